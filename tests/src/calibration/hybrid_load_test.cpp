// The engine's held load and warm-up hold (src/calibration/hybrid_load.cpp): the load's residual
// alone, the fits on traces measured on true cars that hold 6 bar or keep their first run to 80 s, and
// the refusals.
#include "calibration/hybrid_load.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "calibration/hybrid_support.hpp"

namespace lab2road {
namespace {

using namespace test;

TEST(EngineLoadResidual, IsTheHeldLoadLessTheSamplesInNoiseUnits) {
  std::unique_ptr<ceres::CostFunction> cost(calibration::EngineLoadResidual::Create(6.5, 0.5));
  double held_bar = 6.5, jacobian = 0.0, residual = 1.0;
  double* blocks[1] = {&held_bar};
  double* rows[1] = {&jacobian};
  ASSERT_TRUE(cost->Evaluate(blocks, &residual, rows));
  EXPECT_NEAR(residual, 0.0, 1e-12);
  EXPECT_NEAR(jacobian, 2.0, 1e-12);  // one over the noise
  held_bar = 5.5;
  ASSERT_TRUE(cost->Evaluate(blocks, &residual, nullptr));
  EXPECT_NEAR(residual, -2.0, 1e-12);
}

TEST(HybridLoadFit, RecoversTheHeldLoadFromTheEngineOnSteps) {
  VehicleParams truth = demo_hybrid();
  truth.hybrid.engine_load_bmep_bar = 6.0;
  HybridFitContext fit(demo_hybrid(), {measured_hybrid_wltc(truth), {}});
  calibration::fit_hybrid_load(fit.ctx);
  ASSERT_NE(find_fit(fit.ctx.result, "engine_load"), nullptr);
  // Where the motor's limit or the battery's stops the shift, the truth's load is not 6 bar: Huber's
  // loss keeps those steps from pulling the centre far.
  EXPECT_NEAR(fit.ctx.params.hybrid.engine_load_bmep_bar, 6.0, 0.4);
}

TEST(HybridLoadFit, WithoutTheEngineRunningTheLoadIsNotFitted) {
  Trip trip = measured_hybrid_wltc(demo_hybrid());
  for (double& rpm : trip.engine_speed_rpm) rpm = 0.0;  // the engine never ran
  HybridFitContext fit(demo_hybrid(), {trip, {}});
  calibration::fit_hybrid_load(fit.ctx);
  EXPECT_EQ(find_fit(fit.ctx.result, "engine_load"), nullptr);
  ASSERT_NE(find_refusal(fit.ctx.result, "engine_load"), nullptr);
  EXPECT_DOUBLE_EQ(fit.ctx.params.hybrid.engine_load_bmep_bar, 0.0);
}

TEST(HybridLoadFit, APowerSplitIsRefused) {
  VehicleParams generic = demo_hybrid();
  generic.hybrid.architecture = HybridArchitecture::power_split;
  HybridFitContext fit(generic, {measured_hybrid_wltc(demo_hybrid()), {}});
  calibration::fit_hybrid_load(fit.ctx);
  ASSERT_NE(find_refusal(fit.ctx.result, "engine_load"), nullptr);
  EXPECT_DOUBLE_EQ(fit.ctx.params.hybrid.engine_load_bmep_bar, 0.0);
}

// The warm-up hold: a true car that keeps its first run going until 80 s; the WLTC's first stop
// comes at about 100 s, so the ECMS may run it a little beyond the hold (never below it).
TEST(HybridWarmupFit, ReadsTheEndOfTheFirstEngineRun) {
  VehicleParams truth = demo_hybrid();
  truth.hybrid.warmup_engine_on_until_s = 80.0;
  // Nearly empty: its engine starts as the car first moves, as the demo's did (at 16 s).
  truth.hybrid.initial_soc = truth.hybrid.battery.min_soc + 0.02;
  HybridFitContext fit(demo_hybrid(), {measured_hybrid_wltc(truth), {}});
  calibration::fit_hybrid_warmup(fit.ctx);
  ASSERT_NE(find_fit(fit.ctx.result, "engine_warmup"), nullptr);
  EXPECT_GE(fit.ctx.params.hybrid.warmup_engine_on_until_s, 80.0);
  EXPECT_LE(fit.ctx.params.hybrid.warmup_engine_on_until_s, 100.0);
}

// The light load after the first start: a true car whose engine holds 1 bar until 40 s, then 6 bar,
// its first run held to 80 s. Nearly empty (the floor + 2 points), its engine starts in the first
// acceleration (at 28 s) and runs light while the motor drives. The phase ends at the first two driving
// samples at 3 bar or more.
VehicleParams light_load_car(double light_until_s) {
  VehicleParams p = demo_hybrid();
  p.hybrid.engine_load_bmep_bar = 6.0;
  p.hybrid.warmup_engine_on_until_s = 80.0;
  p.hybrid.warmup_load_until_s = light_until_s;
  p.hybrid.warmup_load_bmep_bar = light_until_s > 0.0 ? 1.0 : 0.0;
  p.hybrid.initial_soc = p.hybrid.battery.min_soc + 0.02;
  return p;
}

TEST(HybridWarmupLoadFit, ReadsTheLightLoadAfterTheFirstStart) {
  HybridFitContext fit(light_load_car(0.0), {measured_hybrid_wltc(light_load_car(40.0)), {}});
  calibration::fit_hybrid_warmup_load(fit.ctx);
  const NotFitted* refusal = find_refusal(fit.ctx.result, "engine_warmup_load");
  ASSERT_NE(find_fit(fit.ctx.result, "engine_warmup_load"), nullptr) << (refusal ? refusal->reason : "");
  EXPECT_NEAR(fit.ctx.params.hybrid.warmup_load_bmep_bar, 1.0, 0.5);
  EXPECT_GE(fit.ctx.params.hybrid.warmup_load_until_s, 40.0);
  EXPECT_LE(fit.ctx.params.hybrid.warmup_load_until_s, 80.0);
}

TEST(HybridWarmupLoadFit, AnEngineAtItsHeldLoadFromTheStartHasNone) {
  HybridFitContext fit(light_load_car(0.0), {measured_hybrid_wltc(light_load_car(0.0)), {}});
  calibration::fit_hybrid_warmup_load(fit.ctx);
  EXPECT_EQ(find_fit(fit.ctx.result, "engine_warmup_load"), nullptr);
  ASSERT_NE(find_refusal(fit.ctx.result, "engine_warmup_load"), nullptr);
  EXPECT_DOUBLE_EQ(fit.ctx.params.hybrid.warmup_load_until_s, 0.0);
}

TEST(HybridWarmupFit, AShortFirstRunIsNoHold) {
  Trip trip = measured_hybrid_wltc(demo_hybrid());
  for (std::size_t i = 0; i < trip.size(); ++i) trip.engine_speed_rpm[i] = i >= 15 && i < 25 ? 1500.0 : 0.0;
  HybridFitContext fit(demo_hybrid(), {trip, {}});
  calibration::fit_hybrid_warmup(fit.ctx);
  EXPECT_EQ(find_fit(fit.ctx.result, "engine_warmup"), nullptr);
  ASSERT_NE(find_refusal(fit.ctx.result, "engine_warmup"), nullptr);
  EXPECT_DOUBLE_EQ(fit.ctx.params.hybrid.warmup_engine_on_until_s, 0.0);
}

}  // namespace
}  // namespace lab2road
