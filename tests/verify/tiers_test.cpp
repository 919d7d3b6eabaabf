// The long tier of a scenario: `verify --long` lays [long.case] over [case]; the default tier still
// validates [long], so a typo there is caught by every run, not only by the long one.
#include <gtest/gtest.h>

#include <string>

#include "verify/driver.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {
namespace {

const std::string scenario = R"(name = "tiered"
title = "a scenario with a long tier"
[case]
scenes = ["a.toml"]
bead_fractions = [0.2, 0.1]
[long.case]
bead_fractions = [0.2, 0.1, 0.05]
[[checks]]
name = "bead_chain_converges_to_apm"
tolerance_relative = 0.01
order_min = 0.8
reason = "r"
)";

TEST(Tiers, TheLongTierReplacesItsKeysAndTheDefaultValidatesThem) {
  const Scenario defaults(std::string_view(scenario), "tiered.toml");
  EXPECT_EQ(defaults.case_table().numbers("bead_fractions")->size(), 2u);
  EXPECT_NO_THROW(validate_scenario(defaults));
  const Scenario long_tier(std::string_view(scenario), "tiered.toml", Tier::long_tier);
  EXPECT_EQ(long_tier.case_table().numbers("bead_fractions")->size(), 3u);
  EXPECT_NO_THROW(validate_scenario(long_tier));
  std::string typo = scenario;
  typo.replace(typo.find("[long.case]\nbead_fractions"), 27, "[long.case]\nbead_fraction ");
  const Scenario with_typo(std::string_view(typo), "typo.toml");
  try {
    validate_scenario(with_typo);
    ADD_FAILURE() << "a misspelt key of [long.case] was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("typo.toml:7: key 'long.case.bead_fraction'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vac::verify
