#include "cabin_climate.hpp"

#include <algorithm>

#include "units.hpp"

namespace lab2road {

double heat_pump_cop(const CabinClimateParams& climate, double ambient_c) {
  const double hot_k = climate.condenser_c + kZeroCelsius_k;
  const double cold_k = ambient_c - climate.evaporator_below_ambient_k + kZeroCelsius_k;
  if (cold_k >= hot_k) return climate.max_heat_pump_cop;
  const double cop = climate.heat_pump_carnot_share * hot_k / (hot_k - cold_k);
  return std::clamp(cop, climate.resistive_efficiency, climate.max_heat_pump_cop);
}

double cabin_heat_demand_w(const CabinClimateParams& climate, const ThermalParams& thermal, double ambient_c) {
  ThermalParams cabin = thermal;  // its set point, with the electric car's losses and gains
  cabin.cabin_loss_w_per_k = climate.cabin_loss_w_per_k;
  cabin.cabin_heat_gains_w = climate.cabin_heat_gains_w;
  return heater_demand_w(cabin, ambient_c);
}

CabinClimateLoad cabin_climate_load(const CabinClimateParams& climate, const ThermalParams& thermal, const AcLoad& ac,
                                    double ambient_c) {
  CabinClimateLoad load;
  const double heat_w = cabin_heat_demand_w(climate, thermal, ambient_c);
  if (heat_w > 0.0) {
    const double cop =
        climate.heating == CabinHeating::heat_pump ? heat_pump_cop(climate, ambient_c) : climate.resistive_efficiency;
    load.heating_w = heat_w / cop + thermal.heater_blower_w_per_kw * heat_w / 1000.0;
  }
  load.cooling_w = 1000.0 * ac.compressor_kw / climate.compressor_motor_efficiency + ac.electric_w;
  return load;
}

}  // namespace lab2road
