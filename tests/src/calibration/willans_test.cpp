// The Willans fit (src/calibration/willans*.cpp): the line and the cold penalty recovered from
// per-second CO2 made by a known car, the extended shape when asked, and what bags alone support.
#include <gtest/gtest.h>

#include "calibration/calibration_support.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(Calibration, RecoversTheWillansLineFromNoisyPerSecondCo2) {
  const VehicleParams truth = true_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.willans);
  // a, l and l2 trade against each other: 5 % and 15 %. The classic line holds b, c, a2 at 0.
  EXPECT_NEAR(result.params.willans.a / truth.willans.a, 1.0, 0.05);
  EXPECT_NEAR(result.params.willans.l / truth.willans.l, 1.0, 0.15);
  EXPECT_EQ(result.params.willans.b, 0.0);
  EXPECT_EQ(result.params.willans.c, 0.0);
  EXPECT_EQ(result.params.willans.a2, 0.0);
  // What matters: the calibrated car predicts other (hot) tests of the true car, the generic one does not.
  for (const char* other : {"nedc", "hwfet", "us06"}) {
    const double expected = hot_cycle_gkm(truth, other);
    EXPECT_NEAR(hot_cycle_gkm(result.params, other) / expected, 1.0, 0.015) << other;
  }
  EXPECT_GT(std::abs(hot_cycle_gkm(small_gasoline(), "hwfet") / hot_cycle_gkm(truth, "hwfet") - 1.0), 0.03);
}

// The cold penalty's size and shape from the warm-up's course: a car whose penalty fades evenly as the
// engine warms (exponent 0.5, the scale giving CO2MPAS-form's penalty at 23 °C) gets a shape that
// follows it, and so predicts a colder start; a car of CO2MPAS's form keeps k = 1.
TEST(Calibration, TellsTheColdPenaltysShapeFromTheWarmUp) {
  VehicleParams even = true_car();
  const double tn_23 = (23.0 + 273.15) / (even.willans.target_coolant_c + 273.15);
  even.willans.cold_scale = (std::pow(tn_23, -2.5) - 1.0) / (std::pow(tn_23, -0.5) - 1.0);
  even.willans.cold_exponent = 0.5;
  for (const VehicleParams& truth : {even, true_car()}) {
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
    const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
    const WillansParams& fitted = result.params.willans;
    const bool co2mpas_form = truth.willans.cold_scale == 1.0;
    if (co2mpas_form) {
      EXPECT_EQ(fitted.cold_scale, 1.0);
      EXPECT_NEAR(fitted.cold_exponent, truth.willans.cold_exponent, 0.5);
    } else {
      EXPECT_GT(fitted.cold_scale, 2.0);
      EXPECT_LE(fitted.cold_exponent, 1.0);
    }
    // The penalty at 40 and 60 °C within 6 % of the truth's (the two shapes differ by 6 and 12 % there),
    // and an 8 °C start within 0.6 %: the winter scale (×1.45 from 8 °C, docs/model.md) enlarges the
    // cold extra of both, and with it the fitted shape's small error (0.5 % before it).
    for (const double coolant_c : {40.0, 60.0}) {
      EXPECT_NEAR((cold_friction_multiplier(fitted, coolant_c, 0.0) - 1.0) /
                      (cold_friction_multiplier(truth.willans, coolant_c, 0.0) - 1.0),
                  1.0, 0.06)
          << coolant_c << " °C, k " << truth.willans.cold_scale;
    }
    EXPECT_NEAR(cold_cycle_gkm(result.params, "wltc3b", 8.0) / cold_cycle_gkm(truth, "wltc3b", 8.0), 1.0, 0.006)
        << "k " << truth.willans.cold_scale;
  }
}

TEST(Calibration, ExtendedShapeFitsCo2mpasTermsWhenAsked) {
  VehicleParams truth = true_car();
  const VehicleParams generic = small_gasoline();
  truth.willans.b = generic.willans.b, truth.willans.c = generic.willans.c, truth.willans.a2 = generic.willans.a2;
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  CalibrationOptions options = with_gear_count();
  options.extended_willans_shape = true;
  const CalibrationResult result = calibrate(generic, trips, options);
  ASSERT_TRUE(result.values.willans);
  EXPECT_NE(result.params.willans.b, 0.0);
  EXPECT_NEAR(result.params.willans.a / truth.willans.a, 1.0, 0.05);
  EXPECT_NEAR(result.params.willans.l / truth.willans.l, 1.0, 0.15);
  for (const char* other : {"nedc", "hwfet", "us06"}) {
    EXPECT_NEAR(hot_cycle_gkm(result.params, other) / hot_cycle_gkm(truth, other), 1.0, 0.015) << other;
  }
}

TEST(Calibration, FromBagsFitsOnlyWhatFourValuesSupport) {
  const VehicleParams truth = true_car();
  Trip trip = measured_wltc(truth, Noise{});
  trip.co2_gps.clear();  // a lab test with bags only
  const TestProcedure wltc = cycle("wltc3b");
  SimulationOptions sim;
  sim.start_coolant_c = 23.0;
  const ProcedureResult measured = simulate_procedure(truth, wltc, sim);
  std::vector<Bag> bags;
  for (const PhaseResult& phase : measured.phases)
    bags.push_back({phase.name, phase.start_s, phase.end_s, phase.co2_gkm()});
  ASSERT_EQ(bags.size(), 4u);
  const std::vector<MeasuredTrip> trips{{trip, bags}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.willans);
  const VehicleParams generic = small_gasoline();
  EXPECT_EQ(result.params.willans.b, 0.0);  // the classic line
  EXPECT_EQ(result.params.willans.a2, 0.0);
  EXPECT_EQ(result.params.willans.l2, generic.willans.l2);  // held: four values cannot tell it
  EXPECT_NEAR(simulate_procedure(result.params, wltc, sim).co2_gkm / measured.co2_gkm, 1.0, 0.005);
  EXPECT_NEAR(hot_cycle_gkm(result.params, "nedc") / hot_cycle_gkm(truth, "nedc"), 1.0, 0.03);
}

}  // namespace
}  // namespace lab2road
