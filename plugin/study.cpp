#include "study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "effects.hpp"
#include "enum_names.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/json_text.hpp"
#include "io/output_text.hpp"
#include "io/text_format.hpp"
#include "run_outputs.hpp"

namespace lab2road {

namespace {

using nlohmann::json;

std::filesystem::path resolve(const std::filesystem::path& study_file, const std::string& relative) {
  const std::filesystem::path p(relative);
  return p.is_absolute() ? p : std::filesystem::absolute(study_file.parent_path() / p).lexically_normal();
}

double number(const json& obj, const std::string& where, const char* key, double min, double max,
              const std::string& source) {
  const json& value = obj.at(key);
  if (!value.is_number() || !std::isfinite(value.get<double>())) {
    throw InputError(source, "key '" + where + key + "'", "expected a number");
  }
  const double x = value.get<double>();
  if (x < min || x > max) {
    throw InputError(source, "key '" + where + key + "'", format("expected %g to %g, got %g", min, max, x));
  }
  return x;
}

// SUMO's --seed: a non-negative int.
constexpr std::uint64_t kMaxSeed = 2147483647;

// A variant's speed_limits: {"edge:ID" | "type:TYPE" | "all": km/h}.
std::map<std::string, double> read_speed_limits(const json& limits, const std::string& prefix,
                                                const std::string& source) {
  if (!limits.is_object()) {
    throw InputError(source, "key '" + prefix + "speed_limits'",
                     "expected {\"edge:ID\" | \"type:TYPE\" | \"all\": km/h}");
  }
  std::map<std::string, double> speed_limits_kmh;
  for (const auto& [target, value] : limits.items()) {
    const bool known = target == "all" || target.rfind("edge:", 0) == 0 || target.rfind("type:", 0) == 0;
    if (!known || !value.is_number() || !(value.get<double>() > 0.0 && value.get<double>() <= 300.0)) {
      throw InputError(source, "key '" + prefix + "speed_limits." + target + "'",
                       "expected edge:ID, type:TYPE or all, with a limit of 0 to 300 km/h");
    }
    speed_limits_kmh[target] = value.get<double>();
  }
  return speed_limits_kmh;
}

std::map<std::string, double> read_effects(const json& effects, const std::string& prefix, const std::string& source) {
  if (!effects.is_object()) throw InputError(source, "key '" + prefix + "effects'", "expected {effect: strength}");
  std::map<std::string, double> strengths;
  for (const auto& [name, value] : effects.items()) {
    if (find_effect(name) == nullptr) {
      throw InputError(source, "key '" + prefix + "effects." + name + "'",
                       "unknown effect; expected one of: " + effect_names());
    }
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      throw InputError(source, "key '" + prefix + "effects." + name + "'", "expected a number (the strength)");
    }
    try {
      Effects checked;  // the strength's range, as a run checks it, said with the key
      set_effect(checked, name, value.get<double>());
    } catch (const std::invalid_argument& error) {
      throw InputError(source, "key '" + prefix + "effects." + name + "'", error.what());
    }
    strengths[name] = value.get<double>();
  }
  return strengths;
}

// As run's --ac and --humidity-pct (plugin/cli/environment_options.hpp).
void read_climate(const json& obj, const std::string& prefix, const std::string& source, RunChanges& c) {
  if (obj.contains("ac")) {
    const json& ac = obj.at("ac");
    c.ac = ac.is_string() ? enum_from_name<AcMode>(kAcModeNames, ac.get<std::string>()) : std::nullopt;
    if (!c.ac) throw InputError(source, "key '" + prefix + "ac'", "expected one of: " + names_list(kAcModeNames));
  }
  if (obj.contains("humidity_pct")) c.humidity_pct = number(obj, prefix, "humidity_pct", 0, 100, source);
}

RunChanges read_changes(const json& obj, const std::string& where, const std::filesystem::path& file) {
  const std::string source = file.string();
  if (!obj.is_object()) throw InputError(source, "key '" + where + "'", "expected an object of changes");
  static const std::set<std::string> kKeys = {
      "name",        "ambient_c", "altitude_offset_m", "start_coolant_c",    "demand_scale",
      "effects",     "fleet",     "speed_limits",      "grid_co2_g_per_kwh", "ac",
      "humidity_pct"};
  for (const auto& [key, value] : obj.items()) {
    if (!kKeys.count(key)) {
      throw InputError(source, "key '" + where + "." + key + "'",
                       "unknown; expected name, ambient_c, altitude_offset_m, start_coolant_c, demand_scale, effects, "
                       "fleet, speed_limits, grid_co2_g_per_kwh, ac or humidity_pct");
    }
  }
  RunChanges c;
  const std::string prefix = where + ".";
  if (obj.contains("ambient_c")) c.ambient_c = number(obj, prefix, "ambient_c", -40, 60, source);
  if (obj.contains("altitude_offset_m"))
    c.altitude_offset_m = number(obj, prefix, "altitude_offset_m", -500, 5000, source);
  if (obj.contains("start_coolant_c")) c.start_coolant_c = number(obj, prefix, "start_coolant_c", -40, 120, source);
  if (obj.contains("demand_scale")) c.demand_scale = number(obj, prefix, "demand_scale", 0.01, 100, source);
  // As run's --grid-co2-g-per-kwh (plugin/cli/option_ranges.hpp, kGridCo2Option).
  if (obj.contains("grid_co2_g_per_kwh"))
    c.grid_co2_g_per_kwh = number(obj, prefix, "grid_co2_g_per_kwh", 0, 2000, source);
  read_climate(obj, prefix, source, c);
  if (obj.contains("effects")) c.effects = read_effects(obj.at("effects"), prefix, source);
  if (obj.contains("speed_limits")) c.speed_limits_kmh = read_speed_limits(obj.at("speed_limits"), prefix, source);
  if (obj.contains("fleet")) {
    if (!obj.at("fleet").is_string()) throw InputError(source, "key '" + prefix + "fleet'", "expected a file name");
    c.fleet = resolve(file, obj.at("fleet").get<std::string>());
    // The non-throwing check: a name too long for the file system is bad input, not a crash.
    if (std::error_code error; !std::filesystem::exists(*c.fleet, error)) {
      throw InputError(
          source, "key '" + prefix + "fleet'",
          "no such fleet mapping file: " + c.fleet->string() + (error ? " (" + error.message() + ")" : ""));
    }
  }
  return c;
}

RunChanges on_top(RunChanges base, const RunChanges& variant) {
  if (variant.ambient_c) base.ambient_c = variant.ambient_c;
  if (variant.altitude_offset_m) base.altitude_offset_m = variant.altitude_offset_m;
  if (variant.start_coolant_c) base.start_coolant_c = variant.start_coolant_c;
  if (variant.demand_scale) base.demand_scale = variant.demand_scale;
  if (variant.grid_co2_g_per_kwh) base.grid_co2_g_per_kwh = variant.grid_co2_g_per_kwh;
  if (variant.ac) base.ac = variant.ac;
  if (variant.humidity_pct) base.humidity_pct = variant.humidity_pct;
  for (const auto& [name, strength] : variant.effects) base.effects[name] = strength;
  if (variant.fleet) base.fleet = variant.fleet;
  for (const auto& [target, kmh] : variant.speed_limits_kmh) base.speed_limits_kmh[target] = kmh;
  return base;
}

bool same(const RunChanges& a, const RunChanges& b) {
  return a.ambient_c == b.ambient_c && a.altitude_offset_m == b.altitude_offset_m &&
         a.start_coolant_c == b.start_coolant_c && a.demand_scale == b.demand_scale &&
         a.grid_co2_g_per_kwh == b.grid_co2_g_per_kwh && a.ac == b.ac && a.humidity_pct == b.humidity_pct &&
         a.effects == b.effects && a.fleet == b.fleet && a.speed_limits_kmh == b.speed_limits_kmh;
}

// A variant's name is a directory under --out and a field of comparison.csv and of diff_NAME.xml:
// letters, digits, '_', '.', '-' only, not "." or "..", at most kMaxVariantName characters.
constexpr std::size_t kMaxVariantName = 64;
void check_variant_name(const std::string& name, const std::string& source, const std::string& where) {
  const bool safe =
      name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") == std::string::npos;
  if (!safe || name == "." || name == ".." || name.size() > kMaxVariantName) {
    throw InputError(source, "key '" + where + ".name'",
                     "'" + name + "': expected 1 to " + std::to_string(kMaxVariantName) +
                         " letters, digits, '_', '.' or '-' (a directory name; not . or ..)");
  }
}

std::string number_text(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

std::vector<int> read_seeds(const json& seeds, const std::string& source) {
  if (!seeds.is_array() || seeds.empty()) throw InputError(source, "key 'seeds'", "expected a list of integers");
  std::vector<int> out;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const json& s = seeds[k];
    const std::string key = "key 'seeds[" + std::to_string(k) + "]'";
    if (!s.is_number_integer()) throw InputError(source, key, "expected integers, got " + describe_json(s));
    // SUMO's --seed is an int: a larger one would wrap to a negative seed.
    const bool in_range = s.is_number_unsigned() ? s.get<std::uint64_t>() <= kMaxSeed : s.get<std::int64_t>() >= 0;
    if (!in_range) throw InputError(source, key, "seed " + s.dump() + " is outside 0.." + std::to_string(kMaxSeed));
    out.push_back(static_cast<int>(s.get<std::int64_t>()));
  }
  if (std::set<int>(out.begin(), out.end()).size() != out.size())
    throw InputError(source, "key 'seeds'", "a seed appears twice");
  return out;
}

// What run refuses of --ac and --humidity-pct, by the same rule (climate_conflict()), said with the key
// of a run: the baseline, or a variant with the baseline's changes.
void check_climate(const RunChanges& changes, const std::string& where, const std::string& source) {
  const ClimateConflict conflict = climate_conflict(changes.ac.value_or(AcMode::off), changes.humidity_pct.has_value(),
                                                    changes.effects.count("auxiliary_load_ambient") > 0);
  const std::string reason(climate_conflict_reason(conflict));
  if (conflict == ClimateConflict::humidity_without_ac)
    throw InputError(source, "key '" + where + ".humidity_pct'", reason + "; expected \"ac\": \"automatic\" or \"on\"");
  if (conflict == ClimateConflict::ac_beside_ambient_effect)
    throw InputError(source, "key '" + where + ".effects.auxiliary_load_ambient'",
                     reason + " (\"ac\"); give one of them");
}

}  // namespace

