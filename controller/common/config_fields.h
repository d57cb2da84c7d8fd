#pragma once
// A configuration struct's keys, listed once (Drake's Serialize pattern). Each struct X has
//   void fields(ConfigFields& f, X& c);
// next to it, naming every member with its valid range (and any condition across members). The strict
// YAML loader (unknown keys, types and ranges are errors naming the file and the key path) and the YAML
// writer walk that one list, so the keys a file may hold and the keys written out cannot disagree.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "controller/common/types.h"
#include "controller/common/yaml_reader.h"

namespace handover {

class ConfigFields {
 public:
  virtual ~ConfigFields() = default;
  virtual void field(const std::string& key, double& value, double min, double max) = 0;
  virtual void field(const std::string& key, int& value, int min, int max) = 0;
  virtual void field(const std::string& key, std::uint64_t& value, std::uint64_t max) = 0;
  virtual void field(const std::string& key, bool& value) = 0;
  virtual void field(const std::string& key, std::vector<double>& value, size_t min_size, double min, double max) = 0;
  virtual void field(const std::string& key, Eigen::Vector3d& value, double min, double max) = 0;
  // One of the names in `choices`.
  virtual void field(const std::string& key, std::string& value, const std::vector<std::string>& choices) = 0;
  // A nested block of keys.
  virtual void section(const std::string& key, const std::function<void(ConfigFields&)>& fields) = 0;
  // A condition across members, checked after them: the loader fails naming `key` if it does not hold.
  virtual void require(bool holds, const std::string& key, const std::string& reason) = 0;
};

// The block `key` holding a struct's own fields.
template <typename C>
void section(ConfigFields& f, const std::string& key, C& c) {
  f.section(key, [&c](ConfigFields& inner) { fields(inner, c); });
}

// Reads a YAML map into a config through its fields: absent keys keep their values.
class YamlConfigLoader final : public ConfigFields {
 public:
  explicit YamlConfigLoader(const YamlReader& reader) : r_(reader) {}
  void field(const std::string& key, double& value, double min, double max) override { r_.read(key, value, min, max); }
  void field(const std::string& key, int& value, int min, int max) override { r_.read(key, value, min, max); }
  void field(const std::string& key, std::uint64_t& value, std::uint64_t max) override { r_.read(key, value, max); }
  void field(const std::string& key, bool& value) override { r_.read(key, value); }
  void field(const std::string& key, std::vector<double>& value, size_t min_size, double min, double max) override {
    r_.read(key, value, min_size, min, max);
  }
  void field(const std::string& key, Eigen::Vector3d& value, double min, double max) override {
    r_.read(key, value, min, max);
  }
  void field(const std::string& key, std::string& value, const std::vector<std::string>& choices) override;
  void section(const std::string& key, const std::function<void(ConfigFields&)>& fields) override;
  void require(bool holds, const std::string& key, const std::string& reason) override {
    if (!holds) r_.fail(key, reason);
  }

 private:
  const YamlReader& r_;
};

// Writes a config's every key as YAML (numbers exactly: they read back to the same bits).
class YamlConfigWriter final : public ConfigFields {
 public:
  explicit YamlConfigWriter(YAML::Node& node) : node_(node) {}
  void field(const std::string& key, double& value, double, double) override { node_[key] = exactText(value); }
  void field(const std::string& key, int& value, int, int) override { node_[key] = value; }
  void field(const std::string& key, std::uint64_t& value, std::uint64_t) override { node_[key] = value; }
  void field(const std::string& key, bool& value) override { node_[key] = value; }
  void field(const std::string& key, std::vector<double>& value, size_t, double, double) override;
  void field(const std::string& key, Eigen::Vector3d& value, double, double) override;
  void field(const std::string& key, std::string& value, const std::vector<std::string>&) override { node_[key] = value; }
  void section(const std::string& key, const std::function<void(ConfigFields&)>& fields) override;
  void require(bool, const std::string&, const std::string&) override {}
  // The shortest decimal text that reads back to the same double.
  static std::string exactText(double value);

 private:
  YAML::Node& node_;
};

// Loads `c` from the map `r` and rejects any key its fields do not name.
template <typename C>
void loadConfig(const YamlReader& r, C& c) {
  YamlConfigLoader loader(r);
  fields(loader, c);
  r.finish();
}

template <typename C>
C loadConfigFile(const std::string& path) {
  C c;
  loadConfig(YamlReader::fromFile(path), c);
  return c;
}

// Every key of `c` with its value (a copy is walked: fields() takes its struct by reference).
template <typename C>
YAML::Node configToYaml(C c) {
  YAML::Node node(YAML::NodeType::Map);
  YamlConfigWriter writer(node);
  fields(writer, c);
  return node;
}

template <typename C>
std::string configToYamlText(const C& c) {
  YAML::Emitter out;
  out << configToYaml(c);
  return out.c_str();
}

}  // namespace handover
