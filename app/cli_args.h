#pragma once
// Command-line options of the form `--name value`, strict: unknown or repeated options, missing or
// malformed values throw UsageError (the program exits with code 2).
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace handover::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The value of --perception: vision or oracle.
std::string perceptionOption(const std::string& value);

class Args {
 public:
  // Parses argv[first..argc) accepting only the options in `allowed` (names without the leading --).
  Args(int argc, char** argv, int first, const std::set<std::string>& allowed);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name) const;  // required
  std::string text(const std::string& name, const std::string& fallback) const;
  int integer(const std::string& name, int fallback, int min, int max) const;
  // A required finite number in [min, max].
  double number(const std::string& name, double min, double max) const;
  // Comma-separated finite numbers, exactly `count` of them (count < 0: any number).
  std::vector<double> numbers(const std::string& name, int count) const;

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace handover::cli
