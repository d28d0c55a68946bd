// Data checks before a calibration fits a measured signal of a trip: is the signal there for most of
// the trip, without long gaps, of the trip's length, and not frozen? And is the trip long enough at all?
// The reasons are sentences for a user; they name the signal, not the file (the caller adds that).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trip.hpp"

namespace lab2road {

struct SignalQuality {
  std::string signal;
  double coverage = 0.0;       // share of the trip's samples that are measured, 0..1
  double span_coverage = 0.0;  // share measured of the samples from the first to the last measured one, 0..1
  double longest_gap_s = 0.0;  // longest time between two consecutive measured samples
  double gap_from_s = std::numeric_limits<double>::quiet_NaN();  // where that gap starts
  // Longest time one value is held while the vehicle speed changes, counting only values the limits'
  // stuck check applies to (SignalLimits::stuck_checked_above/below).
  double longest_stuck_s = 0.0;
  double stuck_value = std::numeric_limits<double>::quiet_NaN();
  double stuck_from_s = std::numeric_limits<double>::quiet_NaN();
  // First and last measured sample; NaN when nothing is measured.
  double measured_from_s = std::numeric_limits<double>::quiet_NaN();
  double measured_to_s = std::numeric_limits<double>::quiet_NaN();
  double trip_from_s = std::numeric_limits<double>::quiet_NaN();
  double trip_to_s = std::numeric_limits<double>::quiet_NaN();
};

struct SignalLimits {
  double min_coverage = 0.8;  // share of samples, 0..1
  // Longest gap between measured samples, and longest unmeasured stretch at the trip's start or end.
  double max_gap_s = 10.0;
  // Longest time a value may be held while the speed changes; infinity: no stuck check.
  double max_stuck_s = std::numeric_limits<double>::infinity();
  // The stuck check applies only to values strictly between these (engine speed: above 0, where 0 is the
  // engine off; coolant: below 60 °C, where above it a thermostat holds the temperature).
  double stuck_checked_above = -std::numeric_limits<double>::infinity();
  double stuck_checked_below = std::numeric_limits<double>::infinity();
};

// The limits for a signal of the trip format by its column name (engine_speed_rpm, coolant_temp_c, …);
// the reasons for each value are in signal_quality.cpp. Unknown names get the general limits.
SignalLimits default_signal_limits(std::string_view signal_name);

// The trip's vector of a signal by its column name in the trip format; nullptr for an unknown name.
const std::vector<double>* trip_signal(const Trip& trip, std::string_view signal_name);

// Throws InputError when `values` is not empty and has not one value per sample of the trip.
SignalQuality assess_signal(const Trip& trip, std::string_view signal_name, const std::vector<double>& values,
                            const SignalLimits& limits);
SignalQuality assess_signal(const Trip& trip, std::string_view signal_name, const std::vector<double>& values);

// Why the signal cannot be fitted; nothing when it can. Checks, in this order: measured at all; of the
// trip's length; coverage; gaps; stuck.
std::optional<std::string> unusable_reason(const SignalQuality& quality, const SignalLimits& limits);

// Why the trip is too short to calibrate on (by duration or by distance); nothing when it is not.
std::optional<std::string> too_short_reason(const Trip& trip, double min_duration_s, double min_distance_km);

}  // namespace lab2road
