#include "electric_machine.hpp"

#include <cmath>

namespace lab2road {

using machine_map::copper_coefficient;
using machine_map::no_load_loss_w;

double machine_torque_for_electric_nm(const ElectricMachineParams& machine, double electric_w, double speed_radps) {
  // a·T² + ω·T + (b − P) = 0, the root nearer zero: T = 2(P − b) / (ω + √(ω² + 4a(P − b))).
  const double a = copper_coefficient(machine);
  const double net_w = electric_w - no_load_loss_w(machine, speed_radps);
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
