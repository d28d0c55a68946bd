// The gear fit (src/calibration/gears.cpp): ratios and shifts from a measured gear, and the ratios
// identified on a synthesised trip's engine speed.
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(Calibration, AMeasuredGearGivesTheRatiosAndTheShifts) {
  const VehicleParams truth = true_car();
  Trip trip = measured_wltc(truth, Noise{});
  trip.gear = measured_gear(truth, trip);
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, {});  // no gear count needed
  ASSERT_TRUE(result.values.gears);
  const FitRecord* record = find_fit(result, "gears");
  ASSERT_NE(record, nullptr);
  EXPECT_NE(record->signals.find("measured gear"), std::string::npos) << record->signals;
  const GearStrategy& gears = *result.values.gears;
  ASSERT_EQ(gears.ratios.size(), static_cast<std::size_t>(truth.gearbox.gear_count));
  // 2nd gear up: enough samples above walking pace for the ratio; 1st keeps the generic one.
  for (std::size_t g = 1; g < gears.ratios.size(); ++g)
    EXPECT_NEAR(gears.ratios[g] / truth.gearbox.ratios[g], 1.0, 0.01) << g;

  // The gear alone, without engine speed: the shifts still come from it.
  trip.engine_speed_rpm.clear();
  const std::vector<MeasuredTrip> gear_only{{trip, {}}};
  const CalibrationResult shifts = calibrate(small_gasoline(), gear_only, {});
  ASSERT_TRUE(shifts.values.gears);
  EXPECT_FALSE(shifts.values.gears->upshift_speed_mps.empty());
  EXPECT_FALSE(shifts.values.idle_speed_rpm);  // idle needs the engine speed
}

TEST(GearIdentification, FindsTheRatiosOfASynthesisedTrip) {
  const VehicleParams truth = true_car();
  const Trip trip = measured_wltc(truth, Noise{});
  const double k = truth.drivetrain.final_drive_ratio * kRpmPerRadps / truth.dynamic_radius_m;
  const GearIdentification found = identify_gears(trip, k, truth.engine.idle_speed_rpm, {});
  // The generic manual car leaves 1st gear at walking pace: the gears it drives in are found.
  ASSERT_GE(found.ratios.size(), static_cast<std::size_t>(truth.gearbox.gear_count - 1));
  for (std::size_t g = 1; g < found.ratios.size(); ++g) EXPECT_GT(found.ratios[g - 1], found.ratios[g]);
  for (const double ratio : found.ratios) {
    double nearest = 1e9;
    for (int g = 0; g < truth.gearbox.gear_count; ++g) {
      nearest = std::min(nearest, std::abs(ratio / truth.gearbox.ratios[static_cast<std::size_t>(g)] - 1.0));
    }
    EXPECT_LT(nearest, 0.02) << ratio;
  }
  std::size_t in_gear = 0;
  for (const int g : found.gear) in_gear += g > 0;
  EXPECT_GT(in_gear, trip.size() / 2);
}

}  // namespace
}  // namespace lab2road
