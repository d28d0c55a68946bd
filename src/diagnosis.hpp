// Diagnosis: where a calibrated model and measured road trips disagree, which effect of the
// catalogue explains it, and how much of the gap it closes. The steps of `lab2road diagnose`:
// measure the gap per trip; locate it in time (windows where the cumulative error grows) and over
// operating conditions (the CO2-rate residual binned against speed, acceleration, grade, altitude,
// ambient and coolant temperature, engine load); fit every candidate effect's one strength and score
// it by 5-fold cross-validation over interleaved minutes of every trip (bag phases for trips measured
// by bags), so that a parameter fitting noise is not rewarded; name
// the best only when it explains a significant share of the residual, else `none`.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "validation.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

struct DiagnosisOptions {
  SimulationOptions simulation;
  double max_time_shift_s = 10.0;
  double smoothing_s = 60.0;         // the CO2-rate residual is compared as a moving mean (lag, noise)
  double min_explained_share = 0.5;  // of the cross-validated residual, for an effect to be named
  double min_gap_pct = 1.0;          // below this mean absolute trip error there is nothing to explain
  double window_s = 120.0;           // length of the windows the cumulative error is located in
  // Called as each stage begins (the base model's residuals, each candidate effect), for a progress
  // line: a diagnosis of 100 000 samples takes minutes. Empty: nothing is called.
  std::function<void(std::string_view stage)> on_stage;
};

struct TripDiagnosis {
  std::string file;
  double distance_km = 0.0;
  double measured_gkm = 0.0;
  double before_gkm = 0.0, after_gkm = 0.0;
  double before_error_pct = 0.0, after_error_pct = 0.0;
  double co2_time_shift_s = 0.0;
  // A hybrid's: the charge correction's slope (g CO2 per Wh out of the drive battery, SAE J1711's
  // K_CO2; 0 for other cars) and the measured trip's energy out of the battery (Wh).
  double k_co2_g_per_wh = 0.0, measured_battery_wh = 0.0;
  // Per trip sample: the signals the residual is binned against, and the smoothed residuals. The
  // powertrain's temperature is the engine's coolant, an electric car's cells; its load the engine's
  // power (an electric car's motor's) over its rated power.
  std::vector<double> time_s, speed_kmh, accel_mps2, grade_pct, altitude_m, ambient_c, powertrain_temp_c,
      powertrain_load;
  std::vector<double> measured_gps, before_gps, after_gps;  // smoothed CO2 rates
};

struct ConditionBin {
  double from = 0.0, to = 0.0;
  std::size_t samples = 0;
  double mean_residual_gps = 0.0;  // simulated − measured
  double relative_residual = 0.0;  // Σ residual / Σ measured in the bin
};

struct ConditionAnalysis {
  std::string signal, unit;
  double correlation = 0.0;  // of the residual with the signal, over all samples
  std::vector<ConditionBin> bins;
};

struct ErrorWindow {
  std::string file;
  double from_s = 0.0, to_s = 0.0;
  double error_g = 0.0;  // growth of the cumulative error (simulated − measured) in it
  double measured_g = 0.0;
};

struct CandidateEffect {
  std::string effect, unit;
  double strength = 0.0;               // fitted on all trips
  double cv_score = 0.0;               // held-out residual sum of squares / the base model's
  double explained_share = 0.0;        // 1 − cv_score
  std::vector<double> fold_strengths;  // fitted without each fold's minutes in turn
};

// What the diagnosis compares: a combustion car's CO2, an electric car's drive battery energy at the
// terminals (issue 16). The fields named _gps, _gkm and _g of the results below are in these units.
struct DiagnosedQuantity {
  std::string name = "CO2";
  std::string rate_unit = "g/s";     // the per-sample residual's
  std::string total_unit = "g";      // a window's error
  std::string per_km_unit = "g/km";  // a trip's
};

struct DiagnosisResult {
  DiagnosedQuantity quantity;
  std::string effect = "none";
  double strength = 0.0;
  std::string unit;
  std::string evidence;  // the finding in a sentence or two
  std::vector<TripDiagnosis> trips;
  std::vector<CandidateEffect> candidates;  // best first
  std::vector<ConditionAnalysis> conditions;
  std::vector<ErrorWindow> windows;  // largest growth first
  double before_mae_pct = 0.0, after_mae_pct = 0.0;
  VehicleParams model;  // the base model with the named effect added
};

// The range searched for each effect's strength (the unit of the catalogue).
struct StrengthRange {
  double lower, upper;
};
StrengthRange strength_range(std::string_view effect);

// Throws std::invalid_argument when no road trip measures CO2 or fuel per second (for an electric car:
// the drive battery's voltage and current); InputError for a hybrid's trip without its drive
// battery's voltage and current (its CO2 is compared corrected for the charge change, SAE J1711).
DiagnosisResult diagnose(const VehicleParams& base, std::span<const MeasuredTrip> road_trips,
                         const DiagnosisOptions& options);

// The signal that drives an effect's disagreement, for plots: "speed_kmh" for rolling resistance, …
// (for an electric car "battery_c" and "motor_load" where a combustion car's are the coolant and the
// engine's load).
std::string driving_signal(std::string_view effect, bool electric = false);

// Whether the diagnosis offers an effect as a candidate for a powertrain: an engine's effects
// (cold_start, altitude_engine, high_load) not for an electric car, the battery's and the cabin's
// (battery_cold, cabin_heating) only for one; a hybrid's the combustion car's but high_load.
bool is_candidate(std::string_view effect, Powertrain powertrain);

}  // namespace lab2road