Study parse_study(const std::string& text, const std::filesystem::path& path) {
  const std::string source = path.string();
  const json root = parse_json_text(text, source);
  if (!root.is_object()) throw InputError(source, "", "not a JSON object (a study file)");
  static const std::set<std::string> kKeys = {"scenario", "seeds", "end_s", "baseline", "variants", "description"};
  for (const auto& [key, value] : root.items()) {
    if (!kKeys.count(key)) {
      throw InputError(source, "key '" + key + "'",
                       "unknown; expected scenario, seeds, end_s, baseline, variants or description");
    }
  }
  Study study;
  study.file = std::filesystem::absolute(path);
  if (!root.contains("scenario") || !root.at("scenario").is_string()) {
    throw InputError(source, "key 'scenario'", "missing; expected the sumocfg, relative to the study file");
  }
  study.scenario = resolve(study.file, root.at("scenario").get<std::string>());
  if (std::error_code error; !std::filesystem::exists(study.scenario, error)) {
    throw InputError(
        source, "key 'scenario'",
        "no such SUMO configuration: " + study.scenario.string() + (error ? " (" + error.message() + ")" : ""));
  }
  study.seeds = root.contains("seeds") ? read_seeds(root.at("seeds"), source) : std::vector<int>{1};
  if (root.contains("end_s")) study.end_s = number(root, "", "end_s", 1, 1e7, source);
  const RunChanges baseline =
      root.contains("baseline") ? read_changes(root.at("baseline"), "baseline", study.file) : RunChanges{};
  check_climate(baseline, "baseline", source);
  study.variants.push_back({"baseline", baseline});
  if (!root.contains("variants") || !root.at("variants").is_array() || root.at("variants").empty()) {
    throw InputError(source, "key 'variants'", "missing; expected a list of variants, each with a name and changes");
  }
  std::set<std::string> names{"baseline"};
  for (std::size_t k = 0; k < root.at("variants").size(); ++k) {
    const json& v = root.at("variants")[k];
    const std::string where = "variants[" + std::to_string(k) + "]";
    if (!v.is_object() || !v.contains("name") || !v.at("name").is_string() || v.at("name").get<std::string>().empty()) {
      throw InputError(source, "key '" + where + ".name'", "missing; every variant has a name");
    }
    const std::string name = v.at("name").get<std::string>();
    check_variant_name(name, source, where);
    if (!names.insert(name).second)
      throw InputError(source, "key '" + where + ".name'", "'" + name + "' appears twice");
    const RunChanges changes = on_top(baseline, read_changes(v, where, study.file));
    check_climate(changes, where, source);
    if (same(changes, baseline)) {
      throw InputError(source, "key '" + where + "'", "variant '" + name + "' changes nothing against the baseline");
    }
    study.variants.push_back({name, changes});
  }
  // Each run is a full simulation (minutes): more than this is a mistake in the seeds (a range typed
  // out too far), and its run list and outputs would fill the disk before anything is compared.
  if (const std::size_t runs = study.variants.size() * study.seeds.size(); runs > kMaxStudyRuns) {
    throw InputError(source, "key 'seeds'",
                     std::to_string(study.variants.size()) + " variants x " + std::to_string(study.seeds.size()) +
                         " seeds = " + std::to_string(runs) + " runs; expected at most " +
                         std::to_string(kMaxStudyRuns));
  }
  return study;
}

