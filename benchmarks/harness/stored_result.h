#pragma once
// Reading back a result file (an episode, a perception row) when a suite resumes: it is reused only if
// it is whole, has every key a summary reads with its type, is about what its path says, and was
// produced from the same configuration and scenario files. Anything else is redone, or refused.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace handover {

enum class JsonType { number, number_or_null, integer, boolean, boolean_or_null, string, string_or_null, array };

struct RequiredKey {
  std::string pointer;  // JSON pointer, e.g. "/tcp_jerk/median"
  JsonType type;
};

// What the file must say about itself: pointer -> value (e.g. "/scenario" -> "location_x", "/seed" -> 3),
// and the fingerprints (config_fingerprint, scenario_fingerprint at the top level).
struct ResultIdentity {
  std::vector<std::pair<std::string, nlohmann::json>> fields;
  std::string config_fingerprint, scenario_fingerprint;
};

struct StoredResult {
  enum class Verdict {
    reuse,
    redo,                // unreadable, incomplete, about something else, or from changed scenario files
    other_configuration  // complete, but run with another configuration: the folder is someone else's
  };
  Verdict verdict = Verdict::redo;
  std::string reason;  // why it is not reused
  nlohmann::json json;
};

// Empty when `j` has every key of `keys` with its type, else what is wrong ("/tcp_jerk/median: missing").
std::string schemaError(const nlohmann::json& j, const std::vector<RequiredKey>& keys);

StoredResult readStoredResult(const std::filesystem::path& path, const std::vector<RequiredKey>& keys,
                              const ResultIdentity& expected);

// For a suite resuming in `folder`: the stored result to reuse; nullopt, with "resume: redoing FILE:
// reason" on stderr, for one to run again; InputError naming the folder (exit 2) for a result of another
// configuration.
std::optional<nlohmann::json> resumable(const std::filesystem::path& path, const std::vector<RequiredKey>& keys,
                                        const ResultIdentity& expected, const std::string& folder);

// A number as written by nlohmann::json: NaN and infinities were written as null.
double numberOrNan(const nlohmann::json& j);

}  // namespace handover
