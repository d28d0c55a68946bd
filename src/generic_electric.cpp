#include "generic_electric.hpp"

#include <cmath>

#include "io/text_format.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

// Chosen on the EPA 2022 electric test cars, even rows (the odd rows score them): docs/validation.md.
// The consumers while driving a test: 12 V electronics, pumps and fans, the battery's management.
constexpr double kLowVoltageLoad_w = 600.0;
constexpr double kMotorLossScale = 1.5;  // the generic map's losses times this
// The spinning loss at base speed, 0.2 kW for a 150 kW motor, growing less than in proportion with
// the rated power: a car's 500 kW is two or three motors, those not needed idling, not one machine
// three times the size.
constexpr double kSpinLossReference_kw = 0.2, kSpinLossReferencePower_kw = 150.0;
constexpr double kSpinLossPowerExponent = 0.55;
// The machines' constant loss while energised (inverter switching, excitation): 0. Fitted with the
// rest on the even rows it was 0.27 kW·(P/150 kW)^0.6, which scored worse on the odd rows
// (docs/validation.md); the term stays for a car whose drive is known.
constexpr double kConstantLoss_kw = 0.0;
constexpr double kChargerEfficiency = 0.89;  // socket to terminals, the charge's own overheads included

// Generic sizes of a car's pack and motor when the spec does not give them (EPA 2022 electric cars:
// 35–100 kWh at 1700–2700 kg test mass, about 0.03 kWh/kg; 80–400 kW, about 0.08 kW/kg; PMSMs with base
// speeds of 4000–5000 rpm; a 400 V pack class).
constexpr double kCapacity_kwh_per_kg = 0.03;
constexpr double kMotorPower_kw_per_kg = 0.08;
constexpr double kBaseSpeed_rpm = 4500.0;
constexpr double kMaxOverBaseSpeed = 3.5;  // field weakening to 3.5 times the base speed
constexpr double kPackVoltage_v = 360.0;
constexpr double kReductionRatio = 9.0;
constexpr double kChargeRate_c = 1.5;             // regenerative charge power per capacity (kW/kWh)
constexpr double kDischargeOverMotorPower = 1.2;  // the pack feeds the motor at its peak, and its losses

void set_battery(const VehicleSpec& spec, const VehicleParams& p, BatteryParams& battery, double motor_kw,
                 std::vector<std::string>& derived) {
  const BatterySpec& bs = spec.battery;
  battery.chemistry = bs.chemistry.value_or(BatteryChemistry::nmc);
  battery.capacity_kwh = bs.capacity_kwh.value_or(kCapacity_kwh_per_kg * p.road_load.mass_kg);
  if (!bs.capacity_kwh) derived.push_back(format("battery %.0f kWh (from the test mass)", battery.capacity_kwh));
  battery.nominal_voltage_v = bs.voltage_v.value_or(kPackVoltage_v);
  battery.resistance_ohm = bs.resistance_ohm.value_or(
      generic_pack_resistance_ohm(battery.chemistry, battery.capacity_kwh, battery.nominal_voltage_v));
  if (!bs.resistance_ohm)
    derived.push_back(
        format("battery resistance %.3f Ω (from chemistry, capacity and voltage)", battery.resistance_ohm));
  battery.max_discharge_kw = bs.max_discharge_kw.value_or(kDischargeOverMotorPower * motor_kw);
  battery.max_charge_kw = bs.max_charge_kw.value_or(kChargeRate_c * battery.capacity_kwh);
}

void set_motor(const VehicleSpec& spec, const VehicleParams& p, ElectricDriveParams& drive,
               std::vector<std::string>& derived) {
  const MotorSpec& ms = spec.motor;
  ElectricMachineParams& machine = drive.machine;
  machine.rated_power_kw = ms.rated_power_kw.value_or(kMotorPower_kw_per_kg * p.road_load.mass_kg);
  if (!ms.rated_power_kw) derived.push_back(format("motor %.0f kW (from the test mass)", machine.rated_power_kw));
  machine.peak_torque_nm = ms.peak_torque_nm.value_or(1000.0 * machine.rated_power_kw / rpm_to_radps(kBaseSpeed_rpm));
  if (!ms.peak_torque_nm)
    derived.push_back(format("motor torque %.0f N·m (base speed %.0f rpm)", machine.peak_torque_nm, kBaseSpeed_rpm));
  machine.max_speed_rpm = ms.max_speed_rpm.value_or(kMaxOverBaseSpeed * base_speed_radps(machine) * kRpmPerRadps);
  machine.loss_scale = kMotorLossScale;
  // Each machine's spinning loss is that of its share of the rated power; one machine unless the
  // spec says more (an AWD car with a machine per axle as two was tried: docs/validation.md).
  machine.machine_count = ms.motor_count.value_or(1);
  const double share = machine.rated_power_kw / machine.machine_count / kSpinLossReferencePower_kw;
  machine.spin_loss_kw = kSpinLossReference_kw * std::pow(share, kSpinLossPowerExponent);
  machine.constant_loss_kw = kConstantLoss_kw;
  if (ms.reduction_ratio) {
    drive.reduction_ratio = *ms.reduction_ratio;
  } else if (spec.vehicle.n_v_ratio_rpm_per_kmh) {
    // n/v in rpm per km/h: motor rpm = n/v · v; wheel rpm = v / (2π·r) in the same units.
    drive.reduction_ratio =
        *spec.vehicle.n_v_ratio_rpm_per_kmh * 2.0 * std::numbers::pi * p.dynamic_radius_m * kKmhPerMps / 60.0;
    derived.push_back(format("reduction %.2f (from n/v)", drive.reduction_ratio));
  } else {
    drive.reduction_ratio = kReductionRatio;
    derived.push_back(format("reduction %.1f (generic)", drive.reduction_ratio));
  }
}

}  // namespace

void set_electric_drive(const VehicleSpec& spec, VehicleParams& p, std::vector<std::string>& derived) {
  ElectricDriveParams& drive = p.electric_drive;
  set_motor(spec, p, drive, derived);
  set_battery(spec, p, drive.battery, drive.machine.rated_power_kw, derived);
  drive.battery_thermal = generic_battery_thermal(drive.battery.capacity_kwh);
  drive.cabin_climate.heating = spec.climate.heating.value_or(CabinHeating::resistive);
  drive.charger.efficiency = spec.charger.efficiency.value_or(kChargerEfficiency);
  if (spec.charger.power_kw) drive.charger.power_kw = *spec.charger.power_kw;
  drive.high_voltage_auxiliary_w = 1000.0 * spec.vehicle.auxiliary_power_kw.value_or(0.0);
  p.electrics.electric_load_w = spec.vehicle.electric_load_w.value_or(kLowVoltageLoad_w);
}

}  // namespace lab2road
