// Output files (atomic_file.h): a write that fails at any step, as on a full
// disk, leaves the old file as it was (bytes and mode) and no temporary file
// beside it, and says which path and why; special targets are written in
// place or refused, never replaced by a regular file.
#include "tracer/base/atomic_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/test_scenes.h"
#include "tracer/base/error.h"

namespace tracer {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t files_in(const std::filesystem::path& dir) {
  size_t count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++count;
  return count;
}

mode_t mode_of(const std::string& path) {
  struct stat info {};
  EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
  return info.st_mode & 07777;
}

// The message of the OutputError write_file_atomically throws; "" if none.
std::string write_error(const std::string& path, const std::string& bytes) {
  try {
    write_file_atomically(path, bytes, "test file");
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, FailureAtAnyStepKeepsTheOldFileAndLeavesNoTemporary) {
  for (const auto& [step, doing] :
       {std::pair{WriteStep::create, ""}, std::pair{WriteStep::write, ""},
        std::pair{WriteStep::sync, "fsync: "}, std::pair{WriteStep::close, "close: "},
        std::pair{WriteStep::rename, "rename: "}}) {
    SCOPED_TRACE(int(step));
    const tests::TempDir dir;
    const std::string path = dir.write("frame.png", "the old frame");
    ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
    fail_next_atomic_write_at(step);
    const std::string message = write_error(path, "a new frame, never seen");
    EXPECT_EQ(message, path + ": cannot write test file: " + doing + "No space left on device");
    EXPECT_EQ(read_all(path), "the old frame");
    EXPECT_EQ(mode_of(path), 0600u);
    EXPECT_EQ(files_in(dir.path()), 1u) << "a temporary file was left behind";
    // The failure was for one write only.
    EXPECT_EQ(write_error(path, "the next frame"), "");
    EXPECT_EQ(read_all(path), "the next frame");
  }
}

TEST(AtomicFile, ReplacesAFileKeepingItsModeAndCreatesANewOne) {
  const tests::TempDir dir;
  const std::string path = dir.write("stats.json", "{}");
  ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
  EXPECT_EQ(write_error(path, "{\"a\": 1}"), "");
  EXPECT_EQ(read_all(path), "{\"a\": 1}");
  EXPECT_EQ(mode_of(path), 0640u);
  const std::string fresh = dir.file("new.json");
  EXPECT_EQ(write_error(fresh, ""), "") << "an empty file is a file";
  EXPECT_TRUE(std::filesystem::is_regular_file(fresh));
  EXPECT_EQ(files_in(dir.path()), 2u);
}

TEST(AtomicFile, ALinkKeepsPointingAtItsReplacedTarget) {
  const tests::TempDir dir;
  const std::string target = dir.write("real.png", "old");
  const std::string link = dir.file("link.png");
  std::filesystem::create_symlink(target, link);
  EXPECT_EQ(write_error(link, "new"), "");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(read_all(target), "new");

  const std::string dangling = dir.file("dangling.png");
  std::filesystem::create_symlink(dir.file("nowhere/x.png"), dangling);
  EXPECT_EQ(write_error(dangling, "x"), dangling + ": is a symbolic link to nothing; not written");
}

TEST(AtomicFile, SpecialTargetsAreWrittenInPlaceOrRefused) {
  const tests::TempDir dir;
  EXPECT_EQ(write_error(dir.path().string(), "x"),
            dir.path().string() + ": is a directory; not written");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(write_error(fifo, "x"), fifo + ": is a FIFO with no reader; nothing written");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  // A character device stays a device (as root, a rename would replace it).
  EXPECT_EQ(write_error("/dev/null", "discarded"), "");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  EXPECT_EQ(write_error("", "x"), "empty output path for the test file");
  const std::string missing_folder = dir.file("no/such/folder/out.png");
  EXPECT_EQ(
      write_error(missing_folder, "x").rfind(missing_folder + ": cannot write test file: ", 0), 0u);
}

}  // namespace
}  // namespace tracer
