// Drives one vehicle model over a trip or a test procedure and adds up the results, in total and per
// phase. The per-step history is recorded only when asked for (it is the costly part).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/cycles.hpp"
#include "trip.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

// Below this coolant temperature the engine counts as cold (the EU RDE definition).
inline constexpr double kColdEngineCoolant_c = 70.0;
inline constexpr double kDefaultAmbient_c = 23.0;

struct SimulationOptions {
  double step_s = 0.0;                      // 0: one step per trip sample interval
  std::optional<double> ambient_c;          // overrides the trip's ambient temperature
  std::optional<double> start_coolant_c;    // overrides the trip's start temperature (default: ambient)
  std::optional<double> relative_humidity;  // 0..1; default: the procedure's, else kDefaultRelativeHumidity
  std::optional<AcMode> air_conditioning;   // default: the procedure's, else off (docs/model.md)
  bool record_history = false;
  // The trip's measured coolant (where it has one) replaces the model's at each sample: the cold
  // penalty follows the warm-up as it happened (the diagnosis; docs/diagnosis.md).
  bool coolant_from_trip = false;
};

struct PhaseResult {
  std::string name;
  double start_s = 0.0, end_s = 0.0;
  double distance_km = 0.0, co2_g = 0.0, fuel_g = 0.0;
  double battery_wh = 0.0, wall_wh = 0.0;  // electric: out of the drive battery's cells; from the wall
  double co2_gkm() const { return distance_km > 0.0 ? co2_g / distance_km : 0.0; }
  double wall_wh_per_km() const { return distance_km > 0.0 ? wall_wh / distance_km : 0.0; }
};

struct StepRecord {
  double time_s;
  StepInput input;
  StepOutput output;
};

struct TripResult {
  double duration_s = 0.0, distance_km = 0.0, co2_g = 0.0, fuel_g = 0.0;
  double cold_co2_g = 0.0;        // emitted while the coolant was below kColdEngineCoolant_c
  double wheel_energy_kwh = 0.0;  // ∫ P_wheel dt (negative parts included)
  double positive_wheel_energy_kwh = 0.0;
  std::size_t steps = 0, power_limited_steps = 0;
  double power_limited_s = 0.0;  // time the demand exceeded the full-load power (the engine at full load)
  double start_coolant_c = 0.0, end_coolant_c = 0.0;
  double key_off_s = 0.0;  // time in the trip's key-off soaks (key_off.hpp), simulated with the engine off
  // Electric: the energy out of the drive battery's cells (net of recuperation; what its state of
  // charge says) and what the wall gives to put it back; the state of charge at both ends.
  double battery_wh = 0.0, wall_wh = 0.0;
  double start_soc = 0.0, end_soc = 0.0;
  // Electric: of battery_wh, what the cabin's heating and cooling and the pack's heater drew.
  double cabin_climate_wh = 0.0, battery_heating_wh = 0.0;
  double end_battery_c = 0.0;  // the cells' temperature at the end
  std::vector<PhaseResult> phases;
  std::vector<StepRecord> history;
};

// Advances `state` over the trip (the caller owns the state, so trips can follow one another). The
// trip's key-off soaks (key_off.hpp) are simulated with the engine off: no fuel, the coolant cooling.
TripResult simulate_trip(const VehicleParams& params, VehicleState& state, const Trip& trip,
                         const SimulationOptions& options);

struct ProcedureResult {
  std::string name;
  double co2_gkm = 0.0, fuel_l_per_100km = 0.0;  // weighted as the procedure prescribes
  double distance_km = 0.0, duration_s = 0.0, co2_g = 0.0, fuel_g = 0.0, cold_co2_g = 0.0;
  double ambient_c = 0.0, start_coolant_c = 0.0;
  // Electric: totals, and per km weighted as the CO2 is (the FTP-75's bags); the drive battery's
  // state of charge at the start and the end.
  double battery_wh = 0.0, wall_wh = 0.0, battery_wh_per_km = 0.0, wall_wh_per_km = 0.0;
  double start_soc = 0.0, end_soc = 0.0;
  double cabin_climate_wh = 0.0, battery_heating_wh = 0.0, end_battery_c = 0.0;  // as in TripResult
  Weighting weighting = Weighting::distance;
  std::vector<PhaseResult> phases;
  std::vector<TripResult> segments;
};

ProcedureResult simulate_procedure(const VehicleParams& params, const TestProcedure& procedure,
                                   const SimulationOptions& options);

// Start temperature of a trip: the option, else the trip's first-row coolant, else ambient.
double start_coolant_c(const Trip& trip, const SimulationOptions& options);
// Ambient temperature of the trip's first sample: the option, else the trip's column, else 23 °C.
double start_ambient_c(const Trip& trip, const SimulationOptions& options);

// The acceleration of interval k (samples k to k+1) that drives the model, for the vehicle's
// trace_acceleration_smoothing (vehicle_model.hpp): the interval's own at 0, the mean of the central
// differences at samples k and k+1 at 1. A trip's end intervals use their own for the missing neighbour.
double trace_acceleration_mps2(const Trip& trip, std::size_t k, double smoothing);

// Road grade per sample: the grade column where given, else from altitude over at least 20 m of road,
// clamped to ±25 %; 0 without either.
std::vector<double> trip_grade_pct(const Trip& trip);

}  // namespace lab2road
