#include "effects.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/range.hpp"
#include "io/text_format.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

const std::array<EffectInfo, 10>& effect_catalogue() {
  static const std::array<EffectInfo, 10> catalogue{{
      {"payload_mass", "kg", "mass added to the vehicle", &Effects::payload_mass_kg, -1000, 5000},
      {"rolling_resistance", "-", "factor on F0 (F0 *= 1 + strength)", &Effects::rolling_resistance_factor, -1, 10},
      {"aero_drag", "-", "factor on F2 (F2 *= 1 + strength)", &Effects::aero_drag_factor, -1, 10},
      {"auxiliary_load_ambient", "kW/K", "engine load per K of ambient temperature above 20 °C (A/C)",
       &Effects::auxiliary_load_ambient_kw_per_k, -1, 2},
      {"auxiliary_load_constant", "kW", "constant electric consumers", &Effects::auxiliary_load_constant_kw, -5, 50},
      {"altitude_engine", "1/km", "fractional fuel penalty per km of altitude under load",
       &Effects::altitude_engine_per_km, -1, 2, kActsOnEngines},
      {"cold_start", "-", "factor on the cold-engine penalty", &Effects::cold_start_factor, -1, 20, kActsOnEngines},
      {"high_load", "-", "factor on the high-load fuel extra (knock, enrichment, transient)",
       &Effects::high_load_factor, -1, 20, kActsOnConventional},
      {"battery_cold", "-", "factor on the drive battery's cold effects (resistance rise, charge and power derating)",
       &Effects::battery_cold_factor, -1, 20, kActsOnElectric},
      {"cabin_heating", "-", "factor on an electric car's cabin heating power", &Effects::cabin_heating_factor, -1, 20,
       kActsOnElectric},
  }};
  return catalogue;
}

const EffectInfo* find_effect(std::string_view name) {
  for (const auto& info : effect_catalogue()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::string effect_names() {
  std::string names;
  for (const auto& info : effect_catalogue()) {
    if (!names.empty()) names += ", ";
    names += info.name;
  }
  return names;
}

void set_effect(Effects& effects, std::string_view name, double strength) {
  const EffectInfo* info = find_effect(name);
  if (info == nullptr) {
    throw std::invalid_argument("unknown effect '" + std::string(name) + "'; expected one of: " + effect_names());
  }
  if (!std::isfinite(strength)) {
    throw std::invalid_argument("effect '" + std::string(name) + "': strength must be a finite number");
  }
  const Range range{info->min_strength, info->max_strength, info->unit.data() /* a literal: terminated */};
  if (!range.contains(strength)) {
    throw std::invalid_argument("effect '" + std::string(name) + "': " + outside_range("strength", strength, range));
  }
  effects.*(info->strength) = strength;
}

unsigned effect_scope(Powertrain powertrain) {
  if (powertrain == Powertrain::electric) return kActsOnElectric;
  return is_hybrid(powertrain) ? kActsOnHybrid : kActsOnConventional;
}

bool effect_acts_on(const EffectInfo& info, Powertrain powertrain) {
  return (info.acts_on & effect_scope(powertrain)) != 0;
}

void require_effects_act(const Effects& effects, Powertrain powertrain) {
  for (const auto& info : effect_catalogue()) {
    if (effects.*(info.strength) == 0.0 || effect_acts_on(info, powertrain)) continue;
    const char* why = powertrain == Powertrain::electric ? "an electric car (it acts on an engine)"
                      : is_hybrid(powertrain)
                          ? "a hybrid (its step has no high-load extra, no drive-battery "
                            "temperature and no electric cabin heater)"
                          : "a car with an engine alone (it acts on an electric car's battery or cabin)";
    throw std::invalid_argument("effect '" + std::string(info.name) + "': cannot act on " + why + "; remove it");
  }
}

Effects combined(const Effects& model, const Effects& run) {
  Effects sum = model;
  for (const auto& info : effect_catalogue()) sum.*(info.strength) += run.*(info.strength);
  return sum;
}

std::string strength_text(double strength, std::string_view unit) {
  const std::string text = format("%.4g", strength);
  return unit.empty() || unit == "-" ? text : text + " " + std::string(unit);
}

void set_effect_from_assignment(Effects& effects, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    throw std::invalid_argument("effect '" + std::string(assignment) +
                                "': expected NAME=STRENGTH, e.g. payload_mass=150");
  }
  const std::string_view name = assignment.substr(0, eq);
  std::string_view value = assignment.substr(eq + 1);
  if (!value.empty() && value.front() == '+') value.remove_prefix(1);  // from_chars takes no '+'
  double strength = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), strength);
  if (error != std::errc{} || end != value.data() + value.size()) {
    throw std::invalid_argument("effect '" + std::string(name) + "': strength '" + std::string(value) +
                                "' is not a number");
  }
  set_effect(effects, name, strength);
}

}  // namespace lab2road
