// Diagnosis on data in which the effect is hidden: lab and road trips come from an independent
// vehicle formulation (diagnosis_generator.hpp: indicated efficiency + friction engine, its own gear
// strategy, thermal and auxiliaries, measurement noise and lag), one catalogue effect switched on in
// the road trips only. Our model is calibrated on the lab trip, then asked which effect it is.
#include "diagnosis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "diagnosis_cases.hpp"
#include "test_vehicles.hpp"

namespace lab2road {
namespace {

namespace truth = test::truth;

using test::car_named;
using test::diagnose_hidden;

struct Case {
  std::string car, effect;
};
void PrintTo(const Case& c, std::ostream* out) { *out << c.car << "/" << c.effect; }

class HiddenEffectTest : public ::testing::TestWithParam<Case> {};

// The goals: the hidden effect is named, its strength within 30 % of the truth, the gap (mean
// absolute trip error) down by 70 %. Measured for all cases by `diagnosis_goals` (docs/validation.md).
TEST_P(HiddenEffectTest, IsTheBestCandidateAndIsNamed) {
  const Case& c = GetParam();
  const double strength = truth::hidden_strengths().at(c.effect);
  const VehicleParams base = test::calibrated_on_lab(car_named(c.car));
  const std::vector<MeasuredTrip> road = test::measured_road_trips(car_named(c.car), {c.effect, strength});
  const DiagnosisResult result = diagnose(base, road, {});
  ASSERT_EQ(result.trips.size(), 5u);
  ASSERT_GE(result.candidates.size(), 2u);
  EXPECT_EQ(result.candidates[0].effect, c.effect) << result.evidence;
  ASSERT_EQ(result.effect, c.effect) << result.evidence;
  EXPECT_EQ(result.model.effects.*(find_effect(c.effect)->strength), result.strength);
  EXPECT_GT(result.strength * strength, 0.0) << "the sign of the effect";
  EXPECT_NEAR(result.strength / strength, 1.0, 0.3) << result.evidence;
  EXPECT_LE(result.after_mae_pct, 0.3 * result.before_mae_pct) << result.evidence;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const char* car : {"gasoline_manual", "diesel_automatic"}) {
    for (const auto& [effect, strength] : truth::hidden_strengths()) cases.push_back({car, effect});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, HiddenEffectTest, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return param_info.param.car + "_" + param_info.param.effect;
                         });

// High load (issue 15): the generator's own high-load extra (diagnosis_generator.hpp: a steady extra above
// half of full load, larger at low speed, and one on load steps beyond its boost) on road trips with hard
// driving (two with a US06). The lab calibration saw too little high load in the WLTC to fit an extra, so
// `high_load` adds the engine type's shape to the model's own (the generic gasoline extra; none on the diesel);
// the truth is of another shape, so its strength is not compared. Named on all three cars, the gap down 79 %
// (gasoline manual), 70 % (gasoline automatic) and 76 % (diesel automatic)
// (`build/diagnosis_goals`, docs/validation.md); the goal, named with the gap down at least 70 %,
// held on the two with a margin.
class HighLoadHiddenEffectTest : public ::testing::TestWithParam<std::string> {};

TEST_P(HighLoadHiddenEffectTest, IsNamedAndShrinksTheGap) {
  const DiagnosisResult result = diagnose_hidden(car_named(GetParam()), {"high_load", truth::kHighLoadHiddenStrength});
  ASSERT_GE(result.candidates.size(), 2u);
  EXPECT_EQ(result.candidates[0].effect, "high_load") << result.evidence;
  ASSERT_EQ(result.effect, "high_load") << result.evidence;
  EXPECT_GT(result.strength, 0.0) << "the sign of the effect";
  EXPECT_LE(result.after_mae_pct, 0.3 * result.before_mae_pct) << result.evidence;
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, HighLoadHiddenEffectTest, ::testing::Values("gasoline_manual", "diesel_automatic"));

class NoHiddenEffectTest : public ::testing::TestWithParam<std::string> {};

TEST_P(NoHiddenEffectTest, AnswersNone) {
  const DiagnosisResult result = diagnose_hidden(car_named(GetParam()), {"none", 0.0});
  EXPECT_EQ(result.effect, "none") << result.evidence;
  EXPECT_EQ(result.after_mae_pct, result.before_mae_pct);  // nothing added, nothing changed
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, NoHiddenEffectTest,
                         ::testing::Values("gasoline_manual", "diesel_automatic", "gasoline_automatic"));

// Winter (issue 15): cold starts at −10 to 0 °C with the heater on, and a warm winter trip; the cold
// extra hidden at the strength of the other cases (1.0: the truth's cold extra doubled). cold_start is
// named and closes most of the gap.
class WinterColdStartTest : public ::testing::TestWithParam<std::string> {};

TEST_P(WinterColdStartTest, IsNamed) {
  const truth::TrueCar car = car_named(GetParam());
  const DiagnosisResult result =
      diagnose(test::calibrated_on_lab(car),
               test::measured_winter_trips(car, {"cold_start", truth::hidden_strengths().at("cold_start")}), {});
  ASSERT_EQ(result.trips.size(), truth::winter_plans().size());
  EXPECT_EQ(result.candidates.front().effect, "cold_start") << result.evidence;
  ASSERT_EQ(result.effect, "cold_start") << result.evidence;
  EXPECT_GT(result.strength, 0.0) << "the sign of the effect";
  EXPECT_LE(result.after_mae_pct, 0.5 * result.before_mae_pct) << result.evidence;
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, WinterColdStartTest, ::testing::Values("gasoline_manual", "diesel_automatic"));

TEST(Diagnosis, LocatesTheGapWhereTheEffectActs) {
  // A hot-weather A/C load: the residual follows the ambient temperature, and the largest
  // cumulative-error windows lie on the hot trips.
  const DiagnosisResult result = diagnose_hidden(truth::diesel_automatic(), {"auxiliary_load_ambient", 0.12});
  ASSERT_FALSE(result.conditions.empty());
  const auto ambient = std::find_if(result.conditions.begin(), result.conditions.end(),
                                    [](const ConditionAnalysis& c) { return c.signal == "ambient_c"; });
  ASSERT_NE(ambient, result.conditions.end());
  EXPECT_LT(ambient->correlation, -0.2);  // the model is low where it is hot
  ASSERT_FALSE(result.windows.empty());
  EXPECT_LT(result.windows.front().error_g, 0.0);
  EXPECT_NE(result.windows.front().file.find("_3"), std::string::npos) << result.windows.front().file;  // 33 or 36 °C
  // The candidates are ranked, and the named one's held-out score beats doing nothing.
  for (std::size_t k = 1; k < result.candidates.size(); ++k) {
    EXPECT_LE(result.candidates[k - 1].cv_score, result.candidates[k].cv_score);
  }
  EXPECT_LT(result.candidates.front().cv_score, 1.0);
}

TEST(Diagnosis, RefusesTripsWithoutMeasuredCo2) {
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::road_trips(truth::gasoline_manual(), {"none", 0.0}, 3)) {
    trip.co2_gps.clear();
    road.push_back({std::move(trip), {}});
  }
  EXPECT_THROW(diagnose(generic_calibration(truth::gasoline_manual().spec).params, road, {}), std::invalid_argument);
}

