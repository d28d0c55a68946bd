#include "road_load.hpp"

#include <algorithm>
#include <cmath>

#include "environment.hpp"
#include "units.hpp"

namespace lab2road {

double tyre_rolling_ratio(const RoadLoadParams& params, double ambient_c) {
  return 1.0 + params.tyre_rolling_per_k * std::max(0.0, kReferenceTemp_c - ambient_c);
}

double wheel_force_n(const RoadLoadParams& params, const Effects& effects, double speed_mps, double accel_mps2,
                     double grade_pct, double air_density_ratio, double rolling_ratio) {
  const double mass_kg = params.mass_kg + effects.payload_mass_kg;
  const double inertia_n = mass_kg * accel_mps2 * (1.0 + params.rotating_mass_factor);
  if (speed_mps < kStandstillSpeed_mps) return accel_mps2 > 0.0 ? inertia_n : 0.0;

  // sin/cos of the grade angle without trigonometric calls: tan φ = grade.
  const double grade = grade_pct / 100.0;
  const double cos_grade = 1.0 / std::sqrt(1.0 + grade * grade);
  const double sin_grade = grade * cos_grade;
  const double speed_kmh = mps_to_kmh(speed_mps);
  // Rolling resistance is proportional to the load: payload scales F0.
  const double load_factor = params.mass_kg > 0.0 ? mass_kg / params.mass_kg : 1.0;
  const double f0_n = params.f0_n * (1.0 + effects.rolling_resistance_factor) * load_factor * rolling_ratio;
  const double f2_n_per_kmh2 = params.f2_n_per_kmh2 * (1.0 + effects.aero_drag_factor) * air_density_ratio;
  return f0_n * cos_grade + params.f1_n_per_kmh * speed_kmh + f2_n_per_kmh2 * speed_kmh * speed_kmh + inertia_n +
         mass_kg * kGravity_mps2 * sin_grade;
}

double generic_frontal_area_m2(double mass_kg) { return 0.84 * (0.4041 * std::log(mass_kg) - 0.338); }

RoadLoadCoefficients generic_road_load(double mass_kg, double rolling_resistance_kg_per_t, double drag_coefficient,
                                       double frontal_area_m2) {
  const double f0_n = mass_kg * kGravity_mps2 * rolling_resistance_kg_per_t / 1000.0;
  const double f2_n_per_kmh2 =
      drag_coefficient * frontal_area_m2 * reference_air_density_kgpm3() / 2.0 / (kKmhPerMps * kKmhPerMps);
  const double f1_n_per_kmh = 1.38045 - 35.8675 * f2_n_per_kmh2;
  return {f0_n, f1_n_per_kmh, f2_n_per_kmh2};
}

RoadLoadCoefficients road_load_from_mass(double mass_kg) {
  return {0.140 * mass_kg + 0.786, 2.75e-5 * mass_kg - 0.0329, 1.11e-5 * mass_kg + 0.0203};
}

double generic_drag_coefficient(std::string_view body) {
  // CO2MPAS's drag coefficients by body.
  if (body == "sedan" || body == "coupe") return 0.27;
  if (body == "station_wagon" || body == "cabriolet") return 0.28;
  if (body == "hatchback" || body == "mpv") return 0.30;
  if (body == "suv") return 0.35;
  if (body == "pickup") return 0.40;
  return 0.30;
}

void apply_road_load_override(RoadLoadParams& params, const RoadLoadOverride& override_values) {
  if (override_values.mass_kg) params.mass_kg = *override_values.mass_kg;
  if (override_values.coefficients) {
    params.f0_n = override_values.coefficients->f0_n;
    params.f1_n_per_kmh = override_values.coefficients->f1_n_per_kmh;
    params.f2_n_per_kmh2 = override_values.coefficients->f2_n_per_kmh2;
  }
}

}  // namespace lab2road
