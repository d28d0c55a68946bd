// Validation: a model's simulation of a measured trip beside the measurement. Per trip the CO2 in
// g/km (from per-second CO2 or fuel, or from bag values), the error of the CO2 rate, engine speed and
// coolant where measured; over trips the paper's Table 5 statistics.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/bags_csv.hpp"
#include "simulation.hpp"
#include "trip.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

struct MeasuredTrip {
  Trip trip;
  std::vector<Bag> bags;  // empty without a bags file
};

// The measured CO2 mass rate per sample (NaN where not measured): co2_gps, else fuel_gps or
// fuel_ccps converted with the fuel's constants. Empty when the trip measures neither.
std::vector<double> measured_co2_gps(const Trip& trip, const FuelProperties& fuel);
// The drive battery's measured power at its terminals per sample (kW, positive discharging): voltage
// times current, NaN where either is not measured. Empty when the trip measures neither.
std::vector<double> measured_drive_battery_kw(const Trip& trip);
// Which column the measured CO2 came from ("co2_gps", "fuel_gps", "fuel_ccps"), empty if none.
std::string measured_co2_source(const Trip& trip);

// CO2 (g) and distance (km) of a trip between two times. A sample's rate covers the interval it starts,
// as the simulation's steps do (unmeasured samples count 0); the distance is trapezoidal in speed.
// `rate_gps` may be empty: the distance alone.
struct TripIntegral {
  double co2_g = 0.0, distance_km = 0.0;
};
TripIntegral integrate_trip(const Trip& trip, const std::vector<double>& rate_gps, double from_s, double to_s);

// `values` delayed by shift_s on the trip's time axis: result(t) = values(t + shift_s), linearly
// interpolated; NaN where t + shift_s leaves the trip or meets an unmeasured sample.
std::vector<double> shifted_signal(const std::vector<double>& time_s, const std::vector<double>& values,
                                   double shift_s);

// `values` through a first-order lag of time constant lag_s (an analyser's response): it keeps the
// mass and smears a step over seconds. NaN samples stay NaN and hold the filter. lag_s = 0: a copy.
std::vector<double> first_order_lag(const std::vector<double>& time_s, const std::vector<double>& values, double lag_s);

// The delay of `measured` behind `reference` (s, within ±max_shift_s, at the trip's sample interval),
// the shift that maximises their correlation. 0 when the signals do not correlate (below min_correlation)
// or the best shift correlates hardly better (by less than 0.01) than none.
struct TimeShift {
  double shift_s = 0.0;
  double correlation = 0.0;  // at the chosen shift
};
TimeShift estimate_time_shift(const std::vector<double>& time_s, const std::vector<double>& reference,
                              const std::vector<double>& measured, double max_shift_s, double min_correlation = 0.3);

struct BagComparison {
  std::string phase;
  double measured_gkm = 0.0, simulated_gkm = 0.0;
};

struct TripValidation {
  std::string file;
  double distance_km = 0.0;
  std::optional<double> measured_gkm;  // none: the trip measures no CO2 or fuel
  double simulated_gkm = 0.0;
  std::optional<double> error_pct;  // simulated / measured − 1, in percent
  std::optional<double> co2_rate_mae_gps;
  std::optional<double> engine_speed_mae_rpm;
  std::optional<double> coolant_mae_c;
  double co2_time_shift_s = 0.0;  // applied to the measured CO2 rate before its MAE
  std::vector<BagComparison> bags;
  TripResult simulation;                         // with history
  std::vector<double> measured_co2_gps_aligned;  // per trip sample, after the time shift
};

struct ValidationSummary {
  std::size_t trips = 0;  // with a measured CO2
  std::optional<double> mean_error_pct, std_error_pct, mae_pct, std_abs_error_pct;
};

struct ValidationOptions {
  SimulationOptions simulation;  // record_history is forced on
  double max_time_shift_s = 10.0;
};

TripValidation validate_trip(const VehicleParams& params, const MeasuredTrip& measured,
                             const ValidationOptions& options);
ValidationSummary summarize(std::span<const TripValidation> trips);

// Mean absolute difference over the trip samples where both are finite; none if there are none.
std::optional<double> mean_absolute_error(const std::vector<double>& simulated, const std::vector<double>& measured);

// For each simulated step of `simulation` (its history), the trip sample it falls in: the last sample
// at or before the step's start (steps start at samples; a sample longer than a step holds several).
std::vector<std::size_t> step_samples(const Trip& trip, const TripResult& simulation);

// A trip's simulated signals per trip sample (the history is per step; steps start at samples).
struct SimulatedSignals {
  std::vector<double> co2_gps, engine_speed_rpm, coolant_c;
};
SimulatedSignals simulated_per_sample(const Trip& trip, const TripResult& simulation);

}  // namespace lab2road
