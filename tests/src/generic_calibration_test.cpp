#include "generic_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "units.hpp"
#include "wheels.hpp"

namespace lab2road {
namespace {

// Only the keys the vehicle format requires.
VehicleSpec minimal_spec(FuelType fuel = FuelType::gasoline, TransmissionType type = TransmissionType::manual) {
  VehicleSpec spec;
  spec.id = "minimal";
  spec.fuel = fuel;
  spec.engine.capacity_cc = fuel == FuelType::diesel ? 1968.0 : 1395.0;
  spec.engine.rated_power_kw = fuel == FuelType::diesel ? 110.0 : 92.0;
  spec.transmission.type = type;
  spec.vehicle.mass_kg = 1350.0;
  return spec;
}

// Engine rpm per km/h in a gear.
double rpm_per_kmh(const VehicleParams& p, int gear) {
  return p.gearbox.ratios[static_cast<std::size_t>(gear - 1)] * p.drivetrain.final_drive_ratio * kRpmPerRadps /
         p.dynamic_radius_m / kKmhPerMps;
}

void expect_complete_model(const VehicleParams& p) {
  EXPECT_GT(p.dynamic_radius_m, 0.2);
  EXPECT_LT(p.dynamic_radius_m, 0.45);
  ASSERT_GE(p.gearbox.gear_count, 1);
  ASSERT_LE(p.gearbox.gear_count, kMaxGears);
  for (int g = 0; g < p.gearbox.gear_count; ++g) {
    EXPECT_GT(p.gearbox.ratios[static_cast<std::size_t>(g)], 0.0) << "gear " << g + 1;
    if (g > 0) {
      EXPECT_LT(p.gearbox.ratios[static_cast<std::size_t>(g)], p.gearbox.ratios[static_cast<std::size_t>(g - 1)])
          << "gear " << g + 1;
    }
  }
  EXPECT_GT(p.drivetrain.final_drive_ratio, 0.0);
  EXPECT_GT(p.road_load.mass_kg, 0.0);
  EXPECT_GT(p.running_order_mass_kg, 0.0);
  EXPECT_GT(p.road_load.f0_n, 0.0);
  EXPECT_GT(p.road_load.f2_n_per_kmh2, 0.0);
  const double force_100_n = p.road_load.f0_n + p.road_load.f1_n_per_kmh * 100.0 + p.road_load.f2_n_per_kmh2 * 1e4;
  EXPECT_GT(force_100_n, 0.0);
  const EngineParams& e = p.engine;
  EXPECT_GT(e.idle_speed_rpm, 0.0);
  EXPECT_LT(e.idle_speed_rpm, e.rated_speed_rpm);
  EXPECT_GT(e.max_gear_speed_rpm, e.rated_speed_rpm);
  EXPECT_GT(e.max_torque_nm, 0.0);
  EXPECT_GT(e.stroke_mm, 30.0);
  EXPECT_LT(e.stroke_mm, 200.0);
  EXPECT_GE(e.cylinders, 1);
  EXPECT_GT(e.inertia_kgm2, 0.0);
  EXPECT_GT(p.thermal.heat_capacity_j_per_k, 0.0);
  EXPECT_DOUBLE_EQ(p.willans.target_coolant_c, p.thermal.thermostat_c);
  EXPECT_GT(p.electrics.battery_capacity_wh, 0.0);
  EXPECT_GT(p.electrics.alternator_max_power_w, p.electrics.electric_load_w);
}

TEST(GenericCalibration, RequiredKeysAloneGiveACompleteModel) {
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    for (TransmissionType type : {TransmissionType::manual, TransmissionType::automatic, TransmissionType::dct}) {
      SCOPED_TRACE(std::string(to_string(fuel)) + " " + std::string(to_string(type)));
      const GenericCalibration calibration = generic_calibration(minimal_spec(fuel, type));
      expect_complete_model(calibration.params);
      EXPECT_FALSE(calibration.derived.empty()) << "the defaults are reported";
    }
  }
}

TEST(GenericCalibration, CvtGetsARatioRange) {
  const VehicleParams p = generic_calibration(minimal_spec(FuelType::gasoline, TransmissionType::cvt)).params;
  EXPECT_EQ(p.gearbox.gear_count, 2);
  EXPECT_GT(p.gearbox.ratios[0], p.gearbox.ratios[1]);
  EXPECT_GT(p.gearbox.ratios[1], 0.0);
  EXPECT_TRUE(p.drivetrain.torque_converter);
}

TEST(GenericCalibration, TopGearRunsAtAPlausibleSpeedAt100kmh) {
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    const VehicleParams p = generic_calibration(minimal_spec(fuel)).params;
    const double rpm = 100.0 * rpm_per_kmh(p, p.gearbox.gear_count);
    EXPECT_GT(rpm, 1500.0) << to_string(fuel);
    EXPECT_LT(rpm, 3500.0) << to_string(fuel);
  }
}

