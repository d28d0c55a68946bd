#include "battery_thermal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lab2road {
namespace {

BatteryThermalParams pack() { return generic_battery_thermal(60.0); }

TEST(BatteryThermal, TheLabAndWarmerLeaveThePackAsRated) {
  const BatteryThermalParams thermal = pack();
  BatteryParams battery;
  for (double cell_c : {23.0, 30.0, 45.0}) {
    const BatteryParams at = battery_at_temperature(battery, thermal, cell_c);
    EXPECT_EQ(at.resistance_ohm, battery.resistance_ohm) << cell_c;
    EXPECT_EQ(at.max_charge_kw, battery.max_charge_kw) << cell_c;
    EXPECT_EQ(at.max_discharge_kw, battery.max_discharge_kw) << cell_c;
    EXPECT_EQ(battery_heater_w(thermal, cell_c), 0.0) << cell_c;
  }
}

TEST(BatteryThermal, ColderCellsHaveMoreResistanceAndLessPower) {
  const BatteryThermalParams thermal = pack();
  double previous_factor = 1.0, previous_charge = 1.0, previous_discharge = 1.0;
  for (double cell_c : {20.0, 10.0, 0.0, -7.0, -15.0, -25.0, -40.0}) {
    const double factor = cold_resistance_factor(thermal, cell_c);
    EXPECT_GT(factor, previous_factor) << cell_c;
    EXPECT_LE(factor, thermal.max_resistance_factor) << cell_c;
    EXPECT_LE(cold_charge_share(thermal, cell_c), previous_charge) << cell_c;
    EXPECT_LE(cold_discharge_share(thermal, cell_c), previous_discharge) << cell_c;
    EXPECT_GE(cold_discharge_share(thermal, cell_c), thermal.discharge_min_share) << cell_c;
    previous_factor = factor;
    previous_charge = cold_charge_share(thermal, cell_c);
    previous_discharge = cold_discharge_share(thermal, cell_c);
  }
  // Published cell data (docs/model.md): about ×2–2.5 at 0 °C and ×3–4 at −10 °C of the resistance at 25 °C.
  EXPECT_GT(cold_resistance_factor(thermal, 0.0), 2.0);
  EXPECT_LT(cold_resistance_factor(thermal, 0.0), 2.5);
  EXPECT_GT(cold_resistance_factor(thermal, -10.0), 3.0);
  EXPECT_LT(cold_resistance_factor(thermal, -10.0), 4.0);
  // Regenerative braking is cut well before the discharge power is.
  EXPECT_LT(cold_charge_share(thermal, -7.0), 0.5);
  EXPECT_GT(cold_discharge_share(thermal, -7.0), 0.8);
}

TEST(BatteryThermal, TheHeaterRunsOnlyBelowItsThreshold) {
  const BatteryThermalParams thermal = pack();
  EXPECT_EQ(battery_heater_w(thermal, thermal.heater_on_below_c + 0.1), 0.0);
  EXPECT_EQ(battery_heater_w(thermal, thermal.heater_on_below_c - 0.1), thermal.heater_w);
}

// The heat balance: what the pack stored is what came in less what left through its insulation,
// and the result does not depend on the step length.
TEST(BatteryThermal, ThePackStoresWhatItIsGivenLessItsLossAnyStep) {
  const BatteryThermalParams thermal = pack();
  const double ambient_c = -15.0, heat_w = 3000.0;
  for (double dt_s : {0.1, 1.0, 10.0}) {
    double cell_c = ambient_c, lost_j = 0.0;
    for (double t = 0.0; t < 1800.0 - 1e-9; t += dt_s) {
      const double next_c = next_battery_c(thermal, cell_c, heat_w, ambient_c, dt_s);
      lost_j += thermal.loss_w_per_k * (next_c - ambient_c) * dt_s;  // implicit: at the step's end
      cell_c = next_c;
    }
    const double stored_j = thermal.heat_capacity_j_per_k * (cell_c - ambient_c);
    EXPECT_NEAR(stored_j, heat_w * 1800.0 - lost_j, 1e-9 * heat_w * 1800.0) << dt_s;
    // Without loss 3 kW for half an hour would warm 60 kWh of pack (430 kg) by 12.6 K; the insulation
    // keeps a little of that.
    EXPECT_GT(cell_c - ambient_c, 11.0) << dt_s;
    EXPECT_LT(cell_c - ambient_c, 12.6) << dt_s;
  }
  // Left alone the pack cools toward the ambient and never past it.
  double cell_c = 20.0;
  for (int k = 0; k < 1000; ++k) cell_c = next_battery_c(thermal, cell_c, 0.0, ambient_c, 3600.0);
  EXPECT_GT(cell_c, ambient_c - 1e-9);
  EXPECT_LT(cell_c, ambient_c + 0.01);
}

}  // namespace
}  // namespace lab2road
