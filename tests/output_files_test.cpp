// io::StagedOutputs: a run's files appear together or not at all, and a failed run leaves the old files and no
// temporaries or folders of its own behind.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <thread>
#include <fstream>
#include <iterator>
#include <string>

#include "io/output_files.hpp"

namespace fcomb::io {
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
  io::StagedOutputs out;
  out.write(dir / "a.txt", "alpha");
  out.write(dir / "sub" / "deeper" / "b.txt", "beta");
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
    io::StagedOutputs out;
    out.write(dir / "image.png", "new image");
    out.write(dir / "new" / "folder" / "metrics.md", "table");
    // The last output cannot be written: its parent is a regular file.
    EXPECT_THROW(out.write(dir / "image.png" / "x.json", "{}"), io::OutputError);
  }  // destroyed without commit
  EXPECT_EQ(read(dir / "image.png"), "old image");
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(entries(dir), 1u);
}

TEST_F(StagedOutputsTest, StagedPathIsBesideTheTargetAndOwnedUntilCommit) {
  io::StagedOutputs out;
  const fs::path tmp = out.stage(dir / "x.bin");
  EXPECT_EQ(tmp.parent_path(), dir);
  EXPECT_NE(tmp, dir / "x.bin");
  EXPECT_TRUE(fs::exists(tmp));                             // created at once: staging proves the folder writable
  EXPECT_THROW(out.stage(dir / "x.bin"), io::OutputError);  // one file, two outputs: one would be lost
  EXPECT_EQ(out.staged(dir / "x.bin"), tmp);
  std::ofstream(tmp) << "payload";
  out.commit();
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_EQ(read(dir / "x.bin"), "payload");
  EXPECT_THROW(out.stage(dir / "y.bin"), std::logic_error);
}

TEST_F(StagedOutputsTest, WriteFileAtomicallyReplacesInPlace) {
  io::write_file_atomically(dir / "r.json", "1");
  io::write_file_atomically(dir / "r.json", "2");
  EXPECT_EQ(read(dir / "r.json"), "2");
  EXPECT_EQ(entries(dir), 1u);
  EXPECT_THROW(io::write_file_atomically(dir / "r.json" / "under_a_file", "3"), io::OutputError);
  EXPECT_EQ(read(dir / "r.json"), "2");
}

TEST_F(StagedOutputsTest, TheSameFileUnderTwoNamesIsRefused) {
  io::StagedOutputs out;
  out.stage(dir / "x.png");
  EXPECT_THROW(out.stage(dir / "." / "x.png"), io::OutputError);
  fs::create_symlink(dir / "x.png", dir / "link.png");
  std::ofstream(dir / "x.png") << "old";
  EXPECT_THROW(out.stage(dir / "link.png"), io::OutputError);
}

TEST_F(StagedOutputsTest, AnInputIsNeverAnOutput) {
  std::ofstream(dir / "scene.gltf") << "{}";
  std::ofstream(dir / "scene.bin") << "data";
  {
    io::StagedOutputs out;
    out.protect_input(dir / "scene.gltf");
    EXPECT_THROW(out.stage(dir / "scene.gltf"), io::OutputError);
    out.stage(dir / "scene.bin");
    EXPECT_THROW(out.protect_input(dir / "sub" / ".." / "scene.bin"), io::OutputError);  // protected after staging
  }
  EXPECT_EQ(read(dir / "scene.gltf"), "{}");
  EXPECT_EQ(read(dir / "scene.bin"), "data");
}

TEST_F(StagedOutputsTest, FoldersAndDeviceNodesAreRefusedUpFront) {
  fs::create_directories(dir / "folder");
  io::StagedOutputs out;
  EXPECT_THROW(out.stage(dir / "folder"), io::OutputError);
  EXPECT_THROW(out.stage("/dev/null"), io::OutputError);  // renaming over it (as root) would destroy the device node
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(fs::is_directory(dir / "folder"));
}

TEST_F(StagedOutputsTest, AFolderThatAppearsBeforeCommitStopsEveryRename) {
  std::ofstream(dir / "a.txt") << "old a";
  io::StagedOutputs out;
  out.write(dir / "a.txt", "new a");
  out.write(dir / "b.txt", "new b");
  fs::create_directories(dir / "b.txt");
  EXPECT_THROW(out.commit(), io::OutputError);
  EXPECT_EQ(read(dir / "a.txt"), "old a");
}

