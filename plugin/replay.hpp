// Offline coupling: the same models and outputs as `lab2road run`, from a trajectory file SUMO wrote
// (--fcd-output with the attributes speed, acceleration, slope, z, type, lane).
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "effects.hpp"
#include "fleet.hpp"
#include "sumo/controller.hpp"

namespace lab2road {

struct ReplayOptions {
  std::filesystem::path fcd;
  std::filesystem::path scenario;  // optional: a sumocfg whose files name the models (lab2road.vehicle)
  std::filesystem::path out_dir;
  double interval_s = 300.0;
  double ambient_c = 20.0;
  double altitude_offset_m = 0.0;
  std::optional<double> start_coolant_c;
  Effects effects;
  std::vector<std::string> effect_assignments;
  std::filesystem::path fleet_file;
  OnMissingModel on_missing = OnMissingModel::error;
};

// Reads the fcd file timestep by timestep (it may be far larger than memory allows as one document);
// throws InputError naming the file and what is missing. `stop` ends early with partial outputs.
RunReport replay_fcd(const ReplayOptions& options, const std::atomic<bool>& stop);

}  // namespace lab2road
