#include "battery.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lab2road {
namespace {

constexpr BatteryChemistry kChemistries[] = {BatteryChemistry::nmc, BatteryChemistry::nca, BatteryChemistry::lfp};

TEST(Battery, OpenCircuitVoltageRisesWithChargeAndIsNominalAtHalf) {
  for (const BatteryChemistry chemistry : kChemistries) {
    BatteryParams battery;
    battery.chemistry = chemistry;
    EXPECT_NEAR(open_circuit_voltage_v(battery, 0.5), battery.nominal_voltage_v, 1e-9);
    for (double soc = 0.0; soc < 1.0; soc += 0.01) {
      EXPECT_LT(open_circuit_voltage_v(battery, soc), open_circuit_voltage_v(battery, soc + 0.01))
          << to_string(chemistry) << " at " << soc;
    }
    // A lithium-ion cell lies between 2.5 and 4.3 V over its window.
    EXPECT_GT(cell_open_circuit_voltage_v(chemistry, 0.0), 2.5);
    EXPECT_LT(cell_open_circuit_voltage_v(chemistry, 1.0), 4.3);
  }
}

TEST(Battery, LfpIsFlatterThanNmcInTheMiddle) {
  const double lfp =
      cell_open_circuit_voltage_v(BatteryChemistry::lfp, 0.9) - cell_open_circuit_voltage_v(BatteryChemistry::lfp, 0.1);
  const double nmc =
      cell_open_circuit_voltage_v(BatteryChemistry::nmc, 0.9) - cell_open_circuit_voltage_v(BatteryChemistry::nmc, 0.1);
  EXPECT_LT(lfp, 0.5 * nmc);
}

TEST(Battery, CellsGiveTheTerminalsPowerPlusTheHeatExactly) {
  const BatteryParams battery;
  for (const double terminal_w : {-80000.0, -5000.0, -1.0, 0.0, 1.0, 300.0, 20000.0, 150000.0}) {
    for (const double soc : {0.1, 0.5, 0.95}) {
      const BatteryFlow flow = battery_flow(battery, soc, terminal_w);
      EXPECT_EQ(flow.terminal_w, terminal_w);
      EXPECT_NEAR(flow.chemical_w, flow.terminal_w + flow.loss_w, 1e-9 * (1.0 + std::abs(terminal_w)));
      // The circuit's own equation: the cells' power is V_oc·I, the heat I²R.
      EXPECT_NEAR(flow.chemical_w, open_circuit_voltage_v(battery, soc) * flow.current_a,
                  1e-9 * (1.0 + std::abs(terminal_w)));
      EXPECT_NEAR(flow.loss_w, flow.current_a * flow.current_a * battery.resistance_ohm, 1e-9 * (1.0 + flow.loss_w));
      EXPECT_GE(flow.loss_w, 0.0);
      EXPECT_EQ(flow.current_a > 0.0, terminal_w > 0.0);
    }
  }
}

TEST(Battery, HeatGrowsWithPowerBothWays) {
  const BatteryParams battery;
  double last_loss_w = 0.0;
  for (double power_w = 1000.0; power_w <= 150000.0; power_w += 1000.0) {
    const double loss_w = battery_flow(battery, 0.5, power_w).loss_w;
    EXPECT_GT(loss_w, last_loss_w);
    EXPECT_GT(battery_flow(battery, 0.5, -power_w).loss_w, 0.0);
    last_loss_w = loss_w;
  }
  // Charging, the cells store less than the terminals take.
  EXPECT_GT(battery_flow(battery, 0.5, -50000.0).chemical_w, -50000.0);
}

TEST(Battery, DischargeStaysWithinRatingEnergyAndMatchedLoad) {
  BatteryParams battery;
  const double dt_s = 1.0;
  EXPECT_DOUBLE_EQ(max_terminal_discharge_w(battery, 0.5, dt_s), 1000.0 * battery.max_discharge_kw);
  EXPECT_EQ(max_terminal_discharge_w(battery, battery.min_soc, dt_s), 0.0);
  // Nearly empty: the step cannot take more than is left above min_soc.
  const double soc = battery.min_soc + 1e-6;
  const double limit_w = max_terminal_discharge_w(battery, soc, dt_s);
  const BatteryFlow flow = battery_flow(battery, soc, limit_w);
  EXPECT_GE(next_battery_soc(battery, soc, flow.chemical_w, dt_s), battery.min_soc - 1e-12);
  // A tiny pack with a high resistance: no more than V²/(4R) at the terminals.
  battery.resistance_ohm = 2.0;
  const double v = open_circuit_voltage_v(battery, 0.5);
  EXPECT_LE(max_terminal_discharge_w(battery, 0.5, dt_s), v * v / 8.0 + 1e-6);
}

TEST(Battery, ChargePowerTapersToNothingAtFull) {
  const BatteryParams battery;
  const double dt_s = 1.0;
  EXPECT_DOUBLE_EQ(max_terminal_charge_w(battery, 0.5, dt_s), 1000.0 * battery.max_charge_kw);
  double last_w = max_terminal_charge_w(battery, battery.charge_taper_soc, dt_s);
  for (double soc = battery.charge_taper_soc + 0.01; soc <= battery.max_soc; soc += 0.01) {
    const double charge_w = max_terminal_charge_w(battery, soc, dt_s);
    EXPECT_LT(charge_w, last_w) << soc;
    last_w = charge_w;
  }
  EXPECT_EQ(max_terminal_charge_w(battery, battery.max_soc, dt_s), 0.0);
}

TEST(Battery, StateOfChargeCountsTheCellsEnergy) {
  const BatteryParams battery;
  // A tenth of the capacity out of the cells is a tenth of the state of charge, whatever the step.
  const double tenth_wh = 100.0 * battery.capacity_kwh;
  EXPECT_NEAR(next_battery_soc(battery, 0.8, tenth_wh * 3.6, 1000.0), 0.7, 1e-12);
  EXPECT_NEAR(next_battery_soc(battery, 0.8, tenth_wh * 3600.0, 1.0), 0.7, 1e-12);
  EXPECT_NEAR(next_battery_soc(battery, 0.5, -tenth_wh * 3600.0, 1.0), 0.6, 1e-12);
}

TEST(Battery, GenericResistanceScalesWithVoltageSquaredOverEnergy) {
  const double base = generic_pack_resistance_ohm(BatteryChemistry::nmc, 60.0, 360.0);
  EXPECT_GT(base, 0.02);  // automotive packs: tens to about a hundred milliohms
  EXPECT_LT(base, 0.2);
  EXPECT_NEAR(generic_pack_resistance_ohm(BatteryChemistry::nmc, 120.0, 360.0), base / 2.0, 1e-12);
  EXPECT_NEAR(generic_pack_resistance_ohm(BatteryChemistry::nmc, 60.0, 720.0), base * 4.0, 1e-12);
}

TEST(Battery, ChemistryNamesRoundTrip) {
  for (const BatteryChemistry chemistry : kChemistries) {
    EXPECT_EQ(chemistry_from_name(to_string(chemistry)), chemistry);
  }
  EXPECT_FALSE(chemistry_from_name("lead_acid"));
}

}  // namespace
}  // namespace lab2road
