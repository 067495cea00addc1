// The pre-parse guard that keeps non-ASCII characters outside strings and comments away from
// toml++ (toml_text_guard.hpp), and its use by the case reader.
#include <gtest/gtest.h>

#include "core/config_reader.hpp"
#include "core/toml_text_guard.hpp"
#include "test_schema_fixture.hpp"

namespace frazil::config {
namespace {

// "Ґ" (U+0490) and "é" (U+00E9) in UTF-8.
#define GHE "\xd2\x90"
#define E_ACUTE "\xc3\xa9"

TEST(TomlTextGuard, AcceptsNonAsciiInsideStringsAndComments) {
  for (const char* text : {
           "a = \"" GHE "\"\n",                             // basic string
           "a = '" GHE "'\n",                               // literal string
           "a = \"\"\"\n" GHE "\n\"\"\"\n",                 // multi-line basic
           "a = '''\n" GHE "\n'''\n",                       // multi-line literal
           "a = 1 # " GHE "\n",                             // comment
           "# " GHE "\n[s]\n",                              // comment line
           "\"" GHE "\" = 1\n",                             // quoted key
           "a = \"x\\\"" GHE "\"\n",                        // after an escaped quote: still inside
           "a = \"\"\"x\"\"\"\"\nb = \"" GHE "\"\n",        // closing delimiter with an extra quote
           "a = [\"x\", '" GHE "',\n  \"" GHE "\"]\n",      // array items, one on a new line
           "t = { \"" GHE "\" = 1, k.\"" GHE "\" = 2 }\n",  // inline table, dotted key
           "[a.\"" GHE "\"]\n[[ \"" GHE "\" ]]\n",          // table headers
           "\xEF\xBB\xBF"
           "a = 1\n",  // byte-order mark
       }) {
    EXPECT_FALSE(find_non_ascii_outside_strings(text)) << text;
  }
}

TEST(TomlTextGuard, FindsNonAsciiInKeysAndValuesWithItsPosition) {
  struct Case {
    const char* text;
    int line, column;
    std::uint32_t code_point;
  };
  for (const Case& c : {
           Case{"[s]\nd" GHE "t = 1\n", 2, 2, 0x490},
           Case{"a = \"" E_ACUTE E_ACUTE "\" " GHE "\n", 1, 10, 0x490},  // columns count characters
           Case{"a = 'x'\n" E_ACUTE " = 2\n", 2, 1, 0xE9},
           Case{"a = \"\"\"x\"\"\"\"\n" GHE " = 1\n", 2, 1, 0x490},
           Case{"a = '''x'''\nb = 1" GHE "\n", 2, 6, 0x490},
           Case{"a = [1,\n  2, # " GHE "\n  " GHE "]\n", 3, 3, 0x490},
           // A quote inside a bare value does not open a string (toml++ scans on through it
           // and reached undefined behaviour on U+011D; fuzzer finding).
           Case{"c = 1979-05-\"7T0;2\xc4\x9d\"\n", 1, 19, 0x11D},
           Case{"a = x'" GHE "'\n", 1, 7, 0x490},
       }) {
    const auto found = find_non_ascii_outside_strings(c.text);
    ASSERT_TRUE(found) << c.text;
    EXPECT_EQ(found->line, c.line) << c.text;
    EXPECT_EQ(found->column, c.column) << c.text;
    EXPECT_EQ(found->code_point, c.code_point) << c.text;
  }
}

TEST(TomlTextGuard, LeavesMalformedUtf8ToTheParser) {
  EXPECT_FALSE(find_non_ascii_outside_strings("a\xff = 1\n"));
  EXPECT_FALSE(is_utf8("a\xff"));
  EXPECT_FALSE(is_utf8("\xc0\xaf"));      // overlong '/'
  EXPECT_FALSE(is_utf8("\xed\xa0\x80"));  // surrogate
  EXPECT_TRUE(is_utf8("caf" E_ACUTE " " GHE));
}

TEST(TomlTextGuard, CaseReaderReportsTheCharacterWithFileLineAndColumn) {
  const Schema schema = testing::make_test_schema();
  try {
    read_case_text(schema, "[time]\nst" GHE "eps = 3\n", "case.toml");
    FAIL() << "accepted";
  } catch (const CaseError& error) {
    const std::string text = error.diagnostics().front().to_string();
    EXPECT_EQ(text.rfind("case.toml:2:3: error: ", 0), 0u) << text;
    EXPECT_NE(text.find("U+0490"), std::string::npos) << text;
  }
}

TEST(TomlTextGuard, CaseReaderReportsItInSetValues) {
  const Schema schema = testing::make_test_schema();
  try {
    read_case_text(schema, "[time]\nsteps = 3\n", "case.toml", {"time.steps=" GHE});
    FAIL() << "accepted";
  } catch (const CaseError& error) {
    // Diagnostics of the file (missing keys of the test schema) come first, then --set's.
    const std::string text = error.diagnostics().back().to_string();
    EXPECT_EQ(text.rfind("--set time.steps=" GHE, 0), 0u) << text;
    EXPECT_NE(text.find("U+0490 in the value"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace frazil::config
