// Road load and energy demand at the wheels:
//   F = F0·cos φ + F1·v + F2·v²·ρ/ρ0 + m·a·(1 + f_rot) + m·g·sin φ   (v in km/h for F0..F2)
#pragma once

#include <optional>
#include <string_view>

#include "effects.hpp"

namespace lab2road {

// The steepest grade, up or down, a step is given (a measured trip's grade from its altitude, a SUMO
// edge's from the network, a replayed slope): steeper is an altitude or network error, not a road.
// One value for all three; no data or scenario of the repository reaches it (hilly_town: 7.4 %).
inline constexpr double kMaxGrade_pct = 20.0;

struct RoadLoadParams {
  double f0_n = 0.0;
  double f1_n_per_kmh = 0.0;
  double f2_n_per_kmh2 = 0.0;
  double mass_kg = 0.0;                // the simulated mass (test mass by default)
  double rotating_mass_factor = 0.03;  // f_rot: 3 % on a one-axis dyno, 6 % on the road
  // Winter: cold tyres roll harder. F0 rises by this fraction per K of ambient below the road load's
  // 20 °C (ISO 28580's temperature correction, K_t = 0.008 /K for passenger-car tyres).
  double tyre_rolling_per_k = 0.008;
};

// The factor on F0 at an ambient temperature: 1 at and above 20 °C.
double tyre_rolling_ratio(const RoadLoadParams& params, double ambient_c);

struct RoadLoadCoefficients {
  double f0_n, f1_n_per_kmh, f2_n_per_kmh2;
};

// A run's replacement of a model's mass and road load (`--mass-kg`, `--road-load`): a model
// calibrated on one test simulates another test's conditions (the NEDC's own road loads and test
// mass, a road trip with the PEMS equipment on board).
struct RoadLoadOverride {
  std::optional<double> mass_kg;
  std::optional<RoadLoadCoefficients> coefficients;
  bool empty() const { return !mass_kg && !coefficients; }
};
void apply_road_load_override(RoadLoadParams& params, const RoadLoadOverride& override_values);

// Below this speed the car is at rest: no rolling or grade force (the brakes hold it).
inline constexpr double kStandstillSpeed_mps = 0.01;

// Wheel force for the mean speed and acceleration over a step. Effects: payload adds mass (F0 scales
// with it, as rolling resistance is proportional to load), rolling_resistance scales F0, aero_drag F2.
// rolling_ratio is tyre_rolling_ratio at the step's ambient.
double wheel_force_n(const RoadLoadParams& params, const Effects& effects, double speed_mps, double accel_mps2,
                     double grade_pct, double air_density_ratio, double rolling_ratio = 1.0);

// Generic F0/F1/F2 (CO2MPAS): F0 = m·g·RRC, F2 = Cd·A·ρ0/2/3.6², F1 = 1.38045 − 35.8675·F2,
// A = 0.84·(0.4041·ln m − 0.338) when the frontal area is unknown.
RoadLoadCoefficients generic_road_load(double mass_kg, double rolling_resistance_kg_per_t, double drag_coefficient,
                                       double frontal_area_m2);
double generic_frontal_area_m2(double mass_kg);

// Regression on test mass alone, for a car of which nothing else is known.
RoadLoadCoefficients road_load_from_mass(double mass_kg);

// Generic drag coefficient by body type (sedan, hatchback, station_wagon, suv, coupe, mpv, cabriolet,
// pickup); 0.30 for an unknown body.
double generic_drag_coefficient(std::string_view body);

}  // namespace lab2road
