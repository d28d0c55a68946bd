#include "key_off.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lab2road {
namespace {

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// A trip at 1 Hz: driving for 60 s, standing for `stand_s` with the fuel flow `standing_fuel_ccps`,
// then driving for 60 s.
Trip trip_with_standstill(double stand_s, double standing_fuel_ccps) {
  Trip trip;
  const int stand_from = 60, stand_to = 60 + static_cast<int>(stand_s);
  for (int t = 0; t <= stand_to + 60; ++t) {
    const bool standing = t >= stand_from && t <= stand_to;
    trip.time_s.push_back(t);
    trip.speed_kmh.push_back(standing ? 0.0 : 40.0);
    trip.fuel_ccps.push_back(standing ? standing_fuel_ccps : 1.0);
  }
  return trip;
}

TEST(KeyOff, ALongStandstillWithoutFuelIsASoak) {
  const Trip trip = trip_with_standstill(600.0, 0.0);
  const std::vector<KeyOff> key_offs = find_key_offs(trip);
  ASSERT_EQ(key_offs.size(), 1u);
  EXPECT_EQ(key_offs[0].first, 60u);
  EXPECT_EQ(key_offs[0].last, 660u);
}

TEST(KeyOff, AnIdlingStandstillIsNone) { EXPECT_TRUE(find_key_offs(trip_with_standstill(600.0, 0.25)).empty()); }

TEST(KeyOff, AStopAsShortAsAStartStopStopIsNone) {
  // Start-stop's stops are the model's own; only a standstill beyond kKeyOffMinStandstill_s is a key-off.
  EXPECT_TRUE(find_key_offs(trip_with_standstill(kKeyOffMinStandstill_s - 1.0, 0.0)).empty());
  EXPECT_EQ(find_key_offs(trip_with_standstill(kKeyOffMinStandstill_s, 0.0)).size(), 1u);
}

TEST(KeyOff, NoFuelWhileMovingIsAFuelCutNotASoak) {
  Trip trip = trip_with_standstill(0.0, 0.0);
  for (double& fuel : trip.fuel_ccps) fuel = 0.0;  // overrun for the whole trip
  EXPECT_TRUE(find_key_offs(trip).empty());
}

TEST(KeyOff, AMeasuredEngineSpeedDecides) {
  Trip running = trip_with_standstill(600.0, 0.0);
  running.engine_speed_rpm.assign(running.size(), 750.0);  // fuel reads 0, the engine turns: a bad fuel signal
  EXPECT_TRUE(find_key_offs(running).empty());

  Trip stopped = trip_with_standstill(600.0, 0.3);
  stopped.engine_speed_rpm.assign(stopped.size(), 800.0);
  for (std::size_t i = 60; i <= 660; ++i) stopped.engine_speed_rpm[i] = 0.0;
  ASSERT_EQ(find_key_offs(stopped).size(), 1u);
}

TEST(KeyOff, UnmeasuredSamplesShowNothing) {
  Trip trip = trip_with_standstill(600.0, 0.0);
  for (std::size_t i = 60; i <= 660; ++i) trip.fuel_ccps[i] = kNotMeasured;
  EXPECT_TRUE(find_key_offs(trip).empty());
  trip.fuel_ccps.clear();
  EXPECT_TRUE(find_key_offs(trip).empty());
}

TEST(KeyOff, TheCursorFindsTheIntervalsInsideEachSoak) {
  const std::vector<KeyOff> key_offs = {{10, 20}, {40, 45}};
  std::size_t cursor = 0;
  std::size_t off = 0;
  for (std::size_t k = 0; k < 60; ++k) {
    const bool inside = (k >= 10 && k < 20) || (k >= 40 && k < 45);
    EXPECT_EQ(in_key_off(key_offs, k, cursor), inside) << k;
    off += inside ? 1 : 0;
  }
  EXPECT_EQ(off, 15u);
}

}  // namespace
}  // namespace lab2road
