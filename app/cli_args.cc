#include "app/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace handover::cli {

Args::Args(int argc, char** argv, int first, const std::set<std::string>& allowed) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    const std::string name = arg.substr(2);
    if (!allowed.count(name)) throw UsageError("unknown option '" + arg + "'");
    if (values_.count(name)) throw UsageError("option '" + arg + "' given twice");
    if (i + 1 >= argc) throw UsageError("option '" + arg + "' needs a value");
    values_[name] = argv[++i];
  }
}

std::string Args::text(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing required option '--" + name + "'");
  return it->second;
}

std::string Args::text(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Args::integer(const std::string& name, int fallback, int min, int max) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno != 0 || v < min || v > max)
    throw UsageError("--" + name + " '" + it->second + "': expected an integer in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return static_cast<int>(v);
}

std::string perceptionOption(const std::string& value) {
  if (value != "vision" && value != "oracle") throw UsageError("--perception '" + value + "': expected vision or oracle");
  return value;
}

double Args::number(const std::string& name, double min, double max) const {
  const std::vector<double> v = numbers(name, 1);
  if (v[0] < min || v[0] > max)
    throw UsageError("--" + name + " '" + text(name) + "': expected a number in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v[0];
}

std::vector<double> Args::numbers(const std::string& name, int count) const {
  const std::string s = text(name);
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      throw UsageError("--" + name + " '" + s + "': '" + item + "' is not a finite number");
    out.push_back(v);
  }
  if (!s.empty() && s.back() == ',') throw UsageError("--" + name + " '" + s + "': trailing comma");
  if (count >= 0 && static_cast<int>(out.size()) != count)
    throw UsageError("--" + name + " '" + s + "': expected " + std::to_string(count) + " comma-separated numbers, got " +
                     std::to_string(out.size()));
  return out;
}

}  // namespace handover::cli
