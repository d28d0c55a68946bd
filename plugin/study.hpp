// Policy what-if studies: a study file names a scenario, a baseline and variants (changes to the run:
// ambient temperature, altitude, effects, fleet, demand, seeds); each variant × seed is one `lab2road run`.
// SUMO-free: reading the study, the list of runs, and the comparison of their outputs.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "air_conditioning.hpp"

namespace lab2road {

// What a variant changes in the run; unset keeps the baseline's.
struct RunChanges {
  std::optional<double> ambient_c, altitude_offset_m, start_coolant_c, demand_scale;
  std::optional<double> grid_co2_g_per_kwh;        // --grid-co2-g-per-kwh: the electricity's CO2
  std::optional<AcMode> ac;                        // --ac: every car's A/C
  std::optional<double> humidity_pct;              // --humidity-pct: the A/C's latent load (with ac)
  std::map<std::string, double> effects;           // catalogue id → strength
  std::optional<std::filesystem::path> fleet;      // a --fleet mapping file (absolute)
  std::map<std::string, double> speed_limits_kmh;  // "edge:ID", "type:TYPE" or "all" → km/h
  bool empty() const {
    return !ambient_c && !altitude_offset_m && !start_coolant_c && !demand_scale && !grid_co2_g_per_kwh && !ac &&
           !humidity_pct && effects.empty() && !fleet && speed_limits_kmh.empty();
  }
};

struct StudyVariant {
  std::string name;
  RunChanges changes;  // the baseline's changes with the variant's on top
};

struct Study {
  std::filesystem::path file;
  std::filesystem::path scenario;  // absolute
  std::vector<int> seeds;
  std::optional<double> end_s;
  std::vector<StudyVariant> variants;  // the baseline first
};

// Throws InputError naming the file and the key: unknown keys, an unknown effect, a variant that
// changes nothing, a missing scenario or fleet file, duplicate names, no seeds.
// More runs (variants, the baseline included, x seeds) are refused: docs/reliability.md, "Resource limits".
inline constexpr std::size_t kMaxStudyRuns = 10000;
Study read_study(const std::filesystem::path& path);
Study parse_study(const std::string& text, const std::filesystem::path& path);

struct StudyRun {
  std::string variant;
  int seed = 0;
  std::filesystem::path out_dir;       // DIR/VARIANT/seed_N
  std::vector<std::string> arguments;  // for `lab2road run`, after the subcommand
};
std::vector<StudyRun> study_runs(const Study& study, const std::filesystem::path& out_dir);

// A run is complete when its summary.json exists and is not partial (a study resumes past it).
bool run_complete(const std::filesystem::path& run_dir);

struct MeanInterval {
  double mean = 0.0, half_width_95 = 0.0;  // Student-t over the seeds; 0 with one seed
  std::size_t n = 0;
};
MeanInterval mean_interval(const std::vector<double>& values);

struct VariantComparison {
  std::string variant;
  std::size_t runs = 0;
  MeanInterval co2_kg, co2_gkm, fuel_kg, distance_km, vehicle_h;
  MeanInterval co2_change_pct;  // against the baseline, paired by seed
  // The electric vehicles' energy at the wall and its CO2 at the run's grid intensity, apart from the
  // tailpipe's; against the baseline the energy's difference and the change of both CO2s together
  // (well-to-wheel for the electricity, tank-to-wheel for the fuel), paired by seed.
  MeanInterval electricity_kwh, electricity_co2_kg;
  MeanInterval electricity_change_kwh, co2_with_grid_change_pct;
};

// Reads each complete run's summary.json; the baseline is the first variant.
std::vector<VariantComparison> compare_study(const Study& study, const std::vector<StudyRun>& runs);

// comparison.csv and comparison.md; per-edge CO2 differences (mean over seeds) as SUMO edgedata
// (diff_VARIANT.xml, co2_g_diff and co2_gkm_diff per edge) for sumo-gui.
std::string comparison_csv(const std::vector<VariantComparison>& comparison);
std::string comparison_markdown(const Study& study, const std::vector<VariantComparison>& comparison,
                                const std::vector<std::string>& failed);
// Per variant and edge the CO2 (g) and distance (km) summed over a run's intervals, means over the
// variant's complete seeds; each run's edges.csv read once.
using EdgeTotals = std::map<std::string, std::pair<double, double>>;  // edge → (co2_g, distance_km)
std::map<std::string, EdgeTotals> edge_means_by_variant(const Study& study, const std::vector<StudyRun>& runs);

// Per edge and variant: the baseline's and the variant's CO2 (g, means over the seeds) and the change.
std::string edge_comparison_csv(const Study& study, const std::map<std::string, EdgeTotals>& means);
// diff_NAME.xml: the two runs' CO2 per edge (CO2_abs, mg) as SUMO meandata, one interval each (ids
// the variants' names), valid against meandata_file.xsd. Its CO2_* attributes are non-negative, so
// the signed difference cannot be in it:
std::string edge_difference_xml(const std::map<std::string, EdgeTotals>& means, const std::string& baseline,
                                const std::string& variant);
// diff_NAME_signed.xml: the difference per edge, CO2_abs signed (mg, as SUMO's edgeDataDiff.py writes a
// difference) with co2_g_diff, co2_gkm_diff, co2_g_baseline; for sumo-gui and the maps.
std::string edge_difference_signed_xml(const std::map<std::string, EdgeTotals>& means, const std::string& baseline,
                                       const std::string& variant);
// diff_NAME.view.xml: sumo-gui settings colouring the signed file's CO2_abs on a diverging scale
// (green lower, grey equal, red higher), symmetric to the 95th percentile of the edges' |difference|.
std::string edge_difference_gui_settings(const std::map<std::string, EdgeTotals>& means, const std::string& baseline,
                                         const std::string& variant);

}  // namespace lab2road
