// Calibration: data made by a model with known parameters, plus noise, is calibrated back to those
// parameters; data that cannot support a fit is refused with the reason.
#include "calibration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "test_vehicles.hpp"
#include "units.hpp"

namespace lab2road {
namespace {

using test::cycle;
using test::small_gasoline;

// The "true" car: the generic car with a different engine, warm-up, idle and electrics. Its Willans line
// is the classic one the calibration fits by default (no b, c, a2).
VehicleParams true_car() {
  VehicleParams truth = small_gasoline();
  truth.willans.b = truth.willans.c = truth.willans.a2 = 0.0;
  truth.willans.a *= 1.08;
  truth.willans.l *= 0.85;
  truth.willans.cold_exponent = 2.5;
  truth.thermal.heat_capacity_j_per_k *= 1.3;
  truth.thermal.heat_to_coolant_share = 0.28;
  truth.thermal.thermostat_c = 90.0;
  truth.willans.target_coolant_c = 90.0;
  truth.engine.idle_speed_rpm = 850.0;
  return truth;
}

struct Noise {
  double co2_relative = 0.03, co2_absolute_gps = 0.02, engine_speed_rpm = 20.0, coolant_c = 0.3;
};

// A WLTC measured on the true car from a cold start: CO2 rate, engine speed and coolant per second.
Trip measured_wltc(const VehicleParams& truth, const Noise& noise, double co2_delay_s = 0.0, double co2_lag_s = 0.0) {
  Trip trip = cycle("wltc3b").segments.front().trip;
  trip.phases.clear();
  SimulationOptions sim;
  sim.record_history = true;
  VehicleState state = initial_state(truth, 23.0);
  const TripResult result = simulate_trip(truth, state, trip, sim);
  const SimulatedSignals s = simulated_per_sample(trip, result);
  std::mt19937 random(42);
  std::normal_distribution<double> unit(0.0, 1.0);
  const std::size_t n = trip.size();
  trip.co2_gps.assign(n, std::numeric_limits<double>::quiet_NaN());
  trip.engine_speed_rpm = trip.coolant_temp_c = trip.co2_gps;
  const auto delay = static_cast<std::size_t>(co2_delay_s);
  // An analyser's first-order response, per 1 s sample.
  std::vector<double> analysed(s.co2_gps);
  for (std::size_t i = 1; co2_lag_s > 0.0 && i < n; ++i) {
    analysed[i] = analysed[i - 1] + (1.0 - std::exp(-1.0 / co2_lag_s)) * (s.co2_gps[i] - analysed[i - 1]);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t source = i >= delay ? i - delay : 0;
    trip.co2_gps[i] = std::max(
        0.0, analysed[source] * (1.0 + noise.co2_relative * unit(random)) + noise.co2_absolute_gps * unit(random));
    trip.engine_speed_rpm[i] = s.engine_speed_rpm[i] + noise.engine_speed_rpm * unit(random);
    trip.coolant_temp_c[i] = s.coolant_c[i] + noise.coolant_c * unit(random);
  }
  // The last sample starts no step: its values repeat the one before, as a logger holds them.
  trip.co2_gps[n - 1] = trip.co2_gps[n - 2];
  trip.engine_speed_rpm[n - 1] = trip.engine_speed_rpm[n - 2];
  trip.coolant_temp_c[n - 1] = trip.coolant_temp_c[n - 2];
  trip.start_coolant_c = trip.coolant_temp_c[0];
  trip.source = "synthetic_wltc.csv";
  return trip;
}

// As from a spec that states its 5 gears: 1st hardly shows above walking pace in the generic manual
// car's driving, and the spec's count completes the gears.
CalibrationOptions with_gear_count() {
  CalibrationOptions options;
  options.spec_gear_count = 5;
  return options;
}

double hot_cycle_gkm(const VehicleParams& params, const char* name) {
  SimulationOptions sim;
  sim.start_coolant_c = params.thermal.thermostat_c;
  return simulate_procedure(params, cycle(name), sim).co2_gkm;
}

const FitRecord* find_fit(const CalibrationResult& result, const std::string& component) {
  for (const FitRecord& r : result.fitted) {
    if (r.component == component) return &r;
  }
  return nullptr;
}

const NotFitted* find_refusal(const CalibrationResult& result, const std::string& component) {
  for (const NotFitted& r : result.not_fitted) {
    if (r.component == component) return &r;
  }
  return nullptr;
}

TEST(Calibration, RecoversTheWillansLineFromNoisyPerSecondCo2) {
  const VehicleParams truth = true_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.willans);
  // a, l and l2 trade against each other: 5 % and 15 %. The classic line holds b, c, a2 at 0.
  EXPECT_NEAR(result.params.willans.a / truth.willans.a, 1.0, 0.05);
  EXPECT_NEAR(result.params.willans.l / truth.willans.l, 1.0, 0.15);
  EXPECT_EQ(result.params.willans.b, 0.0);
  EXPECT_EQ(result.params.willans.c, 0.0);
  EXPECT_EQ(result.params.willans.a2, 0.0);
  // What matters: the calibrated car predicts other (hot) tests of the true car, the generic one does not.
  for (const char* other : {"nedc", "hwfet", "us06"}) {
    const double expected = hot_cycle_gkm(truth, other);
    EXPECT_NEAR(hot_cycle_gkm(result.params, other) / expected, 1.0, 0.015) << other;
  }
  EXPECT_GT(std::abs(hot_cycle_gkm(small_gasoline(), "hwfet") / hot_cycle_gkm(truth, "hwfet") - 1.0), 0.03);
}

// A cold start from `start_c` (ambient as cold), g/km: where a cold penalty's shape shows beyond the lab's.
double cold_cycle_gkm(const VehicleParams& params, const char* name, double start_c) {
  SimulationOptions sim;
  sim.start_coolant_c = start_c;
  sim.ambient_c = start_c;
  return simulate_procedure(params, cycle(name), sim).co2_gkm;
}

// The cold penalty's size and shape from the warm-up's course: a car whose penalty fades evenly as the
// engine warms (exponent 0.5, the scale giving CO2MPAS-form's penalty at 23 °C) gets a shape that
// follows it, and so predicts a colder start; a car of CO2MPAS's form keeps k = 1.
TEST(Calibration, TellsTheColdPenaltysShapeFromTheWarmUp) {
  VehicleParams even = true_car();
  const double tn_23 = (23.0 + 273.15) / (even.willans.target_coolant_c + 273.15);
  even.willans.cold_scale = (std::pow(tn_23, -2.5) - 1.0) / (std::pow(tn_23, -0.5) - 1.0);
  even.willans.cold_exponent = 0.5;
  for (const VehicleParams& truth : {even, true_car()}) {
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
    const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
    const WillansParams& fitted = result.params.willans;
    const bool co2mpas_form = truth.willans.cold_scale == 1.0;
    if (co2mpas_form) {
      EXPECT_EQ(fitted.cold_scale, 1.0);
      EXPECT_NEAR(fitted.cold_exponent, truth.willans.cold_exponent, 0.5);
    } else {
      EXPECT_GT(fitted.cold_scale, 2.0);
      EXPECT_LE(fitted.cold_exponent, 1.0);
    }
    // The penalty at 40 and 60 °C within 6 % of the truth's (the two shapes differ by 6 and 12 % there),
    // and an 8 °C start within 0.5 %.
    for (const double coolant_c : {40.0, 60.0}) {
      EXPECT_NEAR((cold_friction_multiplier(fitted, coolant_c, 0.0) - 1.0) /
                      (cold_friction_multiplier(truth.willans, coolant_c, 0.0) - 1.0),
                  1.0, 0.06)
          << coolant_c << " °C, k " << truth.willans.cold_scale;
    }
    EXPECT_NEAR(cold_cycle_gkm(result.params, "wltc3b", 8.0) / cold_cycle_gkm(truth, "wltc3b", 8.0), 1.0, 0.005)
        << "k " << truth.willans.cold_scale;
  }
}

TEST(Calibration, ExtendedShapeFitsCo2mpasTermsWhenAsked) {
  VehicleParams truth = true_car();
  const VehicleParams generic = small_gasoline();
  truth.willans.b = generic.willans.b, truth.willans.c = generic.willans.c, truth.willans.a2 = generic.willans.a2;
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  CalibrationOptions options = with_gear_count();
  options.extended_willans_shape = true;
  const CalibrationResult result = calibrate(generic, trips, options);
  ASSERT_TRUE(result.values.willans);
  EXPECT_NE(result.params.willans.b, 0.0);
  EXPECT_NEAR(result.params.willans.a / truth.willans.a, 1.0, 0.05);
  EXPECT_NEAR(result.params.willans.l / truth.willans.l, 1.0, 0.15);
  for (const char* other : {"nedc", "hwfet", "us06"}) {
    EXPECT_NEAR(hot_cycle_gkm(result.params, other) / hot_cycle_gkm(truth, other), 1.0, 0.015) << other;
  }
}

TEST(Calibration, RecoversIdleGearsThermostatAndWarmUp) {
  const VehicleParams truth = true_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.idle_speed_rpm && result.values.gears && result.values.thermal);
  EXPECT_NEAR(*result.values.idle_speed_rpm, truth.engine.idle_speed_rpm, 15.0);
  const GearStrategy& gears = *result.values.gears;
  ASSERT_EQ(gears.ratios.size(), static_cast<std::size_t>(truth.gearbox.gear_count));
  for (std::size_t g = 0; g < gears.ratios.size(); ++g)
    EXPECT_NEAR(gears.ratios[g] / truth.gearbox.ratios[g], 1.0, 0.02) << g;
  EXPECT_NEAR(result.values.thermal->thermostat_c, truth.thermal.thermostat_c, 1.0);
  // The warm-up rate is share / heat capacity; the two trade against each other, the rate does not.
  const double true_rate = truth.thermal.heat_to_coolant_share / truth.thermal.heat_capacity_j_per_k;
  const double fitted_rate =
      result.values.thermal->heat_to_coolant_share / result.values.thermal->heat_capacity_j_per_k;
  EXPECT_NEAR(fitted_rate / true_rate, 1.0, 0.15);
  for (const SignalFitQuality& q : result.quality) {
    EXPECT_LE(q.calibrated_mae, q.generic_mae) << q.signal;
    if (q.signal == "coolant_temp_c") {
      EXPECT_LT(q.calibrated_mae, 1.5);
    }
    if (q.signal == "engine_speed_rpm") {
      EXPECT_LT(q.calibrated_mae, 100.0);
    }
  }
}

