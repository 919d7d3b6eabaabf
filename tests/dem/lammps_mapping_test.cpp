// The mapping of a scene onto LAMMPS (dem/lammps/lammps_mapping.hpp), without LAMMPS: every law's
// pair_coeff and its constants, the dashpot's tsuji coefficient, every Model's place, and the refusal
// of what LAMMPS cannot model exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.hpp"
#include "dem/engine.hpp"
#include "dem/lammps/lammps_mapping.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/scene_reader.hpp"

namespace vac::dem {
namespace {

SceneSpec scene(const std::string& particles, const std::string& material, const std::string& law = "law = \"hertz\"",
                const std::string& more = "", const std::string& relaxation = "damped") {
  return read_scene_text("[scene]\nname = \"m\"\n[particles]\n" + particles + "\n[material]\n" + material +
                             "\n[[models]]\ntype = \"contact\"\n" + law + "\n" + more +
                             "\n[[models]]\ntype = \"damping\"\n"
                             "kind = \"cundall\"\ncoefficient = 0.7\n[run]\nrelaxation = \"" +
                             relaxation + "\"\n",
                         "mapping.toml");
}

const std::string triangle = "generator = \"triangle\"\nradius_mm = 50.0";
const std::string polydisperse = "source = \"inline\"\ndisks = [[0.0, 0.0, 10.0], [18.0, 0.0, 8.0]]";

std::string what(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

double e_star(double E, double nu) { return E / (2 * (1 - nu * nu)); }

TEST(LammpsMapping, HertzWithAFixedDepthIsFourThirdsEStarOverTheDepth) {
  const SceneSpec s =
      scene(triangle, "young_modulus_MPa = 3000.0\npoisson_ratio = 0.35\ndepth_mm = 80.0\nrestitution = 1.0");
  const LammpsContactMapping m = map_contact_law(s);
  // Ours: F = (4/3) E* sqrt(R*) delta^1.5 / depth; LAMMPS: F = k_n sqrt(R* delta) delta.
  EXPECT_NEAR(m.normal_stiffness, 4.0 / 3.0 * e_star(3000, 0.35) / 80.0, 1e-15 * m.normal_stiffness);
  EXPECT_EQ(m.dashpot_alpha, 0.0);  // e = 1: no dashpot
  EXPECT_NE(m.pair_coeff.find("pair_coeff * * hertz "), std::string::npos) << m.pair_coeff;
  EXPECT_NE(m.pair_coeff.find("tangential linear_nohistory 0.0 0.0"), std::string::npos) << m.pair_coeff;
  EXPECT_NE(m.pair_coeff.find("damping viscoelastic limit_damping"), std::string::npos) << m.pair_coeff;
}

TEST(LammpsMapping, FrictionMapsOntoMindlinForHertzAndLinearHistoryForHooke) {
  const SceneSpec hertz = scene(triangle, "depth_mm = 100.0\nfriction = 0.4\ntangential_stiffness_ratio = 0.8");
  const LammpsContactMapping h = map_contact_law(hertz);
  // Ours: k_t = ratio x 1.5 K sqrt(delta); LAMMPS' mindlin: k_t a = k_t sqrt(R* delta).
  EXPECT_NEAR(h.tangential_stiffness, 1.5 * 0.8 * h.normal_stiffness, 1e-15 * h.tangential_stiffness);
  EXPECT_NE(h.pair_coeff.find("tangential mindlin "), std::string::npos) << h.pair_coeff;
  EXPECT_NE(h.pair_coeff.find(" 0.0 0.40000000000000002 damping tsuji"), std::string::npos) << h.pair_coeff;

  const SceneSpec hooke = scene(polydisperse, "friction = 0.3\ntangential_stiffness_ratio = 0.5",
                                "law = \"linear\"\nnormal_stiffness_MPa = 2500.0");
  const LammpsContactMapping k = map_contact_law(hooke);
  EXPECT_EQ(k.normal_stiffness, 2500.0);  // F = k_n delta in both; no depth involved, so any radii map
  EXPECT_EQ(k.tangential_stiffness, 0.5 * 2500.0);
  EXPECT_NE(k.pair_coeff.find("pair_coeff * * hooke 2500 "), std::string::npos) << k.pair_coeff;
  EXPECT_NE(k.pair_coeff.find("tangential linear_history 1250 0.0 0.29999999999999999"), std::string::npos)
      << k.pair_coeff;
}

TEST(LammpsMapping, TheTsujiDashpotEqualsOurs) {
  // Ours: c = 2 zeta sqrt(m* k_tangent); tsuji: c = alpha(e') sqrt(m* k_secant); Hertz k_tangent = 1.5 k_secant.
  for (double e : {0.15, 0.5, 0.9, 0.999}) {
    const double zeta = damping_ratio_from_restitution(e);
    const LammpsContactMapping h =
        map_contact_law(scene(triangle, "depth_mm = 100.0\nrestitution = " + std::to_string(e)));
    EXPECT_NEAR(lammps_tsuji_alpha(h.tsuji_restitution), 2 * zeta * std::sqrt(1.5), 1e-14) << "e = " << e;
    const LammpsContactMapping k =
        map_contact_law(scene(triangle, "restitution = " + std::to_string(e), "law = \"linear\""));
    EXPECT_NEAR(lammps_tsuji_alpha(k.tsuji_restitution), 2 * zeta, 1e-14) << "e = " << e;
    EXPECT_NE(k.pair_coeff.find("damping tsuji limit_damping"), std::string::npos) << k.pair_coeff;
  }
  // Below e = 0.148 (Hertz) our dashpot is more viscous than the fit's alpha(0) = 1.2728 reaches.
  const std::string e = what([&] { map_contact_law(scene(triangle, "depth_mm = 100.0\nrestitution = 0.1")); });
  EXPECT_NE(e.find("material.restitution = 0.1: the contact dashpot needs"), std::string::npos) << e;
  EXPECT_NO_THROW(map_contact_law(scene(triangle, "restitution = 0.1", "law = \"linear\"")));  // linear: down to 0.075
}

TEST(LammpsMapping, TsujiFitIsMonotonicAndItsInverseRoundTrips) {
  double previous = lammps_tsuji_alpha(0.0);
  for (int k = 1; k <= 10000; ++k) {
    const double a = lammps_tsuji_alpha(k / 10000.0);
    ASSERT_LT(a, previous) << "at e = " << k / 10000.0;  // the bisection relies on it
    previous = a;
  }
  for (double e : {0.0, 1e-6, 0.25, 0.5, 0.75, 1.0 - 1e-9, 1.0})
    EXPECT_NEAR(lammps_tsuji_restitution_for_alpha(lammps_tsuji_alpha(e)), e, 1e-6) << e;
  EXPECT_NE(what([] { lammps_tsuji_restitution_for_alpha(2.0); }).find("outside what its restitution fit reaches"),
            std::string::npos);
  EXPECT_NE(what([] { lammps_tsuji_restitution_for_alpha(1e-6); }).find("outside"), std::string::npos);
}

TEST(LammpsMapping, TheDefaultHertzDepthMapsOnlyWhenEveryPairHasTheSameDepth) {
  const LammpsContactMapping equal = map_contact_law(scene(triangle, "depth_mm = 0.0"));
  EXPECT_NEAR(equal.normal_stiffness, 4.0 / 3.0 * e_star(3000, 0.35) / 100.0, 1e-15 * equal.normal_stiffness);
  const std::string refused = what([] { map_contact_law(scene(polydisperse, "depth_mm = 0.0")); });
  EXPECT_NE(refused.find("material.depth_mm is not set"), std::string::npos) << refused;
  EXPECT_NE(refused.find("radii 8 to 10 mm"), std::string::npos) << refused;
  EXPECT_NO_THROW(map_contact_law(scene(polydisperse, "depth_mm = 20.0")));
}

TEST(LammpsMapping, A3DSceneIsDimension3WithKnFourThirdsEStarForEveryPair) {
  // Spheres: F = K delta^1.5 with K = 4/3 E* sqrt(R*) and LAMMPS' hertz k_n sqrt(R* delta) delta give
  // k_n = 4/3 E* for any pair, so a polydisperse packing maps without a depth; Mindlin k_t = 1.5 ratio k_n.
  const SceneSpec s = read_scene_text(
      "[scene]\ndimension = 3\n[particles]\nsource = \"inline\"\nspheres = [[0.0, 0.0, 0.0, 10.0], [18.0, 0.0, 0.0, "
      "8.0]]\n[material]\nyoung_modulus_MPa = 3000\npoisson_ratio = 0.35\nfriction = 0.5\nrestitution = 1.0\n"
      "[[models]]\ntype = \"contact\"\n[run]\nrelaxation = \"none\"\n",
      "spheres.toml");
  const LammpsSetup setup = lammps_setup(s, 1e-7);
  EXPECT_DOUBLE_EQ(setup.contact.normal_stiffness, 4.0 / 3.0 * e_star(3000, 0.35));
  EXPECT_DOUBLE_EQ(setup.contact.tangential_stiffness, 1.5 * 0.79 * setup.contact.normal_stiffness);
  auto has = [&](const std::vector<std::string>& commands, const std::string& c) {
    return std::find(commands.begin(), commands.end(), c) != commands.end();
  };
  EXPECT_TRUE(has(setup.before_atoms, "dimension 3"));
  EXPECT_TRUE(has(setup.before_atoms, "boundary m m m"));
  EXPECT_TRUE(has(setup.after_atoms, "fix vacuumatics_integrate all nve/sphere"));
  for (const std::string& c : setup.after_atoms) EXPECT_EQ(c.find("enforce2d"), std::string::npos) << c;
}

TEST(LammpsMapping, EveryModelOfTheSceneHasItsPlaceAndFireIsRefused) {
  const std::string all_models =
      "[[models]]\ntype = \"atmospheric_pressure\"\npressure_MPa = 0.1\nskin_radius_mm = 50.0\n"
      "[[models]]\ntype = \"gravity\"\n[[models]]\ntype = \"point_loads\"\nloads = [{particle = 1, fy_N_per_mm = "
      "-1.0}]\n"
      "[[models]]\ntype = \"supports\"\nparticles = [0]\nhold = \"all\"";
  const SceneSpec s = scene(triangle, "depth_mm = 100.0", "law = \"hertz\"", all_models);
  EXPECT_EQ(s.models.size(), 6u);
  EXPECT_NO_THROW(check_lammps_can_run(s));
  const LammpsSetup setup = lammps_setup(s, 1e-6);
  auto has = [&](const std::vector<std::string>& list, const std::string& c) {
    return std::find(list.begin(), list.end(), c) != list.end();
  };
  EXPECT_TRUE(has(setup.before_atoms, "dimension 2"));
  EXPECT_TRUE(has(setup.before_atoms, "atom_style sphere"));
  EXPECT_TRUE(has(setup.after_atoms, "fix vacuumatics_integrate all nve/sphere disc"));
  EXPECT_TRUE(has(setup.after_atoms, "fix vacuumatics_models all external pf/callback 1 1"));
  EXPECT_EQ(setup.after_atoms.back() == "thermo 0", true);
  // fix enforce2d after every other fix, so that it clears what they add out of the plane.
  const auto at = [&](const std::string& c) {
    return std::find(setup.after_atoms.begin(), setup.after_atoms.end(), c);
  };
  EXPECT_LT(at("fix vacuumatics_models all external pf/callback 1 1"), at("fix vacuumatics_2d all enforce2d"));
  EXPECT_TRUE(has(setup.after_atoms, "set type 1 density/disc 1.0000000000000001e-09"));  // 1000 kg/m^3 in t/mm^3

  const std::string fire =
      what([&] { check_lammps_can_run(scene(triangle, "depth_mm = 100.0", "law = \"hertz\"", "", "fire")); });
  EXPECT_NE(fire.find("run.relaxation = \"fire\" is not mapped"), std::string::npos) << fire;
  EXPECT_NO_THROW(check_lammps_can_run(scene(triangle, "depth_mm = 100.0", "law = \"hertz\"", "", "none")));
}

TEST(LammpsMapping, ASceneWithoutAContactModelIsRefused) {
  const SceneSpec s = read_scene_text(
      "[scene]\nname = \"free\"\n[particles]\ngenerator = \"triangle\"\nradius_mm = 50.0\n"
      "[[models]]\ntype = \"gravity\"\n[run]\nrelaxation = \"none\"\nmax_steps = 10\n",
      "free.toml");
  const std::string e = what([&] { check_lammps_can_run(s); });
  EXPECT_NE(e.find("no contact Model; LAMMPS computes the contacts"), std::string::npos) << e;
}

TEST(LammpsMapping, AskingForTheEngineNamesWhatIsMissingWhenItIsNotBuilt) {
  const SceneSpec s = scene(triangle, "depth_mm = 100.0");
  const std::vector<std::string> names = engine_names();
  const bool built = std::find(names.begin(), names.end(), "lammps") != names.end();
#ifdef VACUUMATICS_HAVE_LAMMPS
  EXPECT_TRUE(built);
#else
  EXPECT_FALSE(built);
  const std::string e = what([&] { make_engine(s, "lammps"); });
  EXPECT_NE(e.find("liblammps-dev was not found"), std::string::npos) << e;
#endif
  EXPECT_NE(what([&] { make_engine(s, "yade"); }).find("engine \"yade\" is not one of"), std::string::npos);
}

}  // namespace
}  // namespace vac::dem
