#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "app/commands.h"

namespace handover::cli {

int runTrainer(int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path trainer = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "handover-train";
  if (!std::filesystem::exists(trainer)) {
    std::cerr << "handover train: " << trainer.string() << " was not built (it needs Debian's libtorch-dev: scripts/setup.sh "
              << "installs it)\n";
    return 2;
  }
  std::vector<char*> args{const_cast<char*>(trainer.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(trainer.c_str(), args.data());
  std::cerr << "handover train: cannot run " << trainer.string() << ": " << std::strerror(errno) << "\n";
  return 3;
}

}  // namespace handover::cli
