// Reading case text against a schema: values, defaults, and each class of error with its
// location, key and allowed values. (Whole malformed case files: tests/unit/app.)
#include <gtest/gtest.h>

#include "core/config_reader.hpp"
#include "test_schema_fixture.hpp"

namespace frazil::config {
namespace {

const char* kValid = R"(
[fluid]
viscosity = 1.5e-3
density = 810      # an integer is accepted for a real
coupling = "simple"

[time]
steps = 40

[particles.injection]
radii = [1e-4, 2e-4]
)";

// The first diagnostic of an invalid case (fails the test if the case is valid).
Diagnostic first_error(std::string_view text, std::vector<std::string> overrides = {}) {
  const Schema schema = testing::make_test_schema();
  try {
    read_case_text(schema, text, "case.toml", overrides);
  } catch (const CaseError& error) {
    EXPECT_FALSE(error.diagnostics().empty());
    EXPECT_EQ(std::string(error.what()), error.diagnostics().front().to_string());
    return error.diagnostics().front();
  }
  ADD_FAILURE() << "the case was accepted:\n" << text;
  return {};
}

TEST(ConfigReader, ReadsValuesAndFillsDefaults) {
  const Schema schema = testing::make_test_schema();
  const ResolvedConfig cfg = read_case_text(schema, kValid, "case.toml");
  EXPECT_EQ(cfg.get_real("fluid.viscosity"), 1.5e-3);
  EXPECT_EQ(cfg.get_real("fluid.density"), 810.0);
  EXPECT_EQ(cfg.get_string("fluid.coupling"), "simple");
  EXPECT_EQ(cfg.get_int("fluid.outer_iterations"), 3);  // default
  EXPECT_FALSE(cfg.get_bool("fluid.verbose"));          // default
  EXPECT_EQ(cfg.get_int("time.steps"), 40);
  EXPECT_FALSE(cfg.has("time.end_time"));
  EXPECT_EQ(cfg.get_real_array("particles.injection.radii"), (std::vector<double>{1e-4, 2e-4}));
  EXPECT_EQ(cfg.get_vec3("particles.injection.position"), Vec3(0.0, 0.0, 0.0));
  EXPECT_EQ(cfg.get_string("particles.injection.label"), "ice");
  EXPECT_EQ(cfg.entry("fluid.density").origin, Origin::file);
  EXPECT_EQ(cfg.entry("fluid.relaxation").origin, Origin::default_value);
}

TEST(ConfigReader, RemembersWhereEachValueIs) {
  const Schema schema = testing::make_test_schema();
  const ResolvedConfig cfg = read_case_text(schema, kValid, "case.toml");
  const SourceLocation where = cfg.where("fluid.density");
  EXPECT_EQ(where.file, "case.toml");
  EXPECT_EQ(where.line, 4);
  EXPECT_EQ(where.column, 11);
  const InputError late = cfg.error_at("fluid.coupling", "needs a finer mesh");
  EXPECT_STREQ(late.what(), "case.toml:5:12: error: fluid.coupling: needs a finer mesh");
}

TEST(ConfigReader, MisuseOfTheResolvedConfigIsAProgrammingError) {
  const Schema schema = testing::make_test_schema();
  const ResolvedConfig cfg = read_case_text(schema, kValid, "case.toml");
  EXPECT_THROW((void)cfg.get_real("fluid.densty"), std::logic_error);   // not declared
  EXPECT_THROW((void)cfg.get_int("fluid.density"), std::logic_error);   // wrong type
  EXPECT_THROW((void)cfg.get_real("time.end_time"), std::logic_error);  // optional, absent
}

TEST(ConfigReader, UnknownKeySuggestsTheClosestOne) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = 1e-3\ndensty = 800\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.where.line, 3);
  EXPECT_EQ(d.where.column, 1);
  EXPECT_NE(d.message.find("unknown key fluid.densty; did you mean fluid.density?"),
            std::string::npos)
      << d.message;
}

TEST(ConfigReader, UnknownNestedTableListsTheValidOnes) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = 1e-3\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4]\n[particles.wall]\n");
  EXPECT_EQ(d.where.line, 7);
  EXPECT_NE(d.message.find("unknown section [particles.wall] (tables of [particles]: injection)"),
            std::string::npos)
      << d.message;
}

TEST(ConfigReader, WrongTypeSaysWhatWasFoundAndExpected) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = \"thick\"\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 13);
  EXPECT_EQ(d.message,
            "fluid.viscosity: expected a real number (Pa s), found the string \"thick\"");
}

TEST(ConfigReader, BoolIsNotANumber) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = true\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.message, "fluid.viscosity: expected a real number (Pa s), found true");
}

