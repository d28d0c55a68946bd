// A hybrid's energy management from its measured trace: the ECMS's equivalence factor, the state of
// charge it sustains and how hard its penalty pulls toward it, so that the engine runs when it ran (engine speed above
// 0) and the state of charge follows the one the current gives. Internal to the calibration.
#pragma once

#include <ceres/ceres.h>

#include <cstddef>

#include "calibration/hybrid_trace.hpp"
#include "simulation.hpp"
#include "vehicle_model.hpp"

namespace lab2road::calibration {

// The SOC distance one residual unit stands for (a point), and the weight of a step whose engine runs
// in the model and not in the measurement or the other way (as a 2-point SOC error).
inline constexpr double kEcmsSocUnit = 0.01, kEcmsEngineOnWeight = 2.0;

// The SOC's half window the ECMS's penalty spreads over for a target: the generic rule
// (generic_hybrid.cpp), the nearer edge of the window, at least 0.05; a plug-in's the distance to the
// floor (above its target is its charge-depleting range).
double ecms_half_window(const HybridParams& hybrid, double target_soc);

// The model with the block {equivalence factor, target SOC, penalty gain} applied.
VehicleParams with_ecms(const VehicleParams& base, double equivalence_factor, double target_soc, double penalty_gain);

// Per simulated step of the trip, for the block {equivalence factor, target SOC, penalty gain k}: the model's state
// of charge at the step's end less the measured, in points, and the engine-on mismatch (0 or
// kEcmsEngineOnWeight). A simulation per evaluation, and engine starts that jump with the block: a
// grid chooses the block (hybrid_ecms.cpp), Create() is for a Ceres problem that wants it numerically.
struct EcmsTraceResidual {
  VehicleParams base;
  const Trip* trip;
  const HybridTrace* trace;
  SimulationOptions simulation;
  std::size_t steps;
  static constexpr int kBlockSize = 3;
  bool operator()(const double* const* parameters, double* residual) const;
  // Half the sum of the squared residuals at a block.
  double cost(double equivalence_factor, double target_soc, double penalty_gain) const;
  static ceres::CostFunction* Create(const VehicleParams& base, const Trip& trip, const HybridTrace& trace,
                                     const SimulationOptions& simulation);
};

}  // namespace lab2road::calibration
