// The traction motor's loss scale, from the battery's power where the engine is off (measured and
// simulated): the cells then feed the motor alone (and the consumers), or take what it recuperates.
#include "calibration/hybrid_motor.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "calibration/fits.hpp"
#include "calibration/hybrid_trace.hpp"
#include "calibration/residuals.hpp"
#include "electric_machine.hpp"
#include "io/text_format.hpp"
#include "units.hpp"
#include "validation.hpp"

namespace lab2road::calibration {

namespace {

// Electric driving and braking: moving (above 2 m/s, where recuperation has not faded), the motor's
// shaft at least 1 kW either way.
constexpr double kMinSpeed_mps = 2.0, kMinMotor_w = 1000.0;
constexpr std::size_t kMinMotorSamples = 30;
// The residual's scale: a kilowatt, about the spread of the cells' power over a second of driving;
// Huber's loss beyond it (a gear change or a launch the model times differently).
constexpr double kMotorNoise_w = 1000.0;
constexpr double kMinLossScale = 0.3, kMaxLossScale = 3.0;  // the model file's range (io/model_json.cpp)
constexpr int kMotorRounds = 3;

struct MotorRound {
  double scale;
  std::size_t samples;
};

// One round: simulate at the current scale, fit the scale on the engine-off steps.
MotorRound motor_round(Context& ctx, const std::vector<HybridTrace>& traces) {
  double scale = ctx.params.hybrid.motor.loss_scale;
  ElectricMachineParams unit = ctx.params.hybrid.motor;
  unit.loss_scale = 1.0;
  const double r_ohm = ctx.params.hybrid.battery.resistance_ohm;
  ceres::Problem problem;
  std::size_t samples = 0;
  for (std::size_t t = 0; t < ctx.prepared.size(); ++t) {
    const Trip& trip = ctx.prepared[t].trip;
    const HybridTrace& trace = traces[t];
    if (trace.engine_on.empty()) continue;
    const TripResult sim = simulate(ctx.params, trip, ctx.options.simulation, true);
    const std::vector<std::size_t> at = step_samples(trip, sim);
    for (std::size_t j = 0; j < sim.history.size(); ++j) {
      const StepOutput& out = sim.history[j].output;
      const std::size_t k = at[j];
      const double motor_w = out.motor_kw * 1000.0, speed_radps = rpm_to_radps(out.motor_speed_rpm);
      if (out.engine_on || trace.engine_on[k] || sim.history[j].input.speed_mps < kMinSpeed_mps ||
          std::abs(motor_w) < kMinMotor_w || speed_radps <= 0.0 || !std::isfinite(trace.current_a[k]))
        continue;
      const double i = trace.current_a[k];
      const double measured_cells_w = trace.voltage_v[k] * i + i * i * r_ohm;
      const double loss_w = machine_loss_w(unit, motor_w / speed_radps, speed_radps);
      problem.AddResidualBlock(
          MotorLossResidual::Create(out.battery_kw * 1000.0, loss_w, scale, measured_cells_w, kMotorNoise_w),
          new ceres::HuberLoss(1.0), &scale);
      ++samples;
    }
  }
  if (samples < kMinMotorSamples) return {scale, samples};
  problem.SetParameterLowerBound(&scale, 0, kMinLossScale);
  problem.SetParameterUpperBound(&scale, 0, kMaxLossScale);
  solve(problem, 50);
  return {scale, samples};
}

}  // namespace

void fit_hybrid_motor(Context& ctx) {
  std::vector<HybridTrace> traces;
  for (const PreparedTrip& p : ctx.prepared) traces.push_back(hybrid_trace(p.trip, ctx.params.hybrid));
  MotorRound round{ctx.params.hybrid.motor.loss_scale, 0};
  for (int r = 0; r < kMotorRounds; ++r) {
    round = motor_round(ctx, traces);
    if (round.samples < kMinMotorSamples) break;
    ctx.params.hybrid.motor.loss_scale = round.scale;
  }
  if (round.samples < kMinMotorSamples) {
    ctx.params.hybrid.motor = ctx.generic.hybrid.motor;
    ctx.refuse("motor", format("%zu steps driven or braked electrically (engine off, measured and simulated, above "
                               "%.0f m/s, the motor beyond %.0f kW); expected at least %zu",
                               round.samples, kMinSpeed_mps, kMinMotor_w / 1000.0, kMinMotorSamples));
    return;
  }
  const bool at_bound = round.scale <= kMinLossScale * 1.001 || round.scale >= kMaxLossScale * 0.999;
  ctx.result.fitted.push_back(
      {"motor", "hybrid.motor.loss_scale",
       format("drive battery power (voltage × current) where the engine is off (%zu steps)", round.samples),
       format("loss scale %.3f%s", round.scale, at_bound ? " (at its bound)" : "")});
}

}  // namespace lab2road::calibration
