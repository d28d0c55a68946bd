#include "gearbox.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "generic_calibration.hpp"
#include "io/vehicle_json.hpp"
#include "road_load.hpp"
#include "simulation.hpp"
#include "units.hpp"

#include "test_vehicles.hpp"

namespace lab2road {
namespace {

using test::calibration_files;

VehicleSpec compact_spec(TransmissionType type, int gears) {
  VehicleSpec spec;
  spec.id = "compact";
  spec.fuel = FuelType::gasoline;
  spec.engine.capacity_cc = 1395.0;
  spec.engine.rated_power_kw = 110.0;
  spec.transmission.type = type;
  spec.transmission.gears = gears;
  spec.vehicle.mass_kg = 1300.0;
  return spec;
}

VehicleParams manual_car() { return generic_calibration(compact_spec(TransmissionType::manual, 6)).params; }
VehicleParams automatic_car() { return generic_calibration(compact_spec(TransmissionType::automatic, 8)).params; }

double rpm_per_mps_per_ratio(const VehicleParams& p) {
  return p.drivetrain.final_drive_ratio * kRpmPerRadps / p.dynamic_radius_m;
}

// Engine power to drive on the flat at a speed and acceleration (wheels through a ~93 % drivetrain,
// plus about 1 kW of auxiliaries and electrics).
double demand_kw(const VehicleParams& p, double speed_mps, double accel_mps2) {
  const double wheel_kw = wheel_force_n(p.road_load, {}, speed_mps, accel_mps2, 0.0, 1.0) * speed_mps / 1000.0;
  return std::max(0.0, wheel_kw) / 0.93 + 1.0;
}

GearChoice choose(const VehicleParams& p, GearState& state, double speed_mps, double accel_mps2, double dt_s = 1.0) {
  return choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio(p), state, speed_mps, accel_mps2,
                     demand_kw(p, speed_mps, accel_mps2), dt_s);
}

int steady_gear(const VehicleParams& p, double speed_kmh) {
  GearState fresh;
  return choose(p, fresh, kmh_to_mps(speed_kmh), 0.0).gear;
}

TEST(Gearbox, GenericRatiosDecreaseToTheTopRatio) {
  for (int gears = 1; gears <= kMaxGears; ++gears) {
    const std::vector<double> ratios = generic_gear_ratios(gears, 0.8);
    ASSERT_EQ(ratios.size(), static_cast<std::size_t>(gears));
    EXPECT_DOUBLE_EQ(ratios.back(), 0.8) << gears << " gears";
    EXPECT_NEAR(ratios.front() / ratios.back(), typical_ratio_spread(gears), 1e-9) << gears << " gears";
    for (std::size_t i = 1; i < ratios.size(); ++i) EXPECT_LT(ratios[i], ratios[i - 1]) << gears << " gears";
  }
}

TEST(Gearbox, GenericRatiosAreAGeometricProgression) {
  const std::vector<double> ratios = generic_gear_ratios(6, 0.75);
  const double step = ratios[0] / ratios[1];
  for (std::size_t i = 1; i + 1 < ratios.size(); ++i) EXPECT_NEAR(ratios[i] / ratios[i + 1], step, 1e-9);
}

TEST(Gearbox, RatioSpreadGrowsWithGearCount) {
  for (int gears = 2; gears <= kMaxGears; ++gears)
    EXPECT_GE(typical_ratio_spread(gears), typical_ratio_spread(gears - 1));
  // A six-speed manual spans about 4–7 from first to top.
  EXPECT_GT(typical_ratio_spread(6), 4.0);
  EXPECT_LT(typical_ratio_spread(6), 7.0);
}

TEST(Gearbox, NeutralAtStandstill) {
  for (TransmissionType type :
       {TransmissionType::manual, TransmissionType::automatic, TransmissionType::dct, TransmissionType::cvt}) {
    const VehicleParams p = generic_calibration(compact_spec(type, 6)).params;
    GearState state;
    state.gear = 2;
    const GearChoice choice = choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio(p), state, 0.0, 0.0, 1.0, 1.0);
    EXPECT_EQ(choice.gear, 0) << to_string(type);
    EXPECT_EQ(choice.gearbox_speed_rpm, 0.0) << to_string(type);
    EXPECT_EQ(state.gear, 0) << to_string(type);
  }
}

