#include "charger.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

TEST(Charger, TheWallGivesMoreThanTheCellsStore) {
  const ChargerParams charger;
  const BatteryParams battery;
  for (const double soc : {0.1, 0.5, 0.9}) {
    const double factor = wall_energy_per_cell_energy(charger, battery, soc);
    // Above the charger's loss alone (the battery heats too), within 2 % of it at a wall box's power.
    EXPECT_GT(factor, 1.0 / charger.efficiency);
    EXPECT_LT(factor, 1.0 / charger.efficiency * 1.02);
  }
}

TEST(Charger, FasterChargingLosesMoreInTheBattery) {
  ChargerParams slow, fast;
  slow.power_kw = 3.7;
  fast.power_kw = 50.0;
  const BatteryParams battery;
  EXPECT_GT(wall_energy_per_cell_energy(fast, battery, 0.5), wall_energy_per_cell_energy(slow, battery, 0.5));
}

TEST(Charger, ALosslessChargerAndBatteryGiveTheCellsEnergy) {
  ChargerParams charger;
  charger.efficiency = 1.0;
  BatteryParams battery;
  battery.resistance_ohm = 1e-12;
  EXPECT_NEAR(wall_energy_per_cell_energy(charger, battery, 0.5), 1.0, 1e-9);
}

}  // namespace
}  // namespace lab2road
