// Preparing the trips (src/calibration/prepare.cpp): a CO2 delay found by cross-correlation, and
// trips or signals that cannot support a fit refused with the reason.
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(Calibration, RecoversACo2DelayByCrossCorrelation) {
  const VehicleParams truth = true_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}, 3.0), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  bool found = false;
  for (const TripShift& shift : result.time_shifts) {
    if (shift.signal != "co2_gps") continue;
    found = true;
    EXPECT_NEAR(shift.shift_s, 3.0, 0.5);
  }
  EXPECT_TRUE(found);
  EXPECT_NEAR(result.params.willans.a / truth.willans.a, 1.0, 0.04);
}

TEST(Calibration, RefusesATripTooShortToFit) {
  Trip trip = measured_wltc(true_car(), Noise{});
  const std::size_t keep = 40;
  for (auto* signal : {&trip.time_s, &trip.speed_kmh, &trip.co2_gps, &trip.engine_speed_rpm, &trip.coolant_temp_c}) {
    signal->resize(keep);
  }
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  try {
    calibrate(small_gasoline(), trips, with_gear_count());
    FAIL() << "expected a refusal";
  } catch (const CalibrationRefused& refused) {
    EXPECT_NE(std::string(refused.what()).find("synthetic_wltc.csv"), std::string::npos) << refused.what();
  }
}

TEST(Calibration, RefusesATripWithNothingToFit) {
  Trip trip = cycle("wltc3b").segments.front().trip;
  trip.source = "speed_only.csv";
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  try {
    calibrate(small_gasoline(), trips, with_gear_count());
    FAIL() << "expected a refusal";
  } catch (const CalibrationRefused& refused) {
    const std::string what = refused.what();
    EXPECT_NE(what.find("nothing could be fitted"), std::string::npos) << what;
    EXPECT_NE(what.find("willans"), std::string::npos) << what;
    EXPECT_NE(what.find("thermal"), std::string::npos) << what;
  }
}

TEST(Calibration, AFrozenEngineSpeedSensorIsNotFittedAndSaysWhy) {
  Trip trip = measured_wltc(true_car(), Noise{});
  for (std::size_t i = 300; i < 700; ++i) trip.engine_speed_rpm[i] = 2000.0;
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_FALSE(result.values.gears);
  EXPECT_FALSE(result.values.idle_speed_rpm);
  const NotFitted* gears = find_refusal(result, "gears");
  ASSERT_NE(gears, nullptr);
  EXPECT_NE(gears->reason.find("engine_speed_rpm"), std::string::npos) << gears->reason;
  EXPECT_NE(gears->reason.find("2000"), std::string::npos) << gears->reason;
  EXPECT_TRUE(result.values.willans);  // the CO2 signal is still good
}

TEST(Calibration, AGappySignalIsRefusedNotFilledWithDefaults) {
  Trip trip = measured_wltc(true_car(), Noise{});
  for (std::size_t i = 100; i < 1000; ++i) trip.coolant_temp_c[i] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_FALSE(result.values.thermal);
  const NotFitted* thermal = find_refusal(result, "thermal");
  ASSERT_NE(thermal, nullptr);
  EXPECT_NE(thermal->reason.find("coolant_temp_c"), std::string::npos) << thermal->reason;
  EXPECT_EQ(find_fit(result, "thermal"), nullptr);
}

}  // namespace
}  // namespace lab2road
