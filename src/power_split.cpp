#include "power_split.hpp"

namespace lab2road {

double planetary_ratio(const PowerSplitParams& split) { return split.sun_teeth / split.ring_teeth; }

double generator_speed_radps(const PowerSplitParams& split, double engine_radps, double ring_radps) {
  const double rho = planetary_ratio(split);
  return ((1.0 + rho) * engine_radps - ring_radps) / rho;
}

double engine_speed_radps(const PowerSplitParams& split, double generator_radps, double ring_radps) {
  const double rho = planetary_ratio(split);
  return (rho * generator_radps + ring_radps) / (1.0 + rho);
}

double ring_torque_from_engine_nm(const PowerSplitParams& split, double engine_torque_nm) {
  return engine_torque_nm / (1.0 + planetary_ratio(split));
}

double generator_reaction_torque_nm(const PowerSplitParams& split, double engine_torque_nm) {
  const double rho = planetary_ratio(split);
  return -engine_torque_nm * rho / (1.0 + rho);
}

}  // namespace lab2road
