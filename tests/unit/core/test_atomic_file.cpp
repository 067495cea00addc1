// Atomic writes: the target holds either the old content or the complete new one, and no
// temporary file is left behind.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace frazil {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("frazil_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::size_t files_in_dir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, CommitWritesTheTargetAndLeavesNoTemporary) {
  write_file_atomically(dir_ / "case.toml", "a = 1\n");
  EXPECT_EQ(read(dir_ / "case.toml"), "a = 1\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFileTest, TargetIsUntouchedUntilCommit) {
  write_file_atomically(dir_ / "data.txt", "old complete content\n");
  {
    AtomicFile file(dir_ / "data.txt");
    EXPECT_EQ(file.temporary().parent_path(), dir_);  // same folder: rename is atomic
    file.stream() << "new, partly written";
    file.stream().flush();
    EXPECT_EQ(read(dir_ / "data.txt"), "old complete content\n");
    EXPECT_TRUE(fs::exists(file.temporary()));
    file.stream() << " and now complete\n";
    file.commit();
    EXPECT_FALSE(fs::exists(file.temporary()));
  }
  EXPECT_EQ(read(dir_ / "data.txt"), "new, partly written and now complete\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFileTest, AbandonedWriteKeepsTheOldFileAndRemovesTheTemporary) {
  write_file_atomically(dir_ / "data.txt", "old\n");
  try {
    AtomicFile file(dir_ / "data.txt");
    file.stream() << "half of the new conte";
    throw RunError("the solver diverged mid-write");
  } catch (const RunError&) {
  }
  EXPECT_EQ(read(dir_ / "data.txt"), "old\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFileTest, BinaryContentIsWrittenVerbatim) {
  const std::string bytes("a\0b\r\n\xff", 6);
  write_file_atomically(dir_ / "raw.bin", bytes);
  EXPECT_EQ(read(dir_ / "raw.bin"), bytes);
}

TEST_F(AtomicFileTest, MissingFolderIsARunErrorNamingThePath) {
  try {
    write_file_atomically(dir_ / "no" / "such" / "file.txt", "x");
    FAIL() << "wrote into a missing folder";
  } catch (const RunError& error) {
    EXPECT_NE(std::string(error.what()).find("file.txt"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace frazil
