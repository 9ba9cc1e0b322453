// StagedOutputs: a run's files appear together or not at all, and a failed run leaves the old files and no
// temporaries or folders of its own behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli/output_files.hpp"

namespace fcomb::cli {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class StagedOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("fcomb_staged_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::size_t entries(const fs::path& p) const {
    return static_cast<std::size_t>(
        std::distance(fs::recursive_directory_iterator(p), fs::recursive_directory_iterator{}));
  }
  fs::path dir;
};

TEST_F(StagedOutputsTest, NothingIsVisibleBeforeCommitAndEverythingAfter) {
  StagedOutputs out;
  out.write_text(dir / "a.txt", "alpha");
  out.write_text(dir / "sub" / "deeper" / "b.txt", "beta");
  EXPECT_FALSE(fs::exists(dir / "a.txt"));
  EXPECT_FALSE(fs::exists(dir / "sub" / "deeper" / "b.txt"));
  out.commit();
  EXPECT_EQ(read(dir / "a.txt"), "alpha");
  EXPECT_EQ(read(dir / "sub" / "deeper" / "b.txt"), "beta");
  EXPECT_EQ(entries(dir), 4u);  // a.txt, sub, sub/deeper, b.txt: no temporaries left
}

TEST_F(StagedOutputsTest, AFailureBeforeCommitKeepsTheOldFilesAndRemovesTheNewFolders) {
  { std::ofstream(dir / "image.png") << "old image"; }
  {
    StagedOutputs out;
    out.write_text(dir / "image.png", "new image");
    out.write_text(dir / "new" / "folder" / "metrics.md", "table");
    // The last output cannot be written: its parent is a regular file.
    EXPECT_THROW(out.write_text(dir / "image.png" / "x.json", "{}"), OutputError);
  }  // destroyed without commit
  EXPECT_EQ(read(dir / "image.png"), "old image");
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(entries(dir), 1u);
}

TEST_F(StagedOutputsTest, StagedPathIsBesideTheTargetAndOwnedUntilCommit) {
  StagedOutputs out;
  const fs::path tmp = out.stage(dir / "x.bin");
  EXPECT_EQ(tmp.parent_path(), dir);
  EXPECT_NE(tmp, dir / "x.bin");
  EXPECT_TRUE(fs::exists(tmp));  // created at once: staging proves the folder writable
  EXPECT_EQ(out.stage(dir / "x.bin"), tmp);
  std::ofstream(tmp) << "payload";
  out.commit();
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_EQ(read(dir / "x.bin"), "payload");
  EXPECT_THROW(out.stage(dir / "y.bin"), std::logic_error);
}

TEST_F(StagedOutputsTest, WriteFileAtomicallyReplacesInPlace) {
  write_file_atomically(dir / "r.json", "1");
  write_file_atomically(dir / "r.json", "2");
  EXPECT_EQ(read(dir / "r.json"), "2");
  EXPECT_EQ(entries(dir), 1u);
  EXPECT_THROW(write_file_atomically(dir / "r.json" / "under_a_file", "3"), OutputError);
  EXPECT_EQ(read(dir / "r.json"), "2");
}

}  // namespace
}  // namespace fcomb::cli
