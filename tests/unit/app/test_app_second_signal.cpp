// A second signal ends `frazil run` at once (src/app/interrupt.hpp), and what it leaves is whole:
// a real run of a small transient fluid case that writes VTK fields every step, a checkpoint
// every 5 steps and a monitor, is sent SIGINT and then, right after or a few milliseconds
// later, SIGTERM. Sent together, the second stops it at once (exit code 130 or 143, whichever
// signal was handled last); later, the run may have finished the first one's checkpoint. Either
// way its results folder holds no temporary file, only complete CSV rows, VTK files whose XML
// closes and whose appended arrays add up to the data written, and checkpoints that read back.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "io/checkpoint_file.hpp"
#include "restart_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = R"(
[case]
name = "second_signal"
solver = "fluid"
[time]
dt = 1e-3
steps = 100000
[output]
every_steps = 1
checkpoint_every_steps = 5
figures = false
[mesh]
generator = "channel"
length = 1.0
height = 0.5
nx = 40
ny = 20
[fluid]
density = 1.0
viscosity = 0.01
[boundary.inlet]
type = "velocity_inlet"
mean_speed = 1.0
[boundary.outlet]
type = "pressure_outlet"
[boundary.bottom]
type = "wall"
[boundary.top]
type = "wall"
[monitor.dp]
type = "pressure_difference"
patches = ["inlet", "outlet"]
)";

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t lines_of(const fs::path& file) {
  const std::string text = slurp(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// A header and rows of as many fields, each row ended by a line break.
std::string csv_problem(const std::string& text) {
  if (text.empty() || text.back() != '\n') return "does not end with a line break";
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  const auto fields = std::count(header.begin(), header.end(), ',');
  int row = 1;
  for (std::string line; std::getline(in, line); ++row) {
    if (std::count(line.begin(), line.end(), ',') != fields) {
      return "row " + std::to_string(row) + " has another number of fields: " + line;
    }
  }
  return {};
}

// Every element opened is closed, in order ("<?...?>" and "<.../>" stand alone).
std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) {
    const std::size_t close = text.find('>', at);
    if (close == std::string::npos) return "a tag is not closed";
    const std::string tag = text.substr(at + 1, close - at - 1);
    if (tag.empty() || tag.front() == '?' || tag.back() == '/') continue;
    const std::string name = tag.substr(tag.front() == '/' ? 1 : 0, tag.find(' '));
    if (tag.front() != '/') {
      open.push_back(name);
    } else if (open.empty() || open.back() != name) {
      return "</" + name + "> closes no open element";
    } else {
      open.pop_back();
    }
  }
  return open.empty() ? std::string() : "<" + open.back() + "> is never closed";
}

// The XML of a VTK file, and for raw appended data (io/vtk_xml.cpp: "_", then per array a
// UInt64 byte count and the bytes) arrays that fill the data exactly.
std::string vtk_problem(const std::string& text) {
  if (text.rfind("<?xml", 0) != 0) return "no XML declaration";
  if (!ends_with(text, "</VTKFile>\n")) return "does not end with </VTKFile>";
  const std::string begin = "<AppendedData encoding=\"raw\">\n   _";
  const std::string end = "\n  </AppendedData>\n</VTKFile>\n";
  const std::size_t at = text.find(begin);
  if (at == std::string::npos) return xml_problem(text);
  if (!ends_with(text, end)) return "the appended data is not followed by its end tags";
  std::size_t pos = at + begin.size();
  const std::size_t data_end = text.size() - end.size();
  while (pos < data_end) {
    std::uint64_t n = 0;
    if (data_end - pos < sizeof n) return "an array's byte count is cut";
    std::memcpy(&n, text.data() + pos, sizeof n);
    if (n > data_end - pos - sizeof n) return "an array runs past the appended data";
    pos += sizeof n + n;
  }
  return xml_problem(text.substr(0, at + begin.size() - 5) + text.substr(data_end));
}

void expect_every_file_whole(const fs::path& results) {
  std::size_t vtk = 0, csv = 0, checkpoints = 0;
  for (const auto& item : fs::recursive_directory_iterator(results)) {
    if (!item.is_regular_file()) continue;
    const fs::path file = item.path();
    const std::string name = file.filename().string();
    EXPECT_NE(name.front(), '.') << "a temporary file is left: " << file;
    const std::string ext = file.extension().string();
    if (ext == ".csv") {
      EXPECT_EQ(csv_problem(slurp(file)), "") << file;
      ++csv;
    } else if (ext == ".vtu" || ext == ".vtp" || ext == ".pvd") {
      EXPECT_EQ(vtk_problem(slurp(file)), "") << file;
      ++vtk;
    } else if (ext == ".fzc") {
      EXPECT_NO_THROW(io::CheckpointFile::read(file)) << file;
      ++checkpoints;
    } else if (name == "log.txt") {
      const std::string log = slurp(file);
      EXPECT_TRUE(log.empty() || log.back() == '\n') << "log.txt ends inside a line";
    }
  }
  EXPECT_GE(csv, 2u) << "series.csv and the monitor's file";
  EXPECT_GE(vtk, 4u) << "fields.pvd and the fields of 3 steps at least";
  EXPECT_GE(checkpoints, 1u) << "the checkpoint of step 5 at least";
}

class SecondSignal : public ::testing::TestWithParam<int> {};

TEST_P(SecondSignal, StopsAtOnceAndLeavesEveryFileWhole) {
  const int delay_ms = GetParam();
  const fs::path dir =
      fs::temp_directory_path() /
      ("frazil_second_signal_" + std::to_string(::getpid()) + "_" + std::to_string(delay_ms));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path kase = dir / "case.toml", results = dir / "results";
  std::ofstream(kase) << kCase;

  const pid_t pid = testing::spawn({"run", kase.string(), "--out", results.string()},
                                   dir / "out.txt", dir / "err.txt");
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_of(results / "series.csv") < 7 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(pid, SIGTERM);  // the process may already be gone when the first signal was quick
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string err = slurp(dir / "err.txt");
  const bool stopped_at_once = err.find("frazil: second signal: stopping now") != std::string::npos;
  if (WIFEXITED(status)) {
    // 128 + the signal handled last: two pending signals may be handled in either order.
    EXPECT_TRUE(WEXITSTATUS(status) == 143 || WEXITSTATUS(status) == 130) << err;
  } else {
    // The first signal's checkpoint and outputs were done and the handlers restored: SIGTERM
    // ended the process on its way out, as it would any program.
    EXPECT_TRUE(delay_ms > 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << err;
    EXPECT_FALSE(stopped_at_once);
  }
  if (delay_ms == 0) {
    EXPECT_TRUE(stopped_at_once) << err;
  }
  expect_every_file_whole(results);
  fs::remove_all(dir);
}

// Milliseconds between the two signals; 0 a few times, as the run may be anywhere in a step.
INSTANTIATE_TEST_SUITE_P(DelaysInMilliseconds, SecondSignal, ::testing::Values(0, 0, 0, 1, 3, 10));

}  // namespace
}  // namespace frazil::app