TEST(Gearbox, GearboxSpeedFollowsTheChosenGear) {
  const VehicleParams p = manual_car();
  GearState state;
  const double v_mps = kmh_to_mps(50.0);
  const GearChoice choice = choose(p, state, v_mps, 0.0);
  ASSERT_GE(choice.gear, 1);
  EXPECT_NEAR(choice.gearbox_speed_rpm,
              v_mps * rpm_per_mps_per_ratio(p) * p.gearbox.ratios[static_cast<std::size_t>(choice.gear - 1)], 1e-9);
}

TEST(Gearbox, ManualPicksHigherGearAtHigherSteadySpeed) {
  const VehicleParams p = manual_car();
  int previous = 0;
  for (double speed_kmh : {15.0, 30.0, 45.0, 60.0, 80.0, 100.0, 130.0}) {
    const int gear = steady_gear(p, speed_kmh);
    EXPECT_GE(gear, previous) << speed_kmh << " km/h";
    previous = gear;
  }
  EXPECT_GT(steady_gear(p, 130.0), steady_gear(p, 15.0));
  EXPECT_EQ(steady_gear(p, 130.0), p.gearbox.gear_count);
}

TEST(Gearbox, ManualSteadyGearIsWithinTheWltpSpeedWindow) {
  const VehicleParams p = manual_car();
  const EngineParams& e = p.engine;
  for (double speed_kmh = 20.0; speed_kmh <= 160.0; speed_kmh += 10.0) {
    GearState state;
    const GearChoice choice = choose(p, state, kmh_to_mps(speed_kmh), 0.0);
    ASSERT_GE(choice.gear, 1) << speed_kmh << " km/h";
    const double min_rpm = choice.gear == 1   ? e.idle_speed_rpm
                           : choice.gear == 2 ? 0.9 * e.idle_speed_rpm
                                              : e.idle_speed_rpm + 0.125 * (e.rated_speed_rpm - e.idle_speed_rpm);
    EXPECT_GE(choice.gearbox_speed_rpm, min_rpm) << speed_kmh << " km/h, gear " << choice.gear;
    EXPECT_LE(choice.gearbox_speed_rpm, e.max_gear_speed_rpm) << speed_kmh << " km/h, gear " << choice.gear;
  }
}

TEST(Gearbox, ManualHeavyDemandPicksALowerGear) {
  const VehicleParams p = manual_car();
  const double v_mps = kmh_to_mps(60.0);
  GearState light_state, heavy_state;
  const int light = choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio(p), light_state, v_mps, 0.0, 5.0, 1.0).gear;
  const int heavy = choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio(p), heavy_state, v_mps, 1.5,
                                0.8 * p.engine.rated_power_kw, 1.0)
                        .gear;
  EXPECT_LT(heavy, light);
}

TEST(Gearbox, ManualHoldsAGearForTheMinimumTime) {
  const VehicleParams p = manual_car();
  const double k = rpm_per_mps_per_ratio(p);
  // A speed where 3rd turns at 2500 rpm: 3rd still works, but a cruising driver would pick a higher gear.
  const double v_mps = 2500.0 / (k * p.gearbox.ratios[2]);
  ASSERT_GT(steady_gear(p, mps_to_kmh(v_mps)), 3);
  const double dt_s = 0.5;
  GearState state{3, 0.0};
  double held_s = 0.0;
  int gear = 3;
  for (int i = 0; i < 20 && gear == 3; ++i) {
    gear = choose(p, state, v_mps, 0.0, dt_s).gear;
    if (gear == 3) held_s += dt_s;
  }
  EXPECT_GE(held_s, p.gearbox.min_gear_hold_s);
  EXPECT_LE(held_s, p.gearbox.min_gear_hold_s + dt_s);
  EXPECT_GT(gear, 3) << "shifts up once the hold time has passed";
}

TEST(Gearbox, ManualDoesNotHoldAGearThatNoLongerWorks) {
  const VehicleParams p = manual_car();
  GearState state{p.gearbox.gear_count, 0.0};  // just shifted into top gear
  const GearChoice choice = choose(p, state, kmh_to_mps(20.0), 0.0, 0.5);
  EXPECT_LT(choice.gear, p.gearbox.gear_count) << "top gear at 20 km/h would lug below its minimum speed";
}

