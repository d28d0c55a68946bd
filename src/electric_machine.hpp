// A traction motor (permanent-magnet synchronous, as in nearly every battery-electric car) as a loss
// model scaled to its rated power and peak torque: the generic efficiency map. Below the base speed
// (rated power over peak torque) it gives its peak torque, above it its rated power (field
// weakening). Its losses are copper losses ∝ torque², iron losses ∝ speed with windage and friction
// ∝ speed², which together are the spinning loss P_spin at the base speed, and a constant part P_0
// while it is energised (the inverter's switching and gate drive, a wound rotor's excitation), per
// machine: P_loss = s·(c_cu·P_rated·(T/T_peak)² + n·(P_0 + P_spin·(⅔·ω/ω_base + ⅓·(ω/ω_base)²))).
// With c_cu = 0.07, P_0 = 0 and P_spin = 0.75 % of the rated power the peak efficiency is near 95 % at
// 40 % torque and base speed, 93 % at the rated point and below 90 % at light load, as published maps
// of such motors show; s scales the whole map. n machines (one per driven axle) of a share of the
// rated power each, sharing the torque equally, have the copper loss of one (each has n times its
// share's coefficient, (T/n)² of the torque) and n times the torque-free losses: the struct is the
// drive's machines together. Motoring, the electric side gives the shaft power plus the losses;
// generating, it gets the shaft power less them.
#pragma once

#include <algorithm>
#include <cmath>

namespace lab2road {

struct ElectricMachineParams {
  double rated_power_kw = 150.0;  // peak power at the shaft, all machines together
  double peak_torque_nm = 340.0;  // all machines together
  double max_speed_rpm = 14000.0;
  double spin_loss_kw = 1.125;    // P_spin per machine: iron, windage and friction at the base speed (0.75 % of rated)
  double constant_loss_kw = 0.0;  // P_0 per machine: speed- and torque-independent, while energised
  double loss_scale = 1.0;        // s: the map's losses times this
  int machine_count = 1;          // n: identical machines sharing the torque equally
};

// The map's small functions are inline: a hybrid's step evaluates them for each of its five or six
// candidates, and as calls into another file they cost more than their arithmetic (docs/performance.md).

// Base speed (rad/s): where the peak torque reaches the rated power.
inline double base_speed_radps(const ElectricMachineParams& machine) {
  return 1000.0 * machine.rated_power_kw / machine.peak_torque_nm;
}

namespace machine_map {
// The generic map's copper loss at peak torque (a fraction of the rated power), and the spinning
// loss's split at the base speed: two thirds iron, one third windage and friction (see above).
inline constexpr double kCopperLoss = 0.07;
inline constexpr double kIronShare = 2.0 / 3.0;

// The part of the losses that does not depend on torque (W): every machine's constant and spinning
// losses; at zero speed the constant part alone.
inline double no_load_loss_w(const ElectricMachineParams& machine, double speed_radps) {
  const double x = std::abs(speed_radps) / base_speed_radps(machine);
  const double per_machine_kw =
      machine.constant_loss_kw + machine.spin_loss_kw * (kIronShare * x + (1.0 - kIronShare) * x * x);
  return machine.loss_scale * 1000.0 * machine.machine_count * per_machine_kw;
}

// The copper loss per torque² (W/(N·m)²).
inline double copper_coefficient(const ElectricMachineParams& machine) {
  return machine.loss_scale * 1000.0 * machine.rated_power_kw * kCopperLoss /
         (machine.peak_torque_nm * machine.peak_torque_nm);
}
}  // namespace machine_map

// The torque the machine can give or take at a shaft speed (N·m, positive; the same both ways).
inline double torque_limit_nm(const ElectricMachineParams& machine, double speed_radps) {
  const double speed = std::abs(speed_radps);
  if (speed <= base_speed_radps(machine)) return machine.peak_torque_nm;
  return 1000.0 * machine.rated_power_kw / speed;
}

// The braking torque worth asking when generating (N·m, positive): the torque limit, or, at low
// speed, the torque that gives the most electric power (ω/(2a) for copper losses a·T²); beyond it
// more torque only heats the machine.
inline double generating_torque_limit_nm(const ElectricMachineParams& machine, double speed_radps) {
  return std::min(torque_limit_nm(machine, speed_radps),
                  std::abs(speed_radps) / (2.0 * machine_map::copper_coefficient(machine)));
}

// Losses (W) at a shaft torque (either sign) and speed.
inline double machine_loss_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps) {
  return machine_map::copper_coefficient(machine) * torque_nm * torque_nm +
         machine_map::no_load_loss_w(machine, speed_radps);
}

// The electric power (W, at the machine's terminals: positive drawn, negative given back) for a shaft
// torque and speed: T·ω + losses.
inline double machine_electric_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps) {
  return torque_nm * speed_radps + machine_loss_w(machine, torque_nm, speed_radps);
}

// The shaft torque that takes exactly electric_w at this speed (the inverse of machine_electric_w,
// the root nearer zero torque): negative when electric_w does not cover the speed's own losses (the
// machine then brakes), and the torque that gives the most back when none gives electric_w.
double machine_torque_for_electric_nm(const ElectricMachineParams& machine, double electric_w, double speed_radps);

// Efficiency at a point (fraction): shaft over electric power motoring, electric over shaft
// generating; 0 where the losses take all of it.
double machine_efficiency(const ElectricMachineParams& machine, double torque_nm, double speed_radps);

}  // namespace lab2road
