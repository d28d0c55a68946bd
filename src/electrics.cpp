#include "electrics.hpp"

#include <algorithm>

namespace lab2road {

double alternator_power_w(const ElectricsParams& electrics, double soc, double load_w, bool engine_on, bool overrun) {
  if (!engine_on) return 0.0;
  // Charging is bounded by the alternator's rating and by what the battery takes. On overrun the
  // consumers are served for free as well: an extra load costs fuel only while the engine is fired.
  const double charge_limit_w =
      std::max(0.0, std::min(electrics.alternator_max_power_w - load_w, electrics.charge_acceptance_w));
  if (overrun && electrics.brake_energy_recuperation && soc < 1.0) return load_w + charge_limit_w;
  const double wanted_w = load_w + electrics.soc_gain_w * (electrics.balance_soc - soc);
  // The caps limit charging beyond the consumers, not the consumers themselves: a car's alternator is
  // sized for its consumers, and a load the battery served for free would leak energy from the balance.
  return std::clamp(wanted_w, 0.0, load_w + charge_limit_w);
}

double next_soc(const ElectricsParams& electrics, double soc, double alternator_w, double load_w, double dt_s) {
  const double delta = (alternator_w - load_w) * dt_s / (electrics.battery_capacity_wh * 3600.0);
  return std::clamp(soc + delta, 0.0, 1.0);
}

bool start_stop_engine_off(const ElectricsParams& electrics, bool vehicle_stopped, double time_since_start_s,
                           double coolant_c, double soc) {
  return electrics.start_stop && vehicle_stopped && time_since_start_s >= electrics.start_stop_activation_s &&
         coolant_c >= electrics.start_stop_min_coolant_c && soc > electrics.min_soc;
}

}  // namespace lab2road
