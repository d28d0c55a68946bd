#include "electric_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "road_load.hpp"
#include "test_vehicles.hpp"
#include "units.hpp"

namespace lab2road {
namespace {

constexpr double kRadius_m = 0.32;
constexpr double kLowVoltage_w = 300.0;
constexpr double kHighVoltage_w = 500.0;

// A compact electric car's road load (the EPA list's Bolt: 136 N, 0.04 N/(km/h), 0.037 N/(km/h)²).
RoadLoadParams bolt_road_load() { return {135.7, 0.042, 0.0369, 1758.0, 0.03}; }

struct Energies {
  double cells_j = 0, terminal_j = 0, battery_loss_j = 0, shaft_j = 0, machine_loss_j = 0, inverter_loss_j = 0;
  double auxiliary_j = 0, dcdc_loss_j = 0, wheel_j = 0, friction_j = 0, reduction_loss_j = 0, recuperated_j = 0;
  double soc = 0, distance_m = 0;
};

// Drives the flows over a cycle, summing every power over its step.
Energies drive_cycle(const ElectricDriveParams& drive, const char* name) {
  const TestProcedure procedure = test::cycle(name);  // held: the trip below refers into it
  const Trip& trip = procedure.segments.front().trip;
  const RoadLoadParams road = bolt_road_load();
  Energies e;
  e.soc = drive.initial_soc;
  for (std::size_t k = 0; k + 1 < trip.size(); ++k) {
    const double dt_s = trip.time_s[k + 1] - trip.time_s[k];
    const double v0 = kmh_to_mps(trip.speed_kmh[k]), v1 = kmh_to_mps(trip.speed_kmh[k + 1]);
    const double speed_mps = 0.5 * (v0 + v1);
    const double force_n = wheel_force_n(road, {}, speed_mps, (v1 - v0) / dt_s, 0.0, 1.0);
    const ElectricDriveFlow f =
        electric_drive_flow(drive, e.soc, force_n, speed_mps, kRadius_m, kLowVoltage_w, kHighVoltage_w, dt_s);
    e.distance_m += speed_mps * dt_s;
    e.cells_j += f.battery.chemical_w * dt_s;
    e.terminal_j += f.battery.terminal_w * dt_s;
    e.battery_loss_j += f.battery.loss_w * dt_s;
    e.shaft_j += f.shaft_w * dt_s;
    e.machine_loss_j += f.machine_loss_w * dt_s;
    e.inverter_loss_j += f.inverter_loss_w * dt_s;
    e.auxiliary_j += f.auxiliary_w * dt_s;
    e.dcdc_loss_j += f.dcdc_loss_w * dt_s;
    e.wheel_j += f.wheel_w * dt_s;
    e.friction_j += f.friction_brake_w * dt_s;
    e.reduction_loss_j += f.reduction_loss_w * dt_s;
    e.recuperated_j += std::max(0.0, -f.shaft_w) * dt_s;
    e.soc = next_battery_soc(drive.battery, e.soc, f.battery.chemical_w, dt_s);
  }
  return e;
}

TEST(ElectricDrive, BatteryEnergyOutIsMotorPlusConsumersPlusLosses) {
  for (const char* name : {"udds", "hwfet", "us06", "wltc3b"}) {
    const Energies e = drive_cycle(ElectricDriveParams{}, name);
    const double losses_j = e.machine_loss_j + e.inverter_loss_j + e.dcdc_loss_j + e.battery_loss_j;
    EXPECT_NEAR(e.cells_j, e.shaft_j + e.auxiliary_j + losses_j, 1e-9 * std::abs(e.cells_j)) << name;
    EXPECT_NEAR(e.cells_j, e.terminal_j + e.battery_loss_j, 1e-9 * std::abs(e.cells_j)) << name;
    // The wheel side: the shaft's energy is the wheels', the friction brakes' and the gear's.
    EXPECT_NEAR(e.shaft_j, e.wheel_j + e.friction_j + e.reduction_loss_j, 1e-9 * e.cells_j) << name;
    // And every loss is a loss.
    for (const double loss_j :
         {e.machine_loss_j, e.inverter_loss_j, e.dcdc_loss_j, e.battery_loss_j, e.friction_j, e.reduction_loss_j})
      EXPECT_GT(loss_j, 0.0) << name;
    // The state of charge fell by what the cells gave.
    const ElectricDriveParams drive;
    EXPECT_NEAR(drive.initial_soc - e.soc, e.cells_j / (drive.battery.capacity_kwh * 3.6e6), 1e-12) << name;
  }
}

TEST(ElectricDrive, RecuperationIsBoundedByTheMotorAndTheBattery) {
  ElectricDriveParams drive;
  const double speed_mps = 20.0, dt_s = 1.0;
  const double hard_braking_n = -1758.0 * 6.0;  // 6 m/s²: beyond what the motor takes
  ElectricDriveFlow f = electric_drive_flow(drive, 0.5, hard_braking_n, speed_mps, kRadius_m, 0.0, 0.0, dt_s);
  const double speed_radps = speed_mps / kRadius_m * drive.reduction_ratio;
  EXPECT_GE(f.machine_torque_nm, -torque_limit_nm(drive.machine, speed_radps) - 1e-9);
  EXPECT_GT(f.friction_brake_w, 0.0) << "the friction brakes take the rest";
  // A battery that takes little: the terminals take no more than it allows.
  drive.battery.max_charge_kw = 10.0;
  f = electric_drive_flow(drive, 0.5, hard_braking_n, speed_mps, kRadius_m, kLowVoltage_w, 0.0, dt_s);
  EXPECT_GE(f.battery.terminal_w, -10000.0 - 1e-6);
  EXPECT_LT(f.battery.terminal_w, -9000.0) << "and it takes what it can";
  // Full: nothing goes in.
  f = electric_drive_flow(drive, drive.battery.max_soc, hard_braking_n, speed_mps, kRadius_m, 0.0, 0.0, dt_s);
  EXPECT_GE(f.battery.terminal_w, -1e-6);
}

TEST(ElectricDrive, MoreRecuperationShareUsesLessEnergy) {
  double last_j = std::numeric_limits<double>::infinity();
  for (const double share : {0.0, 0.3, 0.6, 1.0}) {
    ElectricDriveParams drive;
    drive.regen_share = share;
    const Energies e = drive_cycle(drive, "udds");
    EXPECT_LT(e.cells_j, last_j) << share;
    last_j = e.cells_j;
  }
}

TEST(ElectricDrive, DrivingIsCutByTheMotorAndTheBattery) {
  ElectricDriveParams drive;
  const double climbing_n = 1758.0 * 4.0;  // 4 m/s² at 30 m/s: far beyond 150 kW
  ElectricDriveFlow f = electric_drive_flow(drive, 0.5, climbing_n, 30.0, kRadius_m, kLowVoltage_w, 0.0, 1.0);
  EXPECT_TRUE(f.power_limited);
  EXPECT_LE(f.shaft_w, 1000.0 * drive.machine.rated_power_kw * (1.0 + 1e-12));
  drive.battery.max_discharge_kw = 30.0;
  f = electric_drive_flow(drive, 0.5, climbing_n, 30.0, kRadius_m, kLowVoltage_w, 0.0, 1.0);
  EXPECT_TRUE(f.power_limited);
  EXPECT_NEAR(f.battery.terminal_w, 30000.0, 1e-6);
  // An empty battery still feeds the consumers but drives nothing.
  f = electric_drive_flow(drive, drive.battery.min_soc, climbing_n, 30.0, kRadius_m, kLowVoltage_w, 0.0, 1.0);
  EXPECT_LE(f.shaft_w, 0.0);
}

TEST(ElectricDrive, AtRestOnlyTheConsumersDraw) {
  const ElectricDriveParams drive;
  const ElectricDriveFlow f =
      electric_drive_flow(drive, 0.5, 500.0, 0.0, kRadius_m, kLowVoltage_w, kHighVoltage_w, 1.0);
  EXPECT_EQ(f.shaft_w, 0.0);
  EXPECT_NEAR(f.battery.terminal_w, kLowVoltage_w / drive.electronics.dcdc_efficiency + kHighVoltage_w, 1e-9);
}

TEST(ElectricDrive, TheCityCycleCostsLessPerKmThanTheHighway) {
  // Over the UDDS the road load's drag is small and recuperation returns part of the braking: an
  // electric car of such a road load uses less per km there than over the HWFET (41 of the EPA 2022
  // list's 58 electric configurations do; the heavy, fast ones with high power do not).
  const ElectricDriveParams drive;
  const Energies udds = drive_cycle(drive, "udds"), hwfet = drive_cycle(drive, "hwfet");
  EXPECT_LT(udds.cells_j / udds.distance_m, hwfet.cells_j / hwfet.distance_m);
  EXPECT_GT(udds.recuperated_j / udds.shaft_j, 0.1) << "a city cycle recuperates a good share";
}

}  // namespace
}  // namespace lab2road
