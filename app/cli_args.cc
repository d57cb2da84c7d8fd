#include "app/cli_args.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace handover::cli {

const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v)) return "'" + text + "' is not a finite number";
      return "";
    },
    "FINITE");

std::vector<double> parseNumbers(const std::string& option, const std::string& s, int count) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      throw UsageError(option + " '" + s + "': '" + item + "' is not a finite number");
    out.push_back(v);
  }
  if (!s.empty() && s.back() == ',') throw UsageError(option + " '" + s + "': trailing comma");
  if (count >= 0 && static_cast<int>(out.size()) != count)
    throw UsageError(option + " '" + s + "': expected " + std::to_string(count) + " comma-separated numbers, got " +
                     std::to_string(out.size()));
  return out;
}

std::vector<std::string> parseNames(const std::string& option, const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) throw UsageError(option + " '" + s + "': an empty name");
    out.push_back(item);
  }
  if (!s.empty() && s.back() == ',') throw UsageError(option + " '" + s + "': trailing comma");
  return out;
}

}  // namespace handover::cli