TEST(Calibration, RecoversACo2DelayByCrossCorrelation) {
  const VehicleParams truth = true_car();
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}, 3.0), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  bool found = false;
  for (const TripShift& shift : result.time_shifts) {
    if (shift.signal != "co2_gps") continue;
    found = true;
    EXPECT_NEAR(shift.shift_s, 3.0, 0.5);
  }
  EXPECT_TRUE(found);
  EXPECT_NEAR(result.params.willans.a / truth.willans.a, 1.0, 0.04);
}

// An analyser's lag smears the cut-off like a delay would; only a real delay keeps fuel in the mass.
TEST(Calibration, TellsAFuelCutDelayFromAnAnalysersLag) {
  for (const double true_delay_s : {0.0, 2.0}) {
    VehicleParams truth = true_car();
    truth.engine.fuel_cut_delay_s = true_delay_s;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}, 0.0, 1.5), {}}};
    const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
    ASSERT_TRUE(result.values.fuel_cut_delay_s);
    EXPECT_EQ(*result.values.fuel_cut_delay_s, true_delay_s);
  }
}

// How the car follows the speed trace, told from the CO2 of 5-s windows: an analyser's lag (after the
// time shift) smears the per-second rate as a smoothing would, but moves nothing between windows.
TEST(Calibration, TellsATraceSmoothingFromAnAnalysersLag) {
  for (const double true_smoothing : {0.0, 1.0}) {
    VehicleParams truth = true_car();
    truth.trace_acceleration_smoothing = true_smoothing;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}, 0.0, 1.5), {}}};
    const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
    ASSERT_TRUE(result.values.trace_acceleration_smoothing);
    EXPECT_EQ(*result.values.trace_acceleration_smoothing, true_smoothing);
    EXPECT_EQ(result.params.trace_acceleration_smoothing, true_smoothing);
  }
}

