// The writers' columns (output/figure_columns.hpp) and the scene warnings (output/diagnosis.hpp): what a
// Model reports becomes a column by its name, summed where several Models report it, and a scene that
// cannot come to rest is named before it runs.
#include <gtest/gtest.h>

#include <string>

#include "dem/scene_reader.hpp"
#include "output/diagnosis.hpp"
#include "output/figure_columns.hpp"

namespace vac::output {
namespace {

dem::Snapshot two_particles() {
  dem::Snapshot s;
  s.position = {{0, 0}, {10, 0}};
  dem::ModelFigures first, second;
  first.model = "supports";
  first.particle_vectors.push_back({"reaction_N_per_mm", {{1, 2}, {0, 0}}});
  first.particle_scalars.push_back({"spin_N_mm_per_mm", {3, 4}});
  second.model = "supports";
  second.particle_vectors.push_back({"reaction_N_per_mm", {{0.5, 0}, {0, -1}}});
  second.particle_vectors.push_back({"pull_N_per_mm", {{7, 7}, {8, 8}}});
  s.models = {first, second};
  return s;
}

TEST(FigureColumns, AVectorReportedTwiceIsOneColumnOfTheSumsInReportOrder) {
  const std::vector<VectorColumn> v = vector_columns(two_particles());
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].name, "reaction_N_per_mm");
  EXPECT_EQ(v[0].values[0].x, 1.5);
  EXPECT_EQ(v[0].values[0].y, 2.0);
  EXPECT_EQ(v[0].values[1].y, -1.0);
  EXPECT_EQ(v[1].name, "pull_N_per_mm");
  EXPECT_EQ(v[1].values[1].x, 8.0);
  const std::vector<ScalarColumn> s = scalar_columns(two_particles());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].name, "spin_N_mm_per_mm");
  EXPECT_EQ(s[0].values[1], 4.0);
}

const std::string triangle_scene = "[particles]\nsource = \"generator\"\ngenerator = \"triangle\"\n";

TEST(SceneWarnings, NoContactModelAndGravityWithoutSupportsAreNamedAndNothingElse) {
  auto warnings = [](const std::string& models) {
    return scene_warnings(dem::read_scene_text(triangle_scene + models, "w.toml"));
  };
  const auto none = warnings("[[models]]\ntype = \"gravity\"\n");
  ASSERT_EQ(none.size(), 2u);
  EXPECT_NE(none[0].find("no contact Model"), std::string::npos);
  EXPECT_NE(none[1].find("gravity but no supports"), std::string::npos);
  const auto held = warnings(
      "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"gravity\"\n"
      "[[models]]\ntype = \"supports\"\nparticles = [0]\n");
  EXPECT_TRUE(held.empty()) << held.front();
  // A point load has a resultant too, but a bending protocol holds its beam by supports it adds itself:
  // only a body force (gravity) asks for supports in the scene.
  const auto loaded = warnings(
      "[[models]]\ntype = \"contact\"\n[[models]]\ntype = \"point_loads\"\n"
      "loads = [{particle = 0, fy_N_per_mm = -1.0}]\n");
  EXPECT_TRUE(loaded.empty()) << loaded.front();
}

}  // namespace
}  // namespace vac::output
