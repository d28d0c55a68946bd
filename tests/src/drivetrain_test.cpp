#include "drivetrain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "environment.hpp"

namespace lab2road {
namespace {

constexpr double kMaxTorque_nm = 250.0;
constexpr double kIdle_rpm = 750.0;

DrivetrainParams manual_drivetrain() {
  DrivetrainParams drivetrain;
  set_generic_gearbox_losses(drivetrain, kMaxTorque_nm, false);
  drivetrain.clutch_launch_speed_rpm = 1100.0;
  return drivetrain;
}

DrivetrainParams converter_drivetrain() {
  DrivetrainParams drivetrain;
  set_generic_gearbox_losses(drivetrain, kMaxTorque_nm, true);
  drivetrain.torque_converter = true;
  return drivetrain;
}

TEST(Drivetrain, GenericLossesArePlausible) {
  for (bool converter : {false, true}) {
    DrivetrainParams drivetrain;
    set_generic_gearbox_losses(drivetrain, kMaxTorque_nm, converter);
    for (const GearboxLoss& loss : {drivetrain.hot, drivetrain.cold}) {
      EXPECT_GT(loss.efficiency, 0.9);
      EXPECT_LT(loss.efficiency, 1.0);
      EXPECT_GT(loss.constant_nm, 0.0);
      EXPECT_GT(loss.per_rpm_nm, 0.0);
    }
  }
}

TEST(Drivetrain, DrivingNeedsMoreInputTorqueThanOutput) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  for (double oil_c : {20.0, 60.0, 90.0}) {
    for (double speed_rpm : {800.0, 2000.0, 5000.0}) {
      for (double output_nm : {0.0, 10.0, 100.0, 240.0}) {
        EXPECT_GT(gearbox_input_torque_nm(drivetrain, output_nm, speed_rpm, oil_c), output_nm)
            << oil_c << " °C, " << speed_rpm << " rpm, " << output_nm << " N·m";
      }
    }
  }
}

TEST(Drivetrain, DrivingLossIsASmallShareAtHighTorque) {
  // A manual gearbox passes well over 90 % of the torque at high load when warm.
  const DrivetrainParams drivetrain = manual_drivetrain();
  const double input_nm = gearbox_input_torque_nm(drivetrain, 200.0, 2500.0, 90.0);
  EXPECT_GT(200.0 / input_nm, 0.9);
}

TEST(Drivetrain, ColdGearboxLosesMoreThanHot) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  for (double output_nm : {-100.0, -10.0, 0.0, 50.0, 200.0}) {
    const double cold_nm = gearbox_input_torque_nm(drivetrain, output_nm, 2000.0, drivetrain.cold_reference_c);
    const double warm_nm = gearbox_input_torque_nm(drivetrain, output_nm, 2000.0, 60.0);
    const double hot_nm = gearbox_input_torque_nm(drivetrain, output_nm, 2000.0, drivetrain.hot_reference_c);
    EXPECT_GT(cold_nm, warm_nm) << output_nm << " N·m";
    EXPECT_GT(warm_nm, hot_nm) << output_nm << " N·m";
  }
}

TEST(Drivetrain, OilTemperatureOutsideTheReferencesUsesTheirSets) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  // Below the cold reference down to the lab's 23 °C: the cold set; colder, winter adds (next test).
  EXPECT_DOUBLE_EQ(gearbox_input_torque_nm(drivetrain, 80.0, 2000.0, kLabTemp_c),
                   gearbox_input_torque_nm(drivetrain, 80.0, 2000.0, drivetrain.cold_reference_c));
  EXPECT_DOUBLE_EQ(gearbox_input_torque_nm(drivetrain, 80.0, 2000.0, 120.0),
                   gearbox_input_torque_nm(drivetrain, 80.0, 2000.0, drivetrain.hot_reference_c));
}

TEST(Drivetrain, LossesGrowWithSpeed) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  EXPECT_GT(gearbox_input_torque_nm(drivetrain, 50.0, 5000.0, 80.0),
            gearbox_input_torque_nm(drivetrain, 50.0, 1000.0, 80.0));
}

TEST(Drivetrain, OnOverrunTheLossesBrake) {
  // The wheels drive the engine: the engine receives less torque than the wheels deliver.
  const DrivetrainParams drivetrain = manual_drivetrain();
  for (double oil_c : {20.0, 90.0}) {
    for (double output_nm : {-20.0, -100.0, -200.0}) {
      const double input_nm = gearbox_input_torque_nm(drivetrain, output_nm, 2500.0, oil_c);
      EXPECT_LT(std::abs(input_nm), std::abs(output_nm)) << oil_c << " °C, " << output_nm << " N·m";
      EXPECT_GT(input_nm, output_nm);
    }
  }
}

