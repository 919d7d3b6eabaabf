// JSON escaping and number round trips: every double written with 17 digits reads back to the same bits.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "io/json_writer.hpp"

namespace vac::io {
namespace {

TEST(JsonWriter, EscapesQuotesBackslashesAndControlCharacters) {
  std::ostringstream out;
  JsonWriter w(out);
  const std::string nasty = std::string("a\"b\\c\nd\te") + '\x01' + "f|g";
  w.begin_object().field("text", nasty).end_object();
  EXPECT_EQ(out.str(), "{\"text\":\"a\\\"b\\\\c\\nd\\te\\u0001f|g\"}");
  EXPECT_EQ(nlohmann::json::parse(out.str())["text"].get<std::string>(), nasty);
}

TEST(JsonWriter, NumbersRoundTripToTheSameBits) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<std::uint64_t> bits;
  int tested = 0;
  while (tested < 20000) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    std::ostringstream out;
    JsonWriter(out).begin_array().value(v).end_array();
    const double back = nlohmann::json::parse(out.str())[0].get<double>();
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << out.str();
    ++tested;
  }
  for (double v : {0.0, -0.0, 5e-324, std::numeric_limits<double>::max(), 1.0 / 3.0}) {
    std::ostringstream out;
    JsonWriter(out).begin_array().value(v).end_array();
    EXPECT_EQ(nlohmann::json::parse(out.str())[0].get<double>(), v);
  }
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  std::ostringstream out;
  JsonWriter(out).begin_array().value(std::numeric_limits<double>::quiet_NaN()).value(-INFINITY).end_array();
  EXPECT_EQ(out.str(), "[null,null]");
}

}  // namespace
}  // namespace vac::io
