// system/src/files.cpp: whole files, written atomically, read with a size limit and named errors.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"

namespace survplan {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("survplan-test-files-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(Files, AnAtomicWriteReplacesTheFileWholeAndLeavesNoTemporary) {
  const fs::path dir = fresh_folder("atomic");
  const std::string file = (dir / "out.txt").string();
  write_file_atomically(file, "first\n");
  write_file_atomically(file, "second\n");
  EXPECT_EQ(read_text_file(file, "the test file"), "second\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  EXPECT_THROW(write_file_atomically((dir / "missing" / "out.txt").string(), "x"), InputError);
  fs::remove_all(dir);
}

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Issue #35, finding 1: `--out /dev/stdout > mission.txt` replaced the machine's /dev/stdout link with a regular file
// (the writer followed the link to a regular file and renamed a temporary over the link). A link is followed and
// what it names is written; the file behind the caller's stdout is written in place; the link stays a link.
TEST(Files, AWriteThroughALinkKeepsTheLinkAndWritesTheStandardStreamInPlace) {
  const fs::path dir = fresh_folder("links");
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "target.txt") << "old\n";
  fs::create_symlink(dir / "real" / "target.txt", dir / "link.txt");
  write_file_atomically((dir / "link.txt").string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(contents(dir / "real" / "target.txt"), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // no temporary left
  // A link to the caller's stdout, as /dev/stdout is: in a child whose stdout is a file.
  fs::create_symlink("/proc/self/fd/1", dir / "stdout");
  const fs::path redirected = dir / "mission.txt";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = ::open(redirected.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    try {
      write_file_atomically((dir / "stdout").string(), "mission\n");
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(fs::is_symlink(dir / "stdout"));
  EXPECT_EQ(fs::read_symlink(dir / "stdout"), "/proc/self/fd/1");
  EXPECT_EQ(contents(redirected), "mission\n");
  // A device is written in place, never replaced.
  fs::create_symlink("/dev/null", dir / "null");
  write_file_atomically((dir / "null").string(), "gone\n");
  EXPECT_TRUE(fs::is_symlink(dir / "null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  fs::remove_all(dir);
}

TEST(Files, ReadingNamesTheFileAndRefusesFoldersAndOversizedFiles) {
  const fs::path dir = fresh_folder("read");
  try {
    read_text_file((dir / "nope.txt").string(), "the instance file");
    FAIL() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the instance file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_text_file(dir.string(), "the instance file"), InputError);
  const std::string big = (dir / "big.txt").string();
  std::ofstream(big) << std::string(100, 'x');
  EXPECT_THROW(read_text_file(big, "the file", 99), InputError);
  EXPECT_EQ(read_text_file(big, "the file", 100).size(), 100u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace survplan
