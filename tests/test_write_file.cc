// Whole-file writes: the content lands complete with no temporary file left; a write that cannot happen
// throws OutputError naming the path and leaves what was there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "controller/common/write_file.h"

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
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "a"), fs::directory_iterator()), 1);  // no temporary left
  fs::remove_all(dir);
}

TEST(WriteWhole, AnImpossibleWriteNamesThePathAndKeepsThePreviousFile) {
  const fs::path dir = fs::temp_directory_path() / "handover_write_whole_bad";
  fs::remove_all(dir);
  writeWhole(dir / "summary.md", "kept\n");
  // A folder where the temporary file would go: opening it fails, the target stays as it was.
  fs::create_directories(temporaryPath(dir / "summary.md"));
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

TEST(WriteWholeSet, AFailureLeavesEveryFileOfTheSetAsItWas) {
  const fs::path dir = fs::temp_directory_path() / "handover_write_set";
  fs::remove_all(dir);
  writeWholeSet({{dir / "color.png", "c1"}, {dir / "depth.png", "d1"}, {dir / "camera.json", "j1"}});
  EXPECT_EQ(contentOf(dir / "color.png"), "c1");
  EXPECT_EQ(contentOf(dir / "camera.json"), "j1");
  fs::create_directories(temporaryPath(dir / "camera.json"));  // the last file cannot be written
  EXPECT_THROW(writeWholeSet({{dir / "color.png", "c2"}, {dir / "depth.png", "d2"}, {dir / "camera.json", "j2"}}), OutputError);
  EXPECT_EQ(contentOf(dir / "color.png"), "c1");
  EXPECT_EQ(contentOf(dir / "depth.png"), "d1");
  EXPECT_EQ(contentOf(dir / "camera.json"), "j1");
  EXPECT_FALSE(fs::exists(temporaryPath(dir / "color.png")));
  EXPECT_FALSE(fs::exists(temporaryPath(dir / "depth.png")));
  fs::remove_all(dir);
}

TEST(WriteWhole, TheTemporaryKeepsTheExtensionForToolsThatGoByIt) {
  EXPECT_EQ(temporaryPath("/out/run.mp4"), fs::path("/out/.run.tmp.mp4"));
  EXPECT_EQ(temporaryPath("episode.json"), fs::path(".episode.tmp.json"));
}

}  // namespace
}  // namespace handover