TEST(Drivetrain, LosslessGearboxPassesTorqueUnchanged) {
  DrivetrainParams drivetrain;  // default: no losses
  EXPECT_DOUBLE_EQ(gearbox_input_torque_nm(drivetrain, 120.0, 3000.0, 20.0), 120.0);
  EXPECT_DOUBLE_EQ(gearbox_input_torque_nm(drivetrain, -120.0, 3000.0, 20.0), -120.0);
}

TEST(Drivetrain, SlippingClutchHoldsAtLeastTheLaunchSpeed) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  for (double gearbox_rpm : {0.0, 300.0, 900.0}) {
    const CouplingPoint point = couple_engine(drivetrain, gearbox_rpm, 80.0, 1.0, kIdle_rpm, kMaxTorque_nm, 1);
    EXPECT_DOUBLE_EQ(point.engine_speed_rpm, 1100.0) << gearbox_rpm << " rpm";
    EXPECT_DOUBLE_EQ(point.engine_torque_nm, 80.0) << "a clutch passes the torque unchanged";
  }
}

TEST(Drivetrain, ClutchSlipsToLaunchSpeedOnlyInFirstGear) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  // In 2nd gear just above idle the clutch is closed: the engine turns with the gearbox.
  EXPECT_DOUBLE_EQ(couple_engine(drivetrain, 900.0, 80.0, 4.0, kIdle_rpm, kMaxTorque_nm, 2).engine_speed_rpm, 900.0);
  // Below idle it slips, to keep the engine running.
  EXPECT_DOUBLE_EQ(couple_engine(drivetrain, 500.0, 80.0, 2.0, kIdle_rpm, kMaxTorque_nm, 2).engine_speed_rpm,
                   kIdle_rpm);
}

TEST(Drivetrain, EngagedClutchTurnsEngineWithGearbox) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  const CouplingPoint point = couple_engine(drivetrain, 2400.0, 90.0, 15.0, kIdle_rpm, kMaxTorque_nm, 1);
  EXPECT_DOUBLE_EQ(point.engine_speed_rpm, 2400.0);
  EXPECT_DOUBLE_EQ(point.engine_torque_nm, 90.0);
}

TEST(Drivetrain, ClutchNeverLetsTheEngineBelowIdle) {
  DrivetrainParams drivetrain = manual_drivetrain();
  drivetrain.clutch_launch_speed_rpm = 0.0;
  EXPECT_GE(couple_engine(drivetrain, 200.0, 50.0, 0.5, kIdle_rpm, kMaxTorque_nm, 1).engine_speed_rpm, kIdle_rpm);
}

TEST(Drivetrain, ConverterEngineSpeedIsAtLeastTurbineSpeed) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  for (double turbine_rpm : {0.0, 500.0, 1000.0, 2000.0, 3000.0}) {
    for (double torque_nm : {5.0, 50.0, 150.0, 250.0}) {
      const CouplingPoint point = couple_engine(drivetrain, turbine_rpm, torque_nm, 3.0, kIdle_rpm, kMaxTorque_nm, 1);
      EXPECT_GE(point.engine_speed_rpm, turbine_rpm);
      EXPECT_GE(point.engine_speed_rpm, kIdle_rpm);
      EXPECT_GT(point.engine_torque_nm, 0.0);
      EXPECT_LE(point.engine_torque_nm, torque_nm) << "a converter multiplies torque, never divides it";
    }
  }
}

TEST(Drivetrain, ConverterSlipFollowsItsCharacteristic) {
  // n_e = sqrt(n_t² + n_stall²·T/T_max).
  const DrivetrainParams drivetrain = converter_drivetrain();
  const CouplingPoint point = couple_engine(drivetrain, 1000.0, 100.0, 3.0, kIdle_rpm, kMaxTorque_nm, 1);
  const double n_stall = drivetrain.converter_stall_speed_rpm;
  EXPECT_NEAR(point.engine_speed_rpm, std::sqrt(1000.0 * 1000.0 + n_stall * n_stall * 100.0 / kMaxTorque_nm), 1e-9);
}

