// Effects that what-if studies and the diagnosis switch on by name. Each has one strength parameter
// with a unit; all are zero by default, so a model without effects is the calibrated model itself.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace lab2road {

struct Effects {
  double payload_mass_kg = 0.0;                  // added to the vehicle mass (inertia, grade, rolling)
  double rolling_resistance_factor = 0.0;        // F0 *= 1 + factor
  double aero_drag_factor = 0.0;                 // F2 *= 1 + factor
  double auxiliary_load_ambient_kw_per_k = 0.0;  // shaft power per K of ambient above 20 °C (A/C)
  double auxiliary_load_constant_kw = 0.0;       // electric consumers, supplied through the alternator
  double altitude_engine_per_km = 0.0;           // fuel *= 1 + strength * altitude_km under load
  double cold_start_factor = 0.0;                // cold-engine friction penalty *= 1 + factor
  double high_load_factor = 0.0;                 // high-load fuel extra (knock, enrichment, transient) *= 1 + factor
  // An electric car's (issue 16): what the cold does to its cells, and its cabin's heating.
  double battery_cold_factor = 0.0;   // the cells' cold rise of resistance and their cold power derating *= 1 + factor
  double cabin_heating_factor = 0.0;  // the cabin's electric heating power *= 1 + factor
};

// The powertrains an effect acts on: an engine's effects (cold start, altitude) cannot act on an
// electric car, a battery's cold not on a combustion car's 12 V battery; a hybrid's step (hybrid_step)
// has no high-load extra (its energy management keeps the engine off full load), no thermal state of
// its drive battery and no electric cabin heater (its cabin heats from the coolant).
enum EffectScope : unsigned {
  kActsOnConventional = 1u,
  kActsOnElectric = 2u,
  kActsOnHybrid = 4u,  // hybrid and plug-in hybrid
  kActsOnEngines = kActsOnConventional | kActsOnHybrid,
  kActsOnAll = kActsOnConventional | kActsOnElectric | kActsOnHybrid,
};

enum class Powertrain;  // vehicle_spec.hpp

struct EffectInfo {
  std::string_view name;  // the catalogue id used on command lines and in reports
  std::string_view unit;
  std::string_view meaning;
  double Effects::*strength;
  // The strengths a run may ask for: a factor's 1 + strength stays >= 0; the rest beyond any plausible
  // cause (the diagnosis searches within narrower ranges, strength_range in diagnosis.cpp).
  double min_strength, max_strength;
  unsigned acts_on = kActsOnAll;  // EffectScope bits
};

inline constexpr double kAuxiliaryAmbientThreshold_c = 20.0;

const std::array<EffectInfo, 10>& effect_catalogue();

// nullptr when the name is not in the catalogue.
const EffectInfo* find_effect(std::string_view name);

// Sets an effect by its catalogue name; throws std::invalid_argument naming the valid ids, or the
// strength's range when it is outside (or not finite).
void set_effect(Effects& effects, std::string_view name, double strength);

// Parses "name=value"; throws std::invalid_argument with what was expected.
void set_effect_from_assignment(Effects& effects, std::string_view assignment);

// Whether the effect can act on a car with (`electric` false) or without an engine: the one test the
// diagnosis's candidates and a run's requested effects share.
bool effect_acts_on(const EffectInfo& info, Powertrain powertrain);

// Throws std::invalid_argument naming the first effect in `effects` (non-zero strength) that cannot
// act on a car of `powertrain`: an argument that cannot take effect.
void require_effects_act(const Effects& effects, Powertrain powertrain);

// The strengths of both, added: a run's effects on top of those a model file carries (a diagnosis).
Effects combined(const Effects& model, const Effects& run);

// A strength with its unit for prose ("-150 kg"; a factor, unit "-", without one: "0.3").
std::string strength_text(double strength, std::string_view unit);

// All catalogue ids, comma-separated, for messages and --help.
std::string effect_names();

}  // namespace lab2road
