#include "validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "units.hpp"

namespace lab2road {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinCorrelationGain = 0.01;  // over no shift at all

double mean(std::span<const double> values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// Sample standard deviation (n − 1), as the paper's Table 5.
double standard_deviation(std::span<const double> values) {
  if (values.size() < 2) return 0.0;
  const double m = mean(values);
  double sum = 0.0;
  for (const double v : values) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}
}  // namespace

std::string measured_co2_source(const Trip& trip) {
  if (!trip.co2_gps.empty()) return "co2_gps";
  if (!trip.fuel_gps.empty()) return "fuel_gps";
  if (!trip.fuel_ccps.empty()) return "fuel_ccps";
  return "";
}

std::vector<double> measured_drive_battery_kw(const Trip& trip) {
  if (trip.drive_battery_voltage_v.empty() || trip.drive_battery_current_a.empty()) return {};
  std::vector<double> kw(trip.size());
  // NaN where either is unmeasured: NaN times anything stays NaN.
  for (std::size_t i = 0; i < trip.size(); ++i)
    kw[i] = trip.drive_battery_voltage_v[i] * trip.drive_battery_current_a[i] / 1000.0;
  return kw;
}

std::vector<double> measured_co2_gps(const Trip& trip, const FuelProperties& fuel) {
  if (!trip.co2_gps.empty()) return trip.co2_gps;
  std::vector<double> co2;
  if (!trip.fuel_gps.empty()) {
    co2 = trip.fuel_gps;
    for (double& v : co2) v *= fuel.co2_g_per_fuel_g;
  } else if (!trip.fuel_ccps.empty()) {
    co2 = trip.fuel_ccps;
    for (double& v : co2) v *= fuel.density_g_per_l / 1000.0 * fuel.co2_g_per_fuel_g;
  }
  return co2;
}

std::vector<double> shifted_signal(const std::vector<double>& time_s, const std::vector<double>& values,
                                   double shift_s) {
  std::vector<double> out(values.size(), kNaN);
  if (values.empty()) return out;
  std::size_t j = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double t = time_s[i] + shift_s;
    if (t < time_s.front() || t > time_s.back()) continue;
    while (j + 1 < time_s.size() && time_s[j + 1] < t) ++j;
    while (j > 0 && time_s[j] > t) --j;
    if (j + 1 >= time_s.size()) {
      out[i] = values[j];
      continue;
    }
    const double w = (t - time_s[j]) / (time_s[j + 1] - time_s[j]);
    if (w <= 0.0)
      out[i] = values[j];
    else if (w >= 1.0)
      out[i] = values[j + 1];
    else
      out[i] = (1.0 - w) * values[j] + w * values[j + 1];  // NaN propagates
  }
  return out;
}

std::vector<double> first_order_lag(const std::vector<double>& time_s, const std::vector<double>& values,
                                    double lag_s) {
  std::vector<double> lagged(values);
  if (lag_s <= 0.0) return lagged;
  double state = kNaN, last_time_s = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    state = std::isfinite(state) ? state + (1.0 - std::exp(-(time_s[i] - last_time_s) / lag_s)) * (values[i] - state)
                                 : values[i];
    last_time_s = time_s[i];
    lagged[i] = state;
  }
  return lagged;
}

TimeShift estimate_time_shift(const std::vector<double>& time_s, const std::vector<double>& reference,
                              const std::vector<double>& measured, double max_shift_s, double min_correlation) {
  TimeShift best;
  if (time_s.size() < 3 || reference.size() != time_s.size() || measured.size() != time_s.size()) return best;
  const double sample_s = (time_s.back() - time_s.front()) / static_cast<double>(time_s.size() - 1);
  const long max_lag = std::lround(max_shift_s / sample_s);
  const auto correlation_at = [&](double shift_s) {
    const std::vector<double> moved = shifted_signal(time_s, measured, shift_s);
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (std::size_t i = 0; i < time_s.size(); ++i) {
      const double x = reference[i], y = moved[i];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x;
      syy += y * y;
      sxy += x * y;
    }
    if (n < 10) return 0.0;
    const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    return vx > 0 && vy > 0 ? (sxy - sx * sy / n) / std::sqrt(vx * vy) : 0.0;
  };
  const double at_zero = correlation_at(0.0);
  best.correlation = at_zero;
  // Ties go to the smaller shift: lags are tried outward from zero.
  for (long lag = 1; lag <= max_lag; ++lag) {
    for (const long signed_lag : {lag, -lag}) {
      const double shift_s = static_cast<double>(signed_lag) * sample_s;
      const double r = correlation_at(shift_s);
      if (r > best.correlation + 1e-9) best = {shift_s, r};
    }
  }
  // A shift must earn its place: the reference is a model, whose own differences (another gear
  // strategy) can move the peak by a sample where the signals have no delay at all.
  if (best.correlation < min_correlation || best.correlation - at_zero < kMinCorrelationGain) {
    best = {0.0, at_zero};
  }
  return best;
}

