// The schema builder: declarations, their checks, and the texts docs and messages use.
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/config_schema.hpp"
#include "test_schema_fixture.hpp"

namespace frazil::config {
namespace {

TEST(ConfigSchema, BuilderRecordsEveryAttribute) {
  const Schema schema = testing::make_test_schema();
  const KeySpec* density = schema.find_key("fluid.density");
  ASSERT_NE(density, nullptr);
  EXPECT_EQ(density->type, ValueType::real);
  EXPECT_EQ(density->unit, "kg/m^3");
  EXPECT_EQ(density->presence, Presence::defaulted);
  EXPECT_EQ(std::get<double>(*density->default_value), 800.0);
  ASSERT_TRUE(density->min.has_value());
  EXPECT_EQ(density->min->value, 0.0);
  EXPECT_FALSE(density->min->inclusive);
  EXPECT_FALSE(density->max.has_value());
  EXPECT_EQ(density->doc, "Liquid density.");
  EXPECT_EQ(schema.find_key("fluid.viscosity")->presence, Presence::required);
  EXPECT_EQ(schema.find_key("time.steps")->presence, Presence::optional);
  EXPECT_EQ(schema.find_key("fluid.nope"), nullptr);
  EXPECT_EQ(schema.find_key("nope"), nullptr);
}

TEST(ConfigSchema, NestedSectionsMakeTheirParentsTables) {
  const Schema schema = testing::make_test_schema();
  EXPECT_TRUE(schema.is_table("particles"));
  EXPECT_TRUE(schema.is_table("particles.injection"));
  EXPECT_FALSE(schema.is_table("particle"));
  EXPECT_FALSE(schema.is_table("particles.inj"));
  EXPECT_NE(schema.find_key("particles.injection.radii"), nullptr);
}

TEST(ConfigSchema, AllowedTextsReadAsEngineersWriteThem) {
  const Schema schema = testing::make_test_schema();
  EXPECT_EQ(schema.find_key("fluid.density")->allowed_text(), "> 0");
  EXPECT_EQ(schema.find_key("fluid.relaxation")->allowed_text(), "in (0, 1]");
  EXPECT_EQ(schema.find_key("fluid.outer_iterations")->allowed_text(), "in [1, 100]");
  EXPECT_EQ(schema.find_key("fluid.coupling")->allowed_text(), "one of simple, piso");
  EXPECT_EQ(schema.find_key("particles.injection.radii")->allowed_text(),
            "each > 0, at least 1 elements");
  EXPECT_EQ(schema.find_key("particles.injection.position")->type_text(), "array of 3 reals");
  EXPECT_EQ(schema.find_key("fluid.density")->default_text(), "800.0");
  EXPECT_EQ(schema.find_key("fluid.coupling")->default_text(), "\"piso\"");
  EXPECT_EQ(schema.find_key("fluid.viscosity")->default_text(), "required");
}

TEST(ConfigSchema, DeclarationMistakesAreReportedTogether) {
  Schema schema;
  auto s = schema.section("bad", "Broken declarations.");
  s.real("no_doc", "m").default_value(1.0);
  s.real("no_presence", "m").doc("Forgot default/required/optional.");
  s.real("bad_default", "kg/m^3").positive().default_value(-1.0).doc("Default out of range.");
  s.enumeration("bad_choice", {"a", "b"}).default_value("c").doc("Default not a choice.");
  s.integer("group_member").default_value(1).doc("In a group but has a default.");
  s.exactly_one_of({"group_member", "missing"});
  try {
    schema.check_declarations();
    FAIL() << "check_declarations() accepted broken declarations";
  } catch (const std::logic_error& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("bad.no_doc has no doc()"), std::string::npos) << text;
    EXPECT_NE(text.find("bad.no_presence needs default_value(), required() or optional()"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("bad.bad_default: the default is invalid: bad.bad_default = -1.0 is out "
                        "of range: must be > 0"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("bad.bad_choice = \"c\" is not one of: a, b"), std::string::npos) << text;
    EXPECT_NE(text.find("bad.group_member is in an exactly_one_of group and must be optional()"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("unknown key 'missing'"), std::string::npos) << text;
  }
}

TEST(ConfigSchema, RejectsDuplicateAndMalformedNames) {
  Schema schema;
  auto s = schema.section("fluid", "Doc.");
  s.real("density", "kg/m^3").default_value(1.0).doc("d");
  EXPECT_THROW(s.real("density", "kg/m^3"), std::logic_error);
  EXPECT_THROW(s.real("Density", "kg/m^3"), std::logic_error);
  EXPECT_THROW(schema.section("fluid", "again"), std::logic_error);
  EXPECT_THROW(schema.section("Fluid", "bad"), std::logic_error);
  EXPECT_THROW(schema.section("a..b", "bad"), std::logic_error);
}

}  // namespace
}  // namespace frazil::config
