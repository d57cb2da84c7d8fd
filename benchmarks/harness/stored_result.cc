#include "benchmarks/harness/stored_result.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "controller/common/input_error.h"

namespace handover {
namespace {

bool hasType(const nlohmann::json& v, JsonType t) {
  switch (t) {
    case JsonType::number: return v.is_number();
    case JsonType::number_or_null: return v.is_number() || v.is_null();
    case JsonType::integer: return v.is_number_integer();
    case JsonType::boolean: return v.is_boolean();
    case JsonType::boolean_or_null: return v.is_boolean() || v.is_null();
    case JsonType::string: return v.is_string();
    case JsonType::string_or_null: return v.is_string() || v.is_null();
    case JsonType::array: return v.is_array();
  }
  return false;
}

const char* typeName(JsonType t) {
  switch (t) {
    case JsonType::number: return "a number";
    case JsonType::number_or_null: return "a number or null";
    case JsonType::integer: return "an integer";
    case JsonType::boolean: return "true or false";
    case JsonType::boolean_or_null: return "true, false or null";
    case JsonType::string: return "a string";
    case JsonType::string_or_null: return "a string or null";
    case JsonType::array: return "a list";
  }
  return "";
}

}  // namespace

std::string schemaError(const nlohmann::json& j, const std::vector<RequiredKey>& keys) {
  if (!j.is_object()) return "not a JSON object";
  for (const RequiredKey& k : keys) {
    const nlohmann::json::json_pointer p(k.pointer);
    if (!j.contains(p)) return k.pointer + ": missing";
    if (!hasType(j.at(p), k.type)) return k.pointer + ": expected " + std::string(typeName(k.type)) + ", found " + j.at(p).dump();
  }
  return "";
}

StoredResult readStoredResult(const std::filesystem::path& path, const std::vector<RequiredKey>& keys,
                              const ResultIdentity& expected) {
  StoredResult out;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    out.reason = "cannot be read";
    return out;
  }
  out.json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (out.json.is_discarded()) {
    out.reason = "not valid JSON (an interrupted write?)";
    return out;
  }
  std::vector<RequiredKey> all = keys;
  for (const auto& [pointer, value] : expected.fields) all.push_back({pointer, value.is_string() ? JsonType::string : JsonType::integer});
  all.push_back({"/config_fingerprint", JsonType::string});
  all.push_back({"/scenario_fingerprint", JsonType::string});
  if (const std::string e = schemaError(out.json, all); !e.empty()) {
    out.reason = "incomplete: " + e;
    return out;
  }
  for (const auto& [pointer, value] : expected.fields) {
    const nlohmann::json& v = out.json.at(nlohmann::json::json_pointer(pointer));
    if (v != value) {
      out.reason = pointer + " is " + v.dump() + ", its path says " + value.dump();
      return out;
    }
  }
  const std::string config = out.json["config_fingerprint"], scenario = out.json["scenario_fingerprint"];
  if (config != expected.config_fingerprint) {
    out.verdict = StoredResult::Verdict::other_configuration;
    out.reason = "run with configuration " + config + ", this run's is " + expected.config_fingerprint;
    return out;
  }
  if (scenario != expected.scenario_fingerprint) {
    out.reason = "its scenario's files have changed since (fingerprint " + scenario + ", now " + expected.scenario_fingerprint + ")";
    return out;
  }
  out.verdict = StoredResult::Verdict::reuse;
  return out;
}

std::optional<nlohmann::json> resumable(const std::filesystem::path& path, const std::vector<RequiredKey>& keys,
                                        const ResultIdentity& expected, const std::string& folder) {
  StoredResult stored = readStoredResult(path, keys, expected);
  if (stored.verdict == StoredResult::Verdict::other_configuration)
    throw InputError(folder, "", "holds results of another configuration (" + path.string() + ": " + stored.reason +
                                     "); give another --out, or remove the folder to start again");
  if (stored.verdict == StoredResult::Verdict::redo) {
    std::fprintf(stderr, "resume: redoing %s: %s\n", path.string().c_str(), stored.reason.c_str());
    return std::nullopt;
  }
  return std::move(stored.json);
}

double numberOrNan(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; }

}  // namespace handover
