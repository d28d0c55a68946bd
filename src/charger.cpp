#include "charger.hpp"

namespace lab2road {

double wall_energy_per_cell_energy(const ChargerParams& charger, const BatteryParams& battery, double soc) {
  const double wall_w = 1000.0 * charger.power_kw;
  const double terminal_w = wall_w * charger.efficiency;
  // Charging: the terminals take terminal_w, the cells store terminal_w less I²R.
  const BatteryFlow flow = battery_flow(battery, soc, -terminal_w);
  return wall_w / -flow.chemical_w;
}

}  // namespace lab2road
