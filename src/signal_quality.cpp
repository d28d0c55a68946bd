#include "signal_quality.hpp"

#include <cmath>
#include <sstream>

#include "io/input_error.hpp"

namespace lab2road {

namespace {

// A step counts as "the speed changes" from this rate on: 0.03 m/s², below the noise of a dyno speed at
// a steady cruise; an OBD speed (1 km/h resolution) at 1 Hz changes by 1 km/h/s or not at all.
constexpr double kSpeedChanging_kmh_per_s = 0.1;

// Rounded to 0.1 for messages: 1800, 312.5, 808.5, -6.7.
std::string format_number(double value) {
  std::ostringstream out;
  const double rounded = std::round(value * 10.0) / 10.0;
  out << (rounded == 0.0 ? 0.0 : rounded);  // no "-0"
  return out.str();
}

bool is_measured(double value) { return std::isfinite(value); }

}  // namespace

SignalLimits default_signal_limits(std::string_view name) {
  SignalLimits limits;
  // All signals: min_coverage 0.8. Below it the unmeasured part (often the cold start or the end) is
  // larger than a WLTC phase (the extra-high is 18 % of the samples): the fit misses a whole driving mode.
  // Fast signals: max_gap_s 10, about one acceleration of the WLTC; interpolating across more invents the
  // transient a fit needs. The shared real logs (Camry D3, Seat Leon OBD, CO2MPAS demo) have no gap above 1 s.
  if (name == "coolant_temp_c" || name == "ambient_temp_c" || name == "altitude_m") {
    // Slow signals: temperatures change with time constants of minutes, the altitude smoothly; a minute
    // interpolated loses little.
    limits.max_gap_s = 60.0;
  }
  if (name == "engine_speed_rpm" || name == "fuel_ccps" || name == "fuel_gps" || name == "co2_gps") {
    // A running engine's speed and fuel flow follow the vehicle's speed and load: the shared logs hold one
    // non-zero value at most 4 s while the speed changes (CO2MPAS demo 800 rpm for 4 s, Seat Leon 3 s,
    // Camry fuel 0 s). Zero is excluded: the engine off (start-stop, the Seat Leon's logs) or a fuel cut
    // on overrun (the Camry's UDDS: 0 cm³/s for 20 s while decelerating) are legitimate while rolling.
    limits.max_stuck_s = 60.0;
    limits.stuck_checked_above = 0.0;
  }
  if (name == "coolant_temp_c") {
    // Above 60 °C a thermostat holds the coolant (the Seat Leon: 91 °C for 67 s while driving); below, a
    // cold engine that is driven warms: at the 1 °C resolution of OBD the Seat Leon holds a value at most
    // 15 s below 60 °C. 120 s leaves room for a slow warm-up in winter.
    limits.max_stuck_s = 120.0;
    limits.stuck_checked_below = 60.0;
  }
  // Currents, ambient temperature, altitude, grade, gear: no stuck check. An alternator switched off
  // delivers 0 A, and the battery then feeds a constant load, for minutes of driving (the CO2MPAS demo's
  // WLTP-H: 356 s); an ambient temperature or a gear is constant for long while the speed changes.
  return limits;
}

const std::vector<double>* trip_signal(const Trip& trip, std::string_view name) {
  if (name == "time_s") return &trip.time_s;
  if (name == "speed_kmh") return &trip.speed_kmh;
  if (name == "altitude_m") return &trip.altitude_m;
  if (name == "grade_pct") return &trip.grade_pct;
  if (name == "ambient_temp_c") return &trip.ambient_temp_c;
  if (name == "engine_speed_rpm") return &trip.engine_speed_rpm;
  if (name == "coolant_temp_c") return &trip.coolant_temp_c;
  if (name == "gear") return &trip.gear;
  if (name == "co2_gps") return &trip.co2_gps;
  if (name == "fuel_gps") return &trip.fuel_gps;
  if (name == "fuel_ccps") return &trip.fuel_ccps;
  if (name == "alternator_current_a") return &trip.alternator_current_a;
  if (name == "battery_current_a") return &trip.battery_current_a;
  if (name == "drive_battery_voltage_v") return &trip.drive_battery_voltage_v;
  if (name == "drive_battery_current_a") return &trip.drive_battery_current_a;
  if (name == "dcdc_current_a") return &trip.dcdc_current_a;
  return nullptr;
}

SignalQuality assess_signal(const Trip& trip, std::string_view signal_name, const std::vector<double>& values) {
  return assess_signal(trip, signal_name, values, default_signal_limits(signal_name));
}

namespace {

// One value per sample, as the speed has: else an error naming the trip and the signal.
void check_signal_size(const Trip& trip, const std::string& signal, std::size_t value_count) {
  const std::size_t n = trip.size();
  if (trip.speed_kmh.size() != n) {
    throw InputError(trip.source, signal,
                     std::to_string(trip.speed_kmh.size()) + " speeds for " + std::to_string(n) +
                         " times; expected one speed per sample");
  }
  if (value_count != 0 && value_count != n) {
    throw InputError(trip.source, signal,
                     std::to_string(value_count) + " values for " + std::to_string(n) +
                         " samples; expected one value per sample (NaN where not measured)");
  }
}

// A run of equal values and the time it is held while the speed changes: a frozen sensor holds its
// value while the car accelerates, a real one at a standstill or a steady cruise may not change.
struct StuckRun {
  bool in_run = false;  // the previous measured value equals the one before it
  double run_s = 0.0;   // time the current value has been held while the speed changes
  double run_from_s = 0.0;

