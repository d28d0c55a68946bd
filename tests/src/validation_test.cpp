// Validation: measured CO2 from any of the trip's signals, time alignment, and the Table 5 statistics.
#include "validation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_vehicles.hpp"

namespace lab2road {
namespace {

Trip constant_trip(std::size_t n, double speed_kmh) {
  Trip trip;
  trip.source = "constant.csv";
  for (std::size_t i = 0; i < n; ++i) {
    trip.time_s.push_back(static_cast<double>(i));
    trip.speed_kmh.push_back(speed_kmh);
  }
  return trip;
}

TEST(MeasuredCo2, ConvertsFuelMassAndVolumeWithTheFuelsConstants) {
  const FuelProperties gasoline = fuel_properties(FuelType::gasoline);
  Trip trip = constant_trip(3, 50.0);
  trip.fuel_gps = {1.0, 2.0, 3.0};
  EXPECT_EQ(measured_co2_source(trip), "fuel_gps");
  EXPECT_NEAR(measured_co2_gps(trip, gasoline)[1], 2.0 * gasoline.co2_g_per_fuel_g, 1e-12);
  trip.fuel_gps.clear();
  trip.fuel_ccps = {1.0, 1.0, 1.0};
  EXPECT_NEAR(measured_co2_gps(trip, gasoline)[0], gasoline.density_g_per_l / 1000.0 * gasoline.co2_g_per_fuel_g,
              1e-12);
  trip.co2_gps = {5.0, 5.0, 5.0};  // a CO2 signal wins over fuel
  EXPECT_EQ(measured_co2_source(trip), "co2_gps");
  EXPECT_EQ(measured_co2_gps(trip, gasoline)[2], 5.0);
}

TEST(TimeShift, FindsTheDelayOfAShiftedCopy) {
  std::vector<double> time_s, reference, delayed;
  for (int i = 0; i < 600; ++i) {
    time_s.push_back(i);
    reference.push_back(std::sin(i * 0.05) + 0.5 * std::sin(i * 0.31));
  }
  for (int i = 0; i < 600; ++i) delayed.push_back(i >= 4 ? reference[static_cast<std::size_t>(i - 4)] : 0.0);
  const TimeShift shift = estimate_time_shift(time_s, reference, delayed, 10.0);
  EXPECT_DOUBLE_EQ(shift.shift_s, 4.0);
  EXPECT_GT(shift.correlation, 0.99);
  const std::vector<double> aligned = shifted_signal(time_s, delayed, shift.shift_s);
  EXPECT_NEAR(aligned[100], reference[100], 1e-12);
  EXPECT_TRUE(std::isnan(aligned[598]));  // beyond the trip's end
}

TEST(FirstOrderLag, KeepsTheMassAndSmearsAStep) {
  std::vector<double> time_s, step;
  for (int i = 0; i < 60; ++i) {
    time_s.push_back(i);
    step.push_back(i >= 10 && i < 30 ? 1.0 : 0.0);
  }
  const std::vector<double> lagged = first_order_lag(time_s, step, 2.0);
  EXPECT_NEAR(lagged[10], 1.0 - std::exp(-1.0 / 2.0), 1e-12);  // the step's first sample
  EXPECT_GT(lagged[30], 0.5);                                  // still high after the step ended
  double in = 0.0, out = 0.0;
  for (std::size_t i = 0; i < step.size(); ++i) in += step[i], out += lagged[i];
  EXPECT_NEAR(out, in, 1e-3);  // the tail has decayed by the end
  EXPECT_EQ(first_order_lag(time_s, step, 0.0), step);
}

TEST(TimeShift, UncorrelatedSignalsAreNotShifted) {
  std::vector<double> time_s, a, b;
  for (int i = 0; i < 500; ++i) {
    time_s.push_back(i);
    a.push_back(std::sin(i * 0.05));
    b.push_back((i * 7919) % 13 - 6.0);  // unrelated
  }
  EXPECT_EQ(estimate_time_shift(time_s, a, b, 10.0).shift_s, 0.0);
}

TEST(Summary, IsThePapersTable5) {
  std::vector<TripValidation> trips(3);
  trips[0].error_pct = 2.0;
  trips[1].error_pct = -1.0;
  trips[2].error_pct = 5.0;
  const ValidationSummary s = summarize(trips);
  EXPECT_EQ(s.trips, 3u);
  EXPECT_NEAR(*s.mean_error_pct, 2.0, 1e-12);
  EXPECT_NEAR(*s.std_error_pct, 3.0, 1e-12);  // sample standard deviation of 2, −1, 5
  EXPECT_NEAR(*s.mae_pct, 8.0 / 3.0, 1e-12);
  EXPECT_GT(*s.std_abs_error_pct, 0.0);
  trips[1].error_pct.reset();  // no measured CO2: left out
  EXPECT_EQ(summarize(trips).trips, 2u);
}

TEST(StepSamples, EachStepFallsInTheLastSampleAtOrBeforeItsStart) {
  // Samples at 0, 1 and 3 s; steps of 0.5 s, one a rounding short of the sample at 1 s.
  Trip trip = constant_trip(3, 20.0);
  trip.time_s = {0.0, 1.0, 3.0};
  TripResult simulation;
  for (const double t_s : {0.0, 0.5, 1.0 - 1e-12, 1.5, 2.0, 2.5, 3.0}) simulation.history.push_back({t_s, {}, {}});
  const std::vector<std::size_t> expected = {0, 0, 1, 1, 1, 1, 2};
  EXPECT_EQ(step_samples(trip, simulation), expected);
  // The per-sample signals average the steps a sample holds.
  for (std::size_t s = 0; s < simulation.history.size(); ++s)
    simulation.history[s].output.co2_gps = static_cast<double>(s);
  const SimulatedSignals signals = simulated_per_sample(trip, simulation);
  EXPECT_DOUBLE_EQ(signals.co2_gps[0], 0.5);
  EXPECT_DOUBLE_EQ(signals.co2_gps[1], 3.5);
  EXPECT_DOUBLE_EQ(signals.co2_gps[2], 6.0);
}

TEST(ValidateTrip, AModelAgainstItsOwnSimulationHasNoError) {
  const VehicleParams car = test::small_gasoline();
  Trip trip = test::cycle("wltc3b").segments.front().trip;
  trip.phases.clear();
  SimulationOptions sim;
  sim.record_history = true;
  VehicleState state = initial_state(car, 23.0);
  const SimulatedSignals s = simulated_per_sample(trip, simulate_trip(car, state, trip, sim));
  trip.co2_gps = s.co2_gps;
  trip.co2_gps.back() = 0.0;
  trip.engine_speed_rpm = s.engine_speed_rpm;
  const TripValidation v = validate_trip(car, {trip, {}}, {});
  ASSERT_TRUE(v.error_pct && v.co2_rate_mae_gps && v.engine_speed_mae_rpm);
  EXPECT_NEAR(*v.error_pct, 0.0, 1e-6);
  EXPECT_NEAR(*v.co2_rate_mae_gps, 0.0, 1e-9);
  EXPECT_NEAR(*v.engine_speed_mae_rpm, 0.0, 1e-9);
  EXPECT_FALSE(v.coolant_mae_c);  // not measured
}

TEST(ValidateTrip, BagsGiveTheDistanceWeightedMeasurement) {
  const VehicleParams car = test::small_gasoline();
  Trip trip = test::cycle("wltc3b").segments.front().trip;
  trip.phases.clear();
  const std::vector<Bag> bags{{"low", 0, 589, 200.0},
                              {"medium", 589, 1022, 150.0},
                              {"high", 1022, 1477, 140.0},
                              {"extra_high", 1477, 1800, 170.0}};
  const TripValidation v = validate_trip(car, {trip, bags}, {});
  ASSERT_EQ(v.bags.size(), 4u);
  ASSERT_TRUE(v.measured_gkm);
  // Between the lowest and the highest bag, and nearer the long phases' values.
  EXPECT_GT(*v.measured_gkm, 140.0);
  EXPECT_LT(*v.measured_gkm, 170.0);
  double simulated_g = 0.0;
  for (const BagComparison& b : v.bags) EXPECT_GT(b.simulated_gkm, 0.0);
  // The phases' simulated grams add up to the trip's (conservation).
  const std::vector<double> distances{3.095, 4.756, 7.162, 8.254};  // GTR 15 phase lengths, km
  for (std::size_t i = 0; i < 4; ++i) simulated_g += v.bags[i].simulated_gkm * distances[i];
  EXPECT_NEAR(simulated_g / v.simulation.co2_g, 1.0, 0.01);
}

}  // namespace
}  // namespace lab2road
