#include "thermal.hpp"

#include <algorithm>
#include <cmath>

namespace lab2road {

ThermalParams generic_thermal(double rated_power_kw, bool diesel) {
  ThermalParams thermal;
  const double engine_mass_kg = (0.4208 * rated_power_kw + 60.0) * (diesel ? 1.1 : 1.0);
  thermal.heat_capacity_j_per_k = 530.0 * engine_mass_kg;
  return thermal;
}

double heater_demand_w(const ThermalParams& thermal, double ambient_c) {
  return std::max(0.0,
                  thermal.cabin_loss_w_per_k * (thermal.cabin_set_point_c - ambient_c) - thermal.cabin_heat_gains_w);
}

double next_coolant_c(const ThermalParams& thermal, double coolant_c, double fuel_power_w, double ambient_c,
                      double speed_mps, double dt_s) {
  const double block_w_per_k = thermal.block_loss_w_per_k + thermal.block_loss_w_per_k_per_mps * speed_mps;
  const double heat_in_w = thermal.heat_to_coolant_share * fuel_power_w;
  const double dt_over_c = dt_s / thermal.heat_capacity_j_per_k;
  // The heater core as one more conductance to the ambient air while it gives less than the cabin asks;
  // once it could give more, the cabin takes only what it asks (a constant draw).
  const double demand_w = heater_demand_w(thermal, ambient_c);
  const double core_w_per_k = demand_w > 0.0 ? thermal.heater_core_w_per_k : 0.0;
  const double loss_w_per_k = block_w_per_k + core_w_per_k;
  double next_c = (coolant_c + dt_over_c * (heat_in_w + loss_w_per_k * ambient_c)) / (1.0 + dt_over_c * loss_w_per_k);
  if (core_w_per_k * (next_c - ambient_c) > demand_w) {
    next_c = (coolant_c + dt_over_c * (heat_in_w - demand_w + block_w_per_k * ambient_c)) /
             (1.0 + dt_over_c * block_w_per_k);
  }
  if (next_c > thermal.thermostat_c) {
    // The open thermostat sends the excess heat to the radiator, up to its capacity.
    const double radiator_w_per_k = thermal.radiator_w_per_k + thermal.radiator_w_per_k_per_mps * speed_mps;
    const double removable_j = radiator_w_per_k * std::max(0.0, thermal.thermostat_c - ambient_c) * dt_s;
    const double excess_j = (next_c - thermal.thermostat_c) * thermal.heat_capacity_j_per_k;
    next_c = thermal.thermostat_c + std::max(0.0, excess_j - removable_j) / thermal.heat_capacity_j_per_k;
  }
  return next_c;
}

double soak_coolant_c(const ThermalParams& thermal, double coolant_c, double ambient_c, double duration_s) {
  const double rate_per_s = thermal.block_loss_w_per_k / thermal.heat_capacity_j_per_k;
  return ambient_c + (coolant_c - ambient_c) * std::exp(-rate_per_s * duration_s);
}

}  // namespace lab2road
