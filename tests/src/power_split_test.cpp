#include "power_split.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

// Willis's equation both ways, and the torques' power balance: what the engine puts in leaves by the
// ring and the sun (the device itself lossless), at any speeds.
TEST(PowerSplit, SpeedsAndTorquesConservePower) {
  const PowerSplitParams split;
  for (const double engine_radps : {0.0, 100.0, 300.0, 500.0}) {
    for (const double ring_radps : {0.0, 150.0, 400.0, 800.0}) {
      const double sun_radps = generator_speed_radps(split, engine_radps, ring_radps);
      EXPECT_NEAR(engine_speed_radps(split, sun_radps, ring_radps), engine_radps, 1e-9);
      for (const double engine_nm : {0.0, 50.0, 140.0}) {
        const double ring_w = ring_torque_from_engine_nm(split, engine_nm) * ring_radps;
        const double sun_w = -generator_reaction_torque_nm(split, engine_nm) * sun_radps;
        EXPECT_NEAR(ring_w + sun_w, engine_nm * engine_radps, 1e-9 * (1.0 + engine_nm * engine_radps));
      }
    }
  }
}

// With the ring held (the car at rest) the engine's whole power goes to the generator; with the
// engine stopped the sun turns backwards 1/ρ times the ring (the limit of electric driving).
TEST(PowerSplit, LimitingCases) {
  const PowerSplitParams split;
  const double rho = planetary_ratio(split);
  EXPECT_NEAR(rho, 30.0 / 78.0, 1e-12);
  EXPECT_NEAR(generator_speed_radps(split, 200.0, 0.0), 200.0 * (1.0 + rho) / rho, 1e-9);
  EXPECT_NEAR(generator_speed_radps(split, 0.0, 300.0), -300.0 / rho, 1e-9);
  EXPECT_LT(generator_reaction_torque_nm(split, 100.0), 0.0);  // it brakes the sun to hold the engine
  EXPECT_GT(ring_torque_from_engine_nm(split, 100.0), -generator_reaction_torque_nm(split, 100.0));
}

}  // namespace
}  // namespace lab2road
