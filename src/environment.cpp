#include "environment.hpp"

#include <cmath>

#include "units.hpp"

namespace lab2road {

namespace {
constexpr double kDryAirGasConstant_jpkgk = 287.05;
// ISA troposphere: lapse rate 6.5 K/km from 288.15 K; exponent g·M/(R·L).
constexpr double kIsaLapse_kpm = 0.0065;
constexpr double kIsaSeaLevel_k = 288.15;
constexpr double kIsaExponent = 5.25588;
}  // namespace

double air_pressure_kpa(double altitude_m) {
  return kSeaLevelPressure_kpa * std::pow(1.0 - kIsaLapse_kpm * altitude_m / kIsaSeaLevel_k, kIsaExponent);
}

double air_density_kgpm3(double ambient_temp_c, double pressure_kpa) {
  return pressure_kpa * 1000.0 / (kDryAirGasConstant_jpkgk * celsius_to_kelvin(ambient_temp_c));
}

double reference_air_density_kgpm3() { return air_density_kgpm3(kReferenceTemp_c, kSeaLevelPressure_kpa); }

double air_density_ratio(double altitude_m, double ambient_temp_c) {
  return air_density_kgpm3(ambient_temp_c, air_pressure_kpa(altitude_m)) / reference_air_density_kgpm3();
}

}  // namespace lab2road
