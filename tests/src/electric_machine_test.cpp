#include "electric_machine.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lab2road {
namespace {

TEST(ElectricMachine, TorqueLimitIsPeakBelowBaseAndRatedPowerAbove) {
  const ElectricMachineParams machine;
  const double base_radps = base_speed_radps(machine);
  EXPECT_DOUBLE_EQ(torque_limit_nm(machine, 0.5 * base_radps), machine.peak_torque_nm);
  EXPECT_NEAR(torque_limit_nm(machine, base_radps), machine.peak_torque_nm, 1e-9);
  for (const double factor : {1.5, 2.0, 3.0}) {
    EXPECT_NEAR(torque_limit_nm(machine, factor * base_radps) * factor * base_radps, 1000.0 * machine.rated_power_kw,
                1e-6);
  }
}

TEST(ElectricMachine, EfficiencyIsInTheRangeOfPublishedMaps) {
  const ElectricMachineParams machine;
  const double base_radps = base_speed_radps(machine);
  // Peak near 95 %, the rated point above 90 %, light load below the peak: published maps of
  // permanent-magnet traction motors peak at 94–97 %.
  double best = 0.0;
  for (double t = 0.05; t <= 1.0; t += 0.05) {
    for (double w = 0.1; w <= 3.0; w += 0.1) {
      const double torque_nm = t * torque_limit_nm(machine, w * base_radps);
      best = std::max(best, machine_efficiency(machine, torque_nm, w * base_radps));
    }
  }
  EXPECT_GT(best, 0.94);
  EXPECT_LT(best, 0.975);
  EXPECT_GT(machine_efficiency(machine, machine.peak_torque_nm, base_radps), 0.90);
  EXPECT_LT(machine_efficiency(machine, 0.02 * machine.peak_torque_nm, 0.3 * base_radps), best - 0.03);
}

TEST(ElectricMachine, EfficiencyRisesWithTorqueAtLightLoad) {
  const ElectricMachineParams machine;
  const double speed_radps = 0.6 * base_speed_radps(machine);
  double last = 0.0;
  for (double t = 0.01; t <= 0.2; t += 0.01) {
    const double efficiency = machine_efficiency(machine, t * machine.peak_torque_nm, speed_radps);
    EXPECT_GT(efficiency, last) << t;
    last = efficiency;
  }
}

TEST(ElectricMachine, GeneratingHarderThanItsLimitGivesLessPower) {
  const ElectricMachineParams machine;
  for (const double speed_radps : {20.0, 50.0, 300.0}) {
    const double limit_nm = generating_torque_limit_nm(machine, speed_radps);
    EXPECT_LE(limit_nm, torque_limit_nm(machine, speed_radps));
    // The electric power given back is greatest at the limit (most negative electric power).
    const double at_limit_w = machine_electric_w(machine, -limit_nm, speed_radps);
    EXPECT_LE(at_limit_w, machine_electric_w(machine, -0.9 * limit_nm, speed_radps));
    if (limit_nm < torque_limit_nm(machine, speed_radps)) {
      EXPECT_LE(at_limit_w, machine_electric_w(machine, -1.1 * limit_nm, speed_radps));
    }
  }
}

TEST(ElectricMachine, LossesGrowWithTorqueAndSpeedAndTheScale) {
  ElectricMachineParams machine;
  const double base_radps = base_speed_radps(machine);
  EXPECT_GT(machine_loss_w(machine, 200.0, base_radps), machine_loss_w(machine, 100.0, base_radps));
  EXPECT_DOUBLE_EQ(machine_loss_w(machine, -200.0, base_radps), machine_loss_w(machine, 200.0, base_radps));
  EXPECT_GT(machine_loss_w(machine, 100.0, base_radps), machine_loss_w(machine, 100.0, 0.5 * base_radps));
  const double loss_w = machine_loss_w(machine, 100.0, base_radps);
  machine.loss_scale = 1.2;
  EXPECT_NEAR(machine_loss_w(machine, 100.0, base_radps), 1.2 * loss_w, 1e-9);
}

TEST(ElectricMachine, ElectricPowerIsShaftPlusLossesAndGeneratingGivesBackLess) {
  const ElectricMachineParams machine;
  const double speed_radps = base_speed_radps(machine);
  for (const double torque_nm : {-300.0, -50.0, 50.0, 300.0}) {
    const double shaft_w = torque_nm * speed_radps;
    const double electric_w = machine_electric_w(machine, torque_nm, speed_radps);
    EXPECT_NEAR(electric_w - shaft_w, machine_loss_w(machine, torque_nm, speed_radps), 1e-9 * std::abs(shaft_w));
    EXPECT_GT(electric_w, shaft_w);
  }
}

TEST(ElectricMachine, TorqueForElectricPowerInvertsTheMap) {
  const ElectricMachineParams machine;
  for (const double speed_radps : {50.0, 300.0, 900.0}) {
    const double limit_nm = torque_limit_nm(machine, speed_radps);
    for (const double share : {-1.0, -0.5, -0.05, 0.0, 0.05, 0.5, 1.0}) {
      const double torque_nm = share * limit_nm;
      const double electric_w = machine_electric_w(machine, torque_nm, speed_radps);
      const double found_nm = machine_torque_for_electric_nm(machine, electric_w, speed_radps);
      // The same electric power; the same torque where the power is monotone in it (beyond the
      // generating limit, a smaller braking torque gives as much).
      EXPECT_NEAR(machine_electric_w(machine, found_nm, speed_radps), electric_w,
                  1e-9 * 1000.0 * machine.rated_power_kw);
      if (torque_nm >= -generating_torque_limit_nm(machine, speed_radps)) {
        EXPECT_NEAR(found_nm, torque_nm, 1e-9 * limit_nm) << speed_radps << " " << share;
      } else {
        EXPECT_GT(found_nm, torque_nm) << speed_radps << " " << share;
      }
    }
  }
  // Less electric power than the spinning losses: the machine must brake to give it.
  EXPECT_LT(machine_torque_for_electric_nm(machine, 0.0, 300.0), 0.0);
  EXPECT_EQ(machine_torque_for_electric_nm(machine, 1000.0, 0.0), 0.0);
}

// The constant part (the inverter's switching, a wound rotor's excitation): the loss at zero torque
// and at rest is it, per machine, and it adds the same at every point.
TEST(ElectricMachine, TheConstantLossIsTheZeroTorqueLossAtRest) {
  ElectricMachineParams machine;
  const double base_radps = base_speed_radps(machine);
  const double without_w = machine_loss_w(machine, 100.0, base_radps);
  machine.constant_loss_kw = 0.3;
  EXPECT_NEAR(machine_loss_w(machine, 0.0, 0.0), 300.0, 1e-9);
  EXPECT_NEAR(machine_loss_w(machine, 100.0, base_radps) - without_w, 300.0, 1e-9);
  machine.machine_count = 2;
  EXPECT_NEAR(machine_loss_w(machine, 0.0, 0.0), 600.0, 1e-9);
}

// The losses are monotone in |torque| and speed, and bounded: at the rated point they stay below a
// fifth of the rated power, one machine or two.
TEST(ElectricMachine, LossesAreMonotoneAndBoundedWithTheConstantPart) {
  for (const int count : {1, 2}) {
    ElectricMachineParams machine;
    machine.constant_loss_kw = 0.4;
    machine.machine_count = count;
    const double base_radps = base_speed_radps(machine);
    double last_w = 0.0;
    for (double w = 0.0; w <= 3.0; w += 0.25) {
      const double loss_w = machine_loss_w(machine, 50.0, w * base_radps);
      EXPECT_GT(loss_w, last_w) << w;
      last_w = loss_w;
    }
    last_w = 0.0;
    for (double t = 0.0; t <= 1.0; t += 0.1) {
      const double loss_w = machine_loss_w(machine, t * machine.peak_torque_nm, base_radps);
      EXPECT_GT(loss_w, last_w) << t;
      last_w = loss_w;
    }
    EXPECT_LT(machine_loss_w(machine, machine.peak_torque_nm, base_radps), 200.0 * machine.rated_power_kw);
  }
}

// Two machines of half the power each (an AWD car's), their torque-free losses each those of a half
// as large machine (less than in proportion to the power, as the generic values grow): the copper
// loss is the same, so at light load the pair costs more than one machine, and the inverse still
// holds.
TEST(ElectricMachine, TwoHalvesCostMoreThanOneMachineAtLightLoad) {
  ElectricMachineParams one;
  one.constant_loss_kw = 0.3;
  one.spin_loss_kw = 0.2;
  ElectricMachineParams two = one;
  two.machine_count = 2;
  two.constant_loss_kw = 0.3 * std::pow(0.5, 0.5);
  two.spin_loss_kw = 0.2 * std::pow(0.5, 0.5);
  const double speed_radps = 0.5 * base_speed_radps(one);
  for (const double torque_nm : {5.0, 20.0, 60.0}) {
    EXPECT_GT(machine_loss_w(two, torque_nm, speed_radps), machine_loss_w(one, torque_nm, speed_radps)) << torque_nm;
    EXPECT_LT(machine_efficiency(two, torque_nm, speed_radps), machine_efficiency(one, torque_nm, speed_radps));
  }
  EXPECT_NEAR(machine_loss_w(two, 300.0, speed_radps) - machine_loss_w(two, 0.0, speed_radps),
              machine_loss_w(one, 300.0, speed_radps) - machine_loss_w(one, 0.0, speed_radps), 1e-9);
  const double electric_w = machine_electric_w(two, 120.0, speed_radps);
  EXPECT_NEAR(machine_torque_for_electric_nm(two, electric_w, speed_radps), 120.0, 1e-9);
}

}  // namespace
}  // namespace lab2road
