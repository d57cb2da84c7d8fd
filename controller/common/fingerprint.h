#pragma once
// FNV-1a, 64 bit: a stable fingerprint of text (configurations, scenario files) across runs and machines,
// to tell whether a stored result was produced from the same inputs. Not cryptographic.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace handover {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;

inline std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = kFnvOffset) {
  for (const unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

// 16 lowercase hex digits.
inline std::string fingerprintHex(std::uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

}  // namespace handover
