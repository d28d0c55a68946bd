// Thermal: the engine's coolant temperature from a heat balance. A share of the fuel power heats the
// engine's thermal mass; heat leaves to the ambient through the block (more with vehicle speed) and,
// once the thermostat opens, through the radiator, which holds the coolant at the thermostat
// temperature while its capacity lasts. In the cold the cabin heater takes heat from the coolant as
// well: its core passes heat in proportion to the coolant's rise over the ambient air, up to what the
// cabin asks, so a winter warm-up is longer.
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
  // The cabin heater (generic, not fitted: a lab warm-up at 23 °C does not use it). The cabin asks
  // cabin_loss_w_per_k·(set point − ambient) less its heat gains (occupants, sun, the engine bay);
  // the core gives at most heater_core_w_per_k·(coolant − ambient). Values in docs/model.md, *Winter*.
  double cabin_set_point_c = 22.0;
  double cabin_loss_w_per_k = 150.0;     // ventilation air and the body's conduction
  double cabin_heat_gains_w = 1200.0;    // no heating above 22 − 1200/150 = 14 °C
  double heater_core_w_per_k = 60.0;     // ≈ effectiveness 0.75 × 0.08 kg/s of air × 1005 J/kg/K
  double heater_blower_w_per_kw = 60.0;  // the blower's electric load per kW of heat asked
};

// The heat the cabin asks of the heater at an ambient temperature (W): 0 in mild weather.
double heater_demand_w(const ThermalParams& thermal, double ambient_c);

// Engine mass ≈ (0.4208·P_rated[kW] + 60 kg)·(1.1 diesel); heat capacity 530 J/kg/K of it.
ThermalParams generic_thermal(double rated_power_kw, bool diesel);

// Coolant temperature after dt with the engine running, the heater drawing its share. The block loss
// and the heater are integrated implicitly, so any step length is stable.
double next_coolant_c(const ThermalParams& thermal, double coolant_c, double fuel_power_w, double ambient_c,
                      double speed_mps, double dt_s);

// Cooling of a parked car with the engine off (a soak), exact exponential decay.
double soak_coolant_c(const ThermalParams& thermal, double coolant_c, double ambient_c, double duration_s);

}  // namespace lab2road