// The small gasoline car with a 6-speed torque-converter automatic, generic, and its gear count.
VehicleParams generic_automatic() {
  VehicleSpec spec = test::small_gasoline_spec();
  spec.transmission.type = TransmissionType::automatic;
  spec.transmission.gears = 6;
  return generic_calibration(spec).params;
}
CalibrationOptions with_six_gears() {
  CalibrationOptions options;
  options.spec_gear_count = 6;
  return options;
}

// A torque converter's slip at launch, from the engine speed below lock-up: the stall speed of a car
// whose converter slips less (or as much) as the generic one.
TEST(Calibration, FitsAConvertersStallSpeedFromTheEngineSpeedAtLaunch) {
  const VehicleParams generic = generic_automatic();
  const CalibrationOptions options = with_six_gears();
  for (const double factor : {0.6, 1.0}) {
    VehicleParams truth = generic;
    truth.drivetrain.converter_stall_speed_rpm *= factor;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
    const CalibrationResult result = calibrate(generic, trips, options);
    ASSERT_TRUE(result.values.converter_stall_speed_rpm) << factor;
    EXPECT_NEAR(*result.values.converter_stall_speed_rpm / generic.drivetrain.converter_stall_speed_rpm, factor, 0.1)
        << factor;
  }
}

// A converter's drag at rest, from the standstills' CO2 with the engine speed measured: a car whose
// converter drags a quarter of the generic torque (or as much), and one that decouples at rest. One
// WLTC tells it to half the generic drag: its 13 % of standstill trade the drag against the friction.
TEST(Calibration, FitsAConvertersDragAtRestFromTheStandstillsFuel) {
  const VehicleParams generic = generic_automatic();
  const CalibrationOptions options = with_six_gears();
  for (const double share : {0.0, 0.25, 1.0}) {
    VehicleParams truth = generic;
    truth.drivetrain.converter_standstill_torque_nm *= share;
    const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{}), {}}};
    const CalibrationResult result = calibrate(generic, trips, options);
    ASSERT_TRUE(result.values.converter_standstill_torque_nm) << share;
    EXPECT_NEAR(*result.values.converter_standstill_torque_nm / generic.drivetrain.converter_standstill_torque_nm,
                share, 0.5)
        << share;
    EXPECT_EQ(result.params.drivetrain.converter_standstill_torque_nm, *result.values.converter_standstill_torque_nm);
  }
}

