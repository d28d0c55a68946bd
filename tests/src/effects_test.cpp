#include "effects.hpp"
#include "vehicle_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <set>
#include <stdexcept>
#include <string>

namespace lab2road {
namespace {

// The message of the std::invalid_argument that the assignment throws ("" when it does not throw).
std::string assignment_error(const std::string& assignment) {
  Effects effects;
  try {
    set_effect_from_assignment(effects, assignment);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(Effects, DefaultIsNoEffect) {
  const Effects effects;
  for (const EffectInfo& info : effect_catalogue()) EXPECT_EQ(effects.*(info.strength), 0.0) << info.name;
}

TEST(Effects, FindsEveryCatalogueId) {
  for (const char* name : {"payload_mass", "rolling_resistance", "aero_drag", "auxiliary_load_ambient",
                           "auxiliary_load_constant", "altitude_engine", "cold_start", "high_load"}) {
    const EffectInfo* info = find_effect(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_EQ(info->name, name);
    EXPECT_FALSE(info->unit.empty()) << name;
    EXPECT_FALSE(info->meaning.empty()) << name;
  }
  EXPECT_EQ(find_effect("bogus"), nullptr);
  EXPECT_EQ(find_effect(""), nullptr);
  EXPECT_EQ(find_effect("Payload_Mass"), nullptr);
}

TEST(Effects, EachIdSetsItsOwnField) {
  const struct {
    const char* name;
    double Effects::*field;
  } expected[] = {
      {"payload_mass", &Effects::payload_mass_kg},
      {"rolling_resistance", &Effects::rolling_resistance_factor},
      {"aero_drag", &Effects::aero_drag_factor},
      {"auxiliary_load_ambient", &Effects::auxiliary_load_ambient_kw_per_k},
      {"auxiliary_load_constant", &Effects::auxiliary_load_constant_kw},
      {"altitude_engine", &Effects::altitude_engine_per_km},
      {"cold_start", &Effects::cold_start_factor},
      {"high_load", &Effects::high_load_factor},
  };
  for (const auto& [name, field] : expected) {
    Effects effects;
    set_effect(effects, name, 0.5);  // within every effect's range
    EXPECT_EQ(effects.*field, 0.5) << name;
    int changed = 0;
    for (const EffectInfo& info : effect_catalogue()) changed += effects.*(info.strength) != 0.0 ? 1 : 0;
    EXPECT_EQ(changed, 1) << name;
  }
}

TEST(Effects, CatalogueIdsAreUniqueAndListed) {
  std::set<std::string_view> names;
  for (const EffectInfo& info : effect_catalogue()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_NE(effect_names().find(info.name), std::string::npos) << info.name;
  }
  EXPECT_EQ(names.size(), 10u);
}

TEST(Effects, WritesAStrengthWithItsUnitAndAFactorWithout) {
  EXPECT_EQ(strength_text(-476.6, "kg"), "-476.6 kg");
  EXPECT_EQ(strength_text(0.3, "-"), "0.3");
  EXPECT_EQ(strength_text(1.23456, ""), "1.235");
}

TEST(Effects, ParsesAnAssignment) {
  Effects effects;
  set_effect_from_assignment(effects, "payload_mass=150");
  EXPECT_DOUBLE_EQ(effects.payload_mass_kg, 150.0);
  set_effect_from_assignment(effects, "aero_drag=-0.1");
  EXPECT_DOUBLE_EQ(effects.aero_drag_factor, -0.1);
  set_effect_from_assignment(effects, "cold_start=0.25");
  EXPECT_DOUBLE_EQ(effects.cold_start_factor, 0.25);
  EXPECT_DOUBLE_EQ(effects.payload_mass_kg, 150.0) << "other effects are kept";
}

TEST(Effects, RejectsAnUnknownIdNamingTheValidOnes) {
  Effects effects;
  EXPECT_THROW(set_effect_from_assignment(effects, "bogus=1"), std::invalid_argument);
  const std::string message = assignment_error("bogus=1");
  EXPECT_NE(message.find("bogus"), std::string::npos) << message;
  EXPECT_NE(message.find("payload_mass"), std::string::npos) << message;
  EXPECT_NE(message.find("cold_start"), std::string::npos) << message;
}

TEST(Effects, RejectsAnAssignmentWithoutValueNamingTheForm) {
  Effects effects;
  EXPECT_THROW(set_effect_from_assignment(effects, "payload_mass"), std::invalid_argument);
  const std::string message = assignment_error("payload_mass");
  EXPECT_NE(message.find("NAME=STRENGTH"), std::string::npos) << message;
}

TEST(Effects, RejectsANonNumericStrengthSayingANumberIsExpected) {
  Effects effects;
  EXPECT_THROW(set_effect_from_assignment(effects, "payload_mass=abc"), std::invalid_argument);
  const std::string message = assignment_error("payload_mass=abc");
  EXPECT_NE(message.find("abc"), std::string::npos) << message;
  EXPECT_NE(message.find("number"), std::string::npos) << message;
  EXPECT_NE(assignment_error("payload_mass=150kg").find("number"), std::string::npos);
  EXPECT_NE(assignment_error("payload_mass=").find("number"), std::string::npos);
}

TEST(Effects, RejectsNonFiniteStrengths) {
  EXPECT_NE(assignment_error("payload_mass=nan").find("finite"), std::string::npos);
  EXPECT_NE(assignment_error("payload_mass=inf").find("finite"), std::string::npos);
}

TEST(Effects, EveryStrengthHasARangeHoldingZeroAndItsBounds) {
  for (const EffectInfo& info : effect_catalogue()) {
    EXPECT_LT(info.min_strength, 0.0) << info.name;  // zero, no effect, inside; both signs possible
    EXPECT_GT(info.max_strength, 0.0) << info.name;
    Effects effects;
    EXPECT_NO_THROW(set_effect(effects, info.name, info.min_strength)) << info.name;
    EXPECT_NO_THROW(set_effect(effects, info.name, info.max_strength)) << info.name;
    for (const double outside : {info.min_strength - 1e-6 * (1.0 + std::abs(info.min_strength)),
                                 info.max_strength * (1.0 + 1e-6), -1e300, 1e300}) {
      try {
        set_effect(effects, info.name, outside);
        ADD_FAILURE() << info.name << " took " << outside;
      } catch (const std::invalid_argument& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(std::string(info.name)), std::string::npos) << message;
        EXPECT_NE(message.find(" is outside "), std::string::npos) << message;
      }
    }
  }
  // A factor's 1 + strength stays >= 0.
  EXPECT_EQ(find_effect("rolling_resistance")->min_strength, -1.0);
  EXPECT_NE(assignment_error("cold_start=-1e300").find("-1e+300 is outside -1..20"), std::string::npos)
      << assignment_error("cold_start=-1e300");
}

TEST(Effects, FailedAssignmentLeavesEffectsUnchanged) {
  Effects effects;
  effects.payload_mass_kg = 75.0;
  EXPECT_THROW(set_effect_from_assignment(effects, "payload_mass=abc"), std::invalid_argument);
  EXPECT_THROW(set_effect(effects, "bogus", 1.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(effects.payload_mass_kg, 75.0);
}

// Every catalogue effect acts on some car; asking one where it cannot act is an error naming it, and
// the effects for every car pass on each powertrain.
TEST(Effects, AnEffectThatCannotActOnThePowertrainIsAnError) {
  const Powertrain all[] = {Powertrain::conventional, Powertrain::electric, Powertrain::hybrid,
                            Powertrain::plugin_hybrid};
  for (const auto& info : effect_catalogue()) {
    ASSERT_NE(info.acts_on & kActsOnAll, 0u) << info.name;
    Effects one;
    one.*(info.strength) = info.max_strength;
    for (const Powertrain powertrain : all) {
      if (effect_acts_on(info, powertrain)) {
        EXPECT_NO_THROW(require_effects_act(one, powertrain)) << info.name;
        continue;
      }
      try {
        require_effects_act(one, powertrain);
        ADD_FAILURE() << info.name << " accepted on powertrain " << static_cast<int>(powertrain);
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(info.name), std::string::npos) << e.what();
      }
    }
  }
  for (const Powertrain powertrain : all) EXPECT_NO_THROW(require_effects_act(Effects{}, powertrain));
}

// The scopes as the steps read the effects: an engine's for both engines, the high-load extra only in
// the conventional step, the drive battery's cold and the electric cabin heater only in the electric.
TEST(Effects, AHybridTakesTheEnginesEffectsButNotTheHighLoadExtra) {
  auto acts = [](const char* name, Powertrain powertrain) { return effect_acts_on(*find_effect(name), powertrain); };
  for (const Powertrain hybrid : {Powertrain::hybrid, Powertrain::plugin_hybrid}) {
    for (const char* name : {"payload_mass", "auxiliary_load_constant", "cold_start", "altitude_engine"})
      EXPECT_TRUE(acts(name, hybrid)) << name;
    for (const char* name : {"high_load", "battery_cold", "cabin_heating"}) EXPECT_FALSE(acts(name, hybrid)) << name;
  }
  EXPECT_TRUE(acts("high_load", Powertrain::conventional));
  EXPECT_FALSE(acts("cold_start", Powertrain::electric));
  EXPECT_TRUE(acts("battery_cold", Powertrain::electric));
}

}  // namespace
}  // namespace lab2road
