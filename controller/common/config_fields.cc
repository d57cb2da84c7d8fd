#include "controller/common/config_fields.h"

#include <algorithm>
#include <charconv>

namespace handover {

void YamlConfigLoader::field(const std::string& key, std::string& value, const std::vector<std::string>& choices) {
  std::string v = value;
  r_.read(key, v);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string known;
    for (const std::string& ch : choices) known += (known.empty() ? "" : ", ") + ch;
    r_.fail(key, "'" + v + "' is not one of: " + known);
  }
  value = v;
}

void YamlConfigLoader::section(const std::string& key, const std::function<void(ConfigFields&)>& fields) {
  if (!r_.has(key)) return;
  const YamlReader inner = r_.child(key);
  YamlConfigLoader loader(inner);
  fields(loader);
  inner.finish();
}

std::string YamlConfigWriter::exactText(double value) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf), value).ptr;
  return std::string(buf, end);
}

void YamlConfigWriter::field(const std::string& key, std::vector<double>& value, size_t, double, double) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (double v : value) list.push_back(exactText(v));
  list.SetStyle(YAML::EmitterStyle::Flow);
  node_[key] = list;
}

void YamlConfigWriter::field(const std::string& key, Eigen::Vector3d& value, double, double) {
  std::vector<double> v(value.data(), value.data() + 3);
  field(key, v, 3, 0, 0);
}

void YamlConfigWriter::section(const std::string& key, const std::function<void(ConfigFields&)>& fields) {
  YAML::Node inner(YAML::NodeType::Map);
  YamlConfigWriter writer(inner);
  fields(writer);
  node_[key] = inner;
}

}  // namespace handover
