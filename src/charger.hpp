// The on-board charger, for the energy counted at the wall: what the grid gives to restore the
// energy a trip took out of the cells. Between the socket and the cells the charger loses a fraction
// (AC to DC, its own fans and pumps, the car's electronics awake while charging), and the battery
// its I²·R at the charging current: E_wall = E_cells / (η_charger · η_battery(P_charge)). The EPA's
// electric test results are such recharge energies (SAE J1634).
#pragma once

#include "battery.hpp"

namespace lab2road {

struct ChargerParams {
  double efficiency = 0.88;  // fraction, socket to the battery's terminals
  double power_kw = 7.2;     // at the socket: a level-2 wall box, as the EPA's tests charge
};

// Energy at the wall per energy stored in the cells (≥ 1), charging at the charger's power at soc.
double wall_energy_per_cell_energy(const ChargerParams& charger, const BatteryParams& battery, double soc);

}  // namespace lab2road
