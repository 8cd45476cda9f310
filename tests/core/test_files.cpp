// core/src/files.cpp: whole files, written atomically, read with a size limit and named errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "survplan/core/error.hpp"
#include "survplan/core/files.hpp"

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
