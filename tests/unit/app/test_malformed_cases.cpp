// Table-driven: every file of tests/data/cases/malformed/ is rejected with the message, line
// and key its header states (see malformed_case.hpp).
#include <algorithm>

#include <gtest/gtest.h>

#include "app/case_schema.hpp"
#include "core/config_reader.hpp"
#include "malformed_case.hpp"

namespace frazil::app {
namespace {

using testing::MalformedCase;

class MalformedCaseTest : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedCaseTest, IsRejectedWithLocationKeyAndMessage) {
  const MalformedCase& c = GetParam();
  ASSERT_FALSE(c.expect_at.empty()) << c.file << " has no '# expect-at:' line";
  ASSERT_FALSE(c.expect_message.empty()) << c.file << " has no '# expect-message:' line";
  try {
    config::read_case_file(case_schema(), c.file, c.overrides);
    FAIL() << c.file << " was accepted";
  } catch (const config::CaseError& error) {
    const config::Diagnostic& first = error.diagnostics().front();
    const std::string line = first.to_string();
    EXPECT_EQ(line.rfind(c.expected_prefix(), 0), 0u)
        << "expected the location " << c.expected_prefix() << "\n got: " << line;
    EXPECT_NE(line.find(": error: "), std::string::npos) << line;
    EXPECT_NE(first.message.find(c.expect_message), std::string::npos)
        << "expected the fragment: " << c.expect_message << "\n got: " << line;
    EXPECT_NE(first.message.find(c.expect_key), std::string::npos)
        << "expected the key: " << c.expect_key << "\n got: " << line;
  }
}

std::string case_name(const ::testing::TestParamInfo<MalformedCase>& info) {
  return info.param.file.stem().string();
}

INSTANTIATE_TEST_SUITE_P(Files, MalformedCaseTest, ::testing::ValuesIn(testing::malformed_cases()),
                         case_name);

TEST(MalformedCases, CoverEveryErrorClass) {
  const auto cases = testing::malformed_cases();
  EXPECT_GE(cases.size(), 10u);
  for (const char* fragment :
       {"unknown key", "did you mean", "expected a real number", "missing required key",
        "is out of range", "is not one of", "TOML syntax error", "elements, expected exactly",
        "may be defined only once", "is not a finite number"}) {
    EXPECT_TRUE(std::any_of(cases.begin(), cases.end(),
                            [&](const MalformedCase& c) {
                              return c.expect_message.find(fragment) != std::string::npos;
                            }))
        << "no malformed case expects \"" << fragment << "\"";
  }
  EXPECT_TRUE(std::any_of(cases.begin(), cases.end(),
                          [](const MalformedCase& c) { return !c.overrides.empty(); }));
}

}  // namespace
}  // namespace frazil::app