Study read_study(const std::filesystem::path& path) { return parse_study(read_input_file(path, "study file"), path); }

std::vector<StudyRun> study_runs(const Study& study, const std::filesystem::path& out_dir) {
  std::vector<StudyRun> runs;
  for (const StudyVariant& v : study.variants) {
    for (const int seed : study.seeds) {
      StudyRun run{v.name, seed, out_dir / v.name / ("seed_" + std::to_string(seed)), {}};
      std::vector<std::string>& a = run.arguments;
      // Paths as --key=PATH: a path that begins with '-' is still a value, not an option.
      a = {"--scenario=" + study.scenario.string(), "--out=" + run.out_dir.string(), "--seed", std::to_string(seed),
           "--quiet"};
      if (study.end_s) a.insert(a.end(), {"--end", number_text(*study.end_s)});
      const RunChanges& c = v.changes;
      if (c.ambient_c) a.insert(a.end(), {"--ambient-c", number_text(*c.ambient_c)});
      if (c.altitude_offset_m) a.insert(a.end(), {"--altitude-offset-m", number_text(*c.altitude_offset_m)});
      if (c.start_coolant_c) a.insert(a.end(), {"--start-coolant-c", number_text(*c.start_coolant_c)});
      if (c.demand_scale) a.insert(a.end(), {"--demand-scale", number_text(*c.demand_scale)});
      if (c.grid_co2_g_per_kwh) a.insert(a.end(), {"--grid-co2-g-per-kwh", number_text(*c.grid_co2_g_per_kwh)});
      if (c.ac) a.insert(a.end(), {"--ac", std::string(enum_name(kAcModeNames, *c.ac))});
      if (c.humidity_pct) a.insert(a.end(), {"--humidity-pct", number_text(*c.humidity_pct)});
      for (const auto& [name, strength] : c.effects)
        a.insert(a.end(), {"--effect", name + "=" + number_text(strength)});
      if (c.fleet) a.push_back("--fleet=" + c.fleet->string());
      for (const auto& [target, kmh] : c.speed_limits_kmh)
        a.insert(a.end(), {"--speed-limit", target + "=" + number_text(kmh)});
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

bool run_complete(const std::filesystem::path& run_dir) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(run_dir / "summary.json", error)) return false;
  std::ifstream in(run_dir / "summary.json");
  if (!in) return false;
  const json summary = json::parse(in, nullptr, false);
  // Complete: says so (partial false, totals there) and every file it lists is there at its size,
  // so that files of another run beside an old summary do not pass.
  if (summary.is_discarded() || !summary.is_object() || !summary.contains("partial") ||
      summary.at("partial") != false || !summary.contains("totals") || !summary.contains("files") ||
      !summary.at("files").is_object() || summary.at("files").empty()) {
    return false;
  }
  for (const auto& [name, size] : summary.at("files").items()) {
    const std::filesystem::path file = run_dir / name;
    if (!size.is_number_unsigned() || !std::filesystem::is_regular_file(file, error) ||
        std::filesystem::file_size(file, error) != size.get<std::uintmax_t>() || error) {
      return false;
    }
  }
  return true;
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval m;
  m.n = values.size();
  if (values.empty()) return m;
  double sum = 0.0;
  for (const double v : values) sum += v;
  m.mean = sum / static_cast<double>(m.n);
  if (m.n < 2) return m;
  double ss = 0.0;
  for (const double v : values) ss += (v - m.mean) * (v - m.mean);
  const double sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  // Student's t, two-sided 95 %, by degrees of freedom (1…30; beyond, 1.96).
  static constexpr double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                  2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                  2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  const std::size_t dof = m.n - 1;
  const double t = dof <= 30 ? kT[dof - 1] : 1.96;
  m.half_width_95 = t * sd / std::sqrt(static_cast<double>(m.n));
  return m;
}

namespace {

// A run's electricity (Wh) and its grid CO2 (g): zero in a summary written before they existed.
double electricity_wh(const json& totals) { return totals.value("electricity_wh", 0.0); }
double electricity_co2_g(const json& totals) { return totals.value("electricity_co2_g", 0.0); }

// One variant's runs (totals by seed) against the baseline's, paired by seed.
VariantComparison compare_variant(const std::string& name, const std::map<int, json>& runs,
                                  const std::map<int, json>& base) {
  VariantComparison c;
  c.variant = name;
  std::vector<double> co2, gkm, fuel, km, hours, change, kwh, grid_kg, kwh_change, grid_change;
  for (const auto& [seed, t] : runs) {
    co2.push_back(t["co2_g"].get<double>() / 1000.0);
    gkm.push_back(t["co2_gkm"].get<double>());
    fuel.push_back(t["fuel_g"].get<double>() / 1000.0);
    km.push_back(t["distance_km"].get<double>());
    hours.push_back(t["vehicle_s"].get<double>() / 3600.0);
    kwh.push_back(electricity_wh(t) / 1000.0);
    grid_kg.push_back(electricity_co2_g(t) / 1000.0);
    if (const auto b = base.find(seed); b != base.end()) {
      const json& bt = b->second;
      change.push_back(100.0 * (t["co2_g"].get<double>() / bt["co2_g"].get<double>() - 1.0));
      kwh_change.push_back((electricity_wh(t) - electricity_wh(bt)) / 1000.0);
      const double with_grid_g = t["co2_g"].get<double>() + electricity_co2_g(t);
      const double base_with_grid_g = bt["co2_g"].get<double>() + electricity_co2_g(bt);
      grid_change.push_back(100.0 * (with_grid_g / base_with_grid_g - 1.0));
    }
  }
  c.runs = co2.size();
  c.co2_kg = mean_interval(co2);
  c.co2_gkm = mean_interval(gkm);
  c.fuel_kg = mean_interval(fuel);
  c.distance_km = mean_interval(km);
  c.vehicle_h = mean_interval(hours);
  c.co2_change_pct = mean_interval(change);
  c.electricity_kwh = mean_interval(kwh);
  c.electricity_co2_kg = mean_interval(grid_kg);
  c.electricity_change_kwh = mean_interval(kwh_change);
  c.co2_with_grid_change_pct = mean_interval(grid_change);
  return c;
}

}  // namespace

std::vector<VariantComparison> compare_study(const Study& study, const std::vector<StudyRun>& runs) {
  // Totals per variant and seed.
  std::map<std::string, std::map<int, json>> totals;
  for (const StudyRun& r : runs) {
    if (!run_complete(r.out_dir)) continue;
    std::ifstream in(r.out_dir / "summary.json");
    totals[r.variant][r.seed] = json::parse(in)["totals"];
  }
  std::vector<VariantComparison> out;
  const auto& base = totals["baseline"];
  for (const StudyVariant& v : study.variants) out.push_back(compare_variant(v.name, totals[v.name], base));
  return out;
}

std::string comparison_csv(const std::vector<VariantComparison>& comparison) {
  std::ostringstream csv;
  // The electricity's columns last: a reader by column number keeps working.
  csv << "variant,runs,co2_kg,co2_kg_ci95,co2_gkm,co2_gkm_ci95,fuel_kg,distance_km,vehicle_h,co2_change_pct,"
         "co2_change_pct_ci95,electricity_kwh,electricity_kwh_ci95,electricity_co2_kg,electricity_co2_kg_ci95,"
         "electricity_change_kwh,electricity_change_kwh_ci95,co2_with_grid_change_pct,co2_with_grid_change_pct_ci95\n";
  const auto cells = [](const MeanInterval& m) { return number_text(m.mean) + ',' + number_text(m.half_width_95); };
  for (const VariantComparison& c : comparison) {
    csv << csv_field(c.variant) << ',' << c.runs << ',' << number_text(c.co2_kg.mean) << ','
        << number_text(c.co2_kg.half_width_95) << ',' << number_text(c.co2_gkm.mean) << ','
        << number_text(c.co2_gkm.half_width_95) << ',' << number_text(c.fuel_kg.mean) << ','
        << number_text(c.distance_km.mean) << ',' << number_text(c.vehicle_h.mean) << ','
        << number_text(c.co2_change_pct.mean) << ',' << number_text(c.co2_change_pct.half_width_95) << ','
        << cells(c.electricity_kwh) << ',' << cells(c.electricity_co2_kg) << ',' << cells(c.electricity_change_kwh)
        << ',' << cells(c.co2_with_grid_change_pct) << '\n';
  }
  return csv.str();
}

namespace {

// The electricity's table, when a variant has electric vehicles: their energy at the wall, its CO2 at
// the grid intensity the runs were given, and against the baseline the energy's difference and the
// change of tailpipe and grid CO2 together.
std::string electricity_markdown(const std::vector<VariantComparison>& comparison) {
  const bool any = std::any_of(comparison.begin(), comparison.end(),
                               [](const VariantComparison& c) { return c.electricity_kwh.mean != 0.0; });
  if (!any) return "";
  std::string md =
      "\nElectric vehicles: energy at the wall (charger losses included), its CO2 at the grid intensity "
      "(grid_co2_g_per_kwh, 0 unless the study sets it), apart from the tailpipe CO2 above.\n\n"
      "| variant | electricity kWh | grid CO2 t | kWh vs baseline | tailpipe + grid CO2 vs baseline |\n"
      "|---|---|---|---|---|\n";
  for (const VariantComparison& c : comparison) {
    const bool baseline = c.variant == "baseline";
    md += format(
        "| %s | %.1f ± %.1f | %.3f ± %.3f | %s | %s |\n", c.variant.c_str(), c.electricity_kwh.mean,
        c.electricity_kwh.half_width_95, c.electricity_co2_kg.mean / 1000.0,
        c.electricity_co2_kg.half_width_95 / 1000.0,
        baseline
            ? "–"
            : format("%+.1f ± %.1f", c.electricity_change_kwh.mean, c.electricity_change_kwh.half_width_95).c_str(),
        baseline ? "–"
                 : format("%+.2f %% ± %.2f", c.co2_with_grid_change_pct.mean, c.co2_with_grid_change_pct.half_width_95)
                       .c_str());
  }
  return md;
}

}  // namespace

std::string comparison_markdown(const Study& study, const std::vector<VariantComparison>& comparison,
                                const std::vector<std::string>& failed) {
  std::ostringstream md;
  md << "# Study " << study.file.filename().string() << "\n\nScenario `" << study.scenario.string() << "`, "
     << study.seeds.size() << " seed(s) per variant. Means over the seeds with their 95 % intervals (Student's t); "
     << "the change against the baseline is paired by seed, so traffic noise common to both cancels.\n\n"
     << "| variant | runs | CO2 t | g/km | fuel t | vehicle-km | vehicle-h | CO2 vs baseline |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const VariantComparison& c : comparison) {
    md << format("| %s | %zu | %.3f ± %.3f | %.1f ± %.1f | %.3f | %.0f | %.1f | %s |\n", c.variant.c_str(), c.runs,
                 c.co2_kg.mean / 1000.0, c.co2_kg.half_width_95 / 1000.0, c.co2_gkm.mean, c.co2_gkm.half_width_95,
                 c.fuel_kg.mean / 1000.0, c.distance_km.mean, c.vehicle_h.mean,
                 c.variant == "baseline"
                     ? "–"
                     : format("%+.2f %% ± %.2f", c.co2_change_pct.mean, c.co2_change_pct.half_width_95).c_str());
  }
  md << electricity_markdown(comparison);
  if (!failed.empty()) {
    md << "\nFailed runs (left out above):\n\n";
    for (const std::string& f : failed) md << "- " << f << "\n";
  }
  return md.str();
}

