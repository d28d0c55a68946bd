// The high-load fit (src/calibration/high_load.cpp): the factor on the generic high-load extra recovered
// from per-second CO2 where the trip reaches high load, and refused, keeping the generic, where it does not.
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

// The true car burns twice the extra of its engine type's shape; its WLTC reaches high load in the extra-high phase.
// The onsets lowered (for the truth and the model's shape alike) so that the WLTC reaches them: the
// generic shape's enrichment (from 60–65 % of rated power) and transients (from half of full load) are
// above most of what the WLTC asks of this car.
VehicleParams with_low_onsets(VehicleParams params) {
  params.high_load = {};  // no extra of its own: the fit scales the shape
  params.high_load_shape.knock_onset_load = 0.5;
  params.high_load_shape.enrichment_onset_power = 0.4;
  params.high_load_shape.transient_onset_load = 0.3;
  return params;
}

VehicleParams hard_working_car() {
  VehicleParams truth = with_low_onsets(true_car());
  truth.high_load = truth.high_load_shape;
  truth.high_load.knock_max *= 2.0;
  truth.high_load.enrichment_max *= 2.0;
  truth.high_load.transient_max *= 2.0;
  return truth;
}

TEST(Calibration, ScalesTheHighLoadExtraWhereTheTripReachesHighLoad) {
  const VehicleParams truth = hard_working_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  const CalibrationResult result = calibrate(with_low_onsets(small_gasoline()), trips, with_gear_count());
  ASSERT_NE(find_fit(result, "high_load"), nullptr) << "the WLTC's extra-high phase reaches high load";
  ASSERT_TRUE(result.values.high_load);
  const double generic_max = small_gasoline().high_load_shape.enrichment_max;
  ASSERT_GT(generic_max, 0.0);
  // The noise (3 % per second) and the Willans line's own slack at high load leave a wide margin.
  EXPECT_NEAR(result.params.high_load.enrichment_max / generic_max, 2.0, 0.6);
  // What matters: a hot US06, harder than anything in the WLTC, predicted within 3 %.
  EXPECT_NEAR(hot_cycle_gkm(result.params, "us06") / hot_cycle_gkm(truth, "us06"), 1.0, 0.03);
}

TEST(Calibration, KeepsTheGenericHighLoadWhereTheTripStaysLight) {
  // The WLTC's low phase only: nowhere near full load.
  Trip low = measured_wltc(true_car(), Noise{});
  const auto keep = static_cast<std::size_t>(590);
  for (auto* signal : {&low.time_s, &low.speed_kmh, &low.altitude_m, &low.grade_pct, &low.ambient_temp_c,
                       &low.engine_speed_rpm, &low.coolant_temp_c, &low.gear, &low.co2_gps, &low.fuel_gps,
                       &low.fuel_ccps, &low.alternator_current_a, &low.battery_current_a}) {
    if (signal->size() > keep) signal->resize(keep);
  }
  const std::vector<MeasuredTrip> trips{{low, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  const NotFitted* refusal = find_refusal(result, "high_load");
  ASSERT_NE(refusal, nullptr);
  EXPECT_NE(refusal->reason.find("keeps the generic high-load extra"), std::string::npos) << refusal->reason;
  EXPECT_FALSE(result.values.high_load) << "nothing fitted: the model file stores no high_load";
  EXPECT_EQ(result.params.high_load.knock_max, small_gasoline().high_load.knock_max) << "the generic extra";
  EXPECT_GT(result.params.high_load.knock_max, 0.0);
}

}  // namespace
}  // namespace lab2road