TEST(GenericCalibration, FirstGearCanDriveOffAtWalkingPace) {
  // At about idle speed, first gear moves the car at 5–12 km/h.
  const VehicleParams p = generic_calibration(minimal_spec()).params;
  const double kmh_at_idle = p.engine.idle_speed_rpm / rpm_per_kmh(p, 1);
  EXPECT_GT(kmh_at_idle, 4.0);
  EXPECT_LT(kmh_at_idle, 12.0);
}

TEST(GenericCalibration, MaximumTorqueDefaultsFromRatedPower) {
  // ≈ P_rated/ω_rated × 1.25 (gasoline) or × 1.1 (diesel).
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    const VehicleParams p = generic_calibration(minimal_spec(fuel)).params;
    const double rated_torque_nm = p.engine.rated_power_kw * 1000.0 / rpm_to_radps(p.engine.rated_speed_rpm);
    EXPECT_NEAR(p.engine.max_torque_nm / rated_torque_nm, fuel == FuelType::diesel ? 1.1 : 1.25, 1e-9);
  }
}

TEST(GenericCalibration, ATurboGasolineWithItsPeakTorqueHoldsItFrom1500Rpm) {
  VehicleSpec spec = minimal_spec();
  spec.engine.turbo = true;
  const VehicleParams without_torque = generic_calibration(spec).params;
  spec.engine.peak_torque_nm = without_torque.engine.max_torque_nm;  // the same torque, now stated
  const VehicleParams with_torque = generic_calibration(spec).params;
  const double at_2000_kw = with_torque.engine.max_torque_nm * rpm_to_radps(2000.0) / 1000.0;
  EXPECT_NEAR(full_load_power_kw(with_torque.engine, 2000.0), std::min(at_2000_kw, with_torque.engine.rated_power_kw),
              0.5);
  EXPECT_LT(full_load_power_kw(without_torque.engine, 2000.0), full_load_power_kw(with_torque.engine, 2000.0));
  spec.engine.turbo = false;  // a naturally aspirated engine keeps CO2MPAS's shape
  EXPECT_EQ(generic_calibration(spec).params.engine.full_load_power_fraction,
            without_torque.engine.full_load_power_fraction);
}

TEST(GenericCalibration, WillansParametersFollowTheEngineType) {
  VehicleSpec spec = minimal_spec();
  spec.engine.turbo = false;
  spec.engine.cylinders = 4;
  const WillansParams expected = default_willans(FuelType::gasoline, false);
  const WillansParams w = generic_calibration(spec).params.willans;
  // b, c and a2 are the engine type's; a and l are adjusted for size and specific power, mildly.
  EXPECT_DOUBLE_EQ(w.b, expected.b);
  EXPECT_DOUBLE_EQ(w.c, expected.c);
  EXPECT_DOUBLE_EQ(w.a2, expected.a2);
  EXPECT_NEAR(w.a / expected.a, 1.0, 0.05);
  EXPECT_NEAR(w.l / expected.l, 1.0, 0.2);
  const WillansParams diesel = generic_calibration(minimal_spec(FuelType::diesel)).params.willans;
  EXPECT_DOUBLE_EQ(diesel.a, default_willans(FuelType::diesel, true).a);
}

