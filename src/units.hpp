// Physical constants and unit conversions shared by every component.
// Quantities are plain doubles; the unit is in each name (speed_mps, power_w).
#pragma once

#include <numbers>

namespace lab2road {

inline constexpr double kGravity_mps2 = 9.80665;
inline constexpr double kKmhPerMps = 3.6;
inline constexpr double kZeroCelsius_k = 273.15;
// rpm = rad/s * kRpmPerRadps
inline constexpr double kRpmPerRadps = 60.0 / (2.0 * std::numbers::pi);

constexpr double kmh_to_mps(double speed_kmh) { return speed_kmh / kKmhPerMps; }
constexpr double mps_to_kmh(double speed_mps) { return speed_mps * kKmhPerMps; }
constexpr double rpm_to_radps(double speed_rpm) { return speed_rpm / kRpmPerRadps; }
constexpr double celsius_to_kelvin(double temp_c) { return temp_c + kZeroCelsius_k; }

}  // namespace lab2road
