// Air conditioning: the compressor's shaft power and the blower's and condenser fan's electric power
// that hold the cabin at its set point on a hot day. The evaporator takes the cabin's heat gain
// (through the body, from the sun, from the occupants) and the fresh air's sensible and latent heat (its
// water condenses on the coil when the ambient air is more humid than saturated air at the coil); the
// compressor delivers it at a coefficient of performance that falls as the condenser gets hotter. A
// steady state: the pull-down of a hot-soaked cabin is not modelled.
#pragma once

#include <array>
#include <string_view>

namespace lab2road {

// The A/C of one car. generic_air_conditioning() has the generic values of a mid-size passenger car;
// their sources and the choice of the fitted constant in docs/model.md ("Air conditioning").
struct AirConditioningParams {
  double cabin_set_point_c = 0.0;   // the cabin temperature the A/C holds
  double auto_on_ambient_c = 0.0;   // automatic mode: compressor on at and above this ambient
  double cabin_ua_w_per_k = 0.0;    // heat through the body per K of ambient above the cabin
  double solar_gain_w = 0.0;        // sun through the glazing on a sunny hot day
  double occupant_heat_w = 0.0;     // the driver's sensible heat
  double fresh_air_kg_per_s = 0.0;  // outside air through the evaporator (the rest recirculates)
  double coil_air_c = 0.0;          // air leaving the evaporator, saturated
  double cop_at_35c = 0.0;          // evaporator heat per compressor shaft work at 35 °C ambient
  double cop_per_k = 0.0;           // the COP lost per K of ambient above 35 °C (gained below)
  double min_cop = 0.0;
  double max_compressor_kw = 0.0;  // the compressor's capacity
  double blower_fan_w = 0.0;       // blower and condenser fan, electric, while the A/C runs
};

AirConditioningParams generic_air_conditioning();

// Whether the A/C runs: `automatic` turns it on when the ambient reaches auto_on_ambient_c (a climate
// control asked to cool), `on` whenever the ambient is above the cabin set point, `off` never.
enum class AcMode { off, automatic, on };
inline constexpr std::array<const char*, 3> kAcModeNames = {"off", "automatic", "on"};  // enum_names.hpp

inline constexpr double kDefaultRelativeHumidity = 0.40;

struct AcLoad {
  double compressor_kw = 0.0;  // on the crankshaft
  double electric_w = 0.0;     // through the alternator
  double evaporator_w = 0.0;   // the heat taken from the cabin and the fresh air
};

// Saturation vapour pressure of water over a flat surface (Magnus formula, Alduchov and Eskridge 1996).
double saturation_vapour_pressure_kpa(double temperature_c);
// Humidity ratio (kg water per kg dry air) at sea-level pressure.
double humidity_ratio(double temperature_c, double relative_humidity);

// The A/C's load at an ambient temperature and relative humidity (0..1). Zero when `mode` is off, in
// automatic mode below auto_on_ambient_c, and whenever the ambient is not above the set point.
AcLoad ac_load(const AirConditioningParams& ac, double ambient_c, double relative_humidity, AcMode mode);

// Why a run's A/C settings cannot take effect as given. One rule for run's options and a study's keys,
// which each say it in their own words (an option or a key) with climate_conflict_reason().
enum class ClimateConflict {
  none,
  humidity_without_ac,       // the humidity acts only through the A/C's latent load
  ac_beside_ambient_effect,  // the catalogue's auxiliary_load_ambient stands in for the A/C
};
ClimateConflict climate_conflict(AcMode mode, bool humidity_given, bool ambient_effect_given);
std::string_view climate_conflict_reason(ClimateConflict conflict);

}  // namespace lab2road
