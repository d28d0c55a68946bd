// Fuel: the extended Willans line with the coolant-temperature correction, and fuel → CO2.
//   BMEP = (a + b·Cm + c·Cm²)·x + a2·x² + (l + l2·Cm²)·(1 + k·(Tn^(−t) − 1)),
//   Tn = (T + 273)/(T_target + 273) ≤ 1; CO2MPAS's form is k = 1, where the exponent t sets both how
//   large the cold penalty is and how it fades as the engine warms.
// x is the fuel mean effective pressure (fuel energy per displacement and cycle, bar).
#pragma once

#include <string_view>

namespace lab2road {

enum class FuelType { gasoline, diesel };

struct FuelProperties {
  double lower_heating_value_kj_per_kg;
  double density_g_per_l;
  double co2_g_per_fuel_g;
};

FuelProperties fuel_properties(FuelType fuel);
std::string_view to_string(FuelType fuel);

struct WillansParams {
  double a = 0.0, b = 0.0, c = 0.0, a2 = 0.0;
  double l = 0.0, l2 = 0.0;              // friction terms, already scaled by cylinders/4
  double cold_exponent = 3.5;            // t
  double target_coolant_c = 85.0;        // the warm engine's coolant temperature
  double cold_scale = 1.0;               // k: the cold penalty's size apart from its shape t
};

// CO2MPAS's initial guesses by engine type, with gasoline factors fitted on the EPA test cars. The
// methodology scales l and l2 with cylinders/4; on the EPA cars that doubles a V8's friction and
// overpredicts it by 80 %, so friction is per displacement here (docs/validation.md).
WillansParams default_willans(FuelType fuel, bool turbo);

// 1 + k·(Tn^(−t) − 1), its cold part scaled by the cold_start effect: 1 for a warm engine, > 1 when cold.
double cold_friction_multiplier(const WillansParams& willans, double coolant_c, double cold_start_factor);

// Solves the Willans quadratic for x ≥ 0 (bar). Above the curve's maximum, x is held at the vertex.
double fuel_mep_bar(const WillansParams& willans, double bmep_bar, double mean_piston_speed_mps,
                    double cold_friction_multiplier);

// Fuel mass rate from x: x·n·V / (LHV·1200).
inline double fuel_rate_gps(double fuel_mep_bar, double speed_rpm, double capacity_cc, double lhv_kj_per_kg) {
  return fuel_mep_bar * speed_rpm * capacity_cc / (lhv_kj_per_kg * 1200.0);
}

}  // namespace lab2road
