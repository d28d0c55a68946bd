// What only the measured CO2 can choose, the Willans line refitted for each candidate: the speed
// trace's smoothing, a converter's drag at rest, the fuel cut-off's delay.
#include "calibration/fits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "calibration/context.hpp"
#include "io/text_format.hpp"
#include "signal_quality.hpp"
#include "units.hpp"

namespace lab2road::calibration {

namespace {

// Analyser + transport time constants (s) tried when a delay is told from a lag: none to a slow bench.
constexpr double kAnalyserLagsTried_s[] = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0};
constexpr double kDragWindow_s = 5.0;  // the converter's drag is told on CO2 over windows this long

// The model's CO2 rate against the measured, mean absolute error, seen through the first-order lag
// that fits best: an analyser's lag smears a fuel cut-off over seconds, as a delay would, but keeps
// the mass; a delay (or a smoothing) wins only by what the measurement really holds. The lag is a
// first-order response, late and one-sided; a smoothing spreads a second's power over both neighbours.
double lagged_co2_rate_mae(const Context& ctx) {
  std::vector<SimulatedSignals> simulated;
  for (const PreparedTrip& p : ctx.prepared) {
    simulated.push_back(p.co2_usable
                            ? simulated_per_sample(p.trip, simulate(ctx.params, p.trip, ctx.options.simulation, true))
                            : SimulatedSignals{});
  }
  double best = std::numeric_limits<double>::infinity();
  for (const double lag_s : kAnalyserLagsTried_s) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t t = 0; t < ctx.prepared.size(); ++t) {
      const PreparedTrip& p = ctx.prepared[t];
      if (!p.co2_usable) continue;
      const std::vector<double> lagged = first_order_lag(p.trip.time_s, simulated[t].co2_gps, lag_s);
      for (std::size_t i = 0; i < p.trip.size(); ++i) {
        if (!std::isfinite(lagged[i]) || !std::isfinite(p.co2_gps[i])) continue;
        sum += std::abs(lagged[i] - p.co2_gps[i]);
        ++n;
      }
    }
    if (n > 0) best = std::min(best, sum / static_cast<double>(n));
  }
  return std::isfinite(best) ? best : 0.0;
}

// The model's CO2 against the measured in consecutive windows of `window_s`, mean absolute error of
// the windows' grams per second: the analyser's lag and a time shift move CO2 within a window, not
// between windows, so what differs is how much the model burns over each stretch of driving.
double window_co2_mae(const Context& ctx, double window_s) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.co2_usable) continue;
    const SimulatedSignals simulated =
        simulated_per_sample(p.trip, simulate(ctx.params, p.trip, ctx.options.simulation, true));
    double model_g = 0.0, measured_g = 0.0, start_s = p.trip.time_s.front();
    for (std::size_t i = 0; i + 1 < p.trip.size(); ++i) {
      const double dt_s = p.trip.time_s[i + 1] - p.trip.time_s[i];
      if (std::isfinite(simulated.co2_gps[i]) && std::isfinite(p.co2_gps[i])) {
        model_g += simulated.co2_gps[i] * dt_s;
        measured_g += p.co2_gps[i] * dt_s;
      }
      if (p.trip.time_s[i + 1] - start_s >= window_s) {
        sum += std::abs(model_g - measured_g) / (p.trip.time_s[i + 1] - start_s);
        ++n;
        model_g = measured_g = 0.0;
        start_s = p.trip.time_s[i + 1];
      }
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

struct RateChoice {
  double value = 0.0, mae = std::numeric_limits<double>::infinity(), first_mae = 0.0;
};

// Of the candidate values of one parameter (set by `apply`), the one whose refitted Willans line
// reproduces the measured CO2 best by `error`; the first (the default) unless another is better by
// `min_gain` of its error. The Willans line is then fitted for it, its record replacing the one before.
template <class Apply, class Error>
RateChoice choose_by_co2(Context& ctx, std::initializer_list<double> candidates, Apply apply, Error error,
                         double min_gain = 0.0) {
  const std::size_t fitted = ctx.result.fitted.size(), not_fitted = ctx.result.not_fitted.size();
  const WillansParams start = ctx.params.willans;
  RateChoice choice;
  for (const double value : candidates) {
    apply(value);
    ctx.params.willans = start;
    fit_willans(ctx);
    ctx.result.fitted.resize(fitted);
    ctx.result.not_fitted.resize(not_fitted);
    const double mae = error();
    if (value == *candidates.begin()) choice.first_mae = mae;
    if (mae < choice.mae - 1e-9) {
      choice.mae = mae;
      choice.value = value;
    }
  }
  if (choice.mae > (1.0 - min_gain) * choice.first_mae) {
    choice.value = *candidates.begin();
    choice.mae = choice.first_mae;
  }
  apply(choice.value);
  ctx.params.willans = start;
  std::erase_if(ctx.result.fitted, [](const FitRecord& r) { return r.component == "willans"; });
  std::erase_if(ctx.result.not_fitted, [](const NotFitted& r) { return r.component.rfind("willans", 0) == 0; });
  fit_willans(ctx);
  return choice;
}

}  // namespace

