#include "controller/common/write_file.h"

#include <atomic>
#include <thread>
#include <functional>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace handover {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw OutputError("cannot write " + path.string() + ": " + what + ": " + std::strerror(error));
}

}  // namespace

std::filesystem::path temporaryPath(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp.replace_filename("." + path.stem().string() + ".tmp" + path.extension().string());
  return tmp;
}

void renameIntoPlace(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "rename", error);
  }
}

namespace {

void createFolderOf(const std::filesystem::path& path) {
  std::error_code ec;
  if (!path.has_parent_path()) return;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw OutputError("cannot write " + path.string() + ": cannot create its folder: " + ec.message());
}

// Writes `text` to `tmp`, synced and closed; on failure removes it and throws naming `path`.
void writeTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path, const std::string& text) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "open " + tmp.filename().string(), errno);
  const char* p = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail(path, "write", error);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, "sync", error);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "close", error);
  }
}

}  // namespace

void writeWhole(const std::filesystem::path& path, const std::string& text) {
  createFolderOf(path);
  const std::filesystem::path tmp = temporaryPath(path);
  writeTemporary(tmp, path, text);
  renameIntoPlace(tmp, path);
}

void writeWholeSet(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::filesystem::path> written;
  try {
    for (const auto& [path, text] : files) {
      createFolderOf(path);
      writeTemporary(temporaryPath(path), path, text);
      written.push_back(temporaryPath(path));
    }
  } catch (...) {
    for (const auto& tmp : written) ::unlink(tmp.c_str());
    throw;
  }
  for (const auto& [path, text] : files) renameIntoPlace(temporaryPath(path), path);
}

void checkWritableDir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw OutputError("cannot write to " + dir.string() + ": " + (ec ? ec.message() : std::string("not a folder")));
  // Named per process and thread: the shards of a sweep start together in one folder.
  static std::atomic<unsigned> count{0};
  const std::filesystem::path probe = dir / (".handover_write_probe." + std::to_string(::getpid()) + "." +
                                             std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id())) + "." +
                                             std::to_string(count++));
  writeWhole(probe, "");
  std::filesystem::remove(probe, ec);
}

}  // namespace handover
