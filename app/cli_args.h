#pragma once
// Shared pieces of the sub-commands' options (CLI11 parses them; main.cc turns its errors into exit
// code 2): value checks and comma-separated lists.
#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace handover::cli {

// A value the options allow but the command cannot use (the program exits with code 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A number that is finite (CLI::Range lets NaN through: it compares false both ways).
extern const CLI::Validator kFinite;
// An option given as comma-separated finite numbers, exactly `count` of them (count < 0: any number).
std::vector<double> parseNumbers(const std::string& option, const std::string& text, int count);
// A comma-separated list of names; empty items are refused.
std::vector<std::string> parseNames(const std::string& option, const std::string& text);

}  // namespace handover::cli
