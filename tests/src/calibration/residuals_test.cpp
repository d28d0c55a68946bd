// Each residual of the calibration alone: zero at the parameters that made synthetic data, non-zero
// away from them, and (for the automatic ones) a Jacobian that matches a central finite difference.
#include "calibration/residuals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "calibration/context.hpp"
#include "engine.hpp"
#include "io/cycles.hpp"
#include "test_vehicles.hpp"
#include "validation.hpp"

namespace lab2road::calibration {
namespace {

constexpr double kCapacity_cc = 1398.0, kStroke_mm = 80.0;
const double kLhv = fuel_properties(FuelType::gasoline).lower_heating_value_kj_per_kg;

// The true blocks of the synthetic data: CO2MPAS's gasoline line with a cold penalty.
struct Blocks {
  double line[kLineSize] = {0.45, -2.2};
  double shape[kShapeSize] = {0.012, -0.0007, -0.0027, -0.0025};
  double cold[kColdSize] = {3.5, 1.2};
  double* all[3] = {line, shape, cold};
};

// Samples over speeds, loads and temperatures, their measured rate the model's own at `truth`.
std::vector<FuelSample> synthetic_samples(const Blocks& truth) {
  std::vector<FuelSample> samples;
  for (const double speed_rpm : {900.0, 1800.0, 3200.0}) {
    for (const double power_kw : {2.0, 15.0, 40.0}) {
      for (const double tn : {0.85, 0.95, 1.0}) {
        FuelSample s{bmep_bar(power_kw, speed_rpm, kCapacity_cc),
                     mean_piston_speed_mps(kStroke_mm, speed_rpm),
                     tn,
                     speed_rpm,
                     1.0,
                     0.0};
        s.measured_fuel_gps = willans_fuel_gps(truth.line, truth.shape, truth.cold, s, kCapacity_cc, kLhv);
        samples.push_back(s);
      }
    }
  }
  return samples;
}

double evaluate(const ceres::CostFunction& cost, double* const* blocks, double** jacobians = nullptr) {
  double residual = 0.0;
  EXPECT_TRUE(cost.Evaluate(blocks, &residual, jacobians));
  return residual;
}

// The analytic Jacobian of a one-residual cost against central differences, block by block.
void expect_jacobian_matches_finite_difference(const ceres::CostFunction& cost, Blocks blocks) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  std::vector<std::vector<double>> jacobian(sizes.size());
  std::vector<double*> rows;
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    jacobian[b].resize(static_cast<std::size_t>(sizes[b]));
    rows.push_back(jacobian[b].data());
  }
  evaluate(cost, blocks.all, rows.data());
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    for (int i = 0; i < sizes[b]; ++i) {
      double& value = blocks.all[b][i];
      const double original = value, step = 1e-6 * std::max(1e-3, std::abs(original));  // a2, c are ~1e-3
      value = original + step;
      const double up = evaluate(cost, blocks.all);
      value = original - step;
      const double down = evaluate(cost, blocks.all);
      value = original;
      const double numeric = (up - down) / (2.0 * step);
      EXPECT_NEAR(jacobian[b][static_cast<std::size_t>(i)], numeric, 1e-5 * std::max(1.0, std::abs(numeric)))
          << "block " << b << ", parameter " << i;
    }
  }
}

TEST(WillansEquation, TheResidualsSolveTheModelsEquation) {
  // willans_fuel_gps on doubles is fuel.cpp's fuel_mep_bar and fuel_rate_gps: one equation.
  const Blocks truth;
  WillansParams w;
  w.a = truth.line[0], w.l = truth.line[1];
  w.b = truth.shape[0], w.c = truth.shape[1], w.a2 = truth.shape[2], w.l2 = truth.shape[3];
  w.cold_exponent = truth.cold[0], w.cold_scale = truth.cold[1];
  for (const FuelSample& s : synthetic_samples(truth)) {
    const double cold = cold_friction_multiplier(w.cold_exponent, w.cold_scale, s.tn, 0.0);
    const double model_gps =
        fuel_rate_gps(fuel_mep_bar(w, s.bmep_bar, s.cm_mps, cold), s.speed_rpm, kCapacity_cc, kLhv);
    EXPECT_NEAR(s.measured_fuel_gps, model_gps, 1e-12 * model_gps);
    EXPECT_GT(model_gps, 0.0);
  }
}

TEST(FuelRateResidual, IsZeroAtTheTruthAndItsJacobianMatchesAFiniteDifference) {
  Blocks blocks;
  for (const FuelSample& s : synthetic_samples(blocks)) {
    std::unique_ptr<ceres::CostFunction> cost(FuelRateResidual::Create(s, kCapacity_cc, kLhv, 0.05));
    EXPECT_NEAR(evaluate(*cost, blocks.all), 0.0, 1e-9);
    expect_jacobian_matches_finite_difference(*cost, blocks);
  }
  // Away from the truth: a lower efficiency a burns more fuel, a positive residual.
  const FuelSample s = synthetic_samples(blocks)[4];
  std::unique_ptr<ceres::CostFunction> cost(FuelRateResidual::Create(s, kCapacity_cc, kLhv, 0.05));
  blocks.line[0] = 0.40;
  EXPECT_GT(evaluate(*cost, blocks.all), 1.0);
}

