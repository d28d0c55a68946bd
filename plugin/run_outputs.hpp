// What `lab2road run` writes into its output directory, each file atomically:
// edges.csv, vehicles.csv, network.csv, edgedata.xml (SUMO meandata per interval), edgedata_total.xml
// (one interval: the whole run) and summary.json.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "accounting.hpp"
#include "run_environment.hpp"

namespace lab2road {

// How a run went: what summary.json reports beside the totals.
struct RunReport {
  bool partial = false;
  std::string partial_reason;  // why it stopped early (an interrupt, SUMO's error, a truncated input)
  double simulated_s = 0.0;
  double wall_s = 0.0;
  std::size_t vehicle_steps = 0;
  double power_limited_s = 0.0;          // vehicle-seconds at the engine's full load, the demand above it
  std::vector<std::string> class_lines;  // per class: vehicles, km, CO2 (class_summary_lines), for the run's end
};

// Per class a run counted (vehicles, km, CO2), then the vehicles left out by vClass: one line each,
// "  truck: 12 vehicles, 34.5 km, 28.1 kg CO2 (815 g/km)".
std::vector<std::string> class_summary_lines(const Accounting& accounting);

// edges.csv: one row per edge and interval with vehicles on it, these columns (then SUMO's two when
// compared). Written by write_run_outputs, read back by a study (plugin/study.cpp) by these names.
namespace edges_csv {
inline constexpr const char* kColumns[] = {"interval_begin_s", "interval_end_s", "edge",      "co2_g",
                                           "fuel_g",           "distance_km",    "vehicle_s", "co2_gkm"};
inline constexpr const char* kEdge = kColumns[2];
inline constexpr const char* kCo2_g = kColumns[3];
inline constexpr const char* kDistance_km = kColumns[5];
// The header without SUMO's columns: the names, comma-separated.
std::string header();
// Last in edges.csv, network.csv and vehicles.csv (after SUMO's when compared): the electric vehicles'
// energy at the wall, Wh (negative where recuperation gave more than was drawn), and its CO2 at the
// run's --grid-co2-g-per-kwh, g, apart from the tailpipe's co2_g.
inline constexpr const char* kElectricity_wh = "electricity_wh";
inline constexpr const char* kElectricityCo2_g = "electricity_co2_g";
}  // namespace edges_csv

// `lab2road gui`: each vehicle's CO2 rate as a numerical vehicle parameter that sumo-gui colours by
// ("by param (numerical)") with its vehicle colour legend, from the settings file below. Bins, so
// that a value is sent (a TraCI round trip) only when the vehicle's colour changes.
namespace vehicle_co2_colours {
inline constexpr const char* kParameter = "lab2road.co2_gps";
inline constexpr const char* kSettingsFile = "view_vehicles.xml";
// The lower edge of each colour from the second on, g/s: green below 1 g/s, red from 6 g/s.
inline constexpr std::array<double, 6> kBinEdges_gps{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
// 0 below the first edge, k from the k-th edge on (an edge belongs to the bin it opens, as sumo-gui's
// thresholds do).
int bin(double co2_gps);
// sumo-gui settings (-g): vehicles coloured by kParameter on these bins, the vehicle colour legend on.
std::string gui_settings();
}  // namespace vehicle_co2_colours

// The run's environment for summary.json ("parameters").
nlohmann::json environment_json(const RunEnvironment& environment);

// Called before a run starts: creates the directory (an error names it when that is impossible),
// removes an old summary.json, so that a folder without a fresh complete summary is never taken as
// complete, and the temporaries a killed writer left (write_file_atomically).
void prepare_run_outputs(const std::filesystem::path& out_dir);

// An edge's length in m as SUMO holds it (0: unknown; edgedata then has no *_normed, *_perVeh).
using EdgeLengthFunction = std::function<double(const std::string&)>;

// `summary` carries what only the caller knows (source, parameters); the report, the number of
// generic models, the totals and the counts are added here. With `with_sumo_co2`, each CSV has
// SUMO's own CO2 beside ours (sumo_co2_g, sumo_co2_gkm) and edgedata_sumo*.xml holds it per edge
// (edgedata*.xml stays valid against SUMO's meandata_file.xsd). summary.json comes last and lists the
// other files with their sizes ("files"), so that a reader can check they are the ones it describes.
// `grid_co2_g_per_kwh` (RunEnvironment's) turns electricity_wh into electricity_co2_g wherever it is.
void write_run_outputs(const std::filesystem::path& out_dir, const Accounting& accounting, nlohmann::json summary,
                       const RunReport& report, std::size_t generic_model_vehicles, bool with_sumo_co2,
                       double grid_co2_g_per_kwh, const EdgeLengthFunction& edge_length_m = {});

}  // namespace lab2road
