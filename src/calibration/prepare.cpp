// Preparing a measured trip for the fits: which signals are usable (else the component is refused,
// with the reason), and the time shifts of engine speed and CO2 against the generic model.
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

bool usable(Context& ctx, const Trip& trip, const char* name, const std::vector<double>& values,
            const char* component) {
  if (values.empty()) return false;
  const SignalLimits limits = default_signal_limits(name);
  const SignalQuality quality = assess_signal(trip, name, values, limits);
  if (const auto reason = unusable_reason(quality, limits)) {
    ctx.refuse(component, trip_name(trip) + ": " + *reason);
    return false;
  }
  return true;
}

std::vector<double>& shift_signal(Context& ctx, const Trip& trip, std::vector<double>& values,
                                  const std::vector<double>& reference, const std::string& name) {
  const TimeShift shift = estimate_time_shift(trip.time_s, reference, values, ctx.options.max_time_shift_s);
  ctx.result.time_shifts.push_back({trip_name(trip), name, shift.shift_s, shift.correlation});
  if (shift.shift_s != 0.0) {
    values = shifted_signal(trip.time_s, values, shift.shift_s);
    ctx.result.fitted.push_back({"time_shift", name, name + " of " + trip_name(trip),
                                 format("%+.0f s (correlation %.2f)", shift.shift_s, shift.correlation)});
  }
  return values;
}

}  // namespace

PreparedTrip prepare(Context& ctx, const MeasuredTrip& measured) {
  PreparedTrip p{&measured, measured.trip, {}, false, false, false, false};
  Trip& trip = p.trip;
  if (const auto reason = too_short_reason(trip, ctx.options.min_trip_duration_s, ctx.options.min_trip_distance_km)) {
    throw CalibrationRefused(trip.source + ": " + *reason);
  }
  p.engine_speed_usable = usable(ctx, trip, "engine_speed_rpm", trip.engine_speed_rpm, "gears");
  p.gear_usable = usable(ctx, trip, "gear", trip.gear, "gears");
  p.coolant_usable = usable(ctx, trip, "coolant_temp_c", trip.coolant_temp_c, "thermal");
  p.currents_usable = has(trip.alternator_current_a) || has(trip.battery_current_a);
  if (has(trip.alternator_current_a)) {
    p.currents_usable &= usable(ctx, trip, "alternator_current_a", trip.alternator_current_a, "electrics");
  }
  if (has(trip.battery_current_a)) {
    p.currents_usable &= usable(ctx, trip, "battery_current_a", trip.battery_current_a, "electrics");
  }
  const std::string co2_column = measured_co2_source(trip);
  std::vector<double> co2 = measured_co2_gps(trip, ctx.generic.fuel_constants);
  if (!co2.empty() && std::none_of(co2.begin(), co2.end(), [](double v) { return v > 0.0; })) {
    // A car that moves burns fuel: a rate never above zero is a broken or unconnected signal, and a
    // model fitted around it would say so nowhere.
    throw CalibrationRefused(trip.source + ": column '" + co2_column +
                             "' is never above 0; expected a measured fuel or CO2 rate (or leave the column out)");
  }
  if (!co2.empty()) p.co2_usable = usable(ctx, trip, co2_column.c_str(), co2, "willans");

  // Time shifts against the generic model's simulation of the same speed trace.
  if (p.engine_speed_usable || p.co2_usable) {
    const TripResult sim = simulate(ctx.generic, trip, ctx.options.simulation, true);
    const SimulatedSignals simulated = simulated_per_sample(trip, sim);
    if (p.engine_speed_usable) {
      // Against the generic model's engine speed: its gears may differ, its rises and falls with the
      // speed trace line up all the same.
      shift_signal(ctx, trip, trip.engine_speed_rpm, simulated.engine_speed_rpm, "engine_speed_rpm");
    }
    if (p.co2_usable) co2 = shift_signal(ctx, trip, co2, simulated.co2_gps, co2_column);
  }
  if (p.co2_usable) p.co2_gps = std::move(co2);
  return p;
}

}  // namespace lab2road::calibration
