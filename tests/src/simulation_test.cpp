#include "simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "environment.hpp"
#include "io/trip_csv.hpp"
#include "key_off.hpp"
#include "test_vehicles.hpp"
#include "units.hpp"
#include "validation.hpp"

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
  // high_load scales a calibrated extra (the shape at factor 1, on US06); the generic model has none
  // of its own, and the effect adds its engine type's shape times the strength.
  VehicleParams calibrated = base;
  calibrated.high_load = calibrated.high_load_shape;
  VehicleParams more = calibrated;
  set_effect(more.effects, "high_load", 0.5);
  EXPECT_GT(co2_gkm(more, "us06", {}), co2_gkm(calibrated, "us06", {}));
  EXPECT_GT(run("high_load", 0.5), hot_base) << "the engine type's shape, scaled, in the generic model";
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

// The Camry's test 61811011 (ANL D3): a cold UDDS, the 10-minute key-off soak, a hot UDDS, measured
// fuel flow throughout. Its calibration (on the warm UDDS 61811012) predicts it.
struct SoakTrip {
  VehicleParams params = load_vehicle(test::source_file("calibrations/camry_2018_xle_udds.model.json")).params;
  Trip trip =
      read_trip_csv(test::shared_data("real/anl_d3_2018_toyota_camry/61811011_udds_cold_soak_udds_hot.trip.csv"));

  TripResult simulate(const Trip& t, bool history) const {
    SimulationOptions options;
    options.record_history = history;
    VehicleState state = initial_state(params, start_coolant_c(t, options));
    return simulate_trip(params, state, t, options);
  }
  double measured_co2_g() const {
    const std::vector<double> rate = measured_co2_gps(trip, params.fuel_constants);
    return integrate_trip(trip, rate, trip.time_s.front(), trip.time_s.back()).co2_g;
  }
};

TEST(Simulation, AKeyOffSoakBurnsNothingAndTheCoolantCools) {
  const SoakTrip soak;
  const std::vector<KeyOff> key_offs = find_key_offs(soak.trip);
  ASSERT_EQ(key_offs.size(), 1u);
  const double from_s = soak.trip.time_s[key_offs[0].first], to_s = soak.trip.time_s[key_offs[0].last];
  EXPECT_NEAR(to_s - from_s, 600.0, 10.0);  // the laboratory's 10-minute soak

  const TripResult result = soak.simulate(soak.trip, true);
  EXPECT_DOUBLE_EQ(result.key_off_s, to_s - from_s);
  double soak_start_c = std::numeric_limits<double>::quiet_NaN(), previous_c = 0.0, soak_end_c = 0.0;
  for (const StepRecord& record : result.history) {
    if (record.time_s < from_s || record.time_s >= to_s) continue;
    EXPECT_EQ(record.output.fuel_gps, 0.0) << record.time_s;
    EXPECT_FALSE(record.output.engine_on) << record.time_s;
    if (std::isnan(soak_start_c)) soak_start_c = previous_c = record.output.coolant_c;
    EXPECT_LE(record.output.coolant_c, previous_c) << record.time_s;
    previous_c = soak_end_c = record.output.coolant_c;
  }
  // Warm after the cold UDDS, cooled over the soak, still well above the 23 °C cell at the restart.
  EXPECT_GT(soak_start_c, 70.0);
  EXPECT_LT(soak_end_c, soak_start_c - 3.0);
  EXPECT_GT(soak_end_c, 40.0);
}

TEST(Simulation, TheSoakTripIsPredictedCloserThanIdlingThroughIt) {
  const SoakTrip soak;
  const double measured_g = soak.measured_co2_g();
  const TripResult soaked = soak.simulate(soak.trip, false);
  Trip without_fuel = soak.trip;  // no signal shows the key-off: the model idles through the soak
  without_fuel.fuel_ccps.clear();
  const TripResult idled = soak.simulate(without_fuel, false);
  EXPECT_EQ(idled.key_off_s, 0.0);
  // What idling through it costs: about the car's measured warm idle, the standstills after the soak.
  const std::vector<KeyOff> key_offs = find_key_offs(soak.trip);
  ASSERT_EQ(key_offs.size(), 1u);
  const std::vector<double> measured_gps = measured_co2_gps(soak.trip, soak.params.fuel_constants);
  double idle_co2_g = 0.0, idle_s = 0.0;
  for (std::size_t i = key_offs[0].last + 60; i + 1 < soak.trip.size(); ++i) {
    if (soak.trip.speed_kmh[i] > 0.0 || soak.trip.speed_kmh[i + 1] > 0.0 || measured_gps[i] <= 0.0) continue;
    const double dt_s = soak.trip.time_s[i + 1] - soak.trip.time_s[i];
    idle_co2_g += measured_gps[i] * dt_s;
    idle_s += dt_s;
  }
  ASSERT_GT(idle_s, 100.0);
  const double idling_soak_g = idle_co2_g / idle_s * soaked.key_off_s;
  EXPECT_NEAR((idled.co2_g - soaked.co2_g) / idling_soak_g, 1.0, 0.35);
  // The stated tolerance of a calibrated car on its other city tests (docs/validation.md): ±5 %.
  EXPECT_NEAR(soaked.co2_g / measured_g - 1.0, 0.0, 0.05);
  EXPECT_LT(std::abs(soaked.co2_g - measured_g), std::abs(idled.co2_g - measured_g));
}

