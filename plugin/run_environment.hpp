// What a run sets for the whole fleet, the same for `run`, `gui` and `replay`: so what-if runs differ
// only in these arguments.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "air_conditioning.hpp"
#include "effects.hpp"
#include "fleet.hpp"
#include "road_load.hpp"

namespace lab2road {

struct RunEnvironment {
  double interval_s = 300.0;  // aggregation interval of the outputs
  double ambient_c = 20.0;
  double altitude_offset_m = 0.0;         // added to the network's heights
  std::optional<double> start_coolant_c;  // default: the ambient (every trip a cold start)
  // The A/C of every car (docs/model.md, "Air conditioning"): off, on from the car's automatic
  // threshold (25 °C), or on whenever the ambient is above the cabin's set point; the humidity sets
  // its latent load.
  AcMode air_conditioning = AcMode::off;
  double relative_humidity = kDefaultRelativeHumidity;
  Effects effects;
  std::vector<std::string> effect_assignments;  // as given, for the summary
  std::filesystem::path fleet_file;
  OnMissingModel on_missing = OnMissingModel::error;
  RoadLoadOverride road_load_override;  // --mass-kg, --road-load: for every model of the run
  // The grid's CO2 per kWh at the wall (--grid-co2-g-per-kwh): electricity_co2_g beside the tailpipe's
  // co2_g, never added into it. 0: tank-to-wheel only.
  double grid_co2_g_per_kwh = 0.0;

  double departure_coolant_c() const { return start_coolant_c.value_or(ambient_c); }
};

}  // namespace lab2road
