// The energy management's fit (src/calibration/hybrid_ecms.cpp): its residual alone, and the fit on a
// trace measured on a hybrid whose ECMS prices electricity and sustains its charge differently.
#include "calibration/hybrid_ecms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "calibration/hybrid_support.hpp"

namespace lab2road {
namespace {

using namespace test;

constexpr double kTrueEquivalence = 2.3, kTrueTarget = 0.65, kTrueGain = 2.0;

VehicleParams true_hybrid() { return calibration::with_ecms(demo_hybrid(), kTrueEquivalence, kTrueTarget, kTrueGain); }

TEST(EcmsTraceResidual, IsZeroAtTheTruthAndGrowsAwayFromIt) {
  const VehicleParams truth = true_hybrid();
  const Trip trip = measured_hybrid_wltc(truth);
  const calibration::HybridTrace trace = calibration::hybrid_trace(trip, truth.hybrid);
  std::unique_ptr<ceres::CostFunction> cost(
      calibration::EcmsTraceResidual::Create(demo_hybrid(), trip, trace, SimulationOptions{}));
  ASSERT_EQ(cost->parameter_block_sizes(), std::vector<int32_t>{3});
  std::vector<double> residual(static_cast<std::size_t>(cost->num_residuals()));
  const auto sum_sq = [&](double s, double target, double gain = kTrueGain) {
    double block[3] = {s, target, gain};
    double* blocks[1] = {block};
    EXPECT_TRUE(cost->Evaluate(blocks, residual.data(), nullptr));
    double sum = 0.0;
    for (const double r : residual) sum += r * r;
    return sum;
  };
  // At the truth only the trace's counting of charge (Ah) against the cells' energy (kWh) is left:
  // well under a point of SOC a step.
  const double at_truth = sum_sq(kTrueEquivalence, kTrueTarget);
  EXPECT_LT(at_truth / static_cast<double>(residual.size()), 0.5);
  EXPECT_GT(sum_sq(kTrueEquivalence, kTrueTarget - 0.1), 4.0 * at_truth);
  EXPECT_GT(sum_sq(kTrueEquivalence + 1.0, kTrueTarget), 4.0 * at_truth);
}

TEST(HybridEcmsFit, RecoversTheEquivalenceTheTargetSocAndTheTrace) {
  HybridFitContext fit(demo_hybrid(), {measured_hybrid_wltc(true_hybrid()), {}});
  calibration::fit_hybrid_ecms(fit.ctx);
  ASSERT_NE(find_fit(fit.ctx.result, "ecms"), nullptr);
  const EcmsParams& ecms = fit.ctx.params.hybrid.ecms;
  // Within a few of the fine grid's steps (0.05, 0.01): near the truth the choices barely change.
  EXPECT_NEAR(ecms.equivalence_factor, kTrueEquivalence, 0.2);
  EXPECT_NEAR(ecms.target_soc, kTrueTarget, 0.03);
  // The penalty's gain is weakly seen on one WLTC (the charge stays near the target, where the
  // penalty's cube is small): what it must reproduce is the truth's trace, within a point rms.
  SimulationOptions options;
  options.record_history = true;
  VehicleState fitted_state = initial_state(fit.ctx.params, 23.0), true_state = initial_state(true_hybrid(), 23.0);
  const Trip& trip = fit.trips[0].trip;
  const TripResult fitted = simulate_trip(fit.ctx.params, fitted_state, trip, options);
  const TripResult truth = simulate_trip(true_hybrid(), true_state, trip, options);
  ASSERT_EQ(fitted.history.size(), truth.history.size());
  double sum_sq = 0.0;
  for (std::size_t j = 0; j < truth.history.size(); ++j) {
    sum_sq += std::pow(fitted.history[j].output.soc - truth.history[j].output.soc, 2);
  }
  EXPECT_LT(std::sqrt(sum_sq / static_cast<double>(truth.history.size())), 0.01);
  EXPECT_DOUBLE_EQ(ecms.half_window, calibration::ecms_half_window(fit.ctx.params.hybrid, ecms.target_soc));
}

}  // namespace
}  // namespace lab2road
