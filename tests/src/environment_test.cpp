#include "environment.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

TEST(Environment, SeaLevelPressureIsStandard) { EXPECT_NEAR(air_pressure_kpa(0.0), 101.325, 1e-9); }

TEST(Environment, PressureFallsWithAltitude) {
  // ISA: 89.88 kPa at 1000 m, 79.50 kPa at 2000 m.
  EXPECT_NEAR(air_pressure_kpa(1000.0), 89.88, 0.05);
  EXPECT_NEAR(air_pressure_kpa(2000.0), 79.50, 0.05);
}

TEST(Environment, DensityAtReferenceConditions) {
  EXPECT_NEAR(reference_air_density_kgpm3(), 1.204, 0.001);
  EXPECT_NEAR(air_density_ratio(0.0, 20.0), 1.0, 1e-12);
}

TEST(Environment, ColdAirIsDenserAndAltitudeThinner) {
  EXPECT_GT(air_density_ratio(0.0, -10.0), air_density_ratio(0.0, 20.0));
  EXPECT_LT(air_density_ratio(1500.0, 20.0), 0.87);
}

}  // namespace
}  // namespace lab2road
