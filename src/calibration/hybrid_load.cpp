// The held engine load of a parallel P0–P2 hybrid, from the engine-on samples of its measured trace.
#include "calibration/hybrid_load.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "calibration/fits.hpp"
#include "calibration/hybrid_trace.hpp"
#include "calibration/residuals.hpp"
#include "drivetrain.hpp"
#include "electric_machine.hpp"
#include "engine.hpp"
#include "io/text_format.hpp"
#include "motor_position.hpp"
#include "units.hpp"

namespace lab2road::calibration {

namespace {

// Driving with the engine on: above 2 m/s, the wheels asking at least 1 kW (braking, the engine is
// dragged, not held), the measured engine speed and the car's within a gearbox's ratios (a slipping
// clutch at launch gives no ratio).
constexpr double kMinSpeed_mps = 2.0, kMinWheel_w = 1000.0;
constexpr double kMinGearRatio = 0.3, kMaxGearRatio = 6.0;
constexpr std::size_t kMinLoadSamples = 60;
// The residual's scale: a bar, about the spread of the demo's held load (6–7 bar over its phases).
constexpr double kLoadNoise_bar = 1.0;
constexpr double kMinLoad_bar = 1.0, kMaxLoad_bar = 20.0;  // the model file's range (io/model_json.cpp)

// The engine's brake load (bar) at one engine-on step: the gearbox input's torque for the wheels'
// demand at the measured ratio, less what the motor gives at the node (the measured terminal power
// less the consumers' share, through the inverter and the motor's map), plus the engine's auxiliaries.
double sample_load_bar(const VehicleParams& p, const StepRecord& step, double engine_rpm, double terminal_w,
                       double coolant_c) {
  const HybridParams& h = p.hybrid;
  const double wheel_radps = step.input.speed_mps / p.dynamic_radius_m;
  const double engine_radps = rpm_to_radps(engine_rpm);
  const double output_radps = wheel_radps * p.drivetrain.final_drive_ratio;
  const double ratio = engine_radps / output_radps;
  if (ratio < kMinGearRatio || ratio > kMaxGearRatio) return kNaN;
  const double wheel_nm = step.output.wheel_power_kw * 1000.0 / wheel_radps;
  const double output_nm =
      wheel_nm / p.drivetrain.final_drive_ratio / p.drivetrain.final_drive_efficiency;  // driving: losses add
  const double input_nm = gearbox_input_torque_nm(p.drivetrain, output_nm / ratio, engine_rpm, coolant_c);
  const double motor_dc_w = terminal_w - dcdc_input_w(h.electronics, p.electrics.electric_load_w);
  const double motor_radps = motor_speed_at_position_radps(
      h.position, DrivelineSpeeds{engine_radps, engine_radps, output_radps, wheel_radps}, h.motor_ratio);
  const double motor_nm =
      machine_torque_for_electric_nm(h.motor, inverter_ac_w(h.electronics, motor_dc_w), motor_radps);
  const double e = h.motor_gear_efficiency;
  const double node_nm = motor_nm >= 0.0 ? motor_nm * h.motor_ratio * e : motor_nm * h.motor_ratio / e;
  const double auxiliary_w = 1000.0 * p.engine.auxiliary_power_kw + p.engine.auxiliary_torque_nm * engine_radps;
  const double brake_w = (input_nm - node_nm) * engine_radps + auxiliary_w;
  return bmep_bar(brake_w / 1000.0, engine_rpm, p.engine.capacity_cc);
}

// An engine-on driving sample: its trip, its time since the trip's start, its load.
struct LoadSample {
  std::size_t trip;
  double t_s, bar;
};

// Every engine-on driving sample's load, simulated for the wheels' demand at the trace's speed.
std::vector<LoadSample> sample_loads(const Context& ctx, const std::vector<HybridTrace>& traces) {
  std::vector<LoadSample> loads;
  for (std::size_t t = 0; t < ctx.prepared.size(); ++t) {
    const Trip& trip = ctx.prepared[t].trip;
    const HybridTrace& trace = traces[t];
    if (trace.engine_on.empty()) continue;
    const TripResult sim = simulate(ctx.params, trip, ctx.options.simulation, true);
    const std::vector<std::size_t> at = step_samples(trip, sim);
    for (std::size_t j = 0; j < sim.history.size(); ++j) {
      const StepRecord& step = sim.history[j];
      const std::size_t k = at[j];
      const double rpm = trip.engine_speed_rpm[k], current_a = trace.current_a[k];
      if (!trace.engine_on[k] || !std::isfinite(rpm) || !std::isfinite(current_a) ||
          step.input.speed_mps < kMinSpeed_mps || step.output.wheel_power_kw * 1000.0 < kMinWheel_w)
        continue;
      const double coolant_c = k < trip.coolant_temp_c.size() && std::isfinite(trip.coolant_temp_c[k])
                                   ? trip.coolant_temp_c[k]
                                   : step.output.coolant_c;
      const double load_bar = sample_load_bar(ctx.params, step, rpm, trace.voltage_v[k] * current_a, coolant_c);
      if (std::isfinite(load_bar)) loads.push_back({t, trip.time_s[k] - trip.time_s.front(), load_bar});
    }
  }
  return loads;
}

// The value below which a share of the sorted loads lie.
double quantile(const std::vector<double>& sorted, double share) {
  return sorted[static_cast<std::size_t>(share * static_cast<double>(sorted.size() - 1))];
}

// A first run at least this long is a warm-up hold, not an ECMS start (the model's minimum run is 5 s).
constexpr double kMinWarmupRun_s = 30.0;
// A light load at the start needs this many driving samples below half the held load in a first run.
constexpr std::size_t kMinLightSamples = 5;

// The first measured run of the engine in a trip: its start and end (s since the trip's start), the
// end at the first sample it is off again while the car moves (a standstill stops any engine).
struct EngineRun {
  double start_s = kNaN, end_s = kNaN;
};

EngineRun first_run(const Trip& trip, const HybridTrace& trace) {
  EngineRun run;
  for (std::size_t i = 0; i < trip.size() && i < trace.engine_on.size(); ++i) {
    const double t_s = trip.time_s[i] - trip.time_s.front();
    if (std::isnan(run.start_s)) {
      if (trace.engine_on[i]) run.start_s = t_s;
    } else if (!trace.engine_on[i]) {
      run.end_s = t_s;
      break;
    }
  }
  return run;
}

}  // namespace

// The warm-up hold: the end of each trip's first engine run where it lasted kMinWarmupRun_s or more,
// the shortest of them (a hold the model applies to every trip must not outlast any trip's).
void fit_hybrid_warmup(Context& ctx) {
  double until_s = kNaN, shortest_run_s = kNaN;
  for (const PreparedTrip& p : ctx.prepared) {
    const EngineRun run = first_run(p.trip, hybrid_trace(p.trip, ctx.params.hybrid));
    const double run_s = run.end_s - run.start_s;
    if (!(run_s >= kMinWarmupRun_s)) {
      shortest_run_s = std::isnan(run_s) ? 0.0 : run_s;
      until_s = kNaN;
      break;
    }
    until_s = std::isnan(until_s) ? run.end_s : std::min(until_s, run.end_s);
    shortest_run_s = std::isnan(shortest_run_s) ? run_s : std::min(shortest_run_s, run_s);
  }
  if (std::isnan(until_s)) {
    ctx.refuse("engine_warmup", format("the engine's first measured run lasts %.0f s; a warm-up hold needs at least "
                                       "%.0f s in every trip",
                                       shortest_run_s, kMinWarmupRun_s));
    return;
  }
  ctx.params.hybrid.warmup_engine_on_until_s = until_s;
  ctx.result.fitted.push_back(
      {"engine_warmup", "hybrid.warmup_engine_on_until_s",
       format("the engine's first run, from engine_speed_rpm (%zu trips)", ctx.prepared.size()),
       format("held on until %.0f s after the start (its first run %.0f s)", until_s, shortest_run_s)});
}

void fit_hybrid_load(Context& ctx) {
  const HybridParams& h = ctx.params.hybrid;
  if (h.architecture != HybridArchitecture::parallel || !before_gearbox(h.position)) {
    ctx.refuse("engine_load",
               "only a parallel hybrid with its motor at P0–P2 holds its engine's load with the motor "
               "on the engine's side of the gearbox");
    return;
  }
  std::vector<HybridTrace> traces;
  for (const PreparedTrip& p : ctx.prepared) traces.push_back(hybrid_trace(p.trip, h));
  std::vector<double> loads;
  for (const LoadSample& s : sample_loads(ctx, traces)) loads.push_back(s.bar);
  if (loads.size() < kMinLoadSamples) {
    ctx.refuse("engine_load",
               format("%zu steps driven with the engine on (measured, above %.0f m/s, the wheels asking %.0f kW or "
                      "more); expected at least %zu",
                      loads.size(), kMinSpeed_mps, kMinWheel_w / 1000.0, kMinLoadSamples));
    return;
  }
  std::sort(loads.begin(), loads.end());
  double held_bar = std::clamp(quantile(loads, 0.5), kMinLoad_bar, kMaxLoad_bar);
  ceres::Problem problem;
  for (const double load_bar : loads)
    problem.AddResidualBlock(EngineLoadResidual::Create(load_bar, kLoadNoise_bar), new ceres::HuberLoss(1.0),
                             &held_bar);
  problem.SetParameterLowerBound(&held_bar, 0, kMinLoad_bar);
  problem.SetParameterUpperBound(&held_bar, 0, kMaxLoad_bar);
  solve(problem, 50);
  ctx.params.hybrid.engine_load_bmep_bar = held_bar;
  ctx.result.fitted.push_back(
      {"engine_load", "hybrid.engine_load_bmep_bar",
       format("the engine's load where it runs, from the wheels' demand and the drive battery's power (%zu steps)",
              loads.size()),
       format("held load %.2f bar; the samples' 10, 50, 90 %%: %.2f, %.2f, %.2f bar", held_bar, quantile(loads, 0.1),
              quantile(loads, 0.5), quantile(loads, 0.9))});
}

// The light load after the first start: in each trip's first engine run, the samples before the first
// two in a row at half the held load or more; their median is the load, the end of the shortest such
// phase its end. A phase of fewer than kMinLightSamples samples in any trip is none: refused.
void fit_hybrid_warmup_load(Context& ctx) {
  const HybridParams& h = ctx.params.hybrid;
  if (!(h.engine_load_bmep_bar > 0.0)) {
    ctx.refuse("engine_warmup_load", "no held engine load to lighten (engine_load not fitted)");
    return;
  }
  std::vector<HybridTrace> traces;
  for (const PreparedTrip& p : ctx.prepared) traces.push_back(hybrid_trace(p.trip, h));
  const std::vector<LoadSample> samples = sample_loads(ctx, traces);
  std::vector<double> light;
  double until_s = kNaN;
  std::size_t fewest = samples.size();
  for (std::size_t t = 0; t < ctx.prepared.size(); ++t) {
    const EngineRun run = first_run(ctx.prepared[t].trip, traces[t]);
    std::vector<LoadSample> in_run;
    for (const LoadSample& s : samples)
      if (s.trip == t && s.t_s >= run.start_s && !(s.t_s >= run.end_s)) in_run.push_back(s);
    std::size_t n = 0;
    while (n + 1 < in_run.size() &&
           !(in_run[n].bar >= 0.5 * h.engine_load_bmep_bar && in_run[n + 1].bar >= 0.5 * h.engine_load_bmep_bar))
      ++n;
    fewest = std::min(fewest, n);
    if (n < kMinLightSamples) break;
    for (std::size_t i = 0; i < n; ++i) light.push_back(in_run[i].bar);
    until_s = std::isnan(until_s) ? in_run[n].t_s : std::min(until_s, in_run[n].t_s);
  }
  if (fewest < kMinLightSamples || std::isnan(until_s)) {
    ctx.refuse("engine_warmup_load",
               format("%zu driving samples after the first start below half the held load (%.1f bar); expected at "
                      "least %zu in every trip for a light load at the start",
                      fewest, 0.5 * h.engine_load_bmep_bar, kMinLightSamples));
    return;
  }
  std::sort(light.begin(), light.end());
  ctx.params.hybrid.warmup_load_until_s = until_s;
  ctx.params.hybrid.warmup_load_bmep_bar = std::clamp(quantile(light, 0.5), 0.0, kMaxLoad_bar);
  ctx.result.fitted.push_back(
      {"engine_warmup_load", "hybrid.warmup_load_until_s, hybrid.warmup_load_bmep_bar",
       format("the engine's load in its first run, as for engine_load (%zu steps)", light.size()),
       format("%.2f bar until %.0f s (the samples' 10, 90 %%: %.2f, %.2f bar)", ctx.params.hybrid.warmup_load_bmep_bar,
              until_s, quantile(light, 0.1), quantile(light, 0.9))});
}

}  // namespace lab2road::calibration