// Without the engine speed the idle speed is generic, and a drag fitted on the standstills would take
// up the idle's friction error: the drag stays generic, and the calibration says why.
TEST(Calibration, WithoutTheEngineSpeedTheConvertersDragStaysGeneric) {
  const VehicleParams generic = generic_automatic();
  const CalibrationOptions options = with_six_gears();
  VehicleParams truth = generic;
  truth.drivetrain.converter_standstill_torque_nm *= 0.25;
  Trip trip = measured_wltc(truth, Noise{});
  trip.engine_speed_rpm.clear();
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(generic, trips, options);
  EXPECT_FALSE(result.values.converter_standstill_torque_nm);
  EXPECT_EQ(result.params.drivetrain.converter_standstill_torque_nm, generic.drivetrain.converter_standstill_torque_nm);
  const auto refused = std::find_if(result.not_fitted.begin(), result.not_fitted.end(),
                                    [](const NotFitted& n) { return n.component == "converter.drag"; });
  ASSERT_NE(refused, result.not_fitted.end());
  EXPECT_NE(refused->reason.find("engine_speed_rpm"), std::string::npos) << refused->reason;
}

TEST(Calibration, AManualHasNoConverterToFit) {
  const std::vector<MeasuredTrip> trips{{measured_wltc(true_car(), Noise{}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_FALSE(result.values.converter_stall_speed_rpm);
  EXPECT_FALSE(result.values.converter_standstill_torque_nm);
  for (const NotFitted& n : result.not_fitted) EXPECT_EQ(n.component.rfind("converter", 0), std::string::npos);
}

TEST(Calibration, FromBagsFitsOnlyWhatFourValuesSupport) {
  const VehicleParams truth = true_car();
  Trip trip = measured_wltc(truth, Noise{});
  trip.co2_gps.clear();  // a lab test with bags only
  const TestProcedure wltc = cycle("wltc3b");
  SimulationOptions sim;
  sim.start_coolant_c = 23.0;
  const ProcedureResult measured = simulate_procedure(truth, wltc, sim);
  std::vector<Bag> bags;
  for (const PhaseResult& phase : measured.phases)
    bags.push_back({phase.name, phase.start_s, phase.end_s, phase.co2_gkm()});
  ASSERT_EQ(bags.size(), 4u);
  const std::vector<MeasuredTrip> trips{{trip, bags}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.willans);
  const VehicleParams generic = small_gasoline();
  EXPECT_EQ(result.params.willans.b, 0.0);  // the classic line
  EXPECT_EQ(result.params.willans.a2, 0.0);
  EXPECT_EQ(result.params.willans.l2, generic.willans.l2);  // held: four values cannot tell it
  EXPECT_NEAR(simulate_procedure(result.params, wltc, sim).co2_gkm / measured.co2_gkm, 1.0, 0.005);
  EXPECT_NEAR(hot_cycle_gkm(result.params, "nedc") / hot_cycle_gkm(truth, "nedc"), 1.0, 0.03);
}

TEST(Calibration, RefusesATripTooShortToFit) {
  Trip trip = measured_wltc(true_car(), Noise{});
  const std::size_t keep = 40;
  for (auto* signal : {&trip.time_s, &trip.speed_kmh, &trip.co2_gps, &trip.engine_speed_rpm, &trip.coolant_temp_c}) {
    signal->resize(keep);
  }
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  try {
    calibrate(small_gasoline(), trips, with_gear_count());
    FAIL() << "expected a refusal";
  } catch (const CalibrationRefused& refused) {
    EXPECT_NE(std::string(refused.what()).find("synthetic_wltc.csv"), std::string::npos) << refused.what();
  }
}

TEST(Calibration, RefusesATripWithNothingToFit) {
  Trip trip = cycle("wltc3b").segments.front().trip;
  trip.source = "speed_only.csv";
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  try {
    calibrate(small_gasoline(), trips, with_gear_count());
    FAIL() << "expected a refusal";
  } catch (const CalibrationRefused& refused) {
    const std::string what = refused.what();
    EXPECT_NE(what.find("nothing could be fitted"), std::string::npos) << what;
    EXPECT_NE(what.find("willans"), std::string::npos) << what;
    EXPECT_NE(what.find("thermal"), std::string::npos) << what;
  }
}

TEST(Calibration, AFrozenEngineSpeedSensorIsNotFittedAndSaysWhy) {
  Trip trip = measured_wltc(true_car(), Noise{});
  for (std::size_t i = 300; i < 700; ++i) trip.engine_speed_rpm[i] = 2000.0;
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_FALSE(result.values.gears);
  EXPECT_FALSE(result.values.idle_speed_rpm);
  const NotFitted* gears = find_refusal(result, "gears");
  ASSERT_NE(gears, nullptr);
  EXPECT_NE(gears->reason.find("engine_speed_rpm"), std::string::npos) << gears->reason;
  EXPECT_NE(gears->reason.find("2000"), std::string::npos) << gears->reason;
  EXPECT_TRUE(result.values.willans);  // the CO2 signal is still good
}

TEST(Calibration, AGappySignalIsRefusedNotFilledWithDefaults) {
  Trip trip = measured_wltc(true_car(), Noise{});
  for (std::size_t i = 100; i < 1000; ++i) trip.coolant_temp_c[i] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_FALSE(result.values.thermal);
  const NotFitted* thermal = find_refusal(result, "thermal");
  ASSERT_NE(thermal, nullptr);
  EXPECT_NE(thermal->reason.find("coolant_temp_c"), std::string::npos) << thermal->reason;
  EXPECT_EQ(find_fit(result, "thermal"), nullptr);
}

TEST(Calibration, IsDeterministic) {
  const std::vector<MeasuredTrip> trips{{measured_wltc(true_car(), Noise{}), {}}};
  const CalibrationResult first = calibrate(small_gasoline(), trips, with_gear_count());
  const CalibrationResult second = calibrate(small_gasoline(), trips, with_gear_count());
  EXPECT_EQ(first.params.willans.a, second.params.willans.a);
  EXPECT_EQ(first.params.willans.l, second.params.willans.l);
  EXPECT_EQ(first.params.thermal.heat_capacity_j_per_k, second.params.thermal.heat_capacity_j_per_k);
}

TEST(Calibration, StartStopFromEngineOffPeriods) {
  VehicleParams truth = true_car();
  truth.electrics.start_stop = true;
  truth.electrics.start_stop_activation_s = 30.0;
  truth.electrics.start_stop_min_coolant_c = 40.0;
  const std::vector<MeasuredTrip> trips{{measured_wltc(truth, Noise{.engine_speed_rpm = 0.0}), {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, with_gear_count());
  ASSERT_TRUE(result.values.start_stop);
  EXPECT_TRUE(result.values.start_stop->enabled);
  EXPECT_TRUE(result.params.electrics.start_stop);

  const std::vector<MeasuredTrip> without{{measured_wltc(true_car(), Noise{}), {}}};
  const CalibrationResult none = calibrate(small_gasoline(), without, with_gear_count());
  ASSERT_TRUE(none.values.start_stop);
  EXPECT_FALSE(none.values.start_stop->enabled);
}

// The gear the true car was in, per sample, as a logger with a gear channel records it.
std::vector<double> measured_gear(const VehicleParams& truth, const Trip& trip) {
  SimulationOptions sim;
  sim.record_history = true;
  VehicleState state = initial_state(truth, 23.0);
  const TripResult result = simulate_trip(truth, state, trip, sim);
  std::vector<double> gear;
  for (const StepRecord& r : result.history) gear.push_back(r.output.gear);
  gear.push_back(gear.back());
  return gear;
}

TEST(Calibration, AMeasuredGearGivesTheRatiosAndTheShifts) {
  const VehicleParams truth = true_car();
  Trip trip = measured_wltc(truth, Noise{});
  trip.gear = measured_gear(truth, trip);
  const std::vector<MeasuredTrip> trips{{trip, {}}};
  const CalibrationResult result = calibrate(small_gasoline(), trips, {});  // no gear count needed
  ASSERT_TRUE(result.values.gears);
  const FitRecord* record = find_fit(result, "gears");
  ASSERT_NE(record, nullptr);
  EXPECT_NE(record->signals.find("measured gear"), std::string::npos) << record->signals;
  const GearStrategy& gears = *result.values.gears;
  ASSERT_EQ(gears.ratios.size(), static_cast<std::size_t>(truth.gearbox.gear_count));
  // 2nd gear up: enough samples above walking pace for the ratio; 1st keeps the generic one.
  for (std::size_t g = 1; g < gears.ratios.size(); ++g)
    EXPECT_NEAR(gears.ratios[g] / truth.gearbox.ratios[g], 1.0, 0.01) << g;

  // The gear alone, without engine speed: the shifts still come from it.
  trip.engine_speed_rpm.clear();
  const std::vector<MeasuredTrip> gear_only{{trip, {}}};
  const CalibrationResult shifts = calibrate(small_gasoline(), gear_only, {});
  ASSERT_TRUE(shifts.values.gears);
  EXPECT_FALSE(shifts.values.gears->upshift_speed_mps.empty());
  EXPECT_FALSE(shifts.values.idle_speed_rpm);  // idle needs the engine speed
}

TEST(GearIdentification, FindsTheRatiosOfASynthesisedTrip) {
  const VehicleParams truth = true_car();
  const Trip trip = measured_wltc(truth, Noise{});
  const double k = truth.drivetrain.final_drive_ratio * kRpmPerRadps / truth.dynamic_radius_m;
  const GearIdentification found = identify_gears(trip, k, truth.engine.idle_speed_rpm, {});
  // The generic manual car leaves 1st gear at walking pace: the gears it drives in are found.
  ASSERT_GE(found.ratios.size(), static_cast<std::size_t>(truth.gearbox.gear_count - 1));
  for (std::size_t g = 1; g < found.ratios.size(); ++g) EXPECT_GT(found.ratios[g - 1], found.ratios[g]);
  for (const double ratio : found.ratios) {
    double nearest = 1e9;
    for (int g = 0; g < truth.gearbox.gear_count; ++g) {
      nearest = std::min(nearest, std::abs(ratio / truth.gearbox.ratios[static_cast<std::size_t>(g)] - 1.0));
    }
    EXPECT_LT(nearest, 0.02) << ratio;
  }
  std::size_t in_gear = 0;
  for (const int g : found.gear) in_gear += g > 0;
  EXPECT_GT(in_gear, trip.size() / 2);
}

TEST(ApplyCalibration, ChangesOnlyWhatWasFitted) {
  VehicleParams params = small_gasoline();
  const VehicleParams before = params;
  CalibratedValues values;
  values.electric_load_w = 123.0;
  apply_calibration(values, params);
  EXPECT_EQ(params.electrics.electric_load_w, 123.0);
  EXPECT_EQ(params.willans.a, before.willans.a);
  EXPECT_EQ(params.engine.idle_speed_rpm, before.engine.idle_speed_rpm);
  EXPECT_EQ(params.gearbox.shift_by_speed_table, before.gearbox.shift_by_speed_table);
}

}  // namespace
}  // namespace lab2road