namespace {
// Where a column of edges.csv is, by the name run_outputs writes (edges_csv::kColumns).
std::size_t edges_column(const std::filesystem::path& file, const std::vector<std::string>& header, const char* name) {
  const auto found = std::find(header.begin(), header.end(), name);
  if (found == header.end()) {
    throw InputError(
        file.string(), "line 1",
        std::string("expected a column '") + name + "' (" + edges_csv::header() + "), as `lab2road run` writes");
  }
  return static_cast<std::size_t>(found - header.begin());
}
}  // namespace

std::map<std::string, EdgeTotals> edge_means_by_variant(const Study& study, const std::vector<StudyRun>& runs) {
  std::map<std::string, EdgeTotals> means;
  for (const StudyVariant& variant : study.variants) {
    EdgeTotals& sum = means[variant.name];  // edge → (co2_g, km)
    std::size_t n = 0;
    for (const StudyRun& r : runs) {
      if (r.variant != variant.name || !run_complete(r.out_dir)) continue;
      ++n;
      const std::filesystem::path file = r.out_dir / "edges.csv";
      std::ifstream in(file);
      std::string line;
      std::getline(in, line);
      const std::vector<std::string> header = csv_record(line);
      const std::size_t edge = edges_column(file, header, edges_csv::kEdge);
      const std::size_t co2 = edges_column(file, header, edges_csv::kCo2_g);
      const std::size_t km = edges_column(file, header, edges_csv::kDistance_km);
      const std::size_t needed = std::max({edge, co2, km}) + 1;
      while (std::getline(in, line)) {
        const std::vector<std::string> cells = csv_record(line);  // an edge id may be quoted
        if (cells.size() < needed) continue;
        sum[cells[edge]].first += std::stod(cells[co2]);
        sum[cells[edge]].second += std::stod(cells[km]);
      }
    }
    const double runs_n = static_cast<double>(std::max<std::size_t>(1, n));
    for (auto& [edge, v] : sum) v = {v.first / runs_n, v.second / runs_n};
  }
  return means;
}