TEST(GenericCalibration, GivenValuesAreKept) {
  VehicleSpec spec = minimal_spec(FuelType::diesel, TransmissionType::dct);
  spec.engine.rated_speed_rpm = 3500.0;
  spec.engine.peak_torque_nm = 340.0;
  spec.engine.idle_speed_rpm = 820.0;
  spec.engine.stroke_mm = 95.5;
  spec.engine.cylinders = 4;
  spec.transmission.gears = 6;
  spec.transmission.ratios = {3.56, 2.53, 1.68, 1.14, 0.86, 0.69};
  spec.transmission.final_drive = 3.45;
  spec.vehicle.test_mass_kg = 1520.0;
  spec.vehicle.road_load = RoadLoadSpec{110.0, 0.35, 0.031};
  spec.vehicle.dynamic_radius_mm = 304.0;
  spec.vehicle.start_stop = true;
  const VehicleParams p = generic_calibration(spec).params;
  EXPECT_EQ(p.id, "minimal");
  EXPECT_EQ(p.fuel, FuelType::diesel);
  EXPECT_EQ(p.gearbox.gear_count, 6);
  for (std::size_t g = 0; g < spec.transmission.ratios.size(); ++g) {
    EXPECT_DOUBLE_EQ(p.gearbox.ratios[g], spec.transmission.ratios[g]) << "gear " << g + 1;
  }
  EXPECT_DOUBLE_EQ(p.drivetrain.final_drive_ratio, 3.45);
  EXPECT_DOUBLE_EQ(p.road_load.mass_kg, 1520.0);
  EXPECT_DOUBLE_EQ(p.running_order_mass_kg, 1350.0);
  EXPECT_DOUBLE_EQ(p.road_load.f0_n, 110.0);
  EXPECT_DOUBLE_EQ(p.road_load.f1_n_per_kmh, 0.35);
  EXPECT_DOUBLE_EQ(p.road_load.f2_n_per_kmh2, 0.031);
  EXPECT_DOUBLE_EQ(p.dynamic_radius_m, 0.304);
  EXPECT_DOUBLE_EQ(p.engine.rated_speed_rpm, 3500.0);
  EXPECT_DOUBLE_EQ(p.engine.max_torque_nm, 340.0);
  EXPECT_DOUBLE_EQ(p.engine.idle_speed_rpm, 820.0);
  EXPECT_DOUBLE_EQ(p.engine.stroke_mm, 95.5);
  EXPECT_EQ(p.engine.cylinders, 4);
  EXPECT_DOUBLE_EQ(p.engine.capacity_cc, 1968.0);
  EXPECT_DOUBLE_EQ(p.engine.rated_power_kw, 110.0);
  EXPECT_TRUE(p.electrics.start_stop);
}

TEST(GenericCalibration, TheBatteryNotTheAlternatorBoundsRecuperation) {
  // A bigger battery takes more charge; either way a fraction of the alternator's rating.
  VehicleSpec spec = minimal_spec(FuelType::gasoline, TransmissionType::manual);
  spec.vehicle.battery_capacity_ah = 60.0;
  const VehicleParams small = generic_calibration(spec).params;
  spec.vehicle.battery_capacity_ah = 95.0;
  const VehicleParams large = generic_calibration(spec).params;
  EXPECT_NEAR(large.electrics.charge_acceptance_w / small.electrics.charge_acceptance_w, 95.0 / 60.0, 1e-9);
  EXPECT_GT(small.electrics.charge_acceptance_w, 100.0);
  EXPECT_LT(large.electrics.charge_acceptance_w, 0.5 * large.electrics.alternator_max_power_w);
}

TEST(GenericCalibration, TyreGivesTheWheelRadius) {
  VehicleSpec spec = minimal_spec();
  spec.vehicle.tyre = "225/40 R18";
  EXPECT_DOUBLE_EQ(generic_calibration(spec).params.dynamic_radius_m, dynamic_radius_m(*parse_tyre_code("225/40 R18")));
}

