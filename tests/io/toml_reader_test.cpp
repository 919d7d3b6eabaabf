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
  EXPECT_EQ(error_of([&] { m.number("density_kg_m3"); }), "scene.toml:3: key 'material.density_kg_m3': must be a number");
  // A missing required key is reported at the line of the table that lacks it.
  EXPECT_EQ(error_of([&] { m.number("young_modulus_MPa"); }),
            "scene.toml:2: key 'material.young_modulus_MPa': missing (a number is required)");
  EXPECT_EQ(error_of([&] { m.positive("ratio", 1); }), "scene.toml:5: key 'material.ratio': must be positive and finite, got -2.5");
  EXPECT_EQ(error_of([&] { m.integer_in("count", 0, 1, 5); }),
            "scene.toml:4: key 'material.count': 7 is out of range: it must lie in [1, 5]");
  EXPECT_NE(error_of([&] { m.only_keys({"density_kg_m3", "count"}); }).find("scene.toml:5: key 'material.ratio': unknown key"),
            std::string::npos);
  const auto models = root.tables("models");
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(models[1].path(), "models[1]");
  EXPECT_EQ(error_of([&] { models[1].choice("type", {"contact", "gravity"}); }),
            "scene.toml:10: key 'models[1].type': missing (one of contact, gravity is required)");
  EXPECT_EQ(error_of([&] { models[0].choice("type", {"gravity"}); }), "scene.toml:8: key 'models[0].type': 'contact' is not one of gravity");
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
  EXPECT_EQ(error_of([] { TomlReader(std::filesystem::path("/nonexistent/scene.toml")); }), "/nonexistent/scene.toml: no such file");
}

TEST(TomlReader, ItsErrorIsAnInputError) {
  try {
    TomlReader("x = [", "bad.toml");
    FAIL();
  } catch (const InputError&) {
  }
}

}  // namespace
}  // namespace vac::io