namespace {
// The edges either variant has, each with both totals ((0, 0) where a variant has none).
std::map<std::string, std::pair<std::pair<double, double>, std::pair<double, double>>> paired_edges(
    const EdgeTotals& base, const EdgeTotals& other) {
  std::map<std::string, std::pair<std::pair<double, double>, std::pair<double, double>>> pairs;
  for (const auto& [e, v] : base) pairs[e].first = v;
  for (const auto& [e, v] : other) pairs[e].second = v;
  return pairs;
}
}  // namespace

std::string edge_comparison_csv(const Study& study, const std::map<std::string, EdgeTotals>& means) {
  std::ostringstream csv;
  csv << "edge,variant,co2_g_baseline,co2_g,co2_g_diff,co2_change_pct,distance_km_baseline,distance_km\n";
  for (std::size_t k = 1; k < study.variants.size(); ++k) {
    const std::string& name = study.variants[k].name;
    for (const auto& [e, totals] : paired_edges(means.at("baseline"), means.at(name))) {
      const auto& [b, o] = totals;
      csv << csv_field(e) << ',' << csv_field(name) << ',' << number_text(b.first) << ',' << number_text(o.first) << ','
          << number_text(o.first - b.first) << ','
          << (b.first > 0 ? number_text(100.0 * (o.first / b.first - 1.0)) : "") << ',' << number_text(b.second) << ','
          << number_text(o.second) << '\n';
    }
  }
  return csv.str();
}

