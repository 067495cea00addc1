// Table-driven: every entry of tests/data/bad/catalogue.tsv (the format is in
// tests/data/bad/README.md) runs the built `frazil` with its command line in a fresh folder and
// must exit with its code (2 for input errors), print nothing on stdout, start stderr with
// "LOCATION: error: " (FILE:LINE:COL for text, the file alone for binary input, "frazil" or
// "--set ARG" for the command line) followed by each of its fragments, and leave the results
// folder it was given exactly as it was: a file written before the run and, for the checkpoint
// entries, the results of the run being continued, byte for byte, with nothing added. A case file
// that `frazil check` refuses (the case_ entries) is refused by `frazil run` with the same line.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "restart_harness.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

const fs::path kCatalogueDir = fs::path(FRAZIL_TEST_DATA_DIR) / "bad";

struct BadInput {
  std::string name;
  std::string what;
  std::string command;
  int exit_code = 0;
  std::string location;
  std::vector<std::string> fragments;
};

void PrintTo(const BadInput& entry, std::ostream* out) {
  *out << entry.name << ": frazil " << entry.command;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, separator);) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

std::vector<BadInput> catalogue() {
  std::vector<BadInput> entries;
  std::ifstream in(kCatalogueDir / "catalogue.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == '#') continue;
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, '\t');) fields.push_back(field);
    BadInput entry;
    if (fields.size() >= 6) {
      entry = {fields[0], fields[1],
               fields[2], std::stoi(fields[3]),
               fields[4], std::vector<std::string>(fields.begin() + 5, fields.end())};
    } else {
      entry.name = "malformed_row_" + std::to_string(entries.size() + 1);  // fails below
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::string substitute(std::string text, const fs::path& out) {
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"{dir}", kCatalogueDir.string()},
        {"{out}", out.string()}}) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
      text.replace(at, key.size(), value);
      at += value.size();
    }
  }
  return text;
}

// Every file under `folder` (relative path -> bytes).
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), folder).string()] = slurp(entry.path());
    }
  }
  return files;
}

struct Outcome {
  int exit_code = -1;  // 128 + signal if killed
  std::string out, err;
};

// Runs the built executable with `args` in `cwd`; a run that takes more than a minute is killed
// (a hang is a failure like a crash).
Outcome run_frazil(const std::vector<std::string>& args, const fs::path& cwd,
                   const fs::path& capture) {
  const fs::path out_file = capture.string() + ".out", err_file = capture.string() + ".err";
  const pid_t pid = testing::spawn(args, out_file, err_file, cwd);
  Outcome outcome;
  int status = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > give_up) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  outcome.out = slurp(out_file);
  outcome.err = slurp(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return outcome;
}

class BadInputCatalogue : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputCatalogue, ExitsWithItsCodeAndMessageAndLosesNothing) {
  const BadInput& entry = GetParam();
  ASSERT_FALSE(entry.command.empty()) << "a row of catalogue.tsv has fewer than 6 fields";

  // A fresh folder to run in, holding the results folder the command is given.
  const fs::path cwd =
      fs::temp_directory_path() / ("frazil_bad_" + entry.name + "_" + std::to_string(::getpid()));
  fs::remove_all(cwd);
  const fs::path out = cwd / "results";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "written before the run\n";
  if (fs::is_directory(kCatalogueDir / entry.name / "results")) {
    fs::copy(kCatalogueDir / entry.name / "results", out, fs::copy_options::recursive);
  }
  const std::map<std::string, std::string> before = snapshot(out);

  const Outcome r = run_frazil(split(substitute(entry.command, out), ' '), cwd, cwd);

  EXPECT_EQ(r.exit_code, entry.exit_code) << r.err;
  EXPECT_EQ(r.out, "") << "stdout of a refused input";
  const std::string first = r.err.substr(0, r.err.find('\n'));
  const std::string prefix = substitute(entry.location, out) + ": error: ";
  EXPECT_EQ(first.rfind(prefix, 0), 0u) << "expected: " << prefix << "...\n     got: " << first;
  for (const std::string& fragment : entry.fragments) {
    EXPECT_NE(first.find(substitute(fragment, out)), std::string::npos)
        << "expected the fragment: " << substitute(fragment, out) << "\n     got: " << first;
  }
  EXPECT_TRUE(snapshot(out) == before) << "the results folder changed";
  std::vector<std::string> in_cwd;
  for (const auto& e : fs::directory_iterator(cwd)) in_cwd.push_back(e.path().filename());
  EXPECT_EQ(in_cwd, std::vector<std::string>{"results"}) << "the run wrote beside its folder";