TEST(Gearbox, GearSpeedNeverExceedsTheMaximumAtPlausibleSpeeds) {
  std::vector<VehicleParams> cars{manual_car(), automatic_car(),
                                  generic_calibration(compact_spec(TransmissionType::dct, 7)).params};
  for (const auto& file : calibration_files()) cars.push_back(load_vehicle(file).params);
  for (const VehicleParams& p : cars) {
    for (double accel_mps2 : {-1.5, 0.0, 1.0, 2.5}) {
      GearState carried;
      for (double speed_kmh = 1.0; speed_kmh <= 160.0; speed_kmh += 1.0) {
        GearState fresh;
        for (GearState* state : {&fresh, &carried}) {
          const GearChoice choice = choose(p, *state, kmh_to_mps(speed_kmh), accel_mps2);
          EXPECT_LE(choice.gearbox_speed_rpm, p.engine.max_gear_speed_rpm)
              << p.id << " at " << speed_kmh << " km/h, " << accel_mps2 << " m/s², gear " << choice.gear;
        }
      }
    }
  }
}

TEST(Gearbox, AutomaticUpshiftsAsItAccelerates) {
  VehicleParams p = automatic_car();
  p.gearbox.kickdown_load_share = 1.0;  // the shift speeds alone; the load axis has its own tests below
  GearState state;
  int previous = 0;
  for (double speed_kmh = 1.0; speed_kmh <= 130.0; speed_kmh += 3.6) {
    const int gear = choose(p, state, kmh_to_mps(speed_kmh), 1.0).gear;
    EXPECT_GE(gear, previous) << speed_kmh << " km/h";
    previous = gear;
  }
  EXPECT_GE(previous, p.gearbox.gear_count - 2);
}

TEST(Gearbox, AutomaticDownshiftsAsItSlowsDown) {
  const VehicleParams p = automatic_car();
  GearState state;
  choose(p, state, kmh_to_mps(120.0), 0.0);
  const int cruising = choose(p, state, kmh_to_mps(120.0), 0.0).gear;
  int previous = cruising;
  for (double speed_kmh = 120.0; speed_kmh >= 5.0; speed_kmh -= 2.0) {
    const int gear = choose(p, state, kmh_to_mps(speed_kmh), -1.0).gear;
    EXPECT_LE(gear, previous) << speed_kmh << " km/h";
    previous = gear;
  }
  EXPECT_LT(previous, cruising);
  EXPECT_LE(previous, 2);
}

TEST(Gearbox, AutomaticKicksDownForFullPower) {
  const VehicleParams p = automatic_car();
  const double v_mps = kmh_to_mps(80.0);
  GearState cruising;
  const int light = choose(p, cruising, v_mps, 0.0).gear;
  GearState kick = cruising;
  const int heavy =
      choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio(p), kick, v_mps, 2.0, 0.85 * p.engine.rated_power_kw, 1.0)
          .gear;
  EXPECT_LT(heavy, light);
}

// The shift map's load axis: hard acceleration at 80 km/h holds a lower gear than a light one, in which
// the engine turns faster (below rated speed) and has more power in hand; the lower gear's share of
// its full load is smaller than the upper gear's would be.
TEST(Gearbox, AutomaticHoldsALowerGearUnderHardAcceleration) {
  const VehicleParams p = automatic_car();
  VehicleParams without = p;
  without.gearbox.kickdown_load_share = 1.0;
  const double v_mps = kmh_to_mps(80.0);
  const double hard_kw = 0.45 * p.engine.rated_power_kw;
  const auto gear_at = [&](const VehicleParams& car, double kw, double accel_mps2 = 1.5) {
    GearState state;
    state.gear = car.gearbox.gear_count;
    return choose_gear(car.gearbox, car.engine, rpm_per_mps_per_ratio(car), state, v_mps, accel_mps2, kw, 1.0).gear;
  };
  const int held = gear_at(p, hard_kw);
  EXPECT_LT(held, gear_at(without, hard_kw));
  const double held_rpm = v_mps * rpm_per_mps_per_ratio(p) * p.gearbox.ratios[static_cast<std::size_t>(held - 1)];
  EXPECT_LE(held_rpm, p.engine.rated_speed_rpm);
  // The same power at a light pedal (0.5 m/s² at 80 km/h: 11 m²/s³, as a lab cycle asks): its own gear.
  EXPECT_EQ(gear_at(p, hard_kw, 0.5), gear_at(without, hard_kw, 0.5));
}

