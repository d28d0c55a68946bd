// The diagnosis cases as the tests (diagnosis_test.cpp) and the measurements (tests/bench/diagnos*) run
// them: a generator car by name, the base model as a user builds it (the car's public spec, calibrated
// on its lab test), its road trips as measured trips, and one case diagnosed.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "calibration.hpp"
#include "diagnosis.hpp"
#include "diagnosis_electric_generator.hpp"
#include "diagnosis_generator.hpp"
#include "diagnosis_hybrid_generator.hpp"
#include "effects.hpp"
#include "generic_calibration.hpp"

namespace lab2road::test {

inline truth::TrueCar car_named(const std::string& name) {
  if (name == "gasoline_manual") return truth::gasoline_manual();
  if (name == "diesel_automatic") return truth::diesel_automatic();
  if (name == "gasoline_automatic") return truth::gasoline_automatic();
  throw std::invalid_argument("unknown generator car '" + name +
                              "': gasoline_manual, diesel_automatic or gasoline_automatic");
}

// What `lab2road calibrate` sets from the spec: its gear ratios are trusted, its gear count completes them.
inline CalibrationOptions lab_calibration_options(const truth::TrueCar& car) {
  CalibrationOptions options;
  options.trust_spec_ratios = !car.spec.transmission.ratios.empty();
  options.spec_gear_count = car.spec.transmission.gears.value_or(0);
  return options;
}

// The seeds draw the measurement noise and the hills' phases; the tests use the defaults.
inline std::vector<MeasuredTrip> measured_lab_test(const truth::TrueCar& car, std::uint32_t seed = truth::kLabSeed) {
  return {{truth::lab_test(car, seed), {}}};
}

inline VehicleParams calibrated_on_lab(const truth::TrueCar& car, std::uint32_t seed = truth::kLabSeed) {
  return calibrate(generic_calibration(car.spec).params, measured_lab_test(car, seed), lab_calibration_options(car))
      .params;
}

inline std::vector<MeasuredTrip> measured_road_trips(const truth::TrueCar& car, const truth::HiddenEffect& hidden,
                                                     std::uint32_t seed = truth::kRoadSeed) {
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::road_trips(car, hidden, seed)) road.push_back({std::move(trip), {}});
  return road;
}

// The winter trips (cold starts at −10 to 0 °C, the heater on) as measured trips.
inline std::vector<MeasuredTrip> measured_winter_trips(const truth::TrueCar& car, const truth::HiddenEffect& hidden,
                                                       std::uint32_t seed = truth::kRoadSeed) {
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::winter_trips(car, hidden, seed)) road.push_back({std::move(trip), {}});
  return road;
}

// One case: the base model calibrated on the lab test, asked about the road trips with `hidden` in them.
inline DiagnosisResult diagnose_hidden(const truth::TrueCar& car, const truth::HiddenEffect& hidden,
                                       std::uint32_t lab_seed = truth::kLabSeed,
                                       std::uint32_t road_seed = truth::kRoadSeed) {
  return diagnose(calibrated_on_lab(car, lab_seed), measured_road_trips(car, hidden, road_seed), {});
}

// Mean absolute trip error (%) of `base` with `effect` added at `strength`: with the hidden effect's
// true strength, what a diagnosis that finds the truth exactly leaves of the gap.
inline double mae_with_effect_pct(const VehicleParams& base, const std::vector<MeasuredTrip>& road,
                                  const std::string& effect, double strength) {
  VehicleParams with_effect = base;
  set_effect(with_effect.effects, effect, strength);
  double sum_pct = 0.0;
  for (const MeasuredTrip& trip : road)
    sum_pct += std::abs(validate_trip(with_effect, trip, {}).error_pct.value_or(0.0));
  return sum_pct / static_cast<double>(road.size());
}

// Electric cars (issue 16): no calibration of an electric car exists, so the base model is the generic
// one from the car's public spec, as `lab2road diagnose --vehicle` takes it.
inline VehicleParams electric_base_model(const truth::TrueElectricCar& car) {
  return generic_calibration(car.spec).params;
}

inline std::vector<MeasuredTrip> measured_electric_trips(const truth::TrueElectricCar& car,
                                                         const truth::HiddenEffect& hidden,
                                                         std::uint32_t seed = truth::kRoadSeed) {
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::electric_road_trips(car, hidden, seed)) road.push_back({std::move(trip), {}});
  return road;
}

inline DiagnosisResult diagnose_electric_hidden(const truth::TrueElectricCar& car, const truth::HiddenEffect& hidden,
                                                std::uint32_t road_seed = truth::kRoadSeed) {
  return diagnose(electric_base_model(car), measured_electric_trips(car, hidden, road_seed), {});
}

// Hybrids (issue 16): the base model is the spec's generic hybrid calibrated on the generator's lab
// test (two WLTCs with the drive battery's voltage and current, and its bags), as `lab2road diagnose
// --vehicle V --calibration-trip LAB --bags B` does; the road trips measure the CO2 and the battery.
inline std::vector<MeasuredTrip> measured_hybrid_lab_test(const truth::TrueHybridCar& car) {
  Trip lab = truth::hybrid_lab_test(car, truth::kLabSeed);
  std::vector<Bag> bags = truth::hybrid_lab_bags(lab);
  return {{std::move(lab), std::move(bags)}};
}

// Calibrated once per car and kept: the hybrid calibration runs its energy management's grid once per
// group of fits it judges (src/calibration/hybrid_guard.hpp), and every hybrid case asks for the base.
inline VehicleParams hybrid_base_model(const truth::TrueHybridCar& car) {
  static std::map<std::string, VehicleParams> calibrated;
  const auto known = calibrated.find(car.car.name);
  if (known != calibrated.end()) return known->second;
  VehicleParams base = calibrate(generic_calibration(car.car.spec).params, measured_hybrid_lab_test(car), {}).params;
  calibrated.emplace(car.car.name, base);
  return base;
}

inline std::vector<MeasuredTrip> measured_hybrid_trips(const truth::TrueHybridCar& car,
                                                       const truth::HiddenEffect& hidden,
                                                       std::uint32_t seed = truth::kRoadSeed) {
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::hybrid_road_trips(car, hidden, seed)) road.push_back({std::move(trip), {}});
  return road;
}

inline DiagnosisResult diagnose_hybrid_hidden(const truth::TrueHybridCar& car, const truth::HiddenEffect& hidden,
                                              std::uint32_t road_seed = truth::kRoadSeed) {
  return diagnose(hybrid_base_model(car), measured_hybrid_trips(car, hidden, road_seed), {});
}

}  // namespace lab2road::test
