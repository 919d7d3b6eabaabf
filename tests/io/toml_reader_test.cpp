// The TOML cursor's errors: each names the file, the line and the dotted key, a missing required key at
// its table's line.
#include <gtest/gtest.h>

#include <string>

#include "io/toml_reader.hpp"

namespace vac::io {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const TomlError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* text = R"(top = 1
[material]
density_kg_m3 = "heavy"
count = 7
ratio = -2.5

[[models]]
type = "contact"

[[models]]
law = "hertz"
)";

TEST(TomlReader, ErrorsNameTheFileTheLineAndTheDottedKey) {
  const TomlReader r(text, "scene.toml");
  const TomlTable root = r.root();
  const TomlTable m = root.required_table("material");
  EXPECT_EQ(m.path(), "material");
  EXPECT_EQ(error_of([&] { m.number("density_kg_m3"); }),
            "scene.toml:3: key 'material.density_kg_m3': must be a number");
  // A missing required key is reported at the line of the table that lacks it.
  EXPECT_EQ(error_of([&] { m.number("young_modulus_MPa"); }),
            "scene.toml:2: key 'material.young_modulus_MPa': missing (a number is required)");
  EXPECT_EQ(error_of([&] { m.positive("ratio", 1); }),
            "scene.toml:5: key 'material.ratio': must be positive and finite, got -2.5");
  EXPECT_EQ(error_of([&] { m.integer_in("count", 0, 1, 5); }),
            "scene.toml:4: key 'material.count': 7 is out of range: it must lie in [1, 5]");
  EXPECT_NE(error_of([&] {
              m.only_keys({"density_kg_m3", "count"});
            }).find("scene.toml:5: key 'material.ratio': unknown key"),
            std::string::npos);
  const auto models = root.tables("models");
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(models[1].path(), "models[1]");
  EXPECT_EQ(error_of([&] {
              models[1].choice("type", {"contact", "gravity"});
            }),
            "scene.toml:10: key 'models[1].type': missing (one of contact, gravity is required)");
  EXPECT_EQ(error_of([&] { models[0].choice("type", {"gravity"}); }),
            "scene.toml:8: key 'models[0].type': 'contact' is not one of gravity");
  EXPECT_EQ(error_of([&] { root.required_table("run"); }), "scene.toml:1: key 'run': missing (a table is required)");
  EXPECT_EQ(error_of([&] { root.table("top"); }), "scene.toml:1: key 'top': must be a table");
}

TEST(TomlReader, DefaultsApplyOnlyWhereTheKeyIsAbsent) {
  const TomlReader r(text, "scene.toml");
  const TomlTable m = r.root().required_table("material");
  EXPECT_EQ(m.number("absent", 4.5), 4.5);
  EXPECT_EQ(m.integer("count", 1), 7);
  EXPECT_EQ(m.string("absent", "x"), "x");
  EXPECT_FALSE(m.numbers("absent").has_value());
}

TEST(TomlReader, SyntaxErrorsAndMissingFilesNameTheirSource) {
  EXPECT_EQ(error_of([] { TomlReader("a = = 3\n", "bad.toml"); }).rfind("bad.toml:1: ", 0), 0u);
  try {
    TomlReader(std::filesystem::path("/nonexistent/scene.toml"));
    ADD_FAILURE();
  } catch (const MissingFileError& e) {  // an InputError: exit 2 in the CLI, FileNotFoundError in Python
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.toml: no such file");
  }
}

TEST(TomlReader, ItsErrorIsAnInputError) {
  try {
    TomlReader("x = [", "bad.toml");
    FAIL();
  } catch (const InputError&) {}
}

}  // namespace
}  // namespace vac::io

namespace vac::io {
namespace {

// A tier of settings laid over the defaults ([long.case] over [case]): the keys it names are replaced,
// the others kept, the tier's table dropped, and a replaced key's errors name the tier's line.
TEST(TomlReader, AnOverlayReplacesTheKeysItNamesAndKeepsTheirLines) {
  const std::string tiers =
      "[case]\nfractions = [0.2, 0.1]\nkept = 3\n[long.case]\nfractions = [0.2, 0.1, 0.01]\nbad = \"x\"\n";
  TomlReader defaults(tiers, "s.toml");
  EXPECT_EQ(defaults.root().required_table("case").numbers("fractions")->size(), 2u);
  TomlReader tiered(tiers, "s.toml");
  tiered.overlay("long");
  const TomlTable c = tiered.root().required_table("case");
  EXPECT_EQ(*c.numbers("fractions"), (std::vector<double>{0.2, 0.1, 0.01}));
  EXPECT_EQ(c.integer("kept"), 3);
  EXPECT_FALSE(tiered.root().has("long"));
  try {
    c.number("bad");
    ADD_FAILURE();
  } catch (const TomlError& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:6: key 'case.bad'"), std::string::npos) << e.what();
  }
  // Nothing to lay over: no change. A sub-table with no table to replace keys of, or not a table: errors.
  TomlReader plain("[case]\nx = 1\n", "p.toml");
  plain.overlay("long");
  EXPECT_EQ(plain.root().required_table("case").integer("x"), 1);
  for (const char* bad :
       {"[case]\nx = 1\n[long.settings]\ny = 2\n", "[case]\nx = 1\n[long]\ncase = 3\n", "long = 2\n"}) {
    TomlReader r(bad, "b.toml");
    EXPECT_THROW(r.overlay("long"), TomlError) << bad;
  }
}

}  // namespace
}  // namespace vac::io
