// The SUMO coupling: steps a scenario, gives every vehicle its model when it departs, advances all
// models each step (batch form) from SUMO's speed, acceleration, slope and height, and adds the
// results up per edge, vehicle and interval.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "effects.hpp"
#include "fleet.hpp"

namespace lab2road {

struct RunOptions {
  std::filesystem::path sumocfg;
  std::filesystem::path out_dir;
  std::optional<double> step_length_s;
  double interval_s = 300.0;
  double ambient_c = 20.0;
  double altitude_offset_m = 0.0;
  std::optional<double> start_coolant_c;  // default: the ambient (every trip a cold start)
  Effects effects;
  std::vector<std::string> effect_assignments;  // as given, for the summary
  std::optional<double> end_s;
  std::optional<int> seed;
  std::filesystem::path fleet_file;
  OnMissingModel on_missing = OnMissingModel::error;
  bool quiet = false;
  std::string compare_sumo_class;  // e.g. HBEFA4/PC_petrol_Euro-4: SUMO's CO2 beside ours
  std::filesystem::path screenshot;  // gui only: a PNG of the view at the end
};

struct RunReport {
  bool partial = false;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::size_t vehicle_steps = 0;
};

// Runs the scenario embedded (libsumo) and writes the outputs into options.out_dir. Stops early, with
// complete outputs marked partial, when `stop` becomes true (Ctrl-C). Throws std::runtime_error with
// SUMO's own message when SUMO cannot load the scenario.
RunReport run_scenario(const RunOptions& options, const std::atomic<bool>& stop);

// The controller lives in a module (liblab2road_sumo.so) loaded on demand; this is its entry point.
using RunScenarioFunction = RunReport (*)(const RunOptions&, const std::atomic<bool>&);
inline constexpr const char* kRunScenarioSymbol = "lab2road_run_scenario";               // liblab2road_sumo.so
inline constexpr const char* kRunScenarioTraciSymbol = "lab2road_run_scenario_traci";   // liblab2road_traci.so

}  // namespace lab2road