std::optional<double> mean_absolute_error(const std::vector<double>& simulated, const std::vector<double>& measured) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::min(simulated.size(), measured.size()); ++i) {
    if (!std::isfinite(simulated[i]) || !std::isfinite(measured[i])) continue;
    sum += std::abs(simulated[i] - measured[i]);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

std::vector<std::size_t> step_samples(const Trip& trip, const TripResult& simulation) {
  std::vector<std::size_t> samples;
  samples.reserve(simulation.history.size());
  std::size_t k = 0;
  for (const StepRecord& record : simulation.history) {
    while (k + 1 < trip.size() && record.time_s >= trip.time_s[k + 1] - 1e-9) ++k;
    samples.push_back(k);
  }
  return samples;
}

SimulatedSignals simulated_per_sample(const Trip& trip, const TripResult& simulation) {
  const std::size_t n = trip.size();
  SimulatedSignals out{std::vector<double>(n, kNaN), std::vector<double>(n, kNaN), std::vector<double>(n, kNaN)};
  std::vector<double> weight(n, 0.0);
  const std::vector<std::size_t> at = step_samples(trip, simulation);
  for (std::size_t s = 0; s < at.size(); ++s) {
    const StepRecord& record = simulation.history[s];
    const std::size_t k = at[s];
    if (weight[k] == 0.0) out.co2_gps[k] = out.engine_speed_rpm[k] = out.coolant_c[k] = 0.0;
    out.co2_gps[k] += record.output.co2_gps;
    out.engine_speed_rpm[k] += record.output.engine_speed_rpm;
    out.coolant_c[k] += record.output.coolant_c;
    weight[k] += 1.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (weight[i] == 0.0) continue;
    out.co2_gps[i] /= weight[i];
    out.engine_speed_rpm[i] /= weight[i];
    out.coolant_c[i] /= weight[i];
  }
  return out;
}

TripIntegral integrate_trip(const Trip& trip, const std::vector<double>& rate_gps, double from_s, double to_s) {
  TripIntegral sum;
  for (std::size_t k = 0; k + 1 < trip.size(); ++k) {
    const double t0 = std::max(trip.time_s[k], from_s), t1 = std::min(trip.time_s[k + 1], to_s);
    if (t1 <= t0) continue;
    const double dt = t1 - t0;
    sum.distance_km += kmh_to_mps(0.5 * (trip.speed_kmh[k] + trip.speed_kmh[k + 1])) * dt / 1000.0;
    if (!rate_gps.empty() && std::isfinite(rate_gps[k])) sum.co2_g += rate_gps[k] * dt;
  }
  return sum;
}

TripValidation validate_trip(const VehicleParams& params, const MeasuredTrip& measured,
                             const ValidationOptions& options) {
  const Trip& trip = measured.trip;
  TripValidation result;
  result.file = trip.source;
  SimulationOptions sim = options.simulation;
  sim.record_history = true;
  VehicleState state = initial_state(params, start_coolant_c(trip, sim));
  result.simulation = simulate_trip(params, state, trip, sim);
  result.distance_km = result.simulation.distance_km;
  result.simulated_gkm = result.distance_km > 0.0 ? result.simulation.co2_g / result.distance_km : 0.0;
  const SimulatedSignals simulated = simulated_per_sample(trip, result.simulation);

  const std::vector<double> co2 = measured_co2_gps(trip, params.fuel_constants);
  if (!co2.empty()) {
    const TripIntegral total = integrate_trip(trip, co2, trip.time_s.front(), trip.time_s.back());
    if (total.distance_km > 0.0) result.measured_gkm = total.co2_g / total.distance_km;
    const TimeShift shift = estimate_time_shift(trip.time_s, simulated.co2_gps, co2, options.max_time_shift_s);
    result.co2_time_shift_s = shift.shift_s;
    result.measured_co2_gps_aligned = shifted_signal(trip.time_s, co2, shift.shift_s);
    result.co2_rate_mae_gps = mean_absolute_error(simulated.co2_gps, result.measured_co2_gps_aligned);
  }
  if (!measured.bags.empty()) {
    double measured_g = 0.0, distance_km = 0.0;
    for (const Bag& bag : measured.bags) {
      // The simulated rate per sample is the mean over its steps: integrating it gives the steps' grams.
      const TripIntegral phase = integrate_trip(trip, simulated.co2_gps, bag.start_s, bag.end_s);
      const double simulated_g = phase.co2_g;
      result.bags.push_back({bag.phase, bag.co2_gkm, phase.distance_km > 0 ? simulated_g / phase.distance_km : 0.0});
      measured_g += bag.co2_gkm * phase.distance_km;
      distance_km += phase.distance_km;
    }
    if (!result.measured_gkm && distance_km > 0.0) result.measured_gkm = measured_g / distance_km;
  }
  if (result.measured_gkm && *result.measured_gkm > 0.0) {
    result.error_pct = 100.0 * (result.simulated_gkm / *result.measured_gkm - 1.0);
  }
  if (!trip.engine_speed_rpm.empty()) {
    result.engine_speed_mae_rpm = mean_absolute_error(simulated.engine_speed_rpm, trip.engine_speed_rpm);
  }
  if (!trip.coolant_temp_c.empty())
    result.coolant_mae_c = mean_absolute_error(simulated.coolant_c, trip.coolant_temp_c);
  return result;
}

ValidationSummary summarize(std::span<const TripValidation> trips) {
  std::vector<double> errors, absolute;
  for (const TripValidation& trip : trips) {
    if (!trip.error_pct) continue;
    errors.push_back(*trip.error_pct);
    absolute.push_back(std::abs(*trip.error_pct));
  }
  ValidationSummary summary;
  summary.trips = errors.size();
  if (errors.empty()) return summary;
  summary.mean_error_pct = mean(errors);
  summary.std_error_pct = standard_deviation(errors);
  summary.mae_pct = mean(absolute);
  summary.std_abs_error_pct = standard_deviation(absolute);
  return summary;
}

}  // namespace lab2road
