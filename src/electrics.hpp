// Electrics and start-stop: the alternator feeds the electric consumers and keeps the battery at its
// balance state of charge; on overrun (fuel cut) it charges for free as hard as the battery takes
// (brake-energy recuperation); with the engine off, the battery feeds the consumers. Start-stop turns
// the engine off at standstill once the engine is warm and the activation time has passed.
#pragma once

namespace lab2road {

struct ElectricsParams {
  double electric_load_w = 300.0;
  double alternator_efficiency = 0.67;
  double alternator_max_power_w = 2000.0;
  double battery_capacity_wh = 70.0 * 12.0;
  // Charging power the battery takes (W): what bounds recuperation on overrun, not the alternator's
  // rating; a 12 V lead-acid battery near its balance charge takes a fraction of an ampere per Ah.
  double charge_acceptance_w = 0.25 * 70.0 * 14.0;
  double balance_soc = 0.80;
  double min_soc = 0.50;        // below it the engine does not stop
  double soc_gain_w = 10000.0;  // charging power per unit SOC below balance
  bool brake_energy_recuperation = true;
  bool start_stop = false;
  double start_stop_activation_s = 30.0;  // after the engine's first start
  double start_stop_min_coolant_c = 80.0;
};

// Electric power the alternator delivers (W, before its efficiency).
double alternator_power_w(const ElectricsParams& electrics, double soc, double load_w, bool engine_on, bool overrun);

// State of charge after dt with the alternator delivering `alternator_w` and consumers drawing `load_w`.
double next_soc(const ElectricsParams& electrics, double soc, double alternator_w, double load_w, double dt_s);

// May the engine stay off for this step?
bool start_stop_engine_off(const ElectricsParams& electrics, bool vehicle_stopped, double time_since_start_s,
                           double coolant_c, double soc);

}  // namespace lab2road