TEST(ConfigReader, MissingRequiredKeyPointsAtItsSection) {
  const Diagnostic d = first_error(
      "[time]\nsteps = 1\n[fluid]\ndensity = 900.0\n"
      "[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.where.line, 3);
  EXPECT_NE(d.message.find("missing required key fluid.viscosity"), std::string::npos) << d.message;
}

TEST(ConfigReader, MissingRequiredSectionHasTheFileOnly) {
  const Diagnostic d = first_error("[time]\nsteps = 1\n[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.where.file, "case.toml");
  EXPECT_EQ(d.where.line, 0);
  EXPECT_EQ(d.to_string().rfind("case.toml: error: missing required key fluid.viscosity", 0), 0u)
      << d.to_string();
}

TEST(ConfigReader, OutOfRangeBoundsAreInclusiveOrExclusiveAsDeclared) {
  const char* base =
      "[fluid]\nviscosity = 1e-3\nrelaxation = {}\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4]\n";
  const Schema schema = testing::make_test_schema();
  const auto with = [&](const char* value) {
    std::string text(base);
    text.replace(text.find("{}"), 2, value);
    return text;
  };
  EXPECT_EQ(read_case_text(schema, with("1.0"), "c").get_real("fluid.relaxation"), 1.0);
  EXPECT_EQ(read_case_text(schema, with("1e-9"), "c").get_real("fluid.relaxation"), 1e-9);
  EXPECT_EQ(first_error(with("0.0")).message,
            "fluid.relaxation = 0.0 is out of range: must be in (0, 1]");
  EXPECT_EQ(first_error(with("1.0000001")).message,
            "fluid.relaxation = 1.0000001 is out of range: must be in (0, 1]");
}

TEST(ConfigReader, NegativeDensityIsRejectedAsNonPhysical) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = 1e-3\ndensity = -800\n[time]\n"
      "steps = 1\n[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.where.line, 3);
  EXPECT_EQ(d.message, "fluid.density = -800.0 is out of range: must be > 0 (kg/m^3)");
}

TEST(ConfigReader, NanIsNeverAValidReal) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = nan\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.message, "fluid.viscosity = nan is not a finite number (Pa s)");
}

TEST(ConfigReader, BadEnumValueSuggestsTheClosestChoice) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = 1e-3\ncoupling = \"simpel\"\n[time]\n"
      "steps = 1\n[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(d.message,
            "fluid.coupling = \"simpel\" is not one of: simple, piso (did you mean \"simple\"?)");
}

TEST(ConfigReader, ArrayElementsAreCheckedOneByOne) {
  const Diagnostic d = first_error(
      "[fluid]\nviscosity = 1e-3\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = [1e-4, -2e-4]\n");
  EXPECT_EQ(d.message, "particles.injection.radii[1] = -0.0002 is out of range: must be > 0 (m)");
  const Diagnostic empty = first_error(
      "[fluid]\nviscosity = 1e-3\n[time]\nsteps = 1\n"
      "[particles.injection]\nradii = []\n");
  EXPECT_EQ(empty.message, "particles.injection.radii has 0 elements, expected at least 1");
}

TEST(ConfigReader, SyntaxErrorHasTomlsLocation) {
  const Diagnostic d = first_error("[fluid]\nviscosity = = 1e-3\n");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_GT(d.where.column, 0);
  EXPECT_EQ(d.message.rfind("TOML syntax error: ", 0), 0u) << d.message;
}

TEST(ConfigReader, DuplicateKeyIsASyntaxError) {
  const Diagnostic d = first_error("[fluid]\nviscosity = 1e-3\nviscosity = 2e-3\n");
  EXPECT_EQ(d.where.line, 3);
  EXPECT_NE(d.message.find("viscosity"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("may be defined only once"), std::string::npos) << d.message;
}

TEST(ConfigReader, ExactlyOneOfGroup) {
  const char* both =
      "[fluid]\nviscosity = 1e-3\n[time]\nsteps = 1\nend_time = 2.0\n"
      "[particles.injection]\nradii = [1e-4]\n";
  const Diagnostic d = first_error(both);
  EXPECT_EQ(d.where.line, 4);  // the later of the two in key order
  EXPECT_EQ(d.message,
            "[time] needs exactly one of time.end_time or time.steps, but end_time and steps "
            "are given");
  const Diagnostic none =
      first_error("[fluid]\nviscosity = 1e-3\n[time]\n[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(none.where.line, 3);
  EXPECT_EQ(none.message, "[time] needs exactly one of time.end_time or time.steps; none is given");
}

TEST(ConfigReader, InvalidValueIsNotAlsoReportedMissing) {
  const Schema schema = testing::make_test_schema();
  try {
    read_case_text(schema,
                   "[fluid]\nviscosity = -1.0\n[time]\nsteps = 0\n"
                   "[particles.injection]\nradii = [1e-4]\n",
                   "case.toml");
    FAIL() << "accepted";
  } catch (const CaseError& error) {
    ASSERT_EQ(error.diagnostics().size(), 2u);
    EXPECT_EQ(error.diagnostics()[0].where.line, 2);
    EXPECT_EQ(error.diagnostics()[1].where.line, 4);
    EXPECT_EQ(error.diagnostics()[1].message, "time.steps = 0 is out of range: must be >= 1");
  }
}

TEST(ConfigReader, AllErrorsAreCollectedInFileOrder) {
  const Schema schema = testing::make_test_schema();
  try {
    read_case_text(schema,
                   "[time]\nsteps = 1\nbogus = 1\n[fluid]\nviscosity = -1.0\nx = 2\n"
                   "[particles.injection]\nradii = [1e-4]\n",
                   "case.toml");
    FAIL() << "accepted";
  } catch (const CaseError& error) {
    std::vector<int> lines;
    for (const Diagnostic& d : error.diagnostics()) lines.push_back(d.where.line);
    EXPECT_EQ(lines, (std::vector<int>{3, 5, 6}));
  }
}

TEST(ConfigReader, MissingFileIsAnInputError) {
  const Schema schema = testing::make_test_schema();
  try {
    read_case_file(schema, "/nonexistent/case.toml");
    FAIL() << "accepted";
  } catch (const CaseError&) {
    FAIL() << "a missing file is not a case error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/case.toml: error: no such case file");
  }
}

}  // namespace
}  // namespace frazil::config