namespace {
// An XML comment may not hold "--", which a valid name may: collapsed to one dash there.
std::string comment_text(const std::string& text) {
  std::string collapsed;
  for (const char c : text) {
    if (c != '-' || collapsed.empty() || collapsed.back() != '-') collapsed += c;
  }
  return collapsed;
}

// The study's meandata interval: the runs' whole span is not known here, a day covers any run.
constexpr const char* kIntervalSpan = "begin=\"0\" end=\"86400\"";
}  // namespace

std::string edge_difference_xml(const std::map<std::string, EdgeTotals>& means, const std::string& baseline,
                                const std::string& variant) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- lab2road study: "
      << comment_text(variant + " and " + baseline)
      << ", per edge, CO2_abs (mg, means over the seeds) of each, one interval each, as SUMO's meandata\n"
         "     (meandata_file.xsd). The signed difference: diff_NAME_signed.xml. -->\n<meandata>\n";
  const auto pairs = paired_edges(means.at(baseline), means.at(variant));
  for (const std::string& run : {baseline, variant}) {
    xml << "    <interval " << kIntervalSpan << " id=\"" << xml_attribute(run) << "\">\n";
    for (const auto& [e, totals] : pairs) {
      const double co2_g = run == baseline ? totals.first.first : totals.second.first;
      xml << "        <edge id=\"" << xml_attribute(e) << "\" CO2_abs=\"" << number_text(co2_g * 1000.0) << "\"/>\n";
    }
    xml << "    </interval>\n";
  }
  xml << "</meandata>\n";
  return xml.str();
}

