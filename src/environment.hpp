// Environment: ambient air as the road-load and engine models see it.
#pragma once

namespace lab2road {

inline constexpr double kSeaLevelPressure_kpa = 101.325;
inline constexpr double kReferenceTemp_c = 20.0;  // road loads are stated at 20 °C, 101.325 kPa
// The test cell's temperature (EPA FTP 20–30 °C, WLTP 23 ± 5 °C): a lab cold start begins here, so the
// calibrated cold penalty and the lab's gearbox losses are those of a 23 °C start; winter adds to them
// below it (docs/model.md, *Winter*).
inline constexpr double kLabTemp_c = 23.0;

// International standard atmosphere (troposphere): pressure from altitude.
double air_pressure_kpa(double altitude_m);

// Ideal gas law for dry air.
double air_density_kgpm3(double ambient_temp_c, double pressure_kpa);

// The density the road-load coefficients refer to (20 °C, 101.325 kPa), about 1.204 kg/m³.
double reference_air_density_kgpm3();

// ρ/ρ0 at an altitude and ambient temperature: the factor on the aerodynamic term F2.
double air_density_ratio(double altitude_m, double ambient_temp_c);

}  // namespace lab2road
