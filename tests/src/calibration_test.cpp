// Calibration as a whole (src/calibration.cpp): data made by a model with known parameters, plus
// noise, is calibrated back to those parameters, the same way every time; apply_calibration changes
// only what was fitted. Each fit's own tests are under tests/src/calibration/.
#include "calibration.hpp"

#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(Calibration, RecoversIdleGearsThermostatAndWarmUp) {
  const VehicleParams truth = true_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.idle_speed_rpm && result.values.gears && result.values.thermal);
  EXPECT_NEAR(*result.values.idle_speed_rpm, truth.engine.idle_speed_rpm, 15.0);
  const GearStrategy& gears = *result.values.gears;
  ASSERT_EQ(gears.ratios.size(), static_cast<std::size_t>(truth.gearbox.gear_count));
  for (std::size_t g = 0; g < gears.ratios.size(); ++g)
    EXPECT_NEAR(gears.ratios[g] / truth.gearbox.ratios[g], 1.0, 0.02) << g;
  EXPECT_NEAR(result.values.thermal->thermostat_c, truth.thermal.thermostat_c, 1.0);
  // The warm-up rate is share / heat capacity; the two trade against each other, the rate does not.
  const double true_rate = truth.thermal.heat_to_coolant_share / truth.thermal.heat_capacity_j_per_k;
  const double fitted_rate =
      result.values.thermal->heat_to_coolant_share / result.values.thermal->heat_capacity_j_per_k;
  EXPECT_NEAR(fitted_rate / true_rate, 1.0, 0.15);
  for (const SignalFitQuality& q : result.quality) {
    EXPECT_LE(q.calibrated_mae, q.generic_mae) << q.signal;
    if (q.signal == "coolant_temp_c") {
      EXPECT_LT(q.calibrated_mae, 1.5);
    }
    if (q.signal == "engine_speed_rpm") {
      EXPECT_LT(q.calibrated_mae, 100.0);
    }
  }
}

TEST(Calibration, IsDeterministic) {
  const std::vector<MeasuredTrip> trips{{measured_wltc(true_car(), Noise{}), {}}};
  const CalibrationResult first = calibrate(small_gasoline(), trips, with_gear_count());
  const CalibrationResult second = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_EQ(first.params.willans.a, second.params.willans.a);
  EXPECT_EQ(first.params.willans.l, second.params.willans.l);
  EXPECT_EQ(first.params.thermal.heat_capacity_j_per_k, second.params.thermal.heat_capacity_j_per_k);
}

TEST(ApplyCalibration, ChangesOnlyWhatWasFitted) {
  VehicleParams params = small_gasoline();
  const VehicleParams before = params;
  CalibratedValues values;
  values.electric_load_w = 123.0;
  apply_calibration(values, params);
  EXPECT_EQ(params.electrics.electric_load_w, 123.0);
  EXPECT_EQ(params.willans.a, before.willans.a);
  EXPECT_EQ(params.engine.idle_speed_rpm, before.engine.idle_speed_rpm);
  EXPECT_EQ(params.gearbox.shift_by_speed_table, before.gearbox.shift_by_speed_table);
}

}  // namespace
}  // namespace lab2road
