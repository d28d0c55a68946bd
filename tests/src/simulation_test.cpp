#include "simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "environment.hpp"
#include "test_vehicles.hpp"
#include "units.hpp"

namespace lab2road {
namespace {

using test::calibration;
using test::cycle;
using test::small_gasoline;

double co2_gkm(const VehicleParams& params, const std::string& name, SimulationOptions options = {}) {
  return simulate_procedure(params, cycle(name), options).co2_gkm;
}

TEST(Simulation, SmallGasolineCarOnAColdWltcIsInTheRealisticRange) {
  // The bound: a 1.4 L gasoline car of 1300 kg, WLTC 3b from a 23 °C cold start.
  const double gkm = co2_gkm(small_gasoline(), "wltc3b");
  EXPECT_GE(gkm, 110.0);
  EXPECT_LE(gkm, 170.0);
}

TEST(Simulation, WheelEnergyEqualsTheRoadLoadIntegral) {
  // Over a cycle from rest to rest on the flat, the inertial work telescopes to zero: the wheel
  // energy is ∫(F0 + F1·v + F2·v²)·v dt, computed here from the cycle alone.
  const VehicleParams params = small_gasoline();
  const TestProcedure procedure = cycle("wltc3b");
  SimulationOptions options;
  options.ambient_c = kReferenceTemp_c;  // ρ = ρ0
  const ProcedureResult result = simulate_procedure(params, procedure, options);
  const Trip& trip = procedure.segments[0].trip;
  const RoadLoadParams& road = params.road_load;
  double road_energy_j = 0.0;
  for (std::size_t k = 0; k + 1 < trip.size(); ++k) {
    const double v_kmh = (trip.speed_kmh[k] + trip.speed_kmh[k + 1]) / 2.0;
    if (v_kmh / 3.6 < kStandstillSpeed_mps) continue;
    const double force_n = road.f0_n + road.f1_n_per_kmh * v_kmh + road.f2_n_per_kmh2 * v_kmh * v_kmh;
    road_energy_j += force_n * v_kmh / 3.6 * (trip.time_s[k + 1] - trip.time_s[k]);
  }
  EXPECT_NEAR(result.segments[0].wheel_energy_kwh * 3.6e6, road_energy_j, 1e-6 * road_energy_j);
}

TEST(Simulation, StepLengthDoesNotChangeTheResult) {
  for (const char* file :
       {"paper_vehicle_1.vehicle.json", "paper_vehicle_6.vehicle.json", "camry_2018_xle.vehicle.json"}) {
    const VehicleParams params = calibration(file);
    SimulationOptions fine, coarse;
    fine.step_s = 0.1;
    coarse.step_s = 1.0;
    const double fine_gkm = co2_gkm(params, "wltc3b", fine);
    const double coarse_gkm = co2_gkm(params, "wltc3b", coarse);
    EXPECT_NEAR(fine_gkm / coarse_gkm, 1.0, 0.01) << file;
  }
}

TEST(Simulation, HighwayCycleBurnsLessPerKmThanCity) {
  for (const char* file :
       {"paper_vehicle_2.vehicle.json", "paper_vehicle_4.vehicle.json", "camry_2018_xle.vehicle.json"}) {
    const VehicleParams params = calibration(file);
    EXPECT_LT(co2_gkm(params, "hwfet"), co2_gkm(params, "udds")) << file;
  }
}

TEST(Simulation, ColdStartCostsMoreThanHotStart) {
  const VehicleParams params = small_gasoline();
  SimulationOptions cold, hot, freezing;
  cold.start_coolant_c = 23.0;
  hot.start_coolant_c = params.thermal.thermostat_c;
  freezing.ambient_c = -7.0;
  EXPECT_GT(co2_gkm(params, "wltc3b", cold), 1.02 * co2_gkm(params, "wltc3b", hot));
  EXPECT_GT(co2_gkm(params, "udds", freezing), co2_gkm(params, "udds", cold));
}

TEST(Simulation, MoreMassMoreDragMoreGradeMoreCo2) {
  const VehicleParams base = small_gasoline();
  const double base_gkm = co2_gkm(base, "wltc3b");
  VehicleParams heavy = base;
  heavy.road_load.mass_kg += 300;
  EXPECT_GT(co2_gkm(heavy, "wltc3b"), base_gkm);
  VehicleParams draggy = base;
  draggy.road_load.f2_n_per_kmh2 *= 1.3;
  EXPECT_GT(co2_gkm(draggy, "wltc3b"), base_gkm);

  // The same cycle uphill at a constant 2 % grade.
  TestProcedure uphill = cycle("wltc3b");
  Trip& trip = uphill.segments[0].trip;
  trip.grade_pct.assign(trip.size(), 2.0);
  EXPECT_GT(simulate_procedure(base, uphill, {}).co2_gkm, 1.1 * base_gkm);
}

TEST(Simulation, EveryEffectMovesCo2TheExpectedWay) {
  const VehicleParams base = small_gasoline();
  SimulationOptions hot_day;
  hot_day.ambient_c = 35.0;
  TestProcedure high = cycle("wltc3b");
  high.segments[0].trip.altitude_m.assign(high.segments[0].trip.size(), 1500.0);
  const auto run = [&](const char* effect, double strength) {
    VehicleParams params = base;
    set_effect(params.effects, effect, strength);
    return std::string(effect) == "altitude_engine" ? simulate_procedure(params, high, {}).co2_gkm
                                                    : co2_gkm(params, "wltc3b", hot_day);
  };
  const double hot_base = co2_gkm(base, "wltc3b", hot_day);
  const double high_base = simulate_procedure(base, high, {}).co2_gkm;
  EXPECT_GT(run("payload_mass", 200), hot_base);
  EXPECT_GT(run("rolling_resistance", 0.2), hot_base);
  EXPECT_LT(run("rolling_resistance", -0.2), hot_base);
  EXPECT_GT(run("aero_drag", 0.2), hot_base);
  EXPECT_GT(run("auxiliary_load_ambient", 0.1), hot_base);
  EXPECT_GT(run("auxiliary_load_constant", 0.5), hot_base);
  EXPECT_GT(run("altitude_engine", 0.05), high_base);
  EXPECT_GT(run("cold_start", 0.5), hot_base);
  EXPECT_GT(run("high_load", 0.5), hot_base);  // the WLTC's extra-high phase and its drive-offs
  for (const auto& info : effect_catalogue()) {
    const double base_gkm = info.name == "altitude_engine" ? high_base : hot_base;
    EXPECT_EQ(run(info.name.data(), 0.0), base_gkm) << info.name << " at zero strength changes nothing";
  }
}

TEST(Simulation, AcLoadNeedsHeatAndThinAirLowersDrag) {
  VehicleParams params = small_gasoline();
  set_effect(params.effects, "auxiliary_load_ambient", 0.1);
  SimulationOptions mild, hot;
  mild.ambient_c = 18.0;
  hot.ambient_c = 35.0;
  VehicleParams plain = small_gasoline();
  // Below 20 °C the A/C term does nothing.
  EXPECT_EQ(co2_gkm(params, "hwfet", mild), co2_gkm(plain, "hwfet", mild));
  EXPECT_GT(co2_gkm(params, "hwfet", hot), co2_gkm(plain, "hwfet", hot));
}

TEST(Simulation, PhasesAddUpToTheTotal) {
  const ProcedureResult result = simulate_procedure(small_gasoline(), cycle("wltc3b"), {});
  ASSERT_EQ(result.phases.size(), 4u);
  double co2_g = 0, distance_km = 0;
  for (const PhaseResult& phase : result.phases) {
    co2_g += phase.co2_g;
    distance_km += phase.distance_km;
  }
  EXPECT_NEAR(co2_g, result.co2_g, 1e-9 * result.co2_g);
  EXPECT_NEAR(distance_km, 23.27, 0.05);  // the WLTC 3b's distance
}

TEST(Simulation, Ftp75IsWeightedFromItsBags) {
  const ProcedureResult result = simulate_procedure(small_gasoline(), cycle("ftp75"), {});
  ASSERT_EQ(result.phases.size(), 3u);
  const PhaseResult &bag1 = result.phases[0], &bag2 = result.phases[1], &bag3 = result.phases[2];
  const double expected = 0.43 * (bag1.co2_g + bag2.co2_g) / (bag1.distance_km + bag2.distance_km) +
                          0.57 * (bag3.co2_g + bag2.co2_g) / (bag3.distance_km + bag2.distance_km);
  EXPECT_NEAR(result.co2_gkm, expected, 1e-9 * expected);
  EXPECT_GT(bag1.co2_gkm(), bag3.co2_gkm()) << "bag 1 starts cold, bag 3 after a 10-minute soak";
}

// The trace smoothing (VehicleParams::trace_acceleration_smoothing): on a steady ramp it changes
// nothing; on a trace that jitters by ±1 km/h from second to second it follows the jitter less, so
// less fuel is burnt in the seconds that happen to accelerate (the seconds that brake save only down
// to the cut-off); and over a cycle it keeps the wheel energy.
TEST(Simulation, TraceSmoothingChangesNothingOnARamp) {
  Trip ramp;
  for (int i = 0; i <= 10; ++i) {
    ramp.time_s.push_back(i);
    ramp.speed_kmh.push_back(3.6 * i);  // 1 m/s²
  }
  for (std::size_t k = 0; k + 1 < ramp.size(); ++k) {
    EXPECT_NEAR(trace_acceleration_mps2(ramp, k, 0.0), 1.0, 1e-12);
    EXPECT_NEAR(trace_acceleration_mps2(ramp, k, 1.0), 1.0, 1e-12);
  }
}

TEST(Simulation, TraceSmoothingFollowsJitterLess) {
  Trip trip;
  for (int i = 0; i <= 600; ++i) {
    trip.time_s.push_back(i);
    trip.speed_kmh.push_back(100.0 + (i % 2 == 0 ? -1.0 : 1.0));
  }
  EXPECT_NEAR(trace_acceleration_mps2(trip, 100, 1.0), 0.0, 1e-12);  // ¼·(+) + ½·(−) + ¼·(+)
  VehicleParams own = calibration("paper_vehicle_1.vehicle.json"), smoothed = own;
  smoothed.trace_acceleration_smoothing = 1.0;
  SimulationOptions warm;
  warm.start_coolant_c = own.thermal.thermostat_c;
  VehicleState a = initial_state(own, 90.0), b = initial_state(smoothed, 90.0);
  const double own_g = simulate_trip(own, a, trip, warm).co2_g;
  const double smoothed_g = simulate_trip(smoothed, b, trip, warm).co2_g;
  EXPECT_LT(smoothed_g, 0.99 * own_g);
}

TEST(Simulation, TraceSmoothingKeepsTheWheelEnergyOfACycle) {
  VehicleParams own = small_gasoline(), smoothed = own;
  smoothed.trace_acceleration_smoothing = 1.0;
  const TestProcedure wltc = cycle("wltc3b");
  const double own_kwh = simulate_procedure(own, wltc, {}).segments[0].wheel_energy_kwh;
  const double smoothed_kwh = simulate_procedure(smoothed, wltc, {}).segments[0].wheel_energy_kwh;
  EXPECT_NEAR(smoothed_kwh / own_kwh, 1.0, 0.005);
}

TEST(Simulation, GradeFromAltitude) {
  Trip trip;
  for (int i = 0; i <= 100; ++i) {
    trip.time_s.push_back(i);
    trip.speed_kmh.push_back(36.0);      // 10 m/s
    trip.altitude_m.push_back(0.5 * i);  // 0.5 m per 10 m: 5 %
  }
  const auto grade = trip_grade_pct(trip);
  EXPECT_NEAR(grade[10], 5.0, 0.01);
  EXPECT_NEAR(grade[99], 5.0, 0.01);
}

}  // namespace
}  // namespace lab2road