std::string edge_difference_signed_xml(const std::map<std::string, EdgeTotals>& means, const std::string& baseline,
                                       const std::string& variant) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- lab2road study: "
      << comment_text(variant + " minus " + baseline)
      << ", per edge, means over the seeds: CO2_abs the difference in mg (signed, as SUMO's\n"
         "     tools/output/edgeDataDiff.py writes one; so not valid against meandata_file.xsd where negative),\n"
         "     co2_g_diff (g), co2_gkm_diff (g per vehicle-km), co2_g_baseline (g). -->\n"
      << "<meandata>\n    <interval " << kIntervalSpan << " id=\"" << xml_attribute(variant + "_minus_" + baseline)
      << "\">\n";
  for (const auto& [e, totals] : paired_edges(means.at(baseline), means.at(variant))) {
    const auto& [b, o] = totals;
    const double gkm_b = b.second > 0 ? b.first / b.second : 0.0, gkm_o = o.second > 0 ? o.first / o.second : 0.0;
    xml << "        <edge id=\"" << xml_attribute(e) << "\" CO2_abs=\"" << number_text((o.first - b.first) * 1000.0)
        << "\" co2_g_diff=\"" << number_text(o.first - b.first) << "\" co2_gkm_diff=\"" << number_text(gkm_o - gkm_b)
        << "\" co2_g_baseline=\"" << number_text(b.first) << "\"/>\n";
  }
  xml << "    </interval>\n</meandata>\n";
  return xml.str();
}

