// The CO2MPAS hybrid demo car calibrated on its WLTP-H test and scored on the same test, as issue 16
// asks. Its goals are NOT MET (docs/validation.md, "The CO2MPAS hybrid demo car calibrated"): each
// phase's CO2 within 2 % of the bag (reached, with the held engine load and the warm-up hold: within
// 4.3 %, −3.8, −4.0, +4.3, +2.7 %), the drive battery's state of charge within 3 points over the test
// (reached: 2.1 points rms, 5.2 points at worst). The tests hold what is reached, so that a change
// that loses it fails. The measured state of charge is the demo's drive battery current integrated over
// its 9 Ah from the 52.5 % it starts at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "calibration/hybrid_fuel.hpp"
#include "calibration/hybrid_support.hpp"
#include "calibration/hybrid_trace.hpp"
#include "io/bags_csv.hpp"
#include "io/trip_csv.hpp"
#include "validation.hpp"

namespace lab2road {
namespace {

using namespace test;

struct DemoCalibration {
  MeasuredTrip measured;
  CalibrationResult result;
};

const DemoCalibration& demo() {
  static const DemoCalibration d = [] {
    DemoCalibration c;
    c.measured.trip = read_trip_csv(shared_data("co2mpas_demo/hybrid_wltp_h.csv"));
    c.measured.bags = read_bags_csv(source_file("calibrations/co2mpas_hybrid_wltp_h.bags.csv"));
    const std::vector<MeasuredTrip> trips{c.measured};
    c.result = calibrate(demo_hybrid(), trips, CalibrationOptions{});
    return c;
  }();
  return d;
}

TEST(HybridDemoCalibration, FitsTheBatteryTheMotorTheEcmsAndTheEngine) {
  const CalibrationResult& result = demo().result;
  for (const char* component : {"battery", "motor", "engine_load", "engine_warmup", "ecms", "willans"}) {
    EXPECT_NE(find_fit(result, component), nullptr) << component;
  }
  ASSERT_TRUE(result.values.hybrid);
  const HybridFit& h = *result.values.hybrid;
  ASSERT_TRUE(h.battery_resistance_ohm && h.equivalence_factor && h.target_soc && h.motor_loss_scale);
  ASSERT_TRUE(h.engine_load_bmep_bar && h.warmup_engine_on_until_s);
  // The demo's engine, where it runs, holds 6–7 bar (its samples' 10–90 %: 5.1–7.4 bar).
  EXPECT_GT(*h.engine_load_bmep_bar, 5.0);
  EXPECT_LT(*h.engine_load_bmep_bar, 8.0);
  // A pack of 60 power cells: tens of milliohms to a few tenths of an ohm.
  EXPECT_GT(*h.battery_resistance_ohm, 0.02);
  EXPECT_LT(*h.battery_resistance_ohm, 0.3);
  EXPECT_NEAR(*h.battery_nominal_voltage_v, 220.0, 0.15 * 220.0);  // 60 NCA cells, 3.67 V nominal
}

// Goal 2 %, NOT MET: held at the 5 % reached (4.3 %).
TEST(HybridDemoCalibration, ReproducesEachPhasesCo2Within5PercentNotThe2PercentGoal) {
  const DemoCalibration& d = demo();
  const Trip trip = calibration::trip_with_bag_phases(d.measured.trip, d.measured.bags);
  VehicleState state = initial_state(d.result.params, start_coolant_c(trip, SimulationOptions{}));
  const TripResult sim = simulate_trip(d.result.params, state, trip, SimulationOptions{});
  ASSERT_EQ(sim.phases.size(), d.measured.bags.size());
  for (std::size_t b = 0; b < d.measured.bags.size(); ++b) {
    EXPECT_NEAR(sim.phases[b].co2_gkm(), d.measured.bags[b].co2_gkm, 0.05 * d.measured.bags[b].co2_gkm)
        << d.measured.bags[b].phase;
  }
}

// Goal 3 points over the test, NOT MET at worst: held at the 2.5 points rms and 6 points at worst
// reached (2.1 and 5.2).
TEST(HybridDemoCalibration, FollowsTheStateOfChargeWithin25PointsRmsNotThe3PointGoal) {
  const DemoCalibration& d = demo();
  const calibration::HybridTrace trace = calibration::hybrid_trace(d.measured.trip, d.result.params.hybrid);
  SimulationOptions options;
  options.record_history = true;
  VehicleState state = initial_state(d.result.params, start_coolant_c(d.measured.trip, options));
  const TripResult sim = simulate_trip(d.result.params, state, d.measured.trip, options);
  const std::vector<std::size_t> at = step_samples(d.measured.trip, sim);
  double worst = 0.0, sum_sq = 0.0;
  for (std::size_t j = 0; j < sim.history.size(); ++j) {
    const std::size_t next = std::min(at[j] + 1, trace.soc.size() - 1);
    const double gap = sim.history[j].output.soc - trace.soc[next];
    worst = std::max(worst, std::abs(gap));
    sum_sq += gap * gap;
  }
  EXPECT_LE(std::sqrt(sum_sq / static_cast<double>(sim.history.size())), 0.025) << "SOC rms gap, fraction";
  EXPECT_LE(worst, 0.06) << "largest SOC gap over the test, fraction";
}

}  // namespace
}  // namespace lab2road
