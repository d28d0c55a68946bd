#include "generic_electric.hpp"

#include <gtest/gtest.h>

#include "generic_calibration.hpp"
#include "units.hpp"

namespace lab2road {
namespace {

VehicleSpec electric_car(double test_mass_kg) {
  VehicleSpec spec;
  spec.id = "ev";
  spec.powertrain = Powertrain::electric;
  spec.vehicle.test_mass_kg = test_mass_kg;
  return spec;
}

TEST(GenericElectric, SizesGrowWithMassAndStayInACarsRange) {
  const ElectricDriveParams small = generic_calibration(electric_car(1500.0)).params.electric_drive;
  const ElectricDriveParams large = generic_calibration(electric_car(2600.0)).params.electric_drive;
  EXPECT_GT(large.battery.capacity_kwh, small.battery.capacity_kwh);
  EXPECT_GT(large.machine.rated_power_kw, small.machine.rated_power_kw);
  // The EPA 2022 electric cars: 35–110 kWh, 80–700 kW.
  for (const ElectricDriveParams& drive : {small, large}) {
    EXPECT_GE(drive.battery.capacity_kwh, 35.0);
    EXPECT_LE(drive.battery.capacity_kwh, 110.0);
    EXPECT_GE(drive.machine.rated_power_kw, 80.0);
    EXPECT_LE(drive.machine.rated_power_kw, 700.0);
    // The battery can feed the motor at its peak.
    EXPECT_GT(drive.battery.max_discharge_kw, drive.machine.rated_power_kw);
  }
}

TEST(GenericElectric, TheReductionComesFromTheSpecElseNvElseGeneric) {
  VehicleSpec spec = electric_car(1800.0);
  spec.vehicle.dynamic_radius_mm = 320.0;
  spec.vehicle.n_v_ratio_rpm_per_kmh = 60.0;
  const ElectricDriveParams from_nv = generic_calibration(spec).params.electric_drive;
  // n/v: at 100 km/h the motor turns 6000 rpm, the wheels 100/3.6/0.32 rad/s.
  const double wheel_rpm = kmh_to_mps(100.0) / 0.32 * kRpmPerRadps;
  EXPECT_NEAR(from_nv.reduction_ratio, 6000.0 / wheel_rpm, 1e-9);
  spec.motor.reduction_ratio = 7.05;
  EXPECT_EQ(generic_calibration(spec).params.electric_drive.reduction_ratio, 7.05);
  EXPECT_GT(generic_calibration(electric_car(1800.0)).params.electric_drive.reduction_ratio, 5.0);
}

TEST(GenericElectric, TheSpecsValuesWinOverTheGenericOnes) {
  VehicleSpec spec = electric_car(1800.0);
  spec.battery.capacity_kwh = 40.0;
  spec.battery.chemistry = BatteryChemistry::lfp;
  spec.motor.rated_power_kw = 110.0;
  spec.vehicle.electric_load_w = 450.0;
  spec.vehicle.auxiliary_power_kw = 2.0;
  const VehicleParams params = generic_calibration(spec).params;
  EXPECT_EQ(params.electric_drive.battery.capacity_kwh, 40.0);
  EXPECT_EQ(params.electric_drive.battery.chemistry, BatteryChemistry::lfp);
  EXPECT_EQ(params.electric_drive.machine.rated_power_kw, 110.0);
  EXPECT_EQ(params.electrics.electric_load_w, 450.0);
  EXPECT_EQ(params.electric_drive.high_voltage_auxiliary_w, 2000.0);
  // The resistance follows the chemistry and size it was not given.
  EXPECT_NEAR(params.electric_drive.battery.resistance_ohm,
              generic_pack_resistance_ohm(BatteryChemistry::lfp, 40.0, params.electric_drive.battery.nominal_voltage_v),
              1e-12);
}

// motor_count machines each of their share of the rated power: their torque-free losses together
// exceed one machine's (each grows less than its power), so at light load two lose more, at the
// same copper loss. An AWD car without the key stays one machine (docs/validation.md).
TEST(GenericElectric, TwoMachinesLoseMoreThanOneAtLightLoad) {
  VehicleSpec spec = electric_car(2200.0);
  spec.motor.rated_power_kw = 300.0;
  spec.vehicle.driven_axles = DrivenAxles::awd;
  const ElectricMachineParams one = generic_calibration(spec).params.electric_drive.machine;
  spec.motor.motor_count = 2;
  const ElectricMachineParams two = generic_calibration(spec).params.electric_drive.machine;
  EXPECT_EQ(one.machine_count, 1);
  EXPECT_EQ(two.machine_count, 2);
  EXPECT_EQ(two.rated_power_kw, one.rated_power_kw);
  const double speed_radps = 0.5 * base_speed_radps(one);
  EXPECT_GT(machine_loss_w(two, 20.0, speed_radps), machine_loss_w(one, 20.0, speed_radps));
  EXPECT_LT(machine_loss_w(two, 20.0, speed_radps), 2.0 * machine_loss_w(one, 20.0, speed_radps));
  const double copper_w = machine_loss_w(one, 300.0, speed_radps) - machine_loss_w(one, 0.0, speed_radps);
  EXPECT_NEAR(machine_loss_w(two, 300.0, speed_radps) - machine_loss_w(two, 0.0, speed_radps), copper_w, 1e-9);
  // At rest only the constant part is left, every machine's.
  EXPECT_NEAR(machine_loss_w(two, 0.0, 0.0), 2000.0 * two.loss_scale * two.constant_loss_kw, 1e-9);
}

}  // namespace
}  // namespace lab2road