TEST(Simulation, Sc03RunsTheAcAndOtherCyclesDoNot) {
  const VehicleParams params = calibration("camry_2018_xle.vehicle.json");
  const double sc03_gkm = co2_gkm(params, "sc03");
  SimulationOptions ac_off;
  ac_off.air_conditioning = AcMode::off;
  const double sc03_off_gkm = co2_gkm(params, "sc03", ac_off);
  // The compressor's 1–3 kW over 600 s and 5.8 km: 10–40 % more CO2 on a mid-size car.
  EXPECT_GT(sc03_gkm, 1.10 * sc03_off_gkm);
  EXPECT_LT(sc03_gkm, 1.40 * sc03_off_gkm);
  // At the lab's 23 °C the A/C is off unless asked for, and automatic mode leaves it off there too.
  SimulationOptions automatic;
  automatic.air_conditioning = AcMode::automatic;
  EXPECT_DOUBLE_EQ(co2_gkm(params, "ftp75", automatic), co2_gkm(params, "ftp75"));
  SimulationOptions hot_automatic = automatic;
  hot_automatic.ambient_c = 35.0;
  SimulationOptions hot = hot_automatic;
  hot.air_conditioning = AcMode::off;
  EXPECT_GT(co2_gkm(params, "hwfet", hot_automatic), co2_gkm(params, "hwfet", hot));
}

VehicleParams electric_compact() { return generic_calibration(test::electric_compact_spec()).params; }

TEST(SimulationElectric, AnElectricCarCountsItsEnergyAtTheBatteryAndTheWall) {
  const VehicleParams params = electric_compact();
  for (const char* name : {"udds", "hwfet", "wltc3b"}) {
    const ProcedureResult result = simulate_procedure(params, cycle(name), {});
    EXPECT_EQ(result.co2_g, 0.0);
    // Compact electric cars use 100–250 Wh/km from the wall on these cycles (EPA 2022 list).
    EXPECT_GT(result.wall_wh_per_km, 100.0) << name;
    EXPECT_LT(result.wall_wh_per_km, 250.0) << name;
    // The wall gives more than the cells gave (charger and charging losses); the cells give less than
    // the wheels' positive work over 0.8 (recuperation returns part of the braking).
    EXPECT_GT(result.wall_wh, result.battery_wh / params.electric_drive.charger.efficiency) << name;
    const TripResult& trip = result.segments.front();
    EXPECT_LT(result.battery_wh, 1000.0 * trip.positive_wheel_energy_kwh / 0.8) << name;
    // The state of charge fell by the cells' energy over the capacity.
    EXPECT_NEAR(result.start_soc - result.end_soc,
                result.battery_wh / (1000.0 * params.electric_drive.battery.capacity_kwh), 1e-9)
        << name;
    double phases_wh = 0.0;
    for (const PhaseResult& phase : result.phases) phases_wh += phase.wall_wh;
    EXPECT_FALSE(result.phases.empty()) << name;
    EXPECT_NEAR(phases_wh, result.wall_wh, 1e-9 * result.wall_wh) << name;
  }
}

TEST(SimulationElectric, TheEnergyDoesNotDependOnTheStepLength) {
  const VehicleParams params = electric_compact();
  SimulationOptions fine;
  fine.step_s = 0.1;
  for (const char* name : {"udds", "wltc3b"}) {
    const double coarse_wh = simulate_procedure(params, cycle(name), {}).wall_wh_per_km;
    EXPECT_NEAR(simulate_procedure(params, cycle(name), fine).wall_wh_per_km, coarse_wh, 0.01 * coarse_wh) << name;
  }
}

