// The rule a hybrid fit passes (src/calibration/hybrid_guard.cpp): kept only where it lowers the error
// on the test it was fitted on. The rule alone, a fit that makes its own test worse refused with both
// errors, and one that helps kept. The demo's fits kept: tests/src/calibration/hybrid_demo_test.cpp.
#include "calibration/hybrid_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "calibration/hybrid_fuel.hpp"
#include "calibration/hybrid_support.hpp"
#include "io/bags_csv.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(FitLowersError, OnlyALowerErrorKeepsTheFit) {
  EXPECT_TRUE(calibration::fit_lowers_error(5.0, 4.0));
  EXPECT_TRUE(calibration::fit_lowers_error(5.0, 5.0));  // the same point: nothing the test sees changed
  EXPECT_FALSE(calibration::fit_lowers_error(5.0, 5.001));
  EXPECT_FALSE(calibration::fit_lowers_error(5.0, 6.0));
  EXPECT_TRUE(calibration::fit_lowers_error(std::nan(""), 6.0));   // nothing to compare it with
  EXPECT_FALSE(calibration::fit_lowers_error(5.0, std::nan("")));  // nothing after it to judge
}

// The WLTC's four phases as bags measured on `truth` (its own simulation's CO2 per phase).
MeasuredTrip measured_with_bags(const VehicleParams& truth) {
  MeasuredTrip m{measured_hybrid_wltc(truth), {}};
  const std::vector<Bag> phases{{"low", 0.0, 589.0, 0.0},
                                {"medium", 589.0, 1022.0, 0.0},
                                {"high", 1022.0, 1477.0, 0.0},
                                {"extra_high", 1477.0, 1800.0, 0.0}};
  const TripResult sim =
      calibration::simulate(truth, calibration::trip_with_bag_phases(m.trip, phases), SimulationOptions{}, false);
  for (std::size_t b = 0; b < phases.size() && b < sim.phases.size(); ++b) {
    m.bags.push_back(phases[b]);
    m.bags.back().co2_gkm = sim.phases[b].co2_gkm();
  }
  return m;
}

// The truth's engine follows the ECMS (no held load): the model is the truth, so its bags are right to
// noise, and a held load read from its engine-on steps (their median) can only move it away.
TEST(KeepIfLowered, AFitThatMakesItsOwnTestWorseIsRefusedWithBothErrors) {
  const VehicleParams truth = demo_hybrid();
  HybridFitContext fit(truth, measured_with_bags(truth));
  ASSERT_EQ(fit.trips.front().bags.size(), 4U);
  const double before_pct = calibration::hybrid_fit_errors(fit.ctx.params, fit.ctx).bags_pct;
  ASSERT_LT(before_pct, 0.5);
  calibration::keep_if_lowered(fit.ctx, "engine_load", calibration::HybridFitMeasure::bags,
                               calibration::fit_hybrid_load);
  EXPECT_EQ(find_fit(fit.ctx.result, "engine_load"), nullptr);
  const NotFitted* refusal = find_refusal(fit.ctx.result, "engine_load");
  ASSERT_NE(refusal, nullptr);
  EXPECT_NE(refusal->reason.find("refused"), std::string::npos) << refusal->reason;
  EXPECT_NE(refusal->reason.find("before it"), std::string::npos) << refusal->reason;
  EXPECT_DOUBLE_EQ(fit.ctx.params.hybrid.engine_load_bmep_bar, truth.hybrid.engine_load_bmep_bar);
}

// The truth holds 6 bar where its engine runs, the model starts without: the fit recovers the load and
// lowers the bags' error, so it is kept.
TEST(KeepIfLowered, AFitThatLowersItsOwnTestsErrorIsKept) {
  VehicleParams truth = demo_hybrid();
  truth.hybrid.engine_load_bmep_bar = 6.0;
  HybridFitContext fit(demo_hybrid(), measured_with_bags(truth));
  const double before_pct = calibration::hybrid_fit_errors(fit.ctx.params, fit.ctx).bags_pct;
  calibration::keep_if_lowered(fit.ctx, "engine_load", calibration::HybridFitMeasure::bags,
                               calibration::fit_hybrid_load);
  ASSERT_NE(find_fit(fit.ctx.result, "engine_load"), nullptr);
  EXPECT_EQ(find_refusal(fit.ctx.result, "engine_load"), nullptr);
  EXPECT_LT(calibration::hybrid_fit_errors(fit.ctx.params, fit.ctx).bags_pct, before_pct);
}

// The same two cars, the held load judged by the bags' error after the Willans line is refitted (the
// rest of the calibration, here only the line: the energy management's grid is slow).
TEST(KeepGroupsThatLowerError, AHeldLoadTheTruthDoesNotHaveIsRefusedAfterTheRest) {
  const VehicleParams truth = demo_hybrid();
  HybridFitContext fit(truth, measured_with_bags(truth));
  calibration::keep_groups_that_lower_error(
      fit.ctx, {{{{"engine_load", calibration::fit_hybrid_load}}, calibration::HybridFitMeasure::bags}},
      calibration::fit_hybrid_fuel);
  EXPECT_EQ(find_fit(fit.ctx.result, "engine_load"), nullptr);
  const NotFitted* refusal = find_refusal(fit.ctx.result, "engine_load");
  ASSERT_NE(refusal, nullptr);
  EXPECT_NE(refusal->reason.find("before it"), std::string::npos) << refusal->reason;
  EXPECT_DOUBLE_EQ(fit.ctx.params.hybrid.engine_load_bmep_bar, 0.0);
  EXPECT_NE(find_fit(fit.ctx.result, "willans"), nullptr);  // the rest's result is the context's
}

TEST(KeepGroupsThatLowerError, AHeldLoadTheTruthHasIsKeptWithTheRestsResult) {
  VehicleParams truth = demo_hybrid();
  truth.hybrid.engine_load_bmep_bar = 6.0;
  HybridFitContext fit(demo_hybrid(), measured_with_bags(truth));
  calibration::keep_groups_that_lower_error(
      fit.ctx, {{{{"engine_load", calibration::fit_hybrid_load}}, calibration::HybridFitMeasure::bags}},
      calibration::fit_hybrid_fuel);
  ASSERT_NE(find_fit(fit.ctx.result, "engine_load"), nullptr);
  EXPECT_EQ(find_refusal(fit.ctx.result, "engine_load"), nullptr);
  EXPECT_NEAR(fit.ctx.params.hybrid.engine_load_bmep_bar, 6.0, 0.4);
  EXPECT_NE(find_fit(fit.ctx.result, "willans"), nullptr);
}

}  // namespace
}  // namespace lab2road
