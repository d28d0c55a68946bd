// Start-stop from the engine-off periods (src/calibration/electrics.cpp).
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(Calibration, StartStopFromEngineOffPeriods) {
  VehicleParams truth = true_car();
  truth.electrics.start_stop = true;
  truth.electrics.start_stop_activation_s = 30.0;
  truth.electrics.start_stop_min_coolant_c = 40.0;
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{.engine_speed_rpm = 0.0}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.start_stop);
  EXPECT_TRUE(result.values.start_stop->enabled);
  EXPECT_TRUE(result.params.electrics.start_stop);

  const std::vector<MeasuredTrip> without{{measured_wltc(true_car(), Noise{}), {}}};
  const CalibrationResult none = calibrate(small_gasoline(), without, with_gear_count());
  ASSERT_TRUE(none.values.start_stop);
  EXPECT_FALSE(none.values.start_stop->enabled);
}

}  // namespace
}  // namespace lab2road