TEST(SimulationElectric, HeavierAndDraggierCarsUseMore) {
  const VehicleParams base = electric_compact();
  VehicleParams heavy = base, draggy = base;
  heavy.road_load.mass_kg += 400.0;
  draggy.road_load.f2_n_per_kmh2 *= 1.3;
  const double base_wh = simulate_procedure(base, cycle("udds"), {}).wall_wh_per_km;
  EXPECT_GT(simulate_procedure(heavy, cycle("udds"), {}).wall_wh_per_km, base_wh);
  EXPECT_GT(simulate_procedure(draggy, cycle("udds"), {}).wall_wh_per_km, base_wh);
}

// Battery and cabin temperature (docs/model.md): nothing in the lab; in the cold the cabin's heater
// and the cold cells cost energy, what they drew is reported, and the books still close.
TEST(SimulationElectric, TheLabHasNoClimateOrBatteryHeating) {
  const VehicleParams params = electric_compact();
  for (const char* name : {"udds", "hwfet"}) {
    const ProcedureResult result = simulate_procedure(params, cycle(name), {});
    EXPECT_EQ(result.cabin_climate_wh, 0.0) << name;
    EXPECT_EQ(result.battery_heating_wh, 0.0) << name;
    // The cells warm only by their own I²R: a fraction of a kelvin.
    EXPECT_GE(result.end_battery_c, 23.0) << name;
    EXPECT_LT(result.end_battery_c, 24.0) << name;
  }
}

TEST(SimulationElectric, ColdDaysCostMoreTheColderAndAHeatPumpLess) {
  VehicleParams resistive = electric_compact();
  VehicleParams pump = resistive;
  pump.electric_drive.cabin_climate.heating = CabinHeating::heat_pump;
  const double lab_wh = simulate_procedure(resistive, cycle("udds"), {}).wall_wh_per_km;
  double previous_wh = lab_wh;
  for (double ambient_c : {10.0, 0.0, -7.0, -20.0}) {
    SimulationOptions options;
    options.ambient_c = ambient_c;
    const ProcedureResult cold = simulate_procedure(resistive, cycle("udds"), options);
    const ProcedureResult pumped = simulate_procedure(pump, cycle("udds"), options);
    EXPECT_GT(cold.wall_wh_per_km, previous_wh) << ambient_c;
    EXPECT_LT(pumped.wall_wh_per_km, cold.wall_wh_per_km) << ambient_c;
    EXPECT_GT(cold.cabin_climate_wh, 0.0) << ambient_c;
    // What the cabin and the pack's heater drew is part of what the cells gave; the rest is at least
    // the drive's energy in the lab's warmth (cold cells lose more, cold tyres roll harder).
    const double lab_battery_wh = simulate_procedure(resistive, cycle("udds"), {}).battery_wh;
    EXPECT_GT(cold.battery_wh - cold.cabin_climate_wh - cold.battery_heating_wh, lab_battery_wh) << ambient_c;
    EXPECT_NEAR(cold.start_soc - cold.end_soc,
                cold.battery_wh / (1000.0 * resistive.electric_drive.battery.capacity_kwh), 1e-9)
        << ambient_c;
    // The pack's heater runs only below its threshold.
    EXPECT_EQ(cold.battery_heating_wh > 0.0, ambient_c < resistive.electric_drive.battery_thermal.heater_on_below_c)
        << ambient_c;
    previous_wh = cold.wall_wh_per_km;
  }
  // At −7 °C with the heater on, city range falls by 20–41 % in published tests (docs/model.md; AAA
  // 2019: 41 % with resistive heaters, 1/(1 − 0.41) = 1.69 the energy): the energy per km rises by 25–80 %
  // (the model: about 1.7); a heat pump takes less.
  SimulationOptions winter;
  winter.ambient_c = -7.0;
  const double winter_wh = simulate_procedure(resistive, cycle("udds"), winter).wall_wh_per_km;
  EXPECT_GT(winter_wh / lab_wh, 1.25);
  EXPECT_LT(winter_wh / lab_wh, 1.80);
  EXPECT_GT(simulate_procedure(pump, cycle("udds"), winter).wall_wh_per_km / lab_wh, 1.1);
}

TEST(SimulationElectric, TheColdEnergyDoesNotDependOnTheStepLength) {
  const VehicleParams params = electric_compact();
  SimulationOptions coarse, fine;
  coarse.ambient_c = fine.ambient_c = -15.0;
  fine.step_s = 0.1;
  const double coarse_wh = simulate_procedure(params, cycle("udds"), coarse).wall_wh_per_km;
  EXPECT_NEAR(simulate_procedure(params, cycle("udds"), fine).wall_wh_per_km, coarse_wh, 0.01 * coarse_wh);
}