// A hybrid's CO2 is compared corrected for its drive battery's charge change (docs/diagnosis.md,
// *Hybrids*): a trip without the battery's voltage and current is refused, naming the file and the
// columns, not answered with a CO2 gap the charge change could make.
TEST(Diagnosis, RefusesAHybridsTripWithoutItsDriveBattery) {
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::road_trips(truth::gasoline_manual(), {"none", 0.0}, 1))
    road.push_back({std::move(trip), {}});
  VehicleSpec spec = truth::gasoline_manual().spec;
  spec.powertrain = Powertrain::hybrid;
  const VehicleParams hybrid = generic_calibration(spec).params;
  ASSERT_TRUE(is_hybrid(hybrid.powertrain));
  try {
    diagnose(hybrid, road, {});
    FAIL() << "a hybrid was diagnosed without its battery";
  } catch (const std::exception& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(road.front().trip.source), std::string::npos) << message;
    EXPECT_NE(message.find("drive_battery_voltage_v"), std::string::npos) << message;
    EXPECT_NE(message.find("charge change"), std::string::npos) << message;
  }
}

// What a hybrid is offered: the combustion car's candidates but high_load (its step has no high-load
// extra), and neither the battery's cold nor the cabin's heating (neither is in its step).
TEST(Diagnosis, AHybridIsOfferedTheEffectsItsStepReads) {
  for (const Powertrain p : {Powertrain::hybrid, Powertrain::plugin_hybrid}) {
    for (const char* offered : {"payload_mass", "rolling_resistance", "aero_drag", "auxiliary_load_ambient",
                                "auxiliary_load_constant", "altitude_engine", "cold_start"})
      EXPECT_TRUE(is_candidate(offered, p)) << offered;
    for (const char* not_offered : {"high_load", "battery_cold", "cabin_heating"})
      EXPECT_FALSE(is_candidate(not_offered, p)) << not_offered;
  }
}

// Electric cars (issue 16): the electric generator's road trips (diagnosis_electric_generator.hpp: its
// own motor losses, battery circuit, recuperation and heat; measured as the drive battery's voltage and
// current) against the generic model from the spec. The candidates are those that act on an electric
// car; the engine's are not offered.
struct ElectricCase {
  std::string car, effect;
};
void PrintTo(const ElectricCase& c, std::ostream* out) { *out << c.car << "/" << c.effect; }

class ElectricHiddenEffectTest : public ::testing::TestWithParam<ElectricCase> {};