TEST(Drivetrain, ConverterAtStallWithFullTorqueRunsAtStallSpeedAndMultipliesTorque) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  const CouplingPoint point = couple_engine(drivetrain, 0.0, kMaxTorque_nm, 0.0, kIdle_rpm, kMaxTorque_nm, 1);
  EXPECT_NEAR(point.engine_speed_rpm, drivetrain.converter_stall_speed_rpm, 1e-9);
  EXPECT_NEAR(kMaxTorque_nm / point.engine_torque_nm, drivetrain.converter_stall_torque_ratio, 1e-9);
}

TEST(Drivetrain, ConverterMultipliesTorqueNearStall) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  const CouplingPoint point = couple_engine(drivetrain, 200.0, 120.0, 0.5, kIdle_rpm, kMaxTorque_nm, 1);
  const double torque_ratio = 120.0 / point.engine_torque_nm;
  EXPECT_GT(torque_ratio, 1.0);
  EXPECT_LE(torque_ratio, drivetrain.converter_stall_torque_ratio);
}

TEST(Drivetrain, ConverterTorqueRatioFallsAsTheTurbineCatchesUp) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  double previous_ratio = 1e9;
  for (double turbine_rpm = 0.0; turbine_rpm <= 3000.0; turbine_rpm += 250.0) {
    const CouplingPoint point = couple_engine(drivetrain, turbine_rpm, 150.0, 3.0, kIdle_rpm, kMaxTorque_nm, 1);
    const double ratio = 150.0 / point.engine_torque_nm;
    EXPECT_LE(ratio, previous_ratio) << turbine_rpm << " rpm";
    EXPECT_GE(ratio, 1.0);
    previous_ratio = ratio;
  }
}

TEST(Drivetrain, ConverterAboveCouplingPointDoesNotMultiply) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  // Light load at speed: speed ratio above the coupling point.
  const CouplingPoint point = couple_engine(drivetrain, 2500.0, 10.0, 5.0, kIdle_rpm, kMaxTorque_nm, 1);
  ASSERT_GT(2500.0 / point.engine_speed_rpm, drivetrain.converter_coupling_speed_ratio);
  EXPECT_NEAR(point.engine_torque_nm, 10.0, 1e-9);
}

TEST(Drivetrain, LockedConverterTurnsEngineWithGearbox) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  const double above_lockup_mps = drivetrain.converter_lockup_speed_mps + 1.0;
  const CouplingPoint point = couple_engine(drivetrain, 1800.0, 140.0, above_lockup_mps, kIdle_rpm, kMaxTorque_nm, 1);
  EXPECT_DOUBLE_EQ(point.engine_speed_rpm, 1800.0);
  EXPECT_DOUBLE_EQ(point.engine_torque_nm, 140.0);
}

TEST(Drivetrain, ConverterOnOverrunPassesTorqueWithoutMultiplication) {
  const DrivetrainParams drivetrain = converter_drivetrain();
  const CouplingPoint point = couple_engine(drivetrain, 1500.0, -40.0, 8.0, kIdle_rpm, kMaxTorque_nm, 1);
  EXPECT_DOUBLE_EQ(point.engine_speed_rpm, 1500.0);
  EXPECT_DOUBLE_EQ(point.engine_torque_nm, -40.0);
}

// Winter: below the lab's 23 °C the losses rise further, monotonically, driving and on overrun.
TEST(Drivetrain, WinterOilRaisesTheLossesBelowTheLabTemperature) {
  const DrivetrainParams drivetrain = manual_drivetrain();
  for (double output_nm : {-60.0, 0.0, 80.0}) {
    double previous_nm = gearbox_input_torque_nm(drivetrain, output_nm, 2000.0, kLabTemp_c);
    for (double oil_c = 18.0; oil_c >= -20.0; oil_c -= 5.0) {
      const double input_nm = gearbox_input_torque_nm(drivetrain, output_nm, 2000.0, oil_c);
      EXPECT_GT(input_nm, previous_nm) << output_nm << " N·m at " << oil_c << " °C";
      previous_nm = input_nm;
    }
  }
  // At −7 °C by winter_loss_per_k per K of the loss torque, no more (30 K · 1 %/K = 30 %).
  const double loss_lab_nm = gearbox_input_torque_nm(drivetrain, 0.0, 2000.0, kLabTemp_c);
  EXPECT_NEAR(gearbox_input_torque_nm(drivetrain, 0.0, 2000.0, -7.0),
              loss_lab_nm * (1.0 + drivetrain.winter_loss_per_k * 30.0), 1e-9);
}

}  // namespace
}  // namespace lab2road
