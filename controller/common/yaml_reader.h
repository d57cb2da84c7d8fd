#pragma once
// Strict reading of YAML configuration into typed structs: every value is type- and range-checked, and
// finish() rejects keys nobody read. Errors name the file, the key path and the reason.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "controller/common/types.h"

namespace handover {

class YamlReader {
 public:
  static constexpr size_t kMaxBytes = 1 << 20;  // the largest shipped file is ~5 KiB
  static constexpr int kMaxDepth = 64;          // nesting of maps and lists
  static constexpr long kMaxValues = 100000;    // keys and items, aliases counted at each use

  // Refuses a path that is missing, a directory, or larger than kMaxBytes (InputError naming it).
  static std::string readText(const std::string& path);
  static YamlReader fromFile(const std::string& path);
  static YamlReader fromString(const std::string& text, const std::string& source);

  bool has(const std::string& key) const;
  // A nested map; its keys are checked by its own finish().
  YamlReader child(const std::string& key) const;
  // Each read leaves `value` untouched when the key is absent.
  void read(const std::string& key, double& value, double min, double max) const;
  void read(const std::string& key, int& value, int min, int max) const;
  void read(const std::string& key, std::uint64_t& value, std::uint64_t max) const;
  void read(const std::string& key, bool& value) const;
  void read(const std::string& key, std::string& value) const;
  void read(const std::string& key, std::vector<double>& value, size_t min_size, double min, double max) const;
  void read(const std::string& key, Eigen::Vector3d& value) const;
  void read(const std::string& key, Eigen::Vector3d& value, double min, double max) const;
  // Exactly N numbers, each in [min, max].
  template <size_t N>
  void read(const std::string& key, std::array<double, N>& value, double min, double max) const {
    if (!has(key)) return;
    std::vector<double> v;
    read(key, v, 0, min, max);
    if (v.size() != N) fail(key, "expected " + std::to_string(N) + " numbers");
    std::copy(v.begin(), v.end(), value.begin());
  }
  // A required [x, y, z], each in [min, max].
  Eigen::Vector3d vector3(const std::string& key, double min, double max) const;
  // The raw node (marked as read), for structures the typed reads do not cover; null if absent.
  YAML::Node raw(const std::string& key) const { return get(key); }
  // A list of maps (e.g. an object's parts): one reader per item, named key[i] in errors.
  // Fails if the key is present but not a list of maps; empty if absent.
  std::vector<YamlReader> list(const std::string& key) const;
  // Keys of this map, in file order.
  std::vector<std::string> keys() const;
  void finish() const;  // throws InputError for any key not read

  const std::string& source() const { return source_; }
  // A hash of the whole text read (fingerprint.h): what an episode was run from.
  std::uint64_t fingerprint() const { return fingerprint_; }
  std::string path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  YamlReader(YAML::Node node, std::string source, std::string prefix);
  YAML::Node get(const std::string& key) const;

  YAML::Node node_;
  std::string source_, prefix_;
  std::shared_ptr<std::set<std::string>> used_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace handover
