#pragma once
// The malformed case files of tests/data/cases/malformed/. Each file states what reading it
// must report, in comment lines at its top:
//
//   # set: time.dt=-2e-3               (optional, repeatable: --set overrides to apply)
//   # expect-at: 12                    (line of the first error, or the --set argument)
//   # expect-key: output.every_steps   (the key the message must name; optional)
//   # expect-message: is out of range  (a fragment of the message)

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace frazil::app::testing {

struct MalformedCase {
  std::filesystem::path file;
  std::vector<std::string> overrides;
  std::string expect_at;
  std::string expect_key;
  std::string expect_message;

  // The expected location prefix of the first diagnostic: "FILE:LINE:" or "--set ARG:".
  std::string expected_prefix() const {
    if (expect_at.rfind("--set", 0) == 0) return expect_at + ":";
    return file.string() + ":" + expect_at + ":";
  }
};

inline std::vector<MalformedCase> malformed_cases() {
  std::vector<MalformedCase> cases;
  const std::filesystem::path dir = std::filesystem::path(FRAZIL_TEST_DATA_DIR) / "cases/malformed";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    MalformedCase c{entry.path(), {}, {}, {}, {}};
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line) && line.rfind("#", 0) == 0;) {
      const auto value_of = [&](const std::string& tag) -> const char* {
        return line.rfind(tag, 0) == 0 ? line.c_str() + tag.size() : nullptr;
      };
      if (const char* v = value_of("# set: ")) c.overrides.emplace_back(v);
      if (const char* v = value_of("# expect-at: ")) c.expect_at = v;
      if (const char* v = value_of("# expect-key: ")) c.expect_key = v;
      if (const char* v = value_of("# expect-message: ")) c.expect_message = v;
    }
    cases.push_back(std::move(c));
  }
  std::sort(cases.begin(), cases.end(),
            [](const MalformedCase& a, const MalformedCase& b) { return a.file < b.file; });
  return cases;
}

}  // namespace frazil::app::testing
