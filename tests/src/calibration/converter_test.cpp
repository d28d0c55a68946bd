// A torque converter's stall speed (src/calibration/converter.cpp), and none for a manual.
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

// A torque converter's slip at launch, from the engine speed below lock-up: the stall speed of a car
// whose converter slips less (or as much) as the generic one.
TEST(Calibration, FitsAConvertersStallSpeedFromTheEngineSpeedAtLaunch) {
  const VehicleParams generic = generic_automatic();
  const CalibrationOptions options = with_six_gears();
  for (const double factor : {0.6, 1.0}) {
    VehicleParams truth = generic;
    truth.drivetrain.converter_stall_speed_rpm *= factor;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
    const CalibrationResult result = calibrate(generic, trips, options);
    ASSERT_TRUE(result.values.converter_stall_speed_rpm) << factor;
    EXPECT_NEAR(*result.values.converter_stall_speed_rpm / generic.drivetrain.converter_stall_speed_rpm, factor, 0.1)
        << factor;
  }
}

TEST(Calibration, AManualHasNoConverterToFit) {
  const std::vector<MeasuredTrip> trips{{measured_wltc(true_car(), Noise{}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_FALSE(result.values.converter_stall_speed_rpm);
  EXPECT_FALSE(result.values.converter_standstill_torque_nm);
  for (const NotFitted& n : result.not_fitted) EXPECT_EQ(n.component.rfind("converter", 0), std::string::npos);
}

}  // namespace
}  // namespace lab2road
