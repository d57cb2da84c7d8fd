#include "controller/common/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/depthguard.h>

#include "controller/common/fingerprint.h"
#include "controller/common/input_error.h"

namespace handover {
namespace {

// What a node holds, in words, for type errors ("expected a number, found a list").
std::string found(const YAML::Node& n) {
  if (n.IsSequence()) return "found a list";
  if (n.IsMap()) return "found a map";
  if (n.IsNull()) return "found nothing";
  std::string text = n.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return "found '" + text + "'";
}

// yaml-cpp keeps every pair of a map with a repeated key and answers lookups with the first, so a
// duplicated key would silently lose its later values: refused, with the path and the line of the repeat.
// `budget` counts the values visited: aliases can make a small file stand for billions of them.
void refuseDuplicateKeys(const YAML::Node& node, const std::string& source, const std::string& prefix, long& budget,
                         int depth = 0) {
  const std::string where = prefix.empty() ? "(top level)" : prefix;
  if (depth > YamlReader::kMaxDepth)
    throw InputError(source, where, "nested deeper than " + std::to_string(YamlReader::kMaxDepth) + " levels");
  if (--budget < 0)
    throw InputError(source, where, "more than " + std::to_string(YamlReader::kMaxValues) + " values (aliases repeated?)");
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& pair : node) {
      if (!pair.first.IsScalar())
        throw InputError(source, (prefix.empty() ? "" : prefix + " ") + "(line " + std::to_string(pair.first.Mark().line + 1) + ")",
                         "a key must be a name, " + found(pair.first));
      const std::string key = pair.first.Scalar();
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      if (!seen.insert(key).second)
        throw InputError(source, path + " (line " + std::to_string(pair.first.Mark().line + 1) + ")", "duplicated key");
      refuseDuplicateKeys(pair.second, source, path, budget, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      refuseDuplicateKeys(node[i], source, prefix + "[" + std::to_string(i) + "]", budget, depth + 1);
  }
}

YAML::Node checked(YAML::Node node, const std::string& source) {
  long budget = YamlReader::kMaxValues;
  refuseDuplicateKeys(node, source, "", budget);
  return node;
}

// Flow brackets deeper than the limit, counted on the text: the parser recurses once per level, so a
// file of nested brackets is refused before it is parsed (the line is that of the first bracket too deep).
void refuseDeepFlow(const std::string& text, const std::string& source) {
  int depth = 0, line = 1;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      if (!quote) continue;
    }
    if (quote) {
      if (c == quote && !(quote == '"' && i > 0 && text[i - 1] == '\\')) quote = 0;
      continue;
    }
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // a comment
    } else if ((c == '"' || c == '\'') && depth > 0) {
      quote = c;  // only inside brackets: in block style an apostrophe may sit inside plain text
    } else if (c == '[' || c == '{') {
      if (++depth > YamlReader::kMaxDepth)
        throw InputError(source, "line " + std::to_string(line),
                         "nested deeper than " + std::to_string(YamlReader::kMaxDepth) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

std::string YamlReader::readText(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "", "cannot open file: no such file");
  if (fs::is_directory(status)) throw InputError(path, "", "is a directory, not a YAML file");
  if (!fs::is_regular_file(status)) throw InputError(path, "", "not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "", "cannot read file: " + ec.message());
  if (size > kMaxBytes)
    throw InputError(path, "", "file of " + std::to_string(size) + " bytes, larger than the " +
                                   std::to_string(kMaxBytes >> 10) + " KiB a YAML input may have");
  std::ifstream in(path, std::ios::binary);
  std::string text(size, '\0');
  if (!in || !in.read(text.data(), static_cast<std::streamsize>(size))) throw InputError(path, "", "cannot read file");
  return text;
}

YamlReader::YamlReader(YAML::Node node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)),
      used_(std::make_shared<std::set<std::string>>()) {
  if (node_.IsNull()) node_ = YAML::Node(YAML::NodeType::Map);
  if (!node_.IsMap()) throw InputError(source_, prefix_.empty() ? "(top level)" : prefix_, "expected a map of keys, " + found(node_));
}

YamlReader YamlReader::fromFile(const std::string& path) { return fromString(readText(path), path); }

YamlReader YamlReader::fromString(const std::string& text, const std::string& source) {
  if (text.size() > kMaxBytes) throw InputError(source, "", "larger than the " + std::to_string(kMaxBytes >> 10) + " KiB a YAML input may have");
  refuseDeepFlow(text, source);
  try {
    YamlReader r(checked(YAML::Load(text), source), source, "");
    r.fingerprint_ = fnv1a(text);
    return r;
  } catch (const YAML::DeepRecursion& e) {  // its message says "bad file"
    throw InputError(source, "line " + std::to_string(e.mark.line + 1),
                     "nested deeper than " + std::to_string(kMaxDepth) + " levels");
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
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) fail(key, "expected a finite number, " + found(n));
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
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) fail(key, "expected an integer, " + found(n));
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
    fail(key, "expected a non-negative integer, " + found(n));
  if (v > max) fail(key, "value " + std::to_string(v) + " outside [0, " + std::to_string(max) + "]");
  value = v;
}

void YamlReader::read(const std::string& key, bool& value) const {
  YAML::Node n = get(key);
  if (!n) return;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false, " + found(n));
  value = v;
}

void YamlReader::read(const std::string& key, std::string& value) const {
  YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsScalar()) fail(key, "expected a string, " + found(n));
  value = n.Scalar();
}

void YamlReader::read(const std::string& key, std::vector<double>& value, size_t min_size, double min, double max) const {
  YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsSequence() || n.size() < min_size)
    fail(key, (min_size ? "expected a list of at least " + std::to_string(min_size) + " numbers, " : std::string("expected a list of numbers, ")) +
                  (n.IsSequence() ? "found " + std::to_string(n.size()) : found(n)));
  std::vector<double> out;
  for (const YAML::Node& item : n) {
    double v = 0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v) || v < min || v > max) {
      std::ostringstream ss;
      ss << "item " << out.size() << " must be a number in [" << min << ", " << max << "], " << found(item);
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
  if (!n.IsSequence()) fail(key, "expected a list, " + found(n));
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string item = path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw InputError(source_, item, "expected a map of keys, " + found(n[i]));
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
