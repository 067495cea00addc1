// The temporary files being written (core/unfinished_files.hpp): remove_unfinished_files()
// removes those tracked at the moment, and only those; AtomicFile tracks its temporary file
// until commit() or its destruction.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/unfinished_files.hpp"

namespace frazil {
namespace {

namespace fs = std::filesystem;

class UnfinishedFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("frazil_unfinished_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(UnfinishedFiles, OnlyTrackedFilesAreRemoved) {
  const fs::path tracked = dir_ / "tracked", released = dir_ / "released";
  std::ofstream(released) << "x";
  { const UnfinishedFile gone(released); }
  const UnfinishedFile tracking(tracked);
  std::ofstream(tracked) << "half";
  remove_unfinished_files();
  EXPECT_FALSE(fs::exists(tracked));
  EXPECT_TRUE(fs::exists(released));
}

TEST_F(UnfinishedFiles, AnAtomicFileIsTrackedUntilCommitted) {
  AtomicFile file(dir_ / "out.txt");
  file.stream() << "written";
  ASSERT_TRUE(fs::exists(file.temporary()));
  remove_unfinished_files();  // as a process ended by a second signal does
  EXPECT_FALSE(fs::exists(file.temporary()));

  AtomicFile done(dir_ / "done.txt");
  done.stream() << "complete";
  done.commit();
  remove_unfinished_files();
  EXPECT_TRUE(fs::exists(dir_ / "done.txt"));
}

TEST_F(UnfinishedFiles, SixtyFiveFilesAtOnceAreTrackedUpToTheTableSize) {
  std::vector<std::unique_ptr<UnfinishedFile>> tracking;
  for (int i = 0; i < 65; ++i) {
    const fs::path file = dir_ / std::to_string(i);
    tracking.push_back(std::make_unique<UnfinishedFile>(file));
    std::ofstream(file) << i;
  }
  remove_unfinished_files();
  int left = 0;
  for (int i = 0; i < 65; ++i) left += fs::exists(dir_ / std::to_string(i)) ? 1 : 0;
  EXPECT_EQ(left, 1) << "64 slots";
}

}  // namespace
}  // namespace frazil