  // A case file that `frazil check` refuses, `frazil run` refuses the same way before it writes.
  if (entry.name.rfind("case_", 0) == 0 && entry.command.rfind("check ", 0) == 0) {
    const std::string command = "run " + entry.command.substr(6) + " --out {out}";
    const Outcome run = run_frazil(split(substitute(command, out), ' '), cwd, cwd);
    EXPECT_EQ(run.exit_code, entry.exit_code) << run.err;
    EXPECT_EQ(run.out, "") << "stdout of a refused run";
    EXPECT_EQ(run.err.substr(0, run.err.find('\n')), first) << "run and check differ";
    EXPECT_TRUE(snapshot(out) == before) << "the refused run changed the results folder";
  }
  fs::remove_all(cwd);
}

std::string entry_name(const ::testing::TestParamInfo<BadInput>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Entries, BadInputCatalogue, ::testing::ValuesIn(catalogue()), entry_name);

TEST(BadInputCatalogueTable, CoversEveryKindOfInput) {
  const std::vector<BadInput> entries = catalogue();
  EXPECT_GE(entries.size(), 40u);
  std::set<std::string> names;
  for (const BadInput& e : entries) EXPECT_TRUE(names.insert(e.name).second) << e.name;
  for (const char* prefix :
       {"case_", "expr_", "msh_v41_ascii_", "msh_v41_binary_", "msh_v22_ascii_", "msh_v22_binary_",
        "geo_", "cli_", "ckpt_", "mismatch_"}) {
    EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                            [&](const BadInput& e) { return e.name.rfind(prefix, 0) == 0; }))
        << "no entry " << prefix << "*";
  }
  EXPECT_TRUE(std::any_of(entries.begin(), entries.end(), [](const BadInput& e) {
    return e.command.rfind("run ", 0) == 0 && e.command.find("--restart") != std::string::npos;
  }));
  // Every class of error the case reader reports, and a case file made bad by --set.
  for (const char* fragment :
       {"unknown key", "did you mean", "expected a real number", "missing required key",
        "is out of range", "is not one of", "TOML syntax error", "elements, expected exactly",
        "may be defined only once", "is not a finite number"}) {
    EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                            [&](const BadInput& e) {
                              return std::any_of(e.fragments.begin(), e.fragments.end(),
                                                 [&](const std::string& f) {
                                                   return f.find(fragment) != std::string::npos;
                                                 });
                            }))
        << "no entry expects \"" << fragment << "\"";
  }
  EXPECT_TRUE(std::any_of(entries.begin(), entries.end(), [](const BadInput& e) {
    return e.name.rfind("case_", 0) == 0 && e.command.find(" --set ") != std::string::npos;
  }));
}

// The catalogue is the single place for these inputs: each file or folder of tests/data/bad/
// (but valid/, the inputs the entries share) belongs to the entry of its name.
TEST(BadInputCatalogueTable, EveryFileBelongsToAnEntry) {
  std::set<std::string> names;
  for (const BadInput& e : catalogue()) names.insert(e.name);
  for (const auto& item : fs::directory_iterator(kCatalogueDir)) {
    const std::string file = item.path().filename().string();
    if (file == "catalogue.tsv" || file == "README.md" || file == "valid") continue;
    EXPECT_TRUE(names.count(item.path().stem().string()) == 1) << file << " is in no entry";
  }
}

// Each entry breaks one thing of a valid input: the shared ones are accepted as they are.
TEST(BadInputCatalogueTable, TheSharedInputsAreValid) {
  const fs::path cwd =
      fs::temp_directory_path() / ("frazil_bad_valid_" + std::to_string(::getpid()));
  fs::create_directories(cwd);
  std::size_t n = 0;
  for (const auto& item : fs::directory_iterator(kCatalogueDir / "valid")) {
    const std::string ext = item.path().extension().string();
    if (ext != ".toml" && ext != ".msh") continue;
    const Outcome r =
        run_frazil({ext == ".toml" ? "check" : "mesh", item.path().string()}, cwd, cwd);
    EXPECT_EQ(r.exit_code, 0) << item.path() << "\n" << r.err;
    ++n;
  }
  EXPECT_EQ(n, 8u);
  fs::remove_all(cwd);
}

}  // namespace
}  // namespace frazil::app