// FTP-75's and HWFET's accelerations ask less than the load axis's power share: not one gear changes
// (the CO2 is the same to the last bit); US06's hard driving is kicked down and burns more.
TEST(Gearbox, KickDownLeavesTheLabCyclesGearsAlone) {
  for (const TransmissionType type : {TransmissionType::automatic, TransmissionType::dct}) {
    const VehicleParams p = generic_calibration(compact_spec(type, type == TransmissionType::dct ? 7 : 8)).params;
    ASSERT_LT(p.gearbox.kickdown_load_share, 1.0);
    VehicleParams without = p;
    without.gearbox.kickdown_load_share = 1.0;
    const auto co2 = [](const VehicleParams& car, const char* name) {
      return simulate_procedure(car, test::cycle(name), {}).co2_g;
    };
    for (const char* name : {"udds", "hwfet"}) {
      EXPECT_DOUBLE_EQ(co2(p, name), co2(without, name)) << to_string(type) << " " << name;
    }
    EXPECT_GT(co2(p, "us06"), 1.005 * co2(without, "us06")) << to_string(type);
  }
}

// A calibrated shift table (gears fitted from measured engine speed) keeps its own gears.
TEST(Gearbox, ACalibratedSpeedTableHasNoLoadAxis) {
  VehicleParams p = automatic_car();
  p.gearbox.shift_by_speed_table = true;
  VehicleParams without = p;
  without.gearbox.kickdown_load_share = 1.0;
  for (double share = 0.3; share <= 0.8; share += 0.1) {
    GearState a, b;
    a.gear = b.gear = p.gearbox.gear_count;
    const double kw = share * p.engine.rated_power_kw, v_mps = kmh_to_mps(90.0);
    EXPECT_EQ(choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio(p), a, v_mps, 1.0, kw, 1.0).gear,
              choose_gear(without.gearbox, without.engine, rpm_per_mps_per_ratio(p), b, v_mps, 1.0, kw, 1.0).gear)
        << share;
  }
}

TEST(Gearbox, GenericShiftSpeedsHaveHysteresis) {
  const VehicleParams p = automatic_car();
  const GearboxParams& g = p.gearbox;
  for (int gear = 1; gear < g.gear_count; ++gear) {
    const auto up = static_cast<std::size_t>(gear - 1);  // from gear to gear + 1
    const auto down = static_cast<std::size_t>(gear);    // from gear + 1 back to gear
    EXPECT_GT(g.upshift_speed_mps[up], g.downshift_speed_mps[down]) << "gear " << gear;
    if (gear > 1) {
      EXPECT_GT(g.upshift_speed_mps[up], g.upshift_speed_mps[up - 1]) << "gear " << gear;
    }
  }
}

TEST(Gearbox, CvtSpeedStaysInTheRatioRangeAndRisesWithDemand) {
  const VehicleParams p = generic_calibration(compact_spec(TransmissionType::cvt, 2)).params;
  const double k = rpm_per_mps_per_ratio(p);
  for (double speed_kmh : {10.0, 50.0, 120.0}) {
    const double v_mps = kmh_to_mps(speed_kmh);
    double previous_rpm = 0.0;
    for (double demand : {0.0, 10.0, 40.0, 100.0}) {
      GearState state;
      const GearChoice choice = choose_gear(p.gearbox, p.engine, k, state, v_mps, 0.0, demand, 1.0);
      EXPECT_EQ(choice.gear, 1);
      EXPECT_GE(choice.gearbox_speed_rpm, v_mps * k * p.gearbox.ratios[1] - 1e-9);
      EXPECT_LE(choice.gearbox_speed_rpm, v_mps * k * p.gearbox.ratios[0] + 1e-9);
      EXPECT_GE(choice.gearbox_speed_rpm, previous_rpm);
      previous_rpm = choice.gearbox_speed_rpm;
    }
  }
}

TEST(Gearbox, TimeInGearAccumulatesAndResetsOnShift) {
  const VehicleParams p = manual_car();
  GearState state;
  choose(p, state, kmh_to_mps(50.0), 0.0, 0.5);
  choose(p, state, kmh_to_mps(50.0), 0.0, 0.5);
  EXPECT_DOUBLE_EQ(state.time_in_gear_s, 1.0);
  choose(p, state, 0.0, 0.0, 0.5);  // stop: neutral
  EXPECT_EQ(state.gear, 0);
  EXPECT_DOUBLE_EQ(state.time_in_gear_s, 0.5);
}

TEST(Gearbox, TransmissionNames) {
  EXPECT_EQ(to_string(TransmissionType::manual), "manual");
  EXPECT_EQ(to_string(TransmissionType::automatic), "automatic");
  EXPECT_EQ(to_string(TransmissionType::dct), "dct");
  EXPECT_EQ(to_string(TransmissionType::cvt), "cvt");
}

}  // namespace
}  // namespace lab2road
