// The CO2MPAS hybrid and plug-in demo cars calibrated on their WLTP-H tests and scored on the same
// tests, as issue 16 asks, each fit kept only where it lowers that test's error (branch hycal4). The
// hybrid's goals are NOT MET (docs/validation.md, "The CO2MPAS hybrid demo car calibrated"): each
// phase's CO2 within 2 % of the bag (reached: within 5.4 %, −5.0, −4.4, +5.4, +2.0 %), the drive
// battery's state of charge within 3 points over the test (reached: 1.5 points rms, 3.5 at worst).
// The plug-in, charge-sustaining from 20 %: its phases within 4.9 % (NOT the 2 % goal), its state of
// charge within 1.9 points at worst (the goal's 3 met: its 30 Ah move a point for a third of the
// hybrid's charge). The tests hold what is reached, so that a change that loses it fails. The
// measured state of charge is the drive battery current integrated over the pack's Ah from the start
// the inputs give.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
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

DemoCalibration calibrate_demo(const VehicleParams& generic, const char* trip, const char* bags) {
  DemoCalibration c;
  c.measured.trip = read_trip_csv(shared_data(trip));
  c.measured.bags = read_bags_csv(source_file(bags));
  const std::vector<MeasuredTrip> trips{c.measured};
  c.result = calibrate(generic, trips, CalibrationOptions{});
  return c;
}

const DemoCalibration& demo() {
  static const DemoCalibration d =
      calibrate_demo(demo_hybrid(), "co2mpas_demo/hybrid_wltp_h.csv", "calibrations/co2mpas_hybrid_wltp_h.bags.csv");
  return d;
}

const DemoCalibration& plugin_demo() {
  static const DemoCalibration d =
      calibrate_demo(test::calibration("co2mpas_plugin_wltp_h.vehicle.json"), "co2mpas_demo/plugin_wltp_h.csv",
                     "calibrations/co2mpas_plugin_wltp_h.bags.csv");
  return d;
}

// Each phase's relative CO2 error against its bag, on the measured trace.
std::vector<double> phase_errors(const DemoCalibration& d) {
  const Trip trip = calibration::trip_with_bag_phases(d.measured.trip, d.measured.bags);
  VehicleState state = initial_state(d.result.params, start_coolant_c(trip, SimulationOptions{}));
  const TripResult sim = simulate_trip(d.result.params, state, trip, SimulationOptions{});
  std::vector<double> errors;
  for (std::size_t b = 0; b < d.measured.bags.size() && b < sim.phases.size(); ++b)
    errors.push_back(sim.phases[b].co2_gkm() / d.measured.bags[b].co2_gkm - 1.0);
  return errors;
}

// The model's state of charge against the measured over the test: {rms, worst}, fractions.
std::pair<double, double> soc_gaps(const DemoCalibration& d) {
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
  return {std::sqrt(sum_sq / static_cast<double>(std::max<std::size_t>(1, sim.history.size()))), worst};
}

// Each hybrid fit is kept only where it lowers the error on this test (src/calibration/hybrid_guard.hpp):
// fitted, or refused with the bags' error without it and with it.
void expect_fitted_or_refused_with_both_errors(const CalibrationResult& result, const char* component) {
  if (find_fit(result, component) != nullptr) return;
  const NotFitted* refusal = find_refusal(result, component);
  ASSERT_NE(refusal, nullptr) << component;
  EXPECT_NE(refusal->reason.find("before it"), std::string::npos) << component << ": " << refusal->reason;
  EXPECT_NE(refusal->reason.find("with it"), std::string::npos) << component << ": " << refusal->reason;
}

