#pragma once
// Writes a file whole: to a temporary file in the same folder, then renamed over the target, so that a
// reader (or a resumed run) never sees half a file. Creates the folder. Throws std::runtime_error.
#include <filesystem>
#include <string>

namespace handover {

void writeWhole(const std::filesystem::path& path, const std::string& text);

}  // namespace handover
