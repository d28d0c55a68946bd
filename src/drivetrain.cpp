#include "drivetrain.hpp"

#include <algorithm>
#include <cmath>

#include "environment.hpp"

namespace lab2road {

void set_generic_gearbox_losses(DrivetrainParams& drivetrain, double max_torque_nm, bool torque_converter) {
  const double constant_hot = 0.0043233434 * max_torque_nm + 0.298236141;
  const double constant_cold = 0.0043233434 * max_torque_nm + 0.695884329;
  const double per_rpm_slope = 2.4526e-06 * max_torque_nm;
  if (torque_converter) {
    drivetrain.hot = {constant_hot, per_rpm_slope + 1.547871e-4, 0.97936885};
    drivetrain.cold = {constant_cold, per_rpm_slope + 5.171569e-4, 0.96921995};
  } else {
    drivetrain.hot = {constant_hot, per_rpm_slope + 5.15957e-5, 0.98951775};
    drivetrain.cold = {constant_cold, per_rpm_slope + 1.2958920e-4, 0.97936885};
  }
}

double gearbox_input_torque_nm(const DrivetrainParams& drivetrain, double output_torque_nm, double input_speed_rpm,
                               double oil_temp_c) {
  const double hot_weight = std::clamp(
      (oil_temp_c - drivetrain.cold_reference_c) / (drivetrain.hot_reference_c - drivetrain.cold_reference_c), 0.0,
      1.0);
  const auto blend = [hot_weight](double cold, double hot) { return cold + hot_weight * (hot - cold); };
  const double constant_nm = blend(drivetrain.cold.constant_nm, drivetrain.hot.constant_nm);
  const double per_rpm_nm = blend(drivetrain.cold.per_rpm_nm, drivetrain.hot.per_rpm_nm);
  const double efficiency = blend(drivetrain.cold.efficiency, drivetrain.hot.efficiency);
  const double winter = 1.0 + drivetrain.winter_loss_per_k * std::max(0.0, kLabTemp_c - oil_temp_c);
  const double loss_nm = (constant_nm + per_rpm_nm * input_speed_rpm) * winter;
  if (output_torque_nm >= 0.0) return (output_torque_nm + loss_nm) / efficiency;
  return output_torque_nm * efficiency + loss_nm;
}

CouplingPoint couple_engine(const DrivetrainParams& drivetrain, double gearbox_speed_rpm, double gearbox_torque_nm,
                            double vehicle_speed_mps, double idle_speed_rpm, double max_torque_nm, int gear) {
  if (!drivetrain.torque_converter) {
    const double launch_rpm = gear == 1 ? std::max(drivetrain.clutch_launch_speed_rpm, idle_speed_rpm) : idle_speed_rpm;
    // A slipping clutch passes the torque and dissipates the speed difference.
    return {std::max(gearbox_speed_rpm, launch_rpm), gearbox_torque_nm};
  }
  if (vehicle_speed_mps >= drivetrain.converter_lockup_speed_mps || gearbox_torque_nm <= 0.0) {
    return {std::max(gearbox_speed_rpm, idle_speed_rpm), gearbox_torque_nm};
  }
  const double load = std::min(1.0, gearbox_torque_nm / max_torque_nm);
  const double stall_rise_rpm = drivetrain.converter_stall_speed_rpm * drivetrain.converter_stall_speed_rpm * load;
  const double engine_rpm = std::max(idle_speed_rpm, std::sqrt(gearbox_speed_rpm * gearbox_speed_rpm + stall_rise_rpm));
  const double speed_ratio = gearbox_speed_rpm / engine_rpm;
  const double torque_ratio = 1.0 + (drivetrain.converter_stall_torque_ratio - 1.0) *
                                        std::max(0.0, 1.0 - speed_ratio / drivetrain.converter_coupling_speed_ratio);
  return {engine_rpm, gearbox_torque_nm / torque_ratio};
}

}  // namespace lab2road
