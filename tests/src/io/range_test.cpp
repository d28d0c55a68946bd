#include "io/range.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lab2road {
namespace {

TEST(Range, ContainsItsBoundsAndNothingNonFinite) {
  const Range speed{0, 500, "km/h"};
  EXPECT_TRUE(speed.contains(0.0));
  EXPECT_TRUE(speed.contains(500.0));
  EXPECT_TRUE(speed.contains(88.5));
  EXPECT_FALSE(speed.contains(-1e-9));
  EXPECT_FALSE(speed.contains(500.0000001));
  EXPECT_FALSE(speed.contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(speed.contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(Range({-1e308, 1e308, "-"}).contains(-std::numeric_limits<double>::infinity()));
}

TEST(Range, OutsideSaysTheNameTheValueTheRangeAndTheUnit) {
  const Range speed{0, 500, "km/h"};
  EXPECT_EQ(outside_range("speed_kmh", 1e300, speed), "speed_kmh 1e+300 is outside 0..500 km/h");
  EXPECT_EQ(outside_range("speed_kmh", 120.0, speed), "");
  EXPECT_EQ(outside_range("", std::numeric_limits<double>::quiet_NaN(), speed), "nan is outside 0..500 km/h");
  // A plain number or factor: no unit.
  EXPECT_EQ(outside_range("ratio", 30.0, Range{0.3, 7, "-"}), "ratio 30 is outside 0.3..7");
  EXPECT_EQ(range_text(Range{-60, 60, "°C"}), "-60..60 °C");
  EXPECT_EQ(range_text(Range{0, 2147483647, "-"}), "0..2147483647");
}

}  // namespace
}  // namespace lab2road
