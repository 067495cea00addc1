// The results folder: default location, --out, and clear errors.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/results_folder.hpp"

namespace frazil {
namespace {

namespace fs = std::filesystem;

TEST(ResultsFolder, DefaultIsResultsSlashCaseName) {
  EXPECT_EQ(results_folder_for("filter2d", std::nullopt), fs::path("results/filter2d"));
  EXPECT_EQ(results_folder_for("filter2d", fs::path("/tmp/x")), fs::path("/tmp/x"));
}

TEST(ResultsFolder, CreatesParentsAndAcceptsAnExistingFolder) {
  const fs::path root = fs::temp_directory_path() / "frazil_results_test";
  fs::remove_all(root);
  create_results_folder(root / "a" / "b");
  EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
  EXPECT_NO_THROW(create_results_folder(root / "a" / "b"));
  fs::remove_all(root);
}

TEST(ResultsFolder, AFileInTheWayIsARunError) {
  const fs::path file = fs::temp_directory_path() / "frazil_results_file";
  write_file_atomically(file, "x");
  EXPECT_THROW(create_results_folder(file), RunError);
  fs::remove(file);
}

}  // namespace
}  // namespace frazil
