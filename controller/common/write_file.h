#pragma once
// Writes a file whole: to a temporary file in the same folder, every write and the close checked,
// synced, then renamed over the target, so that a reader (or a resumed run) never sees half a file and
// a failed write leaves the previous file as it was. Creates the folder. Throws OutputError naming the
// path and the reason; the temporary file is removed.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace handover {

// A result that could not be written (the program exits with code 3).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void writeWhole(const std::filesystem::path& path, const std::string& text);

// Files that belong together (a frame's images and its camera.json): all are written to temporary
// files first, and renamed only once every one is written, so a failure leaves none of them changed.
void writeWholeSet(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// The temporary name writeWhole uses for `path` (same folder and extension: tools that go by the
// extension, like FFmpeg's muxer, can write to it), and the rename into place with its check.
std::filesystem::path temporaryPath(const std::filesystem::path& path);
void renameIntoPlace(const std::filesystem::path& tmp, const std::filesystem::path& path);

// Creates `dir` if needed and checks that a file can be written in it (before any simulation starts).
void checkWritableDir(const std::filesystem::path& dir);

}  // namespace handover
