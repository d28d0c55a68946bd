// The calibration's least-squares residuals, each a functor with a Create() factory that builds its
// Ceres cost function with the block sizes named once (as in Ceres' examples). The Willans residuals
// solve the model's own equation (fuel_mep_bar in fuel.hpp) on Ceres' Jets; the coolant residual
// needs a simulation and is differentiated numerically. tests/src/calibration/residuals_test.cpp
// checks each alone.
#pragma once

#include <ceres/ceres.h>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "fuel.hpp"
#include "simulation.hpp"
#include "trip.hpp"
#include "vehicle_model.hpp"

namespace lab2road::calibration {

// The Willans fit's parameter blocks: line {a, l}, shape {b, c, a2, l2}, cold {t, k}.
inline constexpr int kLineSize = 2, kShapeSize = 4, kColdSize = 2;
inline constexpr int kWillansL2 = 3;  // index of l2 in the shape block

// One simulated step, where the engine burns fuel, with what the fit needs of it.
struct FuelSample {
  double bmep_bar, cm_mps, tn, speed_rpm, duration_s;
  double coolant_c;
  double measured_fuel_gps = std::numeric_limits<double>::quiet_NaN();  // NaN where not measured per second
  int bag = -1;                       // index of the bag the step falls in, −1 for none
  double winter_scale = 1.0;          // winter_cold_scale of the trip's start (1 from the lab's 23 °C up)
  double high_load_multiplier = 1.0;  // the step's high-load factor on the Willans fuel (high_load.hpp)
};

// The fuel rate of a sample for the blocks: the model's Willans equation, x·n·V/(LHV·1200).
template <typename T>
T willans_fuel_gps(const T* line, const T* shape, const T* cold, const FuelSample& s, double capacity_cc,
                   double lhv_kj_per_kg) {
  const WillansLine<T> w{line[0], shape[0], shape[1], shape[2], line[1], shape[3]};
  const T x =
      fuel_mep_bar(w, s.bmep_bar, s.cm_mps, cold_friction_multiplier(cold[0], cold[1] * s.winter_scale, s.tn, 0.0));
  return x * (s.speed_rpm * capacity_cc * s.high_load_multiplier / (lhv_kj_per_kg * 1200.0));
}

// Per second: simulated − measured fuel rate, in units of the measurement noise.
struct FuelRateResidual {
  FuelSample sample;
  double capacity_cc, lhv_kj_per_kg, noise_gps;
  template <typename T>
  bool operator()(const T* line, const T* shape, const T* cold, T* residual) const {
    residual[0] = (willans_fuel_gps(line, shape, cold, sample, capacity_cc, lhv_kj_per_kg) - sample.measured_fuel_gps) /
                  noise_gps;
    return true;
  }
  static ceres::CostFunction* Create(const FuelSample& sample, double capacity_cc, double lhv_kj_per_kg,
                                     double noise_gps) {
    return new ceres::AutoDiffCostFunction<FuelRateResidual, 1, kLineSize, kShapeSize, kColdSize>(
        new FuelRateResidual{sample, capacity_cc, lhv_kj_per_kg, noise_gps});
  }
};

// Per second at high load: the Willans fuel (fixed, without the high-load extra) times 1 + scale·extra −
// measured, in units of the noise. One block {scale}: the factor on the generic high-load extra.
struct HighLoadResidual {
  double willans_fuel_gps, high_load_extra, measured_fuel_gps, noise_gps;
  template <typename T>
  bool operator()(const T* scale, T* residual) const {
    residual[0] = (willans_fuel_gps * (T(1.0) + scale[0] * high_load_extra) - measured_fuel_gps) / noise_gps;
    return true;
  }
  static ceres::CostFunction* Create(double willans_fuel_gps, double high_load_extra, double measured_fuel_gps,
                                     double noise_gps) {
    return new ceres::AutoDiffCostFunction<HighLoadResidual, 1, 1>(
        new HighLoadResidual{willans_fuel_gps, high_load_extra, measured_fuel_gps, noise_gps});
  }
};

// Per bag: simulated − measured CO2 of the phase, in g/km, relative to 1 % of the bag value.
// `weight` > 1 makes a trip's total outweigh its many per-second residuals: a robust per-second fit
// discounts the transients the model does not follow, and would otherwise come out low in g/km.
struct BagResidual {
  std::vector<FuelSample> samples;
  double distance_km, measured_gkm, co2_per_fuel, capacity_cc, lhv_kj_per_kg;
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* line, const T* shape, const T* cold, T* residual) const {
    T fuel_g(0.0);
    for (const FuelSample& s : samples) {
      fuel_g += willans_fuel_gps(line, shape, cold, s, capacity_cc, lhv_kj_per_kg) * s.duration_s;
    }
    residual[0] = weight * (fuel_g * co2_per_fuel / distance_km - measured_gkm) / (0.01 * measured_gkm);
    return true;
  }
  static ceres::CostFunction* Create(BagResidual bag) {
    return new ceres::AutoDiffCostFunction<BagResidual, 1, kLineSize, kShapeSize, kColdSize>(
        new BagResidual(std::move(bag)));
  }
};

// A weak pull towards the generic value: keeps what the data barely sees where physics puts it.
struct PriorResidual {
  int index;
  double target, sigma;
  template <typename T>
  bool operator()(const T* block, T* residual) const {
    residual[0] = (block[index] - target) / sigma;
    return true;
  }
  // On element `index` of a block of BlockSize values.
  template <int BlockSize>
  static ceres::CostFunction* Create(int index, double target, double sigma) {
    return new ceres::AutoDiffCostFunction<PriorResidual, 1, BlockSize>(new PriorResidual{index, target, sigma});
  }
};

// Coolant residuals (simulated − measured, °C) of the trips with a usable coolant trace, for the block
// {heat capacity as a factor on `generic_heat_capacity_j_per_k`, block loss W/K}, the rest of the model
// as `base`; a sample the simulation has no coolant for counts 0. One residual per finite sample.
struct CoolantResidual {
  VehicleParams base;
  double generic_heat_capacity_j_per_k;
  std::vector<const Trip*> trips;
  SimulationOptions simulation;
  std::size_t residuals;
  static constexpr int kBlockSize = 2;
  bool operator()(const double* const* parameters, double* residual) const;
  static ceres::CostFunction* Create(const VehicleParams& base, double generic_heat_capacity_j_per_k,
                                     std::vector<const Trip*> trips, const SimulationOptions& simulation);
};

// One thread, dense QR, silent (LAB2ROAD_DEBUG_CERES=1 prints Ceres' brief report): deterministic.
void solve(ceres::Problem& problem, int iterations);

}  // namespace lab2road::calibration