TEST(GenericCalibration, EngineSpeedPerVehicleSpeedGivesTheTopGear) {
  VehicleSpec spec = minimal_spec();
  spec.vehicle.n_v_ratio_rpm_per_kmh = 30.0;
  const VehicleParams p = generic_calibration(spec).params;
  EXPECT_NEAR(rpm_per_kmh(p, p.gearbox.gear_count), 30.0, 1e-9);
}

TEST(GenericCalibration, RatiosWithoutFinalDriveAreScaledToTheTopGear) {
  VehicleSpec spec = minimal_spec();
  spec.transmission.ratios = {3.5, 2.0, 1.3, 1.0, 0.8};
  spec.vehicle.n_v_ratio_rpm_per_kmh = 28.0;
  const VehicleParams p = generic_calibration(spec).params;
  EXPECT_EQ(p.gearbox.gear_count, 5);
  EXPECT_DOUBLE_EQ(p.gearbox.ratios[0], 3.5);
  EXPECT_NEAR(rpm_per_kmh(p, 5), 28.0, 1e-9);
}

TEST(GenericCalibration, GivenGearCountWithoutRatiosIsKept) {
  VehicleSpec spec = minimal_spec(FuelType::gasoline, TransmissionType::automatic);
  spec.transmission.gears = 9;
  EXPECT_EQ(generic_calibration(spec).params.gearbox.gear_count, 9);
}

TEST(GenericCalibration, HigherMaximumSpeedGivesALongerTopGear) {
  VehicleSpec slow = minimal_spec(), fast = minimal_spec();
  slow.vehicle.max_speed_kmh = 170.0;
  fast.vehicle.max_speed_kmh = 230.0;
  const VehicleParams ps = generic_calibration(slow).params, pf = generic_calibration(fast).params;
  EXPECT_LT(rpm_per_kmh(pf, pf.gearbox.gear_count), rpm_per_kmh(ps, ps.gearbox.gear_count));
}

TEST(GenericCalibration, AerodynamicsGiveTheRoadLoadWhenGiven) {
  VehicleSpec sleek = minimal_spec(), boxy = minimal_spec();
  sleek.vehicle.cd = 0.25;
  boxy.vehicle.cd = 0.40;
  EXPECT_LT(generic_calibration(sleek).params.road_load.f2_n_per_kmh2,
            generic_calibration(boxy).params.road_load.f2_n_per_kmh2);
  VehicleSpec suv = minimal_spec(), sedan = minimal_spec();
  suv.vehicle.body = "suv";
  sedan.vehicle.body = "sedan";
  EXPECT_GT(generic_calibration(suv).params.road_load.f2_n_per_kmh2,
            generic_calibration(sedan).params.road_load.f2_n_per_kmh2);
}

TEST(GenericCalibration, TestMassIsDerivedAboveTheRunningOrderMass) {
  const VehicleParams p = generic_calibration(minimal_spec()).params;
  EXPECT_DOUBLE_EQ(p.running_order_mass_kg, 1350.0);
  EXPECT_GT(p.road_load.mass_kg, p.running_order_mass_kg);
  VehicleSpec with_max = minimal_spec();
  with_max.vehicle.max_mass_kg = 1900.0;
  EXPECT_DOUBLE_EQ(generic_calibration(with_max).params.road_load.mass_kg, wltp_test_mass_kg(1350.0, 1900.0));
}

TEST(GenericCalibration, TestMassAloneGivesALowerRunningOrderMass) {
  VehicleSpec spec = minimal_spec();
  spec.vehicle.mass_kg.reset();
  spec.vehicle.test_mass_kg = 1500.0;
  const VehicleParams p = generic_calibration(spec).params;
  EXPECT_DOUBLE_EQ(p.road_load.mass_kg, 1500.0);
  EXPECT_LT(p.running_order_mass_kg, 1500.0);
  EXPECT_GT(p.running_order_mass_kg, 1300.0);
  expect_complete_model(p);
}

