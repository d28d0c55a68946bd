#include "electric_machine.hpp"

#include <algorithm>
#include <cmath>

namespace lab2road {

namespace {
// The generic map's copper loss at peak torque (a fraction of the rated power), and the spinning
// loss's split at the base speed: two thirds iron, one third windage and friction (see the header).
constexpr double kCopperLoss = 0.07;
constexpr double kIronShare = 2.0 / 3.0;

// The part of the losses that does not depend on torque (W).
double speed_loss_w(const ElectricMachineParams& machine, double speed_radps) {
  const double x = std::abs(speed_radps) / base_speed_radps(machine);
  return machine.loss_scale * 1000.0 * machine.spin_loss_kw * (kIronShare * x + (1.0 - kIronShare) * x * x);
}

// The copper loss per torque² (W/(N·m)²).
double copper_coefficient(const ElectricMachineParams& machine) {
  return machine.loss_scale * 1000.0 * machine.rated_power_kw * kCopperLoss /
         (machine.peak_torque_nm * machine.peak_torque_nm);
}
}  // namespace

double base_speed_radps(const ElectricMachineParams& machine) {
  return 1000.0 * machine.rated_power_kw / machine.peak_torque_nm;
}

double torque_limit_nm(const ElectricMachineParams& machine, double speed_radps) {
  const double speed = std::abs(speed_radps);
  if (speed <= base_speed_radps(machine)) return machine.peak_torque_nm;
  return 1000.0 * machine.rated_power_kw / speed;
}

double generating_torque_limit_nm(const ElectricMachineParams& machine, double speed_radps) {
  return std::min(torque_limit_nm(machine, speed_radps), std::abs(speed_radps) / (2.0 * copper_coefficient(machine)));
}

double machine_loss_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps) {
  return copper_coefficient(machine) * torque_nm * torque_nm + speed_loss_w(machine, speed_radps);
}

double machine_electric_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps) {
  return torque_nm * speed_radps + machine_loss_w(machine, torque_nm, speed_radps);
}

double machine_torque_for_electric_nm(const ElectricMachineParams& machine, double electric_w, double speed_radps) {
  // a·T² + ω·T + (b − P) = 0, the root nearer zero: T = 2(P − b) / (ω + √(ω² + 4a(P − b))).
  const double a = copper_coefficient(machine);
  const double net_w = electric_w - speed_loss_w(machine, speed_radps);
  const double omega = std::abs(speed_radps);
  const double discriminant = omega * omega + 4.0 * a * net_w;
  if (omega <= 0.0) return 0.0;
  // More given back than any torque gives at this speed: the torque that gives the most.
  if (discriminant < 0.0) return -omega / (2.0 * a);
  return 2.0 * net_w / (omega + std::sqrt(discriminant));
}

double machine_efficiency(const ElectricMachineParams& machine, double torque_nm, double speed_radps) {
  const double shaft_w = torque_nm * speed_radps;
  const double electric_w = machine_electric_w(machine, torque_nm, speed_radps);
  if (shaft_w > 0.0) return shaft_w / electric_w;
  if (shaft_w < 0.0 && electric_w < 0.0) return electric_w / shaft_w;
  return 0.0;
}

}  // namespace lab2road
