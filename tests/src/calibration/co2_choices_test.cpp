// What only the CO2 rate chooses (src/calibration/co2_choices.cpp): the fuel cut-off's delay and
// the trace smoothing through an analyser's lag, a converter's drag at rest.
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

// An analyser's lag smears the cut-off like a delay would; only a real delay keeps fuel in the mass.
TEST(Calibration, TellsAFuelCutDelayFromAnAnalysersLag) {
  for (const double true_delay_s : {0.0, 2.0}) {
    VehicleParams truth = true_car();
    truth.engine.fuel_cut_delay_s = true_delay_s;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}, 0.0, 1.5), {}}};
    const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
    ASSERT_TRUE(result.values.fuel_cut_delay_s);
    EXPECT_EQ(*result.values.fuel_cut_delay_s, true_delay_s);
  }
}

// How the car follows the speed trace, told from the CO2 of 5-s windows: an analyser's lag (after the
// time shift) smears the per-second rate as a smoothing would, but moves nothing between windows.
TEST(Calibration, TellsATraceSmoothingFromAnAnalysersLag) {
  for (const double true_smoothing : {0.0, 1.0}) {
    VehicleParams truth = true_car();
    truth.trace_acceleration_smoothing = true_smoothing;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}, 0.0, 1.5), {}}};
    const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
    ASSERT_TRUE(result.values.trace_acceleration_smoothing);
    EXPECT_EQ(*result.values.trace_acceleration_smoothing, true_smoothing);
    EXPECT_EQ(result.params.trace_acceleration_smoothing, true_smoothing);
  }
}

// A converter's drag at rest, from the standstills' CO2 with the engine speed measured: a car whose
// converter drags a quarter of the generic torque (or as much), and one that decouples at rest. One
// WLTC tells it to half the generic drag: its 13 % of standstill trade the drag against the friction.
TEST(Calibration, FitsAConvertersDragAtRestFromTheStandstillsFuel) {
  const VehicleParams generic = generic_automatic();
  const CalibrationOptions options = with_six_gears();
  for (const double share : {0.0, 0.25, 1.0}) {
    VehicleParams truth = generic;
    truth.drivetrain.converter_standstill_torque_nm *= share;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
    const CalibrationResult result = calibrate(generic, trips, options);
    ASSERT_TRUE(result.values.converter_standstill_torque_nm) << share;
    EXPECT_NEAR(*result.values.converter_standstill_torque_nm / generic.drivetrain.converter_standstill_torque_nm,
                share, 0.5)
        << share;
    EXPECT_EQ(result.params.drivetrain.converter_standstill_torque_nm, *result.values.converter_standstill_torque_nm);
  }
}

// Without the engine speed the idle speed is generic, and a drag fitted on the standstills would take
// up the idle's friction error: the drag stays generic, and the calibration says why.
TEST(Calibration, WithoutTheEngineSpeedTheConvertersDragStaysGeneric) {
  const VehicleParams generic = generic_automatic();
  const CalibrationOptions options = with_six_gears();
  VehicleParams truth = generic;
  truth.drivetrain.converter_standstill_torque_nm *= 0.25;
  Trip trip = measured_wltc(truth, Noise{});
  trip.engine_speed_rpm.clear();
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(generic, trips, options);
  EXPECT_FALSE(result.values.converter_standstill_torque_nm);
  EXPECT_EQ(result.params.drivetrain.converter_standstill_torque_nm, generic.drivetrain.converter_standstill_torque_nm);
  const auto refused = std::find_if(result.not_fitted.begin(), result.not_fitted.end(),
                                    [](const NotFitted& n) { return n.component == "converter.drag"; });
  ASSERT_NE(refused, result.not_fitted.end());
  EXPECT_NE(refused->reason.find("engine_speed_rpm"), std::string::npos) << refused->reason;
}

}  // namespace
}  // namespace lab2road
