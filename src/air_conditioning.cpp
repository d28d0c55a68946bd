#include "air_conditioning.hpp"

#include <algorithm>
#include <cmath>

#include "environment.hpp"

namespace lab2road {

namespace {
constexpr double kAirCp_j_per_kg_k = 1006.0;
constexpr double kLatentHeat_j_per_kg = 2.45e6;  // condensation on a coil near 10 °C
constexpr double kWaterToAirMolarMass = 0.622;
}  // namespace

AirConditioningParams generic_air_conditioning() {
  AirConditioningParams ac;
  ac.cabin_set_point_c = 22.0;
  ac.auto_on_ambient_c = 25.0;
  ac.cabin_ua_w_per_k = 120.0;
  ac.solar_gain_w = 400.0;
  ac.occupant_heat_w = 100.0;
  ac.fresh_air_kg_per_s = 0.03;
  ac.coil_air_c = 8.0;
  ac.cop_at_35c = 1.02;  // chosen on the even rows of the EPA SC03 table (docs/validation.md)
  ac.cop_per_k = 0.023;
  ac.min_cop = 0.5;
  ac.max_compressor_kw = 5.0;
  ac.blower_fan_w = 350.0;
  return ac;
}

double saturation_vapour_pressure_kpa(double temperature_c) {
  return 0.61094 * std::exp(17.625 * temperature_c / (temperature_c + 243.04));
}

double humidity_ratio(double temperature_c, double relative_humidity) {
  const double vapour_kpa = std::clamp(relative_humidity, 0.0, 1.0) * saturation_vapour_pressure_kpa(temperature_c);
  return kWaterToAirMolarMass * vapour_kpa / (kSeaLevelPressure_kpa - vapour_kpa);
}

AcLoad ac_load(const AirConditioningParams& ac, double ambient_c, double relative_humidity, AcMode mode) {
  AcLoad load;
  if (mode == AcMode::off || (mode == AcMode::automatic && ambient_c < ac.auto_on_ambient_c)) return load;
  const double above_set_k = ambient_c - ac.cabin_set_point_c;
  if (above_set_k <= 0.0) return load;
  // Sensible heat: through the body, from the sun and the driver, and the fresh air cooled to the cabin.
  const double sensible_w = ac.cabin_ua_w_per_k * above_set_k + ac.solar_gain_w + ac.occupant_heat_w +
                            ac.fresh_air_kg_per_s * kAirCp_j_per_kg_k * above_set_k;
  // Latent heat: the fresh air's water beyond what saturated air at the coil holds condenses.
  const double excess_water = humidity_ratio(ambient_c, relative_humidity) - humidity_ratio(ac.coil_air_c, 1.0);
  const double latent_w = ac.fresh_air_kg_per_s * std::max(0.0, excess_water) * kLatentHeat_j_per_kg;
  load.evaporator_w = sensible_w + latent_w;
  const double cop = std::max(ac.min_cop, ac.cop_at_35c - ac.cop_per_k * (ambient_c - 35.0));
  load.compressor_kw = std::min(ac.max_compressor_kw, load.evaporator_w / cop / 1000.0);
  load.electric_w = ac.blower_fan_w;
  return load;
}

ClimateConflict climate_conflict(AcMode mode, bool humidity_given, bool ambient_effect_given) {
  if (humidity_given && mode == AcMode::off) return ClimateConflict::humidity_without_ac;
  // Both would count the compressor: the stand-in in kW per K and the A/C's own load.
  if (ambient_effect_given && mode != AcMode::off) return ClimateConflict::ac_beside_ambient_effect;
  return ClimateConflict::none;
}

std::string_view climate_conflict_reason(ClimateConflict conflict) {
  switch (conflict) {
    case ClimateConflict::humidity_without_ac:
      return "takes effect only through the A/C, which is off";
    case ClimateConflict::ac_beside_ambient_effect:
      return "stands in for the A/C, which is modelled; both would count the compressor twice";
    case ClimateConflict::none:
      break;
  }
  return "";
}

}  // namespace lab2road