TEST(GenericCalibration, WltpTestMassAddsOptionalEquipmentAndPayloadShare) {
  // + 25 kg and 15 % of the remaining payload up to the maximum laden mass.
  EXPECT_NEAR(wltp_test_mass_kg(1400.0, 1900.0), 1400.0 + 25.0 + 0.15 * (1900.0 - 1425.0), 1e-9);
  for (double mass_kg : {900.0, 1400.0, 2200.0}) {
    EXPECT_GT(wltp_test_mass_kg(mass_kg, 1.3 * mass_kg), mass_kg);
    EXPECT_LT(wltp_test_mass_kg(mass_kg, 1.3 * mass_kg), 1.3 * mass_kg);
  }
  EXPECT_GT(wltp_test_mass_kg(1400.0, 2000.0), wltp_test_mass_kg(1400.0, 1800.0));
  EXPECT_GE(wltp_test_mass_kg(1400.0, 1400.0), 1400.0);
}

TEST(GenericCalibration, TransmissionTypeSetsTheLaunchDevice) {
  EXPECT_FALSE(generic_calibration(minimal_spec()).params.drivetrain.torque_converter);
  EXPECT_TRUE(generic_calibration(minimal_spec(FuelType::gasoline, TransmissionType::automatic))
                  .params.drivetrain.torque_converter);
  VehicleSpec automated = minimal_spec(FuelType::gasoline, TransmissionType::automatic);
  automated.transmission.torque_converter = false;
  EXPECT_FALSE(generic_calibration(automated).params.drivetrain.torque_converter);
  // A clutch launch holds the engine above idle.
  const VehicleParams manual = generic_calibration(minimal_spec()).params;
  EXPECT_GT(manual.drivetrain.clutch_launch_speed_rpm, manual.engine.idle_speed_rpm);
  EXPECT_LT(manual.drivetrain.clutch_launch_speed_rpm, manual.engine.rated_speed_rpm);
}

TEST(GenericCalibration, FourWheelDriveLosesTwoPercentInTheFinalDrive) {
  VehicleSpec awd = minimal_spec();
  awd.vehicle.driven_axles = DrivenAxles::awd;
  EXPECT_DOUBLE_EQ(generic_calibration(awd).params.drivetrain.final_drive_efficiency, 0.98);
  EXPECT_DOUBLE_EQ(generic_calibration(minimal_spec()).params.drivetrain.final_drive_efficiency, 1.0);
}

TEST(GenericCalibration, StartStopIsOffUnlessGiven) {
  EXPECT_FALSE(generic_calibration(minimal_spec()).params.electrics.start_stop);
  VehicleSpec spec = minimal_spec();
  spec.vehicle.start_stop = true;
  const VehicleParams p = generic_calibration(spec).params;
  EXPECT_TRUE(p.electrics.start_stop);
  EXPECT_LE(p.electrics.start_stop_min_coolant_c, p.thermal.thermostat_c) << "a warm engine can stop";
}

TEST(GenericCalibration, HighSpecificPowerMeansTurbo) {
  // 110 kW from 1.4 L (79 kW/L) is turbocharged; 70 kW from 1.6 L (44 kW/L) is not.
  VehicleSpec turbo = minimal_spec(), natural = minimal_spec();
  turbo.engine.rated_power_kw = 110.0;
  natural.engine.capacity_cc = 1598.0;
  natural.engine.rated_power_kw = 70.0;
  EXPECT_DOUBLE_EQ(generic_calibration(turbo).params.willans.a2, default_willans(FuelType::gasoline, true).a2);
  EXPECT_DOUBLE_EQ(generic_calibration(natural).params.willans.a2, default_willans(FuelType::gasoline, false).a2);
}

TEST(GenericCalibration, HigherSpecificPowerMeansMoreFriction) {
  VehicleSpec mild = minimal_spec(), sporty = minimal_spec();
  mild.engine.turbo = sporty.engine.turbo = true;
  mild.engine.rated_power_kw = 100.0;
  sporty.engine.rated_power_kw = 180.0;
  EXPECT_LT(generic_calibration(sporty).params.willans.l, generic_calibration(mild).params.willans.l);
}

}  // namespace
}  // namespace lab2road
