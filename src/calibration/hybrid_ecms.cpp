// The ECMS's equivalence factor and target state of charge, on a fixed grid, coarse then fine: the
// engine's starts jump as the block moves, so the cost is a staircase a gradient does not see.
#include "calibration/hybrid_ecms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "calibration/fits.hpp"
#include "io/text_format.hpp"
#include "validation.hpp"

namespace lab2road::calibration {

namespace {

// The equivalence factor's range: the spec's (io/vehicle_json.cpp); the literature's 2–4 within it.
constexpr double kMinEquivalence = 0.5, kMaxEquivalence = 10.0;
constexpr double kCoarseEquivalenceStep = 0.25, kCoarseSocStep = 0.04;
constexpr double kFineEquivalenceStep = 0.05, kFineSocStep = 0.01;
constexpr double kCoarseEquivalenceLow = 1.0, kCoarseEquivalenceHigh = 5.0;
constexpr double kSocEdge = 0.02;  // a target this far inside the window at least

// The penalty's gain k (ecms.hpp) on a ratio grid: coarse by doubling from the generic 1, fine by √2.
constexpr std::array<double, 5> kCoarseGains{0.25, 0.5, 1.0, 2.0, 4.0};
constexpr std::array<double, 3> kFineGainFactors{0.7071, 1.0, 1.4142};

struct EcmsPoint {
  double equivalence, target, gain, cost;
};

struct Grid {
  double low_s, high_s, step_s, low_soc, high_soc, step_soc;
  std::vector<double> gains;
};

EcmsPoint search(const std::vector<EcmsTraceResidual>& residuals, const Grid& g) {
  EcmsPoint best{0.0, 0.0, 0.0, std::numeric_limits<double>::infinity()};
  const int ns = static_cast<int>(std::floor((g.high_s - g.low_s) / g.step_s + 1e-9));
  const int nt = static_cast<int>(std::floor((g.high_soc - g.low_soc) / g.step_soc + 1e-9));
  for (int i = 0; i <= ns; ++i) {
    for (int j = 0; j <= nt; ++j) {
      for (const double gain : g.gains) {
        const double s = g.low_s + i * g.step_s, target = g.low_soc + j * g.step_soc;
        double cost = 0.0;
        for (const EcmsTraceResidual& r : residuals) cost += r.cost(s, target, gain);
        if (cost < best.cost) best = {s, target, gain, cost};
      }
    }
  }
  return best;
}

// The trace's agreement at the chosen block: SOC rms (points), engine-on agreement (share of steps).
struct EcmsAgreement {
  double soc_rms_points = 0.0, engine_on_agreement = 0.0;
};

EcmsAgreement agreement(const std::vector<EcmsTraceResidual>& residuals, const EcmsPoint& p) {
  double soc_sq = 0.0, agree = 0.0, steps = 0.0;
  for (const EcmsTraceResidual& r : residuals) {
    std::vector<double> res(2 * r.steps);
    const double block[3] = {p.equivalence, p.target, p.gain};
    const double* blocks[1] = {block};
    r(blocks, res.data());
    for (std::size_t j = 0; j < r.steps; ++j) {
      soc_sq += res[2 * j] * res[2 * j];
      agree += res[2 * j + 1] == 0.0 ? 1.0 : 0.0;
    }
    steps += static_cast<double>(r.steps);
  }
  return {std::sqrt(soc_sq / std::max(1.0, steps)), agree / std::max(1.0, steps)};
}

}  // namespace

double ecms_half_window(const HybridParams& hybrid, double target_soc) {
  const BatteryParams& battery = hybrid.battery;
  if (hybrid.plug_in) return std::max(0.05, target_soc - battery.min_soc);
  return std::max(0.05, std::min(target_soc - battery.min_soc, battery.max_soc - target_soc));
}

VehicleParams with_ecms(const VehicleParams& base, double equivalence_factor, double target_soc, double penalty_gain) {
  VehicleParams p = base;
  p.hybrid.ecms.equivalence_factor = equivalence_factor;
  p.hybrid.ecms.penalty_gain = penalty_gain;
  p.hybrid.ecms.target_soc = target_soc;
  p.hybrid.ecms.half_window = ecms_half_window(p.hybrid, target_soc);
  return p;
}

bool EcmsTraceResidual::operator()(const double* const* parameters, double* residual) const {
  const VehicleParams p = with_ecms(base, parameters[0][0], parameters[0][1], parameters[0][2]);
  const TripResult sim = simulate(p, *trip, simulation, true);
  const std::vector<std::size_t> at = step_samples(*trip, sim);
  for (std::size_t j = 0; j < steps; ++j) {
    if (j >= sim.history.size()) {
      residual[2 * j] = residual[2 * j + 1] = 0.0;
      continue;
    }
    const std::size_t k = at[j], next = std::min(k + 1, trace->soc.size() - 1);
    residual[2 * j] = (sim.history[j].output.soc - trace->soc[next]) / kEcmsSocUnit;
    const bool measured_on = trace->engine_on.empty() ? sim.history[j].output.engine_on : trace->engine_on[k];
    residual[2 * j + 1] = sim.history[j].output.engine_on == measured_on ? 0.0 : kEcmsEngineOnWeight;
  }
  return true;
}

double EcmsTraceResidual::cost(double equivalence_factor, double target_soc, double penalty_gain) const {
  std::vector<double> res(2 * steps);
  const double block[3] = {equivalence_factor, target_soc, penalty_gain};
  const double* blocks[1] = {block};
  (*this)(blocks, res.data());
  double sum = 0.0;
  for (const double r : res) sum += r * r;
  return 0.5 * sum;
}

ceres::CostFunction* EcmsTraceResidual::Create(const VehicleParams& base, const Trip& trip, const HybridTrace& trace,
                                               const SimulationOptions& simulation) {
  const std::size_t steps = simulate(base, trip, simulation, true).history.size();
  auto* cost = new ceres::DynamicNumericDiffCostFunction<EcmsTraceResidual>(
      new EcmsTraceResidual{base, &trip, &trace, simulation, steps});
  cost->AddParameterBlock(kBlockSize);
  cost->SetNumResiduals(static_cast<int>(2 * steps));
  return cost;
}

void fit_hybrid_ecms(Context& ctx) {
  std::vector<HybridTrace> traces;
  for (const PreparedTrip& p : ctx.prepared) traces.push_back(hybrid_trace(p.trip, ctx.params.hybrid));
  std::vector<EcmsTraceResidual> residuals;
  for (std::size_t t = 0; t < ctx.prepared.size(); ++t) {
    const Trip& trip = ctx.prepared[t].trip;
    const std::size_t steps = simulate(ctx.params, trip, ctx.options.simulation, true).history.size();
    residuals.push_back({ctx.params, &trip, &traces[t], ctx.options.simulation, steps});
  }
  const BatteryParams& battery = ctx.params.hybrid.battery;
  const double low_soc = battery.min_soc + kSocEdge, high_soc = battery.max_soc - kSocEdge;
  const EcmsPoint coarse =
      search(residuals, {kCoarseEquivalenceLow, kCoarseEquivalenceHigh, kCoarseEquivalenceStep, low_soc, high_soc,
                         kCoarseSocStep, std::vector<double>(kCoarseGains.begin(), kCoarseGains.end())});
  std::vector<double> fine_gains;
  for (const double f : kFineGainFactors) fine_gains.push_back(coarse.gain * f);
  const EcmsPoint best =
      search(residuals, {std::max(kMinEquivalence, coarse.equivalence - kCoarseEquivalenceStep),
                         std::min(kMaxEquivalence, coarse.equivalence + kCoarseEquivalenceStep), kFineEquivalenceStep,
                         std::max(low_soc, coarse.target - kCoarseSocStep),
                         std::min(high_soc, coarse.target + kCoarseSocStep), kFineSocStep, fine_gains});
  ctx.params = with_ecms(ctx.params, best.equivalence, best.target, best.gain);
  const EcmsAgreement a = agreement(residuals, best);
  const bool edge = best.equivalence <= kCoarseEquivalenceLow + 1e-9 ||
                    best.equivalence >= kCoarseEquivalenceHigh - 1e-9 || best.target <= low_soc + 1e-9 ||
                    best.target >= high_soc - 1e-9;
  ctx.result.fitted.push_back(
      {"ecms", "hybrid.ecms.equivalence_factor, hybrid.ecms.target_soc, hybrid.ecms.penalty_gain",
       format("state of charge from drive_battery_current_a, engine on from engine_speed_rpm (%zu trips)",
              residuals.size()),
       format("equivalence %.2f, target SOC %.2f, penalty gain %.2f%s; SOC rms %.2f points, engine on or off as "
              "measured %.1f %% "
              "of the steps",
              best.equivalence, best.target, best.gain, edge ? " (at the grid's edge)" : "", a.soc_rms_points,
              100.0 * a.engine_on_agreement)});
}

}  // namespace lab2road::calibration
