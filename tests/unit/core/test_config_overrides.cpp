// --set section.key=value: parsed as TOML values, validated like the file, located at the
// --set argument.
#include <gtest/gtest.h>

#include "core/config_reader.hpp"
#include "test_schema_fixture.hpp"

namespace frazil::config {
namespace {

const char* kCase =
    "[fluid]\nviscosity = 1e-3\n[time]\nsteps = 10\n"
    "[particles.injection]\nradii = [1e-4]\n";

ResolvedConfig read_with(const Schema& schema, std::vector<std::string> overrides,
                         const char* text = kCase) {
  return read_case_text(schema, text, "case.toml", overrides);
}

std::vector<Diagnostic> errors_with(std::vector<std::string> overrides, const char* text = kCase) {
  const Schema schema = testing::make_test_schema();
  try {
    read_with(schema, std::move(overrides), text);
  } catch (const CaseError& error) {
    return error.diagnostics();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(ConfigOverrides, ReplaceFileValuesAndDefaults) {
  const Schema schema = testing::make_test_schema();
  const ResolvedConfig cfg =
      read_with(schema, {"fluid.viscosity=2.5e-3", "fluid.density = 900", "fluid.verbose=true",
                         "fluid.coupling=simple", "particles.injection.position=[1, 2.5, 0]",
                         "particles.injection.label=\"snow\""});
  EXPECT_EQ(cfg.get_real("fluid.viscosity"), 2.5e-3);
  EXPECT_EQ(cfg.get_real("fluid.density"), 900.0);
  EXPECT_TRUE(cfg.get_bool("fluid.verbose"));
  EXPECT_EQ(cfg.get_string("fluid.coupling"), "simple");
  EXPECT_EQ(cfg.get_vec3("particles.injection.position"), Vec3(1.0, 2.5, 0.0));
  EXPECT_EQ(cfg.get_string("particles.injection.label"), "snow");
  EXPECT_EQ(cfg.entry("fluid.viscosity").origin, Origin::override);
  EXPECT_EQ(cfg.where("fluid.viscosity").file, "--set fluid.viscosity=2.5e-3");
}

TEST(ConfigOverrides, LaterOverridesWin) {
  const Schema schema = testing::make_test_schema();
  const ResolvedConfig cfg = read_with(schema, {"time.steps=5", "time.steps=7"});
  EXPECT_EQ(cfg.get_int("time.steps"), 7);
}

TEST(ConfigOverrides, CanSupplyAMissingRequiredKey) {
  const Schema schema = testing::make_test_schema();
  const ResolvedConfig cfg =
      read_with(schema, {"fluid.viscosity=1e-3"},
                "[time]\nsteps = 1\n[particles.injection]\nradii = [1e-4]\n");
  EXPECT_EQ(cfg.get_real("fluid.viscosity"), 1e-3);
}

TEST(ConfigOverrides, OutOfRangeIsLocatedAtTheArgument) {
  const auto errors = errors_with({"fluid.density=-5"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(),
            "--set fluid.density=-5: error: fluid.density = -5.0 is out of range: must be > 0 "
            "(kg/m^3)");
}

TEST(ConfigOverrides, UnknownKeySuggestsAFullName) {
  const auto errors = errors_with({"fluid.viscosty=1e-3"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message, "unknown key fluid.viscosty; did you mean fluid.viscosity?");
  const auto far = errors_with({"solver.tolerance=1e-3"});
  EXPECT_EQ(far[0].message, "unknown key solver.tolerance; `frazil schema` lists every key");
}

TEST(ConfigOverrides, WrongTypeAndUnparsableValues) {
  EXPECT_EQ(errors_with({"time.steps=2.5"})[0].message,
            "time.steps: expected an integer, found the real number 2.5");
  const std::string garbled = errors_with({"fluid.viscosity=1e-3x"})[0].message;
  EXPECT_EQ(garbled.rfind("fluid.viscosity: cannot read '1e-3x' as a TOML value (", 0), 0u)
      << garbled;
  EXPECT_NE(garbled.find("expected a real number (Pa s)"), std::string::npos) << garbled;
}

TEST(ConfigOverrides, CannotSmuggleInASecondKey) {
  const auto errors = errors_with({"time.steps=3\nfluid.density = -1"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("is more than one TOML value"), std::string::npos)
      << errors[0].message;
}

TEST(ConfigOverrides, MalformedArgument) {
  EXPECT_EQ(errors_with({"time.steps"})[0].message,
            "'time.steps' is not of the form section.key=value (for example --set time.dt=1e-3)");
  EXPECT_EQ(errors_with({"=3"})[0].where.file, "--set =3");
}

TEST(ConfigOverrides, BareStringsForStringAndEnumKeysOnly) {
  const Schema schema = testing::make_test_schema();
  EXPECT_EQ(read_with(schema, {"fluid.coupling=piso"}).get_string("fluid.coupling"), "piso");
  EXPECT_EQ(errors_with({"fluid.coupling=pisoo"})[0].message,
            "fluid.coupling = \"pisoo\" is not one of: simple, piso (did you mean \"piso\"?)");
  EXPECT_EQ(errors_with({"particles.injection.label=a/b"})[0].message.rfind(
                "particles.injection.label = \"a/b\" is not usable as a file name", 0),
            0u);
}

TEST(ConfigOverrides, InvalidUtf8IsRejected) {
  // Found by fuzz_case_reader: a bare string with invalid UTF-8 made case.toml unreadable.
  const auto errors = errors_with({"particles.injection.label=a\xff\xfe"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(), "--set: error: the argument is not valid UTF-8 text");
  EXPECT_EQ(errors_with({"fluid.coupling=\xc0\xaf"})[0].message,  // overlong '/'
            "the argument is not valid UTF-8 text");
  const Schema schema = testing::make_test_schema();
  EXPECT_EQ(read_with(schema, {"fluid.note=caf\xc3\xa9"}).get_string("fluid.note"), "caf\xc3\xa9");
}

TEST(ConfigOverrides, FileErrorsComeBeforeOverrideErrors) {
  const auto errors = errors_with({"time.steps=0"},
                                  "[fluid]\nviscosity = -1.0\n[time]\nsteps = 1\n"
                                  "[particles.injection]\nradii = [1e-4]\n");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].where.file, "case.toml");
  EXPECT_EQ(errors[1].where.file, "--set time.steps=0");
}

}  // namespace
}  // namespace frazil::config
