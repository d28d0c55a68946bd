// Property tests over random plausible vehicle specs (fixed seeds, std::mt19937, over the ranges the
// vehicle-spec reader accepts, narrowed to real cars): the generic model never gives a NaN, a
// negative or a zero fuel over a WLTC, and the calibration on a synthetic trip the model made never
// crashes and gives a model that does neither.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "calibration.hpp"
#include "generic_calibration.hpp"
#include "simulation.hpp"
#include "test_vehicles.hpp"
#include "validation.hpp"

namespace lab2road {
namespace {

double uniform(std::mt19937& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

// A car a user could describe: the ranges of src/io/vehicle_json.cpp, narrowed to what is built
// (40-130 kW per litre, 800-2600 kg); optional fields present half the time.
VehicleSpec random_spec(std::mt19937& random, int index) {
  const auto coin = [&] { return std::bernoulli_distribution(0.5)(random); };
  VehicleSpec spec;
  spec.id = "random_" + std::to_string(index);
  spec.fuel = coin() ? FuelType::gasoline : FuelType::diesel;
  spec.engine.capacity_cc = uniform(random, 900.0, 4500.0);
  spec.engine.rated_power_kw = spec.engine.capacity_cc / 1000.0 * uniform(random, 40.0, 130.0);
  if (coin()) spec.engine.turbo = coin();
  if (coin()) spec.engine.idle_speed_rpm = uniform(random, 650.0, 950.0);
  const TransmissionType types[] = {TransmissionType::manual, TransmissionType::automatic, TransmissionType::dct};
  spec.transmission.type = types[std::uniform_int_distribution<int>(0, 2)(random)];
  spec.transmission.gears =
      std::uniform_int_distribution<int>(5, spec.transmission.type == TransmissionType::manual ? 6 : 9)(random);
  spec.vehicle.mass_kg = uniform(random, 800.0, 2600.0);
  const char* tyres[] = {"175/65 R14", "195/65 R15", "205/55 R16", "225/45 R17", "235/55 R19"};
  spec.vehicle.tyre = tyres[std::uniform_int_distribution<int>(0, 4)(random)];
  if (coin()) {
    const double mass_kg = *spec.vehicle.mass_kg;
    spec.vehicle.road_load = RoadLoadSpec{mass_kg * uniform(random, 0.008, 0.015) * 9.81, uniform(random, 0.0, 0.8),
                                          uniform(random, 0.018, 0.05)};
  }
  if (coin()) spec.vehicle.start_stop = coin();
  return spec;
}

void expect_finite_non_negative(const TripResult& result, const std::string& what) {
  EXPECT_TRUE(std::isfinite(result.co2_g) && result.co2_g > 0.0) << what << ": co2_g " << result.co2_g;
  EXPECT_TRUE(std::isfinite(result.fuel_g) && result.fuel_g > 0.0) << what << ": fuel_g " << result.fuel_g;
  for (const StepRecord& record : result.history) {
    ASSERT_TRUE(std::isfinite(record.output.fuel_gps) && record.output.fuel_gps >= 0.0)
        << what << " at " << record.time_s << " s: fuel_gps " << record.output.fuel_gps;
    ASSERT_TRUE(std::isfinite(record.output.engine_speed_rpm) && std::isfinite(record.output.coolant_c))
        << what << " at " << record.time_s << " s";
  }
}

TripResult wltc_with_history(const VehicleParams& params, const Trip& wltc) {
  SimulationOptions options;
  options.record_history = true;
  VehicleState state = initial_state(params, kDefaultAmbient_c);
  return simulate_trip(params, state, wltc, options);
}

TEST(SpecProperty, RandomPlausibleSpecsGiveFiniteNonNegativeFuelOverAWltc) {
  std::mt19937 random(20261217);
  const Trip wltc = test::cycle("wltc3b").segments.front().trip;
  for (int k = 0; k < 40; ++k) {
    const VehicleSpec spec = random_spec(random, k);
    const VehicleParams params = generic_calibration(spec).params;
    expect_finite_non_negative(wltc_with_history(params, wltc), spec.id);
    const ProcedureResult procedure = simulate_procedure(params, test::cycle("wltc3b"), {});
    EXPECT_TRUE(std::isfinite(procedure.co2_gkm) && procedure.co2_gkm > 50.0 && procedure.co2_gkm < 600.0)
        << spec.id << ": " << procedure.co2_gkm << " g/km (a car, not a unit mistake)";
  }
}

// The model's own per-second CO2, engine speed and coolant as a measured trip of the car.
Trip synthetic_trip(const VehicleParams& truth, const Trip& wltc) {
  Trip trip = wltc;
  trip.phases.clear();
  const TripResult result = wltc_with_history(truth, wltc);
  const SimulatedSignals signals = simulated_per_sample(trip, result);
  trip.co2_gps = signals.co2_gps;
  trip.engine_speed_rpm = signals.engine_speed_rpm;
  trip.coolant_temp_c = signals.coolant_c;
  for (std::vector<double>* column : {&trip.co2_gps, &trip.engine_speed_rpm, &trip.coolant_temp_c}) {
    column->back() = (*column)[column->size() - 2];  // the last sample starts no step
  }
  trip.start_coolant_c = trip.coolant_temp_c.front();
  trip.source = "synthetic_random_car.csv";
  return trip;
}

TEST(SpecProperty, CalibrationOnARandomCarsSyntheticTripNeverCrashes) {
  std::mt19937 random(7);
  const Trip wltc = test::cycle("wltc3b").segments.front().trip;
  for (int k = 0; k < 2; ++k) {
    const VehicleSpec spec = random_spec(random, k);
    VehicleParams truth = generic_calibration(spec).params;
    truth.willans.a *= uniform(random, 0.9, 1.1);  // the car differs from its generic model
    truth.willans.l *= uniform(random, 0.8, 1.2);
    const std::vector<MeasuredTrip> trips = {{synthetic_trip(truth, wltc), {}}};
    CalibrationOptions options;
    options.spec_gear_count = *spec.transmission.gears;
    try {
      const CalibrationResult result = calibrate(generic_calibration(spec).params, trips, options);
      expect_finite_non_negative(wltc_with_history(result.params, wltc), spec.id + " calibrated");
      for (const SignalFitQuality& quality : result.quality) {
        EXPECT_TRUE(std::isfinite(quality.calibrated_mae)) << spec.id << ": " << quality.signal;
      }
    } catch (const CalibrationRefused& refused) {
      ADD_FAILURE() << spec.id << ": a clean synthetic WLTC was refused: " << refused.what();
    }
  }
}

}  // namespace
}  // namespace lab2road
