#include "calibration/residuals.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "calibration/context.hpp"
#include "validation.hpp"

namespace lab2road::calibration {

bool CoolantResidual::operator()(const double* const* parameters, double* residual) const {
  VehicleParams params = base;
  params.thermal.heat_capacity_j_per_k = generic_heat_capacity_j_per_k * parameters[0][0];
  params.thermal.block_loss_w_per_k = parameters[0][1];
  std::size_t r = 0;
  for (const Trip* trip : trips) {
    const TripResult sim = simulate(params, *trip, simulation, true);
    const SimulatedSignals s = simulated_per_sample(*trip, sim);
    for (std::size_t i = 0; i < trip->size(); ++i) {
      if (!std::isfinite(trip->coolant_temp_c[i])) continue;
      residual[r++] = std::isfinite(s.coolant_c[i]) ? s.coolant_c[i] - trip->coolant_temp_c[i] : 0.0;
    }
  }
  return r == residuals;
}

void solve(ceres::Problem& problem, int iterations) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = iterations;
  solver.num_threads = 1;  // deterministic
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (std::getenv("LAB2ROAD_DEBUG_CERES")) std::fprintf(stderr, "%s\n", summary.BriefReport().c_str());
}

ceres::CostFunction* CoolantResidual::Create(const VehicleParams& base, double generic_heat_capacity_j_per_k,
                                             std::vector<const Trip*> trips, const SimulationOptions& simulation) {
  std::size_t residuals = 0;
  for (const Trip* trip : trips) {
    for (const double c : trip->coolant_temp_c) residuals += std::isfinite(c);
  }
  auto* cost = new ceres::DynamicNumericDiffCostFunction<CoolantResidual>(
      new CoolantResidual{base, generic_heat_capacity_j_per_k, std::move(trips), simulation, residuals});
  cost->AddParameterBlock(kBlockSize);
  cost->SetNumResiduals(static_cast<int>(residuals));
  return cost;
}

}  // namespace lab2road::calibration
