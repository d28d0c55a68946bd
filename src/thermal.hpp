// Thermal: the engine's coolant temperature from a heat balance. A share of the fuel power heats the
// engine's thermal mass; heat leaves to the ambient through the block (more with vehicle speed) and,
// once the thermostat opens, through the radiator, which holds the coolant at the thermostat
// temperature while its capacity lasts.
#pragma once

namespace lab2road {

struct ThermalParams {
  double heat_capacity_j_per_k = 0.0;       // ≈ 530 J/kg/K × engine mass
  double heat_to_coolant_share = 0.35;      // share of fuel power that heats the engine
  double block_loss_w_per_k = 15.0;         // to ambient, thermostat closed, at rest
  double block_loss_w_per_k_per_mps = 1.8;  // extra with air flow
  double radiator_w_per_k = 400.0;          // radiator capacity at rest (fan), thermostat open
  double radiator_w_per_k_per_mps = 40.0;   // extra with ram air
  double thermostat_c = 85.0;
};

// Engine mass ≈ (0.4208·P_rated[kW] + 60 kg)·(1.1 diesel); heat capacity 530 J/kg/K of it.
ThermalParams generic_thermal(double rated_power_kw, bool diesel);

// Coolant temperature after dt with the engine running. The block loss is integrated implicitly, so
// any step length is stable.
double next_coolant_c(const ThermalParams& thermal, double coolant_c, double fuel_power_w, double ambient_c,
                      double speed_mps, double dt_s);

// Cooling of a parked car with the engine off (a soak), exact exponential decay.
double soak_coolant_c(const ThermalParams& thermal, double coolant_c, double ambient_c, double duration_s);

}  // namespace lab2road
