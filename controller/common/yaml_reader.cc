#include "controller/common/yaml_reader.h"

#include <cmath>
#include <sstream>

#include "controller/common/input_error.h"

namespace handover {
namespace {

// yaml-cpp keeps every pair of a map with a repeated key and answers lookups with the first, so a
// duplicated key would silently lose its later values: refused, with the path and the line of the repeat.
void refuseDuplicateKeys(const YAML::Node& node, const std::string& source, const std::string& prefix, int depth = 0) {
  if (depth > 64) throw InputError(source, prefix.empty() ? "(top level)" : prefix, "nested deeper than 64 levels");
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& pair : node) {
      const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : "(a non-scalar key)";
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      if (!seen.insert(key).second)
        throw InputError(source, path + " (line " + std::to_string(pair.first.Mark().line + 1) + ")", "duplicated key");
      refuseDuplicateKeys(pair.second, source, path, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      refuseDuplicateKeys(node[i], source, prefix + "[" + std::to_string(i) + "]", depth + 1);
  }
}

YAML::Node checked(YAML::Node node, const std::string& source) {
  refuseDuplicateKeys(node, source, "");
  return node;
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (node_.IsNull()) node_ = YAML::Node(YAML::NodeType::Map);
  if (!node_.IsMap()) throw InputError(source_, prefix_.empty() ? "(top level)" : prefix_, "expected a map of keys");
}

YamlReader YamlReader::fromFile(const std::string& path) {
  try {
    return YamlReader(checked(YAML::LoadFile(path), path), path, "");
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
  }
}

YamlReader YamlReader::fromString(const std::string& text, const std::string& source) {
  try {
    return YamlReader(checked(YAML::Load(text), source), source, "");
  } catch (const YAML::Exception& e) {
    throw InputError(source, "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
  }
}

void YamlReader::fail(const std::string& key, const std::string& reason) const {
  throw InputError(source_, path(key), reason);
}

bool YamlReader::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlReader::get(const std::string& key) const {
  used_->insert(key);
  return node_[key];
}

YamlReader YamlReader::child(const std::string& key) const {
  YAML::Node n = get(key);
  if (!n) fail(key, "missing section");
  return YamlReader(n, source_, path(key));
}

void YamlReader::read(const std::string& key, double& value, double min, double max) const {
  YAML::Node n = get(key);
  if (!n) return;
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) fail(key, "expected a finite number");
  if (v < min || v > max) {
    std::ostringstream ss;
    ss << "value " << v << " outside [" << min << ", " << max << "]";
    fail(key, ss.str());
  }
  value = v;
}

void YamlReader::read(const std::string& key, int& value, int min, int max) const {
  YAML::Node n = get(key);
  if (!n) return;
  int v = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) fail(key, "expected an integer");
  if (v < min || v > max)
    fail(key, "value " + std::to_string(v) + " outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  value = v;
}

void YamlReader::read(const std::string& key, std::uint64_t& value, std::uint64_t max) const {
  YAML::Node n = get(key);
  if (!n) return;
  std::uint64_t v = 0;
  // yaml-cpp wraps negative numbers around: refuse a sign.
  if (!n.IsScalar() || n.Scalar().find('-') != std::string::npos || !YAML::convert<std::uint64_t>::decode(n, v))
    fail(key, "expected a non-negative integer");
  if (v > max) fail(key, "value " + std::to_string(v) + " outside [0, " + std::to_string(max) + "]");
  value = v;
}

void YamlReader::read(const std::string& key, bool& value) const {
  YAML::Node n = get(key);
  if (!n) return;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false");
  value = v;
}

void YamlReader::read(const std::string& key, std::string& value) const {
  YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsScalar()) fail(key, "expected a string");
  value = n.Scalar();
}

void YamlReader::read(const std::string& key, std::vector<double>& value, size_t min_size, double min, double max) const {
  YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsSequence() || n.size() < min_size)
    fail(key, min_size ? "expected a list of at least " + std::to_string(min_size) + " numbers" : "expected a list of numbers");
  std::vector<double> out;
  for (const YAML::Node& item : n) {
    double v = 0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v) || v < min || v > max) {
      std::ostringstream ss;
      ss << "every item must be a number in [" << min << ", " << max << "]";
      fail(key, ss.str());
    }
    out.push_back(v);
  }
  value = out;
}

void YamlReader::read(const std::string& key, Eigen::Vector3d& value) const { read(key, value, -1e9, 1e9); }

void YamlReader::read(const std::string& key, Eigen::Vector3d& value, double min, double max) const {
  std::array<double, 3> v{};
  if (!has(key)) return;
  read(key, v, min, max);
  value = Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d YamlReader::vector3(const std::string& key, double min, double max) const {
  if (!has(key)) fail(key, "missing");
  Eigen::Vector3d v;
  read(key, v, min, max);
  return v;
}

std::vector<YamlReader> YamlReader::list(const std::string& key) const {
  YAML::Node n = get(key);
  std::vector<YamlReader> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list");
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string item = path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw InputError(source_, item, "expected a map of keys");
    out.push_back(YamlReader(n[i], source_, item));
  }
  return out;
}

std::vector<std::string> YamlReader::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

void YamlReader::finish() const {
  for (const std::string& k : keys())
    if (!used_->count(k)) fail(k, "unknown key");
}

}  // namespace handover