  // From the measured sample `previous` to the next measured one, `i`.
  void extend(const Trip& trip, const std::vector<double>& values, std::size_t previous, std::size_t i,
              const SignalLimits& limits, SignalQuality& quality) {
    const double value = values[i];
    if (value != values[previous] || value <= limits.stuck_checked_above || value >= limits.stuck_checked_below) {
      in_run = false;
      return;
    }
    if (!in_run) {
      in_run = true;
      run_s = 0.0;
      run_from_s = trip.time_s[previous];
    }
    for (std::size_t k = previous + 1; k <= i; ++k) {
      const double dt_s = trip.time_s[k] - trip.time_s[k - 1];
      if (std::abs(trip.speed_kmh[k] - trip.speed_kmh[k - 1]) >= kSpeedChanging_kmh_per_s * dt_s) run_s += dt_s;
    }
    if (run_s > quality.longest_stuck_s) {
      quality.longest_stuck_s = run_s;
      quality.stuck_value = value;
      quality.stuck_from_s = run_from_s;
    }
  }
};

}  // namespace

SignalQuality assess_signal(const Trip& trip, std::string_view signal_name, const std::vector<double>& values,
                            const SignalLimits& limits) {
  SignalQuality quality;
  quality.signal = std::string(signal_name);
  check_signal_size(trip, quality.signal, values.size());
  const std::size_t n = trip.size();
  if (n == 0) return quality;
  quality.trip_from_s = trip.time_s.front();
  quality.trip_to_s = trip.time_s.back();
  if (values.empty()) return quality;

  std::size_t measured = 0;
  std::size_t first = n;
  std::size_t last = n;
  std::size_t previous = n;  // the previous measured sample
  StuckRun stuck;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_measured(values[i])) continue;
    ++measured;
    if (first == n) first = i;
    last = i;
    if (previous != n) {
      const double gap_s = trip.time_s[i] - trip.time_s[previous];
      if (gap_s > quality.longest_gap_s) {
        quality.longest_gap_s = gap_s;
        quality.gap_from_s = trip.time_s[previous];
      }
      stuck.extend(trip, values, previous, i, limits, quality);
    }
    previous = i;
  }
  if (measured == 0) return quality;
  quality.coverage = static_cast<double>(measured) / static_cast<double>(n);
  quality.span_coverage = static_cast<double>(measured) / static_cast<double>(last - first + 1);
  quality.measured_from_s = trip.time_s[first];
  quality.measured_to_s = trip.time_s[last];
  return quality;
}

std::optional<std::string> unusable_reason(const SignalQuality& quality, const SignalLimits& limits) {
  const std::string& name = quality.signal;
  if (!(quality.coverage > 0.0)) return name + ": not measured (no column, or no value in it)";
  const std::string trip_span = format_number(quality.trip_from_s) + " to " + format_number(quality.trip_to_s) + " s";
  // Dense where it is measured but shorter than the trip: a log cut or merged with another of a
  // different length, more useful to say than its coverage.
  if (quality.span_coverage >= limits.min_coverage) {
    if (quality.measured_from_s - quality.trip_from_s > limits.max_gap_s) {
      return name + ": starts at " + format_number(quality.measured_from_s) + " s, the trip at " +
             format_number(quality.trip_from_s) + " s: signals of different lengths";
    }
    if (quality.trip_to_s - quality.measured_to_s > limits.max_gap_s) {
      return name + ": ends at " + format_number(quality.measured_to_s) + " s, the trip at " +
             format_number(quality.trip_to_s) + " s: signals of different lengths";
    }
  }
  if (quality.coverage < limits.min_coverage) {
    // Rounded down: 79.6 % is not shown as the 80 % it fails.
    return name + ": measured in only " + std::to_string(static_cast<int>(std::floor(quality.coverage * 100.0))) +
           " % of the samples (" + format_number(quality.measured_from_s) + " to " +
           format_number(quality.measured_to_s) + " s of " + trip_span + "); expected at least " +
           format_number(limits.min_coverage * 100.0) + " %";
  }
  if (quality.longest_gap_s > limits.max_gap_s) {
    return name + ": gap of " + format_number(quality.longest_gap_s) + " s without a value (from " +
           format_number(quality.gap_from_s) + " s); expected at most " + format_number(limits.max_gap_s) + " s";
  }
  if (quality.longest_stuck_s > limits.max_stuck_s) {
    std::string range;
    if (std::isfinite(limits.stuck_checked_below)) range = " below " + format_number(limits.stuck_checked_below);
    return name + ": stuck at " + format_number(quality.stuck_value) + " for " +
           format_number(quality.longest_stuck_s) + " s while the speed changes (from " +
           format_number(quality.stuck_from_s) + " s): a frozen sensor; expected a held value" + range +
           " for at most " + format_number(limits.max_stuck_s) + " s";
  }
  return std::nullopt;
}

std::optional<std::string> too_short_reason(const Trip& trip, double min_duration_s, double min_distance_km) {
  if (trip.size() < 2) return "has " + std::to_string(trip.size()) + " samples; expected a trip of at least two";
  const double duration_s = trip.time_s.back() - trip.time_s.front();
  double distance_km = 0.0;
  for (std::size_t i = 1; i < trip.size() && i < trip.speed_kmh.size(); ++i) {
    distance_km += 0.5 * (trip.speed_kmh[i] + trip.speed_kmh[i - 1]) * (trip.time_s[i] - trip.time_s[i - 1]) / 3600.0;
  }
  if (duration_s >= min_duration_s && distance_km >= min_distance_km) return std::nullopt;
  std::ostringstream distance;  // two decimals: short distances are what this reports
  distance << std::round(distance_km * 100.0) / 100.0;
  return "too short to calibrate on: lasts " + format_number(duration_s) + " s and covers " + distance.str() +
         " km; expected at least " + format_number(min_duration_s) + " s and " + format_number(min_distance_km) + " km";
}

}  // namespace lab2road