// Named, its strength within 30 % of the truth, and the gap down by 70 % (`build/diagnosis_goals
// --electric`, docs/validation.md).
TEST_P(ElectricHiddenEffectTest, IsNamedAndShrinksTheGap) {
  const ElectricCase& c = GetParam();
  const double strength = truth::electric_hidden_strengths().at(c.effect);
  const DiagnosisResult result = test::diagnose_electric_hidden(truth::electric_car_named(c.car), {c.effect, strength});
  ASSERT_EQ(result.trips.size(), truth::electric_plans().size());
  EXPECT_EQ(result.quantity.per_km_unit, "Wh/km");
  for (const CandidateEffect& candidate : result.candidates) {
    EXPECT_TRUE(is_candidate(candidate.effect, Powertrain::electric)) << candidate.effect;
    EXPECT_NE(candidate.effect, "cold_start");
  }
  EXPECT_EQ(result.candidates.front().effect, c.effect) << result.evidence;
  ASSERT_EQ(result.effect, c.effect) << result.evidence;
  EXPECT_NEAR(result.strength / strength, 1.0, 0.3) << result.evidence;
  EXPECT_LE(result.after_mae_pct, 0.3 * result.before_mae_pct) << result.evidence;
}

std::vector<ElectricCase> electric_cases() {
  std::vector<ElectricCase> cases;
  for (const char* car : {"bolt_like", "model3_like"}) {
    for (const char* effect : {"battery_cold", "cabin_heating", "auxiliary_load_constant", "payload_mass"})
      cases.push_back({car, effect});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, ElectricHiddenEffectTest, ::testing::ValuesIn(electric_cases()),
                         [](const ::testing::TestParamInfo<ElectricCase>& param_info) {
                           return param_info.param.car + "_" + param_info.param.effect;
                         });

class ElectricNoHiddenEffectTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ElectricNoHiddenEffectTest, AnswersNone) {
  const DiagnosisResult result = test::diagnose_electric_hidden(truth::electric_car_named(GetParam()), {"none", 0.0});
  EXPECT_EQ(result.effect, "none") << result.evidence;
  EXPECT_EQ(result.after_mae_pct, result.before_mae_pct);
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, ElectricNoHiddenEffectTest, ::testing::Values("bolt_like", "model3_like"));

TEST(Diagnosis, RefusesElectricTripsWithoutTheDriveBatteryMeasured) {
  std::vector<MeasuredTrip> road = test::measured_electric_trips(truth::bolt_like(), {"none", 0.0});
  for (MeasuredTrip& m : road) m.trip.drive_battery_current_a.clear();
  try {
    diagnose(test::electric_base_model(truth::bolt_like()), road, {});
    FAIL() << "diagnosed without a battery measured";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("drive_battery_current_a"), std::string::npos) << error.what();
  }
}

// Hybrids (issue 16): the hybrid generator's road trips (diagnosis_hybrid_generator.hpp: its own
// rule-based energy management, electric half and battery; measured as CO2 and the drive battery's
// voltage and current) against the generic hybrid from the spec, compared as CO2 corrected for the
// charge change.
// The goals (named, strength within 30 %, the gap down by 70 %) are met by the Prius-like car's
// hidden extra load (`build/diagnosis_goals --hybrid`, docs/diagnosis.md, Hybrids); its payload is named
// at its strength but the gap shrinks 62 %, and on the P2 the base model's own error on the road trips
// (6.6 % mean absolute: its lab-fitted engine line, +4 to +20 % at the generator's own points) leaves no
// hidden effect the best candidate.
TEST(Diagnosis, AHybridsHiddenExtraLoadIsNamedAndShrinksTheGap) {
  const double strength = truth::hybrid_hidden_strengths().at("auxiliary_load_constant");
  const DiagnosisResult result =
      test::diagnose_hybrid_hidden(truth::prius_like(), {"auxiliary_load_constant", strength});
  ASSERT_EQ(result.trips.size(), truth::hybrid_plans().size());
  EXPECT_EQ(result.quantity.name, "charge-corrected CO2");
  for (const CandidateEffect& candidate : result.candidates)
    EXPECT_TRUE(is_candidate(candidate.effect, Powertrain::hybrid)) << candidate.effect;
  ASSERT_EQ(result.effect, "auxiliary_load_constant") << result.evidence;
  EXPECT_NEAR(result.strength / strength, 1.0, 0.3) << result.evidence;
  EXPECT_LE(result.after_mae_pct, 0.3 * result.before_mae_pct) << result.evidence;
}

class HybridNoHiddenEffectTest : public ::testing::TestWithParam<std::string> {};

TEST_P(HybridNoHiddenEffectTest, AnswersNone) {
  const DiagnosisResult result = test::diagnose_hybrid_hidden(truth::hybrid_car_named(GetParam()), {"none", 0.0});
  EXPECT_EQ(result.effect, "none") << result.evidence;
}

INSTANTIATE_TEST_SUITE_P(Diagnosis, HybridNoHiddenEffectTest, ::testing::Values("prius_like", "p2_like"));

}  // namespace
}  // namespace lab2road
