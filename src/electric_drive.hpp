// A battery-electric car's powertrain, wheel to cells, for one step: the wheels' power through a
// single reduction gear to the traction motor, its inverter, and the drive battery, which also feeds
// the consumers (the 12 V ones through the DC/DC converter). Braking, the motor recuperates what its
// torque and the battery's charge power allow, fading out at walking pace; the friction brakes take
// the rest. The flows close exactly: cells = shaft + consumers + every loss.
#pragma once

#include "battery.hpp"
#include "battery_thermal.hpp"
#include "cabin_climate.hpp"
#include "charger.hpp"
#include "electric_machine.hpp"
#include "power_electronics.hpp"

namespace lab2road {

struct ElectricDriveParams {
  BatteryParams battery;
  ElectricMachineParams machine;
  PowerElectronicsParams electronics;
  ChargerParams charger;
  BatteryThermalParams battery_thermal;   // the cells' temperature in the cold (battery_thermal.hpp)
  CabinClimateParams cabin_climate;       // heating and cooling from the drive battery
  double reduction_ratio = 9.0;           // motor speed over wheel speed
  double reduction_efficiency = 0.97;     // fraction, the gear and differential, each way
  double regen_share = 1.0;               // fraction of the braking the motor is asked to take
  double regen_fade_speed_mps = 2.0;      // below it recuperation fades to nothing at rest
  double high_voltage_auxiliary_w = 0.0;  // consumers on the drive battery itself (a bus's HVAC)
  double initial_soc = 0.8;               // a trip's start, fraction of the usable capacity
};

// One step's powers (W). Signs: positive is delivered toward the wheels; losses are positive.
struct ElectricDriveFlow {
  double wheel_w = 0.0;           // at the wheels: the demand, less what the limits cut when driving
  double friction_brake_w = 0.0;  // braking the motor did not take
  double reduction_loss_w = 0.0;
  double shaft_w = 0.0;  // at the motor's shaft; shaft = wheel + friction brake + reduction loss
  double machine_loss_w = 0.0;
  double inverter_loss_w = 0.0;
  double auxiliary_w = 0.0;  // the consumers' own power (12 V and drive-battery ones)
  double dcdc_loss_w = 0.0;
  BatteryFlow battery;  // terminals = shaft + machine + inverter losses + consumers + DC/DC loss
  double machine_speed_rpm = 0.0;
  double machine_torque_nm = 0.0;
  bool power_limited = false;  // the motor's or the battery's limit cut the drive
};

// The flows for the wheels' force at a mean speed, with the consumers' loads, at the battery's soc.
ElectricDriveFlow electric_drive_flow(const ElectricDriveParams& drive, double soc, double wheel_force_n,
                                      double speed_mps, double dynamic_radius_m, double low_voltage_load_w,
                                      double high_voltage_load_w, double dt_s);

}  // namespace lab2road