// How the car's power follows the 1 Hz speed trace: each second's own acceleration, or smoothed
// over the neighbouring seconds (vehicle_model.hpp), whichever reproduces the measured CO2 rate best,
// the model seen through the analyser's lag that fits it best (as the cut-off's delay is told). A
// dyno's measured speed is followed second by second; a trace with jitter, or a speed signal of its
// own, may be followed smoothly. The unlagged per-second rate chose a smoothing on data made without
// one (the lag smears like one); so did 5-s windows once the generic knock extra was in the model, a
// 1.5-s lag moving its sharp fuel peaks across the windows' edges. Through the lag, a car driven with
// none is told 0 and one driven with 1 is told 1 (tests/src/calibration/co2_choices_test.cpp). Bags
// cannot tell it.
void fit_trace_smoothing(Context& ctx) {
  if (!ctx.result.values.willans || !ctx.any_co2_rate()) {
    ctx.refuse("speed_trace", "no per-second co2_gps, fuel_gps or fuel_ccps: the smoothing needs the rate");
    return;
  }
  const RateChoice choice = choose_by_co2(
      ctx, {0.0, 0.5, 1.0}, [&ctx](double smoothing) { ctx.params.trace_acceleration_smoothing = smoothing; },
      [&ctx] { return lagged_co2_rate_mae(ctx); });
  ctx.result.values.trace_acceleration_smoothing = choice.value;
  ctx.result.fitted.push_back(
      {"speed_trace", "trace_acceleration_smoothing", "the measured CO2 rate",
       format(
           "%.1f (0: each second's own acceleration; CO2 rate through the analyser's lag, MAE %.4f g/s, %.4f g/s at 0)",
           choice.value, choice.mae, choice.first_mae)});
}

// A torque converter's drag at rest (the car standing in Drive), from the CO2 of 5-s windows with the
// Willans line refitted: the generic drag, shares of it, or none (a neutral-idle control), kept at the
// generic unless 1 % better. Only with the engine speed measured: then the idle speed is the car's
// own, and the standstills' fuel tells the drag. Without it (the Camry's tests), the drag absorbed
// the idle's share of the friction and took the car's HWFET prediction from +1.5 to +3.5 %.
void fit_converter_drag(Context& ctx) {
  if (!ctx.params.drivetrain.torque_converter) return;  // a clutch: nothing drags at rest
  if (!ctx.result.values.willans || !ctx.any_co2_rate()) {
    ctx.refuse("converter.drag", "no per-second co2_gps, fuel_gps or fuel_ccps: the drag at rest needs the rate");
    return;
  }
  if (!ctx.any_engine_speed()) {
    ctx.refuse("converter.drag",
               "no usable engine_speed_rpm signal: the drag at rest is told from the standstills' fuel only where "
               "the idle speed is measured");
    return;
  }
  const double generic_nm = ctx.params.drivetrain.converter_standstill_torque_nm;
  // Shares of the generic drag; 0 is a neutral-idle control, which decouples the converter while the
  // car stands with the brake on.
  const RateChoice choice = choose_by_co2(
      ctx, {1.0, 0.75, 0.5, 0.25, 0.0},
      [&ctx, generic_nm](double share) { ctx.params.drivetrain.converter_standstill_torque_nm = share * generic_nm; },
      [&ctx] { return window_co2_mae(ctx, kDragWindow_s); }, kConverterMinGain);
  const double drag_nm = choice.value * generic_nm;
  ctx.result.values.converter_standstill_torque_nm = drag_nm;
  ctx.result.fitted.push_back(
      {"converter", "drivetrain.converter_standstill_torque_nm", "the measured CO2 rate",
       format("%.1f N·m at rest (generic %.1f; CO2 of 5-s windows, MAE %.4f g/s, %.4f g/s at the generic)", drag_nm,
              generic_nm, choice.mae, choice.first_mae)});
}

// The overrun fuel cut-off's delay, from per-second CO2 or fuel: the delay (0 to 3 s) whose
// refitted Willans line reproduces the measured rate best. Bags cannot tell it.
void fit_fuel_cut_delay(Context& ctx) {
  if (!ctx.result.values.willans || !ctx.any_co2_rate()) {
    ctx.refuse("fuel_cut", "no per-second co2_gps, fuel_gps or fuel_ccps: the cut-off delay needs the rate");
    return;
  }
  const RateChoice choice = choose_by_co2(
      ctx, {0.0, 1.0, 2.0, 3.0}, [&ctx](double delay_s) { ctx.params.engine.fuel_cut_delay_s = delay_s; },
      [&ctx] { return lagged_co2_rate_mae(ctx); });
  ctx.result.values.fuel_cut_delay_s = choice.value;
  ctx.result.fitted.push_back(
      {"fuel_cut", "engine.fuel_cut_delay_s", "the measured CO2 rate on overrun",
       format("%.0f s of overrun before the cut (CO2 rate MAE %.3f g/s; %.3f g/s without a delay)", choice.value,
              choice.mae, choice.first_mae)});
}

}  // namespace lab2road::calibration
