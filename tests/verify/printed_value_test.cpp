#include <gtest/gtest.h>

#include <numbers>

#include "verify/printed_value.hpp"

namespace vac::verify {
namespace {

TEST(PrintedValue, HalfUnitOfTheLastPrintedDigit) {
  EXPECT_DOUBLE_EQ(parse_printed_value("46.9").half_unit, 0.05);
  EXPECT_DOUBLE_EQ(parse_printed_value("25.0").half_unit, 0.05);
  EXPECT_DOUBLE_EQ(parse_printed_value("10").half_unit, 0.5);
  EXPECT_DOUBLE_EQ(parse_printed_value("0.125").half_unit, 0.0005);
  EXPECT_DOUBLE_EQ(parse_printed_value("1.5e-3").half_unit, 0.00005);
  EXPECT_DOUBLE_EQ(parse_printed_value("-3.25").value, -3.25);
}

TEST(PrintedValue, SymbolsAreExact) {
  const PrintedValue p = parse_printed_value("π");
  EXPECT_TRUE(p.symbolic);
  EXPECT_EQ(p.value, std::numbers::pi);
  EXPECT_EQ(parse_printed_value("2π").value, 2 * std::numbers::pi);
  EXPECT_EQ(parse_printed_value("pi/2").value, std::numbers::pi / 2);
}

TEST(PrintedValue, GarbageIsRefusedWithTheText) {
  for (const char* bad : {"", "4.4.4", "abc", "π/x", "x π", "1e999"}) {
    try {
      parse_printed_value(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace vac::verify