std::string edge_difference_gui_settings(const std::map<std::string, EdgeTotals>& means, const std::string& baseline,
                                         const std::string& variant) {
  std::vector<double> magnitudes_mg;
  for (const auto& [e, totals] : paired_edges(means.at(baseline), means.at(variant)))
    magnitudes_mg.push_back(std::abs(totals.second.first - totals.first.first) * 1000.0);
  std::sort(magnitudes_mg.begin(), magnitudes_mg.end());
  // Symmetric about no change, to the 95th percentile of the edges' |difference| (2 significant digits),
  // so that a few extreme edges do not wash out the rest.
  double scale_mg = magnitudes_mg.empty()
                        ? 1.0
                        : magnitudes_mg[static_cast<std::size_t>(0.95 * static_cast<double>(magnitudes_mg.size() - 1))];
  scale_mg = std::strtod(format("%.2g", std::max(scale_mg, 1e-3)).c_str(), nullptr);
  return format(
      "<!-- lab2road study: open with sumo-gui, options n NET, edgedata-files diff_%s_signed.xml,\n"
      "     g diff_%s.view.xml; edges coloured by CO2_abs, the difference in mg: green lower, grey equal,\n"
      "     red higher than the baseline. -->\n"
      "<viewsettings>\n"
      "    <scheme name=\"lab2road CO2 difference\">\n"
      "        <edges laneEdgeMode=\"33\" edgeData=\"CO2_abs\" widthExaggeration=\"2.00\">\n"
      "            <colorScheme name=\"by edgeData (numerical, streetwise)\" interpolated=\"1\">\n"
      "                <entry color=\"0,150,0\" threshold=\"%s\"/>\n"
      "                <entry color=\"200,200,200\" threshold=\"0\"/>\n"
      "                <entry color=\"200,0,0\" threshold=\"%s\"/>\n"
      "            </colorScheme>\n"
      "        </edges>\n"
      "        <legend showSizeLegend=\"1\" showColorLegend=\"1\"/>\n"
      "    </scheme>\n"
      "</viewsettings>\n",
      comment_text(variant), comment_text(variant), number_text(-scale_mg), number_text(scale_mg));
}

}  // namespace lab2road
