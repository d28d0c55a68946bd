// A traction motor (permanent-magnet synchronous, as in nearly every battery-electric car) as a loss
// model scaled to its rated power and peak torque: the generic efficiency map. Below the base speed
// (rated power over peak torque) it gives its peak torque, above it its rated power (field
// weakening). Its losses are copper losses ∝ torque², and iron losses ∝ speed with windage and
// friction ∝ speed², which together are the spinning loss P_spin at the base speed:
// P_loss = s·(c_cu·P_rated·(T/T_peak)² + P_spin·(⅔·ω/ω_base + ⅓·(ω/ω_base)²)). With c_cu = 0.07 and
// P_spin = 0.75 % of the rated power the peak efficiency is near 95 % at 40 % torque and base speed,
// 93 % at the rated point and below 90 % at light load, as published maps of such motors show; s
// scales the whole map. Motoring, the electric side gives the shaft power plus the losses;
// generating, it gets the shaft power less them.
#pragma once

namespace lab2road {

struct ElectricMachineParams {
  double rated_power_kw = 150.0;  // peak power at the shaft
  double peak_torque_nm = 340.0;
  double max_speed_rpm = 14000.0;
  double spin_loss_kw = 1.125;  // P_spin: iron, windage and friction at the base speed (0.75 % of rated)
  double loss_scale = 1.0;      // s: the map's losses times this
};

// Base speed (rad/s): where the peak torque reaches the rated power.
double base_speed_radps(const ElectricMachineParams& machine);

// The torque the machine can give or take at a shaft speed (N·m, positive; the same both ways).
double torque_limit_nm(const ElectricMachineParams& machine, double speed_radps);

// The braking torque worth asking when generating (N·m, positive): the torque limit, or, at low
// speed, the torque that gives the most electric power (ω/(2a) for copper losses a·T²); beyond it
// more torque only heats the machine.
double generating_torque_limit_nm(const ElectricMachineParams& machine, double speed_radps);

// Losses (W) at a shaft torque (either sign) and speed.
double machine_loss_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps);

// The electric power (W, at the machine's terminals: positive drawn, negative given back) for a shaft
// torque and speed: T·ω + losses.
double machine_electric_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps);

// The shaft torque that takes exactly electric_w at this speed (the inverse of machine_electric_w,
// the root nearer zero torque): negative when electric_w does not cover the speed's own losses (the
// machine then brakes), and the torque that gives the most back when none gives electric_w.
double machine_torque_for_electric_nm(const ElectricMachineParams& machine, double electric_w, double speed_radps);

// Efficiency at a point (fraction): shaft over electric power motoring, electric over shaft
// generating; 0 where the losses take all of it.
double machine_efficiency(const ElectricMachineParams& machine, double torque_nm, double speed_radps);

}  // namespace lab2road
