#include "electric_drive.hpp"

#include <algorithm>

#include "road_load.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

// The machine's point for a torque: electric and DC powers from it, so that the balance is exact.
void set_machine_point(const ElectricDriveParams& drive, double torque_nm, double speed_radps, double& electric_w,
                       double& dc_w) {
  electric_w = machine_electric_w(drive.machine, torque_nm, speed_radps);
  dc_w = inverter_dc_w(drive.electronics, electric_w);
}

// Driving: the torque the wheels ask, cut by the motor's torque and the battery's power.
double driving_torque_nm(const ElectricDriveParams& drive, double wheel_torque_nm, double speed_radps,
                         double available_dc_w, bool& limited) {
  double torque_nm = wheel_torque_nm / drive.reduction_ratio / drive.reduction_efficiency;
  const double limit_nm = torque_limit_nm(drive.machine, speed_radps);
  if (torque_nm > limit_nm) torque_nm = limit_nm, limited = true;
  if (speed_radps * kRpmPerRadps > drive.machine.max_speed_rpm) limited = true;
  double electric_w = 0.0, dc_w = 0.0;
  set_machine_point(drive, torque_nm, speed_radps, electric_w, dc_w);
  if (dc_w > available_dc_w) {
    const double ac_w = inverter_ac_w(drive.electronics, available_dc_w);
    torque_nm = std::clamp(machine_torque_for_electric_nm(drive.machine, ac_w, speed_radps), 0.0, torque_nm);
    limited = true;
  }
  return torque_nm;
}

// Braking: the share of the wheels' braking torque asked of the motor, cut by its torque and by the
// power the battery takes.
double braking_torque_nm(const ElectricDriveParams& drive, double wheel_torque_nm, double speed_mps, double speed_radps,
                         double lowest_dc_w) {
  const double fade = std::clamp(speed_mps / drive.regen_fade_speed_mps, 0.0, 1.0);
  double torque_nm = drive.regen_share * fade * wheel_torque_nm / drive.reduction_ratio * drive.reduction_efficiency;
  torque_nm = std::max(torque_nm, -generating_torque_limit_nm(drive.machine, speed_radps));
  double electric_w = 0.0, dc_w = 0.0;
  set_machine_point(drive, torque_nm, speed_radps, electric_w, dc_w);
  if (dc_w < lowest_dc_w) {
    const double ac_w = inverter_ac_w(drive.electronics, lowest_dc_w);
    torque_nm = std::clamp(machine_torque_for_electric_nm(drive.machine, ac_w, speed_radps), torque_nm, 0.0);
  }
  return torque_nm;
}

}  // namespace

ElectricDriveFlow electric_drive_flow(const ElectricDriveParams& drive, double soc, double wheel_force_n,
                                      double speed_mps, double dynamic_radius_m, double low_voltage_load_w,
                                      double high_voltage_load_w, double dt_s) {
  ElectricDriveFlow flow;
  const double auxiliary_dc_w = dcdc_input_w(drive.electronics, low_voltage_load_w) + high_voltage_load_w;
  flow.auxiliary_w = low_voltage_load_w + high_voltage_load_w;
  flow.dcdc_loss_w = auxiliary_dc_w - flow.auxiliary_w;
  double dc_w = 0.0;
  if (speed_mps >= kStandstillSpeed_mps) {
    const double speed_radps = speed_mps / dynamic_radius_m * drive.reduction_ratio;
    const double wheel_torque_nm = wheel_force_n * dynamic_radius_m;
    const double asked_w = wheel_force_n * speed_mps;
    double torque_nm = 0.0;
    if (asked_w >= 0.0) {
      // The consumers are served first: the motor gets what is left of the battery's power.
      const double available_w = max_terminal_discharge_w(drive.battery, soc, dt_s) - auxiliary_dc_w;
      torque_nm =
          driving_torque_nm(drive, wheel_torque_nm, speed_radps, std::max(0.0, available_w), flow.power_limited);
    } else {
      const double lowest_w = -max_terminal_charge_w(drive.battery, soc, dt_s) - auxiliary_dc_w;
      torque_nm = braking_torque_nm(drive, wheel_torque_nm, speed_mps, speed_radps, lowest_w);
    }
    double electric_w = 0.0;
    set_machine_point(drive, torque_nm, speed_radps, electric_w, dc_w);
    flow.machine_torque_nm = torque_nm;
    flow.machine_speed_rpm = speed_radps * kRpmPerRadps;
    flow.shaft_w = torque_nm * speed_radps;
    flow.machine_loss_w = electric_w - flow.shaft_w;
    flow.inverter_loss_w = dc_w - electric_w;
    if (flow.shaft_w >= 0.0 && asked_w >= 0.0) {
      flow.wheel_w = flow.shaft_w * drive.reduction_efficiency;
      flow.reduction_loss_w = flow.shaft_w - flow.wheel_w;
    } else {
      const double recuperated_wheel_w = flow.shaft_w / drive.reduction_efficiency;
      flow.reduction_loss_w = flow.shaft_w - recuperated_wheel_w;
      flow.wheel_w = asked_w;
      flow.friction_brake_w = recuperated_wheel_w - asked_w;
    }
  }
  flow.battery = battery_flow(drive.battery, soc, dc_w + auxiliary_dc_w);
  return flow;
}

}  // namespace lab2road