TEST_F(StagedOutputsTest, AFailedRenameGivesTheReplacedTargetsTheirOldContents) {
  std::ofstream(dir / "a.txt") << "old a";
  std::ofstream(dir / "c.txt") << "old c";
  {
    io::StagedOutputs out;
    out.write(dir / "a.txt", "new a");
    out.write(dir / "b.txt", "new b");
    out.write(dir / "c.txt", "new c");
    // b's temporary becomes a folder: renaming a folder over a file that is not there works, so put a file there.
    const fs::path tb = out.staged(dir / "b.txt");
    fs::remove(tb);
    fs::create_directories(tb / "inside");
    std::ofstream(dir / "b.txt") << "old b";
    EXPECT_THROW(out.commit(), io::OutputError);
    fs::remove_all(tb);
  }
  EXPECT_EQ(read(dir / "a.txt"), "old a");  // renamed, then restored from its hard link
  EXPECT_EQ(read(dir / "b.txt"), "old b");
  EXPECT_EQ(read(dir / "c.txt"), "old c");  // never renamed
  EXPECT_EQ(entries(dir), 3u);              // no temporaries or links left
}

TEST_F(StagedOutputsTest, AFifoIsWrittenNotReplaced) {
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = read(fifo); });
  io::write_file_atomically(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST_F(StagedOutputsTest, ALongLegalNameFitsItsTemporary) {
  const std::string name(250, 'n');  // NAME_MAX is 255: a ".tmpPID" suffix would not fit
  io::write_file_atomically(dir / (name + ".png"), "ok");
  EXPECT_EQ(read(dir / (name + ".png")), "ok");
}

TEST_F(StagedOutputsTest, AShortWriteIsAnErrorAndKeepsTheOldFile) {
  std::ofstream(dir / "big.bin") << "old";
  // A file size limit stands in for a full disk: write() fails with EFBIG, as with ENOSPC.
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  EXPECT_THROW(io::write_file_atomically(dir / "big.bin", std::string(100000, 'x')), io::OutputError);
  EXPECT_THROW(io::write_bytes_checked(dir / "direct.bin", std::string(100000, 'x')), io::OutputError);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(read(dir / "big.bin"), "old");
  EXPECT_FALSE(fs::exists(dir / "direct.bin"));
  EXPECT_EQ(entries(dir), 1u);
}

// SIGINT in the middle of a run (a child of this test, so the test goes on): the temporaries, the folders the
// run created, a scratch folder with files in nested folders and a child the run waits for all go; the process
// ends by the signal.
TEST_F(StagedOutputsTest, SigintRemovesTemporariesCreatedFoldersScratchFoldersAndChildren) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t run = ::fork();
  ASSERT_GE(run, 0);
  if (run == 0) {
    ::close(ready[0]);
    io::install_process_guards();
    io::StagedOutputs out;
    out.write(dir / "new" / "deeper" / "a.png", "image");
    out.write(dir / "b.json", "json");
    const io::ScratchFolder scratch("fcomb-test");
    fs::create_directories(scratch.path() / "data" / "analyze");
    std::ofstream(scratch.path() / "data" / "analyze" / "x.csv") << "1,2";
    std::ofstream(scratch.path() / "top.log") << "log";
    const pid_t sleeper = ::fork();
    if (sleeper == 0) {
      ::execl("/bin/sleep", "sleep", "30", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    io::register_child(sleeper);
    const std::string report = scratch.path().string() + "\n" + std::to_string(sleeper) + "\n";
    (void)!::write(ready[1], report.data(), report.size());
    for (;;) ::pause();
  }
  ::close(ready[1]);
  std::string report;
  char buf[512];
  for (ssize_t r; (r = ::read(ready[0], buf, sizeof buf)) > 0;) {
    report.append(buf, static_cast<std::size_t>(r));
    if (std::count(report.begin(), report.end(), '\n') == 2) break;
  }
  ::close(ready[0]);
  ASSERT_EQ(std::count(report.begin(), report.end(), '\n'), 2) << report;
  const fs::path scratch = report.substr(0, report.find('\n'));
  const pid_t sleeper = std::stoi(report.substr(report.find('\n') + 1));
  EXPECT_TRUE(fs::exists(scratch / "data" / "analyze" / "x.csv"));
  ASSERT_EQ(::kill(run, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(run, &status, 0), run);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_FALSE(fs::exists(scratch));
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(entries(dir), 0u);       // no temporaries
  EXPECT_NE(::kill(sleeper, 0), 0);  // ended (and reaped by the run)
}

}  // namespace
}  // namespace fcomb::io
