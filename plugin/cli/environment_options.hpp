// The command-line options of a run's environment, shared by run, gui and replay.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "option_ranges.hpp"
#include "run_environment.hpp"
#include "vehicle_options.hpp"

namespace lab2road::cli {

struct EnvironmentArguments {
  std::string fleet_file, on_missing = "error", ac = "off";
  std::vector<std::string> effects;
  RoadLoadArguments road_load;
};

inline void add_environment_options(boost::program_options::options_description& options, RunEnvironment& environment,
                                    EnvironmentArguments& arguments) {
  namespace po = boost::program_options;
  options.add_options()("interval", po::value(&environment.interval_s)->default_value(300.0),
                        "aggregation interval of edges.csv and network.csv, s")(
      "ambient-c", po::value(&environment.ambient_c)->default_value(20.0), "ambient temperature, °C")(
      "altitude-offset-m", po::value(&environment.altitude_offset_m)->default_value(0.0),
      "added to the network's heights, m (a town at altitude)")(
      "start-coolant-c", po::value<double>(), "coolant temperature at departure, °C (default: ambient, a cold start)")(
      "ac", po::value(&arguments.ac)->default_value("off"),
      "every car's A/C: off, automatic (on from 25 °C) or on (whenever the ambient is above the cabin's 22 °C)")(
      "humidity-pct", po::value<double>(), "relative humidity, %, for the A/C's latent load (default 40; with --ac)")(
      "effect", po::value(&arguments.effects)->composing(),
      ("an effect for the whole fleet, NAME=STRENGTH; repeatable. NAME: " + effect_names()).c_str())(
      "fleet", po::value(&arguments.fleet_file),
      "fleet mapping CSV: VTYPE,MODEL_FILE per line (vType or vTypeDistribution id)")(
      "on-missing", po::value(&arguments.on_missing)->default_value("error"),
      "a vehicle without a model: error; generic (the generic model of its class: passenger car, van, bus, coach, "
      "truck, tractor-trailer, motorcycle, moped; counted); or sumo (SUMO's own model of its emission class, labelled "
      "sumo:CLASS)")(
      "grid-co2-g-per-kwh", po::value(&environment.grid_co2_g_per_kwh)->default_value(0.0),
      "the grid's CO2 per kWh at the wall, g/kWh: electric vehicles' electricity_co2_g beside the tailpipe co2_g "
      "(never added into it); 0: none (tank-to-wheel only)");
  add_road_load_options(options, arguments.road_load);
}

// --ac and --humidity-pct, refused where they cannot take effect (climate_conflict()).
inline void apply_climate_options(const boost::program_options::variables_map& vm,
                                  const EnvironmentArguments& arguments, RunEnvironment& environment) {
  environment.air_conditioning = ac_mode_option(arguments.ac);
  const auto pct = checked_option(vm, "humidity-pct", kHumidityOption);
  if (pct) environment.relative_humidity = *pct / 100.0;
  const ClimateConflict conflict = climate_conflict(environment.air_conditioning, pct.has_value(),
                                                    environment.effects.auxiliary_load_ambient_kw_per_k != 0.0);
  const std::string reason(climate_conflict_reason(conflict));
  if (conflict == ClimateConflict::humidity_without_ac)
    throw std::invalid_argument("--humidity-pct: " + reason + "; add --ac automatic or --ac on");
  if (conflict == ClimateConflict::ac_beside_ambient_effect)
    throw std::invalid_argument("--effect auxiliary_load_ambient: " + reason + " (--ac); give one of them");
}

// After notify(): checks and converts what the strings say. Throws std::invalid_argument.
inline void apply_environment_options(const boost::program_options::variables_map& vm,
                                      const EnvironmentArguments& arguments, RunEnvironment& environment) {
  if (arguments.on_missing != "error" && arguments.on_missing != "generic" && arguments.on_missing != "sumo") {
    throw std::invalid_argument("--on-missing: expected error, generic or sumo, got '" + arguments.on_missing + "'");
  }
  environment.on_missing = arguments.on_missing == "generic" ? OnMissingModel::generic
                           : arguments.on_missing == "sumo"  ? OnMissingModel::sumo
                                                             : OnMissingModel::error;
  checked_option("interval", environment.interval_s, kIntervalOption);
  checked_option("ambient-c", environment.ambient_c, kAmbientOption);
  checked_option("altitude-offset-m", environment.altitude_offset_m, kAltitudeOffsetOption);
  checked_option("grid-co2-g-per-kwh", environment.grid_co2_g_per_kwh, kGridCo2Option);
  environment.start_coolant_c = checked_option(vm, "start-coolant-c", kStartCoolantOption);
  environment.fleet_file = arguments.fleet_file;
  for (const std::string& effect : arguments.effects) set_effect_from_assignment(environment.effects, effect);
  environment.effect_assignments = arguments.effects;
  apply_climate_options(vm, arguments, environment);
  environment.road_load_override = road_load_override(vm, arguments.road_load);
}

}  // namespace lab2road::cli
