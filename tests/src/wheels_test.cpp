#include "wheels.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

TEST(Wheels, ParsesCodeWithSpaceBeforeConstruction) {
  const auto tyre = parse_tyre_code("225/40 R18");
  ASSERT_TRUE(tyre.has_value());
  EXPECT_DOUBLE_EQ(tyre->width_mm, 225.0);
  EXPECT_DOUBLE_EQ(tyre->aspect_ratio_pct, 40.0);
  EXPECT_DOUBLE_EQ(tyre->rim_diameter_in, 18.0);
}

TEST(Wheels, ParsesPassengerPrefixAndLoadSpeedIndex) {
  const auto tyre = parse_tyre_code("P215/60R17 96T");
  ASSERT_TRUE(tyre.has_value());
  EXPECT_DOUBLE_EQ(tyre->width_mm, 215.0);
  EXPECT_DOUBLE_EQ(tyre->aspect_ratio_pct, 60.0);
  EXPECT_DOUBLE_EQ(tyre->rim_diameter_in, 17.0);
}

TEST(Wheels, ParsesZrConstruction) {
  const auto tyre = parse_tyre_code("205/55ZR16");
  ASSERT_TRUE(tyre.has_value());
  EXPECT_DOUBLE_EQ(tyre->width_mm, 205.0);
  EXPECT_DOUBLE_EQ(tyre->aspect_ratio_pct, 55.0);
  EXPECT_DOUBLE_EQ(tyre->rim_diameter_in, 16.0);
}

TEST(Wheels, RejectsCodesOfAnotherShape) {
  EXPECT_FALSE(parse_tyre_code("abc").has_value());
  EXPECT_FALSE(parse_tyre_code("225/40").has_value());
  EXPECT_FALSE(parse_tyre_code("").has_value());
  EXPECT_FALSE(parse_tyre_code("225 R18").has_value());
}

TEST(Wheels, StaticRadiusIsRimRadiusPlusSidewall) {
  // 205/55 R16: 16·25.4/2 = 203.2 mm rim radius + 0.55·205 = 112.75 mm sidewall.
  const TyreSize tyre{205.0, 55.0, 16.0};
  EXPECT_NEAR(static_radius_m(tyre), 0.316, 0.001);
  EXPECT_NEAR(static_radius_m(tyre), 0.31595, 1e-9);
}

TEST(Wheels, DynamicRadiusIsTheCo2mpasShareOfStatic) {
  for (const TyreSize& tyre : {TyreSize{205.0, 55.0, 16.0}, TyreSize{225.0, 40.0, 18.0}, TyreSize{175.0, 65.0, 14.0}}) {
    EXPECT_NEAR(dynamic_radius_m(tyre) / static_radius_m(tyre), 0.9713, 1e-4);
  }
}

TEST(Wheels, GenericRadiusIsThatOfA205_55R16) {
  EXPECT_NEAR(kGenericDynamicRadius_m, dynamic_radius_m(TyreSize{205.0, 55.0, 16.0}), 0.002);
}

TEST(Wheels, BiggerRimOrSidewallGivesBiggerRadius) {
  const TyreSize base{205.0, 55.0, 16.0};
  EXPECT_GT(static_radius_m(TyreSize{205.0, 55.0, 17.0}), static_radius_m(base));
  EXPECT_GT(static_radius_m(TyreSize{205.0, 65.0, 16.0}), static_radius_m(base));
  EXPECT_GT(static_radius_m(TyreSize{225.0, 55.0, 16.0}), static_radius_m(base));
}

}  // namespace
}  // namespace lab2road