// The engine's operation and the energy management are what this test shows best: they are kept. The
// battery's and the 12 V load's fits, each left out with the rest refitted, lower the bags' error
// (docs/validation.md): they may be refused, and where they are fitted their values hold.
TEST(HybridDemoCalibration, KeepsTheFitsThatLowerItsError) {
  const CalibrationResult& result = demo().result;
  for (const char* component : {"motor", "engine_load", "engine_warmup", "engine_warmup_load", "ecms", "willans"}) {
    EXPECT_NE(find_fit(result, component), nullptr) << component;
  }
  for (const char* component : {"battery", "electrics"}) expect_fitted_or_refused_with_both_errors(result, component);
  ASSERT_TRUE(result.values.hybrid);
  const HybridFit& h = *result.values.hybrid;
  ASSERT_TRUE(h.equivalence_factor && h.target_soc && h.motor_loss_scale);
  ASSERT_TRUE(h.engine_load_bmep_bar && h.warmup_engine_on_until_s);
  // The demo's engine, where it runs, holds 6–7 bar (its samples' 10–90 %: 5.1–7.4 bar).
  EXPECT_GT(*h.engine_load_bmep_bar, 5.0);
  EXPECT_LT(*h.engine_load_bmep_bar, 8.0);
  if (h.battery_resistance_ohm) {
    // A pack of 60 power cells: tens of milliohms to a few tenths of an ohm.
    EXPECT_GT(*h.battery_resistance_ohm, 0.02);
    EXPECT_LT(*h.battery_resistance_ohm, 0.3);
    EXPECT_NEAR(*h.battery_nominal_voltage_v, 220.0, 0.15 * 220.0);  // 60 NCA cells, 3.67 V nominal
  }
  if (result.values.electric_load_w) {
    // The 12 V consumers: the DC/DC's 30.7 A less the service battery's 3.35 A, at 14 V; the
    // converter's current alone (430 W) bounds it from above.
    EXPECT_GT(*result.values.electric_load_w, 300.0);
    EXPECT_LT(*result.values.electric_load_w, 430.0);
  }
  // The light load after the first start: the demo's battery gives 8–16 kW from 15 to 36 s.
  ASSERT_TRUE(h.warmup_load_bmep_bar && h.warmup_load_until_s);
  EXPECT_LT(*h.warmup_load_bmep_bar, 2.0);
  EXPECT_GT(*h.warmup_load_until_s, 30.0);
}

// Goal 2 %, NOT MET: held at the 6 % reached (5.4 %, the high phase; hycal3's 8.6 % before the rule).
TEST(HybridDemoCalibration, ReproducesEachPhasesCo2Within6PercentNotThe2PercentGoal) {
  const DemoCalibration& d = demo();
  const std::vector<double> errors = phase_errors(d);
  ASSERT_EQ(errors.size(), d.measured.bags.size());
  for (std::size_t b = 0; b < errors.size(); ++b) EXPECT_LE(std::abs(errors[b]), 0.06) << d.measured.bags[b].phase;
}

// Goal 3 points over the test, NOT MET at worst: held at the 2 points rms and 4 points at worst
// reached (1.5 and 3.5; hycal3's 1.9 and 4.7 before the rule).
TEST(HybridDemoCalibration, FollowsTheStateOfChargeWithin2PointsRmsNotThe3PointGoal) {
  const auto [rms, worst] = soc_gaps(demo());
  EXPECT_LE(rms, 0.02) << "SOC rms gap, fraction";
  EXPECT_LE(worst, 0.04) << "largest SOC gap over the test, fraction";
}

// The plug-in, charge-sustaining: the same fits, and what its test cannot show said.
TEST(PluginDemoCalibration, FitsAsAHybridAndSaysWhatItsTestCannotShow) {
  const CalibrationResult& result = plugin_demo().result;
  for (const char* component : {"battery", "motor", "engine_load", "ecms", "willans"}) {
    EXPECT_NE(find_fit(result, component), nullptr) << component;
  }
  expect_fitted_or_refused_with_both_errors(result, "electrics");
  EXPECT_NE(find_refusal(result, "charge_depleting"), nullptr);
  EXPECT_NE(find_refusal(result, "charger"), nullptr);
  ASSERT_TRUE(result.values.hybrid && result.values.hybrid->battery_resistance_ohm);
  // Its file's voltage is 240.72 V + 0.0333 Ω × I (charging positive): the fit reads that resistance.
  EXPECT_NEAR(*result.values.hybrid->battery_resistance_ohm, 0.0333, 0.005);
}

// Goal 2 %, NOT MET: held at the 6 % reached (4.9 %, the medium phase).
TEST(PluginDemoCalibration, ReproducesEachPhasesCo2Within6PercentNotThe2PercentGoal) {
  const DemoCalibration& d = plugin_demo();
  const std::vector<double> errors = phase_errors(d);
  ASSERT_EQ(errors.size(), d.measured.bags.size());
  for (std::size_t b = 0; b < errors.size(); ++b) EXPECT_LE(std::abs(errors[b]), 0.06) << d.measured.bags[b].phase;
}

// Goal 3 points over the test, met: 1.0 points rms, 1.9 at worst (held at 1 and 2; hycal3's 0.7 and
// 1.6 with the 12 V load's fit, which the rule refuses: docs/validation.md).
TEST(PluginDemoCalibration, FollowsTheStateOfChargeWithin2PointsAtWorst) {
  const auto [rms, worst] = soc_gaps(plugin_demo());
  EXPECT_LE(rms, 0.01) << "SOC rms gap, fraction";
  EXPECT_LE(worst, 0.02) << "largest SOC gap over the test, fraction";
}

}  // namespace
}  // namespace lab2road