TEST(BagResidual, IsZeroAtTheTruthAndItsJacobianMatchesAFiniteDifference) {
  Blocks blocks;
  const std::vector<FuelSample> samples = synthetic_samples(blocks);
  const double co2_per_fuel = 3.17, distance_km = 0.2;
  double fuel_g = 0.0;
  for (const FuelSample& s : samples) fuel_g += s.measured_fuel_gps * s.duration_s;
  const BagResidual bag{samples, distance_km, fuel_g * co2_per_fuel / distance_km, co2_per_fuel, kCapacity_cc, kLhv};
  std::unique_ptr<ceres::CostFunction> cost(BagResidual::Create(bag));
  EXPECT_NEAR(evaluate(*cost, blocks.all), 0.0, 1e-9);
  expect_jacobian_matches_finite_difference(*cost, blocks);
  // 1 % more fuel than measured is one unit of the residual (its scale is 1 % of the bag).
  blocks.line[0] /= 1.01;
  EXPECT_GT(evaluate(*cost, blocks.all), 0.5);
}

TEST(HighLoadResidual, IsZeroAtTheScaleThatMadeTheFuelAndItsJacobianIsTheExtra) {
  // 2 g/s of Willans fuel, a generic extra of 8 %, measured with 1.5 times the extra: 2·1.12 g/s.
  const double willans_gps = 2.0, extra = 0.08, noise_gps = 0.1;
  std::unique_ptr<ceres::CostFunction> cost(
      HighLoadResidual::Create(willans_gps, extra, willans_gps * (1.0 + 1.5 * extra), noise_gps));
  EXPECT_EQ(cost->parameter_block_sizes(), std::vector<int32_t>{1});
  double scale[1] = {1.5}, jacobian[1] = {0.0};
  double* blocks[1] = {scale};
  double* rows[1] = {jacobian};
  EXPECT_NEAR(evaluate(*cost, blocks, rows), 0.0, 1e-12);
  EXPECT_NEAR(jacobian[0], willans_gps * extra / noise_gps, 1e-12);  // linear in the scale
  scale[0] = 0.5;  // too little extra: the model burns less than measured
  EXPECT_NEAR(evaluate(*cost, blocks), -willans_gps * extra / noise_gps, 1e-12);
}

TEST(PriorResidual, IsTheDistanceFromTheTargetInSigmas) {
  double shape[kShapeSize] = {0.0, 0.0, 0.0, -0.004};
  double* blocks[1] = {shape};
  std::unique_ptr<ceres::CostFunction> cost(PriorResidual::Create<kShapeSize>(kWillansL2, -0.002, 0.001));
  EXPECT_EQ(cost->parameter_block_sizes(), std::vector<int32_t>{kShapeSize});
  EXPECT_NEAR(evaluate(*cost, blocks), -2.0, 1e-12);
  shape[kWillansL2] = -0.002;
  EXPECT_NEAR(evaluate(*cost, blocks), 0.0, 1e-12);
}

TEST(CoolantResidual, IsZeroAtTheThermalParametersThatMadeTheTrace) {
  const VehicleParams base = test::small_gasoline();
  // The measured coolant: the model's own on a cold WLTC, with 1.3 times the base's heat capacity and
  // a block loss of 12 W/K.
  VehicleParams truth = base;
  truth.thermal.heat_capacity_j_per_k = 1.3 * base.thermal.heat_capacity_j_per_k;
  truth.thermal.block_loss_w_per_k = 12.0;
  Trip trip = test::cycle("wltc3b").segments.front().trip;
  trip.start_coolant_c = 20.0;
  const SimulationOptions options;
  trip.coolant_temp_c = simulated_per_sample(trip, simulate(truth, trip, options, true)).coolant_c;
  std::size_t finite = 0;
  for (const double c : trip.coolant_temp_c) finite += std::isfinite(c);
  ASSERT_GT(finite, 1000u);

  std::unique_ptr<ceres::CostFunction> cost(
      CoolantResidual::Create(base, base.thermal.heat_capacity_j_per_k, {&trip}, options));
  ASSERT_EQ(cost->num_residuals(), static_cast<int>(finite));
  ASSERT_EQ(cost->parameter_block_sizes(), std::vector<int32_t>{CoolantResidual::kBlockSize});
  const auto max_abs_residual_c = [&](double capacity_factor, double block_loss_w_per_k) {
    double x[2] = {capacity_factor, block_loss_w_per_k};
    double* blocks[1] = {x};
    std::vector<double> residual(finite);
    EXPECT_TRUE(cost->Evaluate(blocks, residual.data(), nullptr));
    double worst = 0.0;
    for (const double r : residual) worst = std::max(worst, std::abs(r));
    return worst;
  };
  EXPECT_LT(max_abs_residual_c(1.3, 12.0), 1e-9);
  // A lighter engine warms faster: the residual shows it by degrees.
  EXPECT_GT(max_abs_residual_c(1.0, 12.0), 1.0);
}

}  // namespace
}  // namespace lab2road::calibration
