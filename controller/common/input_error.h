#pragma once
// Bad input (a file, a config key, a command-line value): names the source, the key and the reason.
#include <stdexcept>
#include <string>

namespace handover {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& key, const std::string& reason)
      : std::runtime_error(compose(source, key, reason)), source_(source), key_(key), reason_(reason) {}

  const std::string& source() const { return source_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string compose(const std::string& source, const std::string& key, const std::string& reason) {
    std::string msg = source;
    if (!key.empty()) msg += ": " + key;
    return msg + ": " + reason;
  }
  std::string source_, key_, reason_;
};

}  // namespace handover
