// The files a SUMO configuration names, read as SUMO's own option loader reads it: any root element
// (<configuration>, <sumoConfiguration>, ...), an option as an element at any depth with a `value`
// (or `v`) attribute or as its text, the long names and SUMO's synonyms (net, n, routes, r,
// additional, a), comma-separated file lists, and names relative to the configuration file.
// `lab2road run` asks SUMO itself after it loaded the scenario (options given on SUMO's command line
// included); this reader serves where no SUMO runs (replay, study's plots) and before SUMO starts.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lab2road {

struct ScenarioFiles {
  std::vector<std::filesystem::path> net_files;
  std::vector<std::filesystem::path> route_files;
  std::vector<std::filesystem::path> additional_files;
};

// The files that can define vTypes and vehicles (additional files, then route files, as SUMO
// loads them), absolute.
std::vector<std::filesystem::path> fleet_type_files(const ScenarioFiles& files);

// Empty lists when the configuration cannot be read (SUMO then says why).
ScenarioFiles read_scenario_files(const std::filesystem::path& sumocfg);

// SUMO's file list: comma-separated, each name trimmed (a space inside a name is kept), relative
// names resolved against `base_dir`.
std::vector<std::filesystem::path> split_file_list(const std::string& value, const std::filesystem::path& base_dir);

// The files a sumocfg names under one option (net-file, route-files, additional-files), absolute.
std::vector<std::filesystem::path> sumocfg_inputs(const std::filesystem::path& sumocfg, const char* key);

}  // namespace lab2road