// Winter (docs/model.md, *Winter*): a colder day costs more, monotonically; the engine warms more
// slowly with the heater; a warm engine on a mild day is what it was.
TEST(Simulation, WinterCostsMoreTheColderTheDay) {
  const VehicleParams params = small_gasoline();
  double previous_gkm = 0.0;
  for (double ambient_c : {23.0, 15.0, 5.0, -7.0, -15.0}) {
    SimulationOptions options;
    options.ambient_c = ambient_c;
    const double gkm = co2_gkm(params, "ftp75", options);
    EXPECT_GT(gkm, previous_gkm) << ambient_c << " °C";
    previous_gkm = gkm;
  }
  // The 20 °F FTP of the EPA cars costs 17 % more than the 75 °F one on average (docs/validation.md).
  SimulationOptions lab, winter;
  lab.ambient_c = 23.0;
  winter.ambient_c = -6.7;
  const double ratio = co2_gkm(params, "ftp75", winter) / co2_gkm(params, "ftp75", lab);
  EXPECT_GT(ratio, 1.08);
  EXPECT_LT(ratio, 1.30);
}

TEST(Simulation, WinterLeavesTheLabAndTheWarmEngineUnchanged) {
  // The winter parameters set to nothing: at 23 °C the cold start is the same, and a hot HWFET at
  // 20 °C too (the tyres' and the gearbox's winter terms start below 20 and 23 °C).
  const VehicleParams params = small_gasoline();
  VehicleParams no_winter = params;
  no_winter.willans.winter_friction_per_k = 0.0;
  no_winter.drivetrain.winter_loss_per_k = 0.0;
  no_winter.road_load.tyre_rolling_per_k = 0.0;
  no_winter.thermal.heater_core_w_per_k = 0.0;
  no_winter.thermal.heater_blower_w_per_kw = 0.0;
  SimulationOptions lab;
  lab.ambient_c = 23.0;
  EXPECT_DOUBLE_EQ(co2_gkm(params, "ftp75", lab), co2_gkm(no_winter, "ftp75", lab));
  SimulationOptions mild;
  mild.ambient_c = 20.0;
  EXPECT_DOUBLE_EQ(co2_gkm(params, "hwfet", mild), co2_gkm(no_winter, "hwfet", mild));
}

TEST(Simulation, HeaterLengthensTheWinterWarmUp) {
  const VehicleParams params = small_gasoline();
  VehicleParams no_heater = params;
  no_heater.thermal.heater_core_w_per_k = 0.0;
  SimulationOptions winter;
  winter.ambient_c = -7.0;
  winter.record_history = true;
  const auto seconds_below_70c = [&winter](const VehicleParams& p) {
    const ProcedureResult r = simulate_procedure(p, cycle("udds"), winter);
    double seconds = 0.0;
    for (const StepRecord& step : r.segments.front().history) seconds += step.output.coolant_c < 70.0 ? 1.0 : 0.0;
    return seconds;
  };
  EXPECT_GT(seconds_below_70c(params), 1.1 * seconds_below_70c(no_heater));
  EXPECT_GT(co2_gkm(params, "udds", winter), co2_gkm(no_heater, "udds", winter));
}

// The diagnosis's option: the trip's measured coolant drives the cold penalty; without one, nothing
// changes.
TEST(Simulation, MeasuredCoolantDrivesTheColdPenaltyWhenAsked) {
  const VehicleParams params = small_gasoline();
  Trip trip = cycle("udds").segments[0].trip;
  SimulationOptions own, measured;
  measured.coolant_from_trip = true;
  const auto co2_g = [&](const Trip& t, const SimulationOptions& options) {
    VehicleState state = initial_state(params, 20.0);
    return simulate_trip(params, state, t, options).co2_g;
  };
  EXPECT_DOUBLE_EQ(co2_g(trip, measured), co2_g(trip, own));  // no coolant column
  // An engine measured cold all the way (a winter warm-up that never ends) burns more than the model's
  // own warm-up; one measured warm from the start burns less.
  trip.coolant_temp_c.assign(trip.size(), 20.0);
  EXPECT_GT(co2_g(trip, measured), 1.03 * co2_g(trip, own));
  trip.coolant_temp_c.assign(trip.size(), params.thermal.thermostat_c);
  EXPECT_LT(co2_g(trip, measured), co2_g(trip, own));
}

}  // namespace
}  // namespace lab2road
