// Whole-file writes: the content lands complete with no temporary file left; a write that cannot happen
// throws OutputError naming the path and leaves what was there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmarks/harness/write_file.h"

namespace handover {
namespace {

namespace fs = std::filesystem;

std::string contentOf(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WriteWhole, ReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "handover_write_whole";
  fs::remove_all(dir);
  writeWhole(dir / "a" / "episode.json", "first\n");  // creates the folders
  writeWhole(dir / "a" / "episode.json", "second\n");
  EXPECT_EQ(contentOf(dir / "a" / "episode.json"), "second\n");
  EXPECT_FALSE(fs::exists(dir / "a" / "episode.json.tmp"));
  fs::remove_all(dir);
}

TEST(WriteWhole, AnImpossibleWriteNamesThePathAndKeepsThePreviousFile) {
  const fs::path dir = fs::temp_directory_path() / "handover_write_whole_bad";
  fs::remove_all(dir);
  writeWhole(dir / "summary.md", "kept\n");
  // A folder where the temporary file would go: opening it fails, the target stays as it was.
  fs::create_directories(dir / "summary.md.tmp");
  try {
    writeWhole(dir / "summary.md", "lost\n");
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "summary.md").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(contentOf(dir / "summary.md"), "kept\n");
  // A file where a folder should be.
  EXPECT_THROW(writeWhole(dir / "summary.md" / "x.json", "{}"), OutputError);
  EXPECT_THROW(checkWritableDir(dir / "summary.md"), OutputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace handover
