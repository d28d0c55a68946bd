// `lab2road diagnose`: calibrates on a lab trip (or takes a model), measures the gap to road trips,
// locates it, names the catalogue effect that explains it (or none), adds it to the model and shows
// the gap shrink. Writes report.json, report.md, residuals.csv, model.json and the plots into DIR.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "calibration.hpp"
#include "commands.hpp"
#include "diagnosis.hpp"
#include "effects.hpp"
#include "generic_calibration.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/json_text.hpp"
#include "io/model_json.hpp"
#include "io/output_text.hpp"
#include "io/text_format.hpp"
#include "io/vehicle_json.hpp"
#include "measured_data.hpp"
#include "option_ranges.hpp"
#include "progress.hpp"
#include "vehicle_options.hpp"

#ifndef LAB2ROAD_VERSION
#define LAB2ROAD_VERSION "0.0.0"
#endif

namespace lab2road::cli {

namespace po = boost::program_options;
using nlohmann::json;

namespace {

// Per trip; a hybrid's with its charge correction's slope and the measured battery's energy out.
json trips_json(const DiagnosisResult& d, const std::vector<std::string>& names) {
  json trips = json::array();
  for (std::size_t j = 0; j < d.trips.size(); ++j) {
    const TripDiagnosis& t = d.trips[j];
    json trip = {{"file", t.file},
                 {"name", names[j]},
                 {"distance_km", t.distance_km},
                 {"measured_gkm", t.measured_gkm},
                 {"before_gkm", t.before_gkm},
                 {"after_gkm", t.after_gkm},
                 {"before_error_pct", t.before_error_pct},
                 {"after_error_pct", t.after_error_pct},
                 {"co2_time_shift_s", t.co2_time_shift_s}};
    if (t.k_co2_g_per_wh != 0.0) {
      trip["k_co2_g_per_wh"] = t.k_co2_g_per_wh;
      trip["measured_battery_wh"] = t.measured_battery_wh;
    }
    trips.push_back(std::move(trip));
  }
  return trips;
}

json report_json(const DiagnosisResult& d, const std::vector<std::string>& names, double min_explained_share) {
  const json trips = trips_json(d, names);
  json candidates = json::array();
  for (const CandidateEffect& c : d.candidates) {
    candidates.push_back({{"effect", c.effect},
                          {"strength", c.strength},
                          {"unit", c.unit},
                          {"score", c.cv_score},
                          {"explained_share", c.explained_share},
                          {"fold_strengths", c.fold_strengths}});
  }
  json conditions = json::array();
  for (const ConditionAnalysis& c : d.conditions) {
    json bins = json::array();
    for (const ConditionBin& b : c.bins) {
      bins.push_back({{"from", b.from},
                      {"to", b.to},
                      {"samples", b.samples},
                      {"mean_residual_gps", b.mean_residual_gps},
                      {"relative_residual", b.relative_residual}});
    }
    conditions.push_back({{"signal", c.signal}, {"unit", c.unit}, {"correlation", c.correlation}, {"bins", bins}});
  }
  json windows = json::array();
  for (const ErrorWindow& w : d.windows) {
    windows.push_back({{"file", w.file},
                       {"from_s", w.from_s},
                       {"to_s", w.to_s},
                       {"error_g", w.error_g},
                       {"measured_g", w.measured_g}});
  }
  const std::string signal = d.effect == "none" ? (d.conditions.empty() ? "speed_kmh" : d.conditions.front().signal)
                                                : driving_signal(d.effect, d.quantity.per_km_unit != "g/km");
  return {{"quantity",
           {{"name", d.quantity.name},
            {"rate_unit", d.quantity.rate_unit},
            {"total_unit", d.quantity.total_unit},
            {"per_km_unit", d.quantity.per_km_unit}}},
          {"effect", d.effect},
          {"strength", d.strength},
          {"unit", d.unit},
          {"min_explained_share", min_explained_share},
          {"driving_signal", signal},
          {"evidence", d.evidence},
          {"before_mae_pct", d.before_mae_pct},
          {"after_mae_pct", d.after_mae_pct},
          {"trips", trips},
          {"candidates", candidates},
          {"conditions", conditions},
          {"windows", windows}};
}

std::string residuals_csv(const DiagnosisResult& d, const std::vector<std::string>& names) {
  std::ostringstream csv;
  // An electric car's cells and motor stand in the coolant's and the engine's columns; its rates are kW.
  const bool electric = d.quantity.per_km_unit != "g/km";
  csv << "trip,time_s,speed_kmh,accel_mps2,grade_pct,altitude_m,ambient_c,"
      << (electric ? "battery_c,motor_load" : "coolant_c,engine_load") << ",measured_gps,before_gps,after_gps\n";
  for (std::size_t j = 0; j < d.trips.size(); ++j) {
    const TripDiagnosis& t = d.trips[j];
    for (std::size_t i = 0; i < t.time_s.size(); ++i) {
      csv << csv_field(names[j]);  // a file name may hold a comma
      for (const auto& [values, format] : {std::pair{&t.time_s, "%.2f"},
                                           {&t.speed_kmh, "%.2f"},
                                           {&t.accel_mps2, "%.3f"},
                                           {&t.grade_pct, "%.2f"},
                                           {&t.altitude_m, "%.1f"},
                                           {&t.ambient_c, "%.1f"},
                                           {&t.powertrain_temp_c, "%.1f"},
                                           {&t.powertrain_load, "%.4f"},
                                           {&t.measured_gps, "%.4f"},
                                           {&t.before_gps, "%.4f"},
                                           {&t.after_gps, "%.4f"}}) {
        csv << ',' << csv_number((*values)[i], format);
      }
      csv << '\n';
    }
  }
  return csv.str();
}

void trips_markdown(std::ostringstream& md, const DiagnosisResult& d, const std::vector<std::string>& names) {
  const std::string& u = d.quantity.per_km_unit;
  md << "## The gap per trip (" << d.quantity.name << ")\n\n| trip | measured " << u << " | before " << u << " | after "
     << u << " | error before | error after |\n|---|---|---|---|---|---|\n";
  for (std::size_t j = 0; j < d.trips.size(); ++j) {
    const TripDiagnosis& t = d.trips[j];
    md << format("| %s | %.1f | %.1f | %.1f | %+.2f %% | %+.2f %% |\n", names[j], t.measured_gkm, t.before_gkm,
                 t.after_gkm, t.before_error_pct, t.after_error_pct);
  }
  md << format("\nMean absolute trip error: %.2f %% before, %.2f %% after.\n\n", d.before_mae_pct, d.after_mae_pct);
}

void candidates_markdown(std::ostringstream& md, const DiagnosisResult& d) {
  md << "## Candidates (5-fold cross-validation)\n\nExplained share: how much of the " << d.quantity.name
     << " rate's residual the effect "
        "removes on the minutes it was not fitted on (each fold holds out every fifth minute of every trip, or of a "
        "trip measured by bags every fifth phase). The folds' strengths show how firmly the data fix it.\n\n| effect | "
        "strength (all trips) | strength in the folds | "
        "explained share |\n"
        "|---|---|---|---|\n";
  for (const CandidateEffect& c : d.candidates) {
    std::string folds = "–";
    if (!c.fold_strengths.empty()) {
      const auto [lo, hi] = std::minmax_element(c.fold_strengths.begin(), c.fold_strengths.end());
      folds = format("%.4g to %.4g", *lo, *hi);
    }
    md << format("| %s | %s | %s | %.0f %% |\n", c.effect, strength_text(c.strength, c.unit), folds,
                 100.0 * c.explained_share);
  }
}

void disagreement_markdown(std::ostringstream& md, const DiagnosisResult& d) {
  md << "\n## Where the model disagrees\n\nCorrelation of the " << d.quantity.name
     << " rate's residual (simulated − measured, 10-s means) with each signal, strongest first:\n\n| signal | r | "
        "residual by bin ("
     << d.quantity.rate_unit << ") |\n|---|---|---|\n";
  for (const ConditionAnalysis& c : d.conditions) {
    std::string bins;
    for (const ConditionBin& b : c.bins) {
      bins += format("%s%g–%g: %+.3f", bins.empty() ? "" : "; ", b.from, b.to, b.mean_residual_gps);
    }
    md << format("| %s (%s) | %+.2f | ", c.signal, c.unit, c.correlation) << bins << " |\n";
  }
  md << "\nWindows where the cumulative error grows most ("
     << "simulated − measured):\n\n";
  for (const ErrorWindow& w : d.windows) {
    md << format("- %s, %.0f–%.0f s: %+.1f %s of %.1f %s measured\n", std::filesystem::path(w.file).filename().string(),
                 w.from_s, w.to_s, w.error_g, d.quantity.total_unit, w.measured_g, d.quantity.total_unit);
  }
}

std::string report_markdown(const DiagnosisResult& d, const std::vector<std::string>& names, const std::string& base,
                            bool plotted) {
  std::ostringstream md;
  md << "# Diagnosis\n\n" << d.evidence << "\n\n";
  md << "Base model: `" << base << "`. ";
  if (d.effect == "none") {
    md << "**Named effect: none.**\n\n";
  } else {
    md << format("**Named effect: `%s` = %s**, added to `model.json`.\n\n", d.effect,
                 strength_text(d.strength, d.unit));
  }
  trips_markdown(md, d, names);
  candidates_markdown(md, d);
  disagreement_markdown(md, d);
  if (plotted) {
    const std::string signal = d.effect == "none" ? (d.conditions.empty() ? "speed_kmh" : d.conditions.front().signal)
                                                  : driving_signal(d.effect, d.quantity.per_km_unit != "g/km");
    md << "\n## Plots\n\n![residual](residual_vs_" << signal << ".png)\n\n![cumulative error](cumulative_error.png)\n\n"
       << "![candidates](candidates.png)\n";
  }
  return md.str();
}

struct DiagnoseArguments {
  std::string vehicle_path, model_path, calibration_trip, bags, report_dir;
  std::vector<std::string> trip_files, trip_bags;
};

// The options that cannot go together, and the values out of range.
void check_arguments(const DiagnoseArguments& a, const DiagnosisOptions& diagnosis) {
  if (a.model_path.empty() == a.vehicle_path.empty()) {
    throw std::invalid_argument(
        "give either --model M.model.json, or --vehicle V.vehicle.json with --calibration-trip");
  }
  if (!a.model_path.empty() && (!a.calibration_trip.empty() || !a.bags.empty())) {
    throw std::invalid_argument("--model is already calibrated: --calibration-trip and --bags go with --vehicle");
  }
  if (!(diagnosis.min_explained_share > 0.0 && diagnosis.min_explained_share < 1.0)) {
    throw std::invalid_argument("--min-explained-share: expected a share between 0 and 1");
  }
  if (!kModelStepOption.contains(diagnosis.simulation.step_s)) {
    throw std::invalid_argument("--step-s: expected 0 (as sampled) or a step length up to 10 s");
  }
}

// The base model: its model file's document (the diagnosis adds its effect to it), its parameters
// and its name for the report.
struct BaseModel {
  json document;
  VehicleParams params;
  std::string name;
};

BaseModel given_model(const std::string& model_path) {
  BaseModel base;
  base.document = parse_json_text(read_input_file(model_path, "file"), model_path);
  if (!is_model_document(base.document)) {
    throw InputError(model_path, "", "not a calibrated model file (lab2road.model); use --vehicle for a spec");
  }
  base.params = load_vehicle(model_path).params;
  base.name = model_path;
  return base;
}

// An electric car's base model: the generic one from its spec (an electric car is not calibrated yet,
// issue 16), written as a model file with nothing fitted so that model.json carries the effect; a
// hybrid's too when no calibration trip is given.
BaseModel generic_spec_model(const DiagnoseArguments& a, const std::string& text, const VehicleSpec& spec) {
  const bool electric = spec.powertrain == Powertrain::electric;
  if (electric && (!a.calibration_trip.empty() || !a.bags.empty())) {
    throw std::invalid_argument(
        "--calibration-trip: an electric car cannot be calibrated yet; leave it out, the spec's generic model is "
        "the base (docs/diagnosis.md, Electric cars)");
  }
  CalibrationResult generic;
  generic.params = generic_calibration(spec).params;
  generic.not_fitted.push_back(
      {electric ? "electric" : "hybrid", electric ? "an electric car is not calibrated yet: the spec's generic model"
                                                  : "no --calibration-trip given: the spec's generic hybrid model"});
  BaseModel base;
  base.document = json::parse(
      calibrated_model_json(parse_json_text(text, a.vehicle_path), a.vehicle_path, generic, {}, LAB2ROAD_VERSION));
  base.params = generic.params;
  base.name = a.vehicle_path + " (the generic model of its spec)";
  return base;
}

// Calibrated here on the lab trip; throws CalibrationRefused when the trip cannot support it. An
// electric spec's base is its generic model, and a hybrid's without a calibration trip.
BaseModel calibrated_model(const DiagnoseArguments& a, const SimulationOptions& simulation,
                           const StageProgress& progress) {
  const std::string text = read_input_file(a.vehicle_path, "file");
  const VehicleSpecFile spec = parse_vehicle_spec(text, a.vehicle_path);
  if (spec.spec.powertrain == Powertrain::electric ||
      (is_hybrid(spec.spec.powertrain) && a.calibration_trip.empty() && a.bags.empty())) {
    return generic_spec_model(a, text, spec.spec);
  }
  if (a.calibration_trip.empty()) {
    throw std::invalid_argument(
        "--vehicle needs --calibration-trip (the lab trip to calibrate on), or use --model; only an electric car's "
        "or a hybrid's spec is taken without one (its generic model)");
  }
  std::vector<std::string> bags_files;
  if (!a.bags.empty()) bags_files.push_back(a.bags);
  const std::vector<MeasuredTrip> lab = load_measured_trips({a.calibration_trip}, bags_files);
  CalibrationOptions calibration;
  calibration.simulation = simulation;
  calibration.on_stage = [&progress](std::string_view stage) { progress("calibration: " + std::string(stage)); };
  const CalibrationResult calibrated = calibrate_spec(spec.spec, lab, calibration);
  std::vector<DataFileRecord> data{describe_data_file("trip", a.calibration_trip, lab[0].trip.size())};
  if (!a.bags.empty()) data.push_back(describe_data_file("bags", a.bags, lab[0].bags.size()));
  BaseModel base;
  base.document = json::parse(
      calibrated_model_json(parse_json_text(text, a.vehicle_path), a.vehicle_path, calibrated, data, LAB2ROAD_VERSION));
  base.params = calibrated.params;
  base.name = a.vehicle_path + " calibrated on " + a.calibration_trip;
  return base;
}

// model.json (the base model with the effect), report.json, residuals.csv, the plots, report.md.
void write_report(const DiagnoseArguments& a, const DiagnosisResult& result, BaseModel& base,
                  double min_explained_share) {
  std::vector<std::string> files;
  for (const TripDiagnosis& t : result.trips) files.push_back(t.file);
  const std::vector<std::string> names = unique_trip_names(files);
  std::filesystem::create_directories(a.report_dir);
  const std::filesystem::path dir(a.report_dir);
  base.document["effects"] = effects_json(result.model.effects);
  base.document["diagnosis"] = {{"effect", result.effect},
                                {"strength", result.strength},
                                {"unit", result.unit},
                                {"evidence", result.evidence},
                                {"road_trips", a.trip_files}};
  write_file_atomically(dir / "model.json", base.document.dump(2) + "\n");
  write_file_atomically(dir / "report.json", report_json(result, names, min_explained_share).dump(2) + "\n");
  write_file_atomically(dir / "residuals.csv", residuals_csv(result, names));

  const std::string plot_warning = run_plot_script("plot_diagnosis.py", {dir});
  const bool plotted = plot_warning.empty();
  if (!plotted) std::cerr << "lab2road diagnose: warning: " << plot_warning << "; the report stands\n";
  write_file_atomically(dir / "report.md", report_markdown(result, names, base.name, plotted));
}

void add_diagnose_options(po::options_description& options, DiagnoseArguments& a, DiagnosisOptions& diagnosis) {
  options.add_options()("help,h", "show this help")(
      "vehicle", po::value(&a.vehicle_path),
      "vehicle spec (*.vehicle.json), calibrated on --calibration-trip (an electric car: its generic model, "
      "without one; a hybrid: its generic model when none is given)")(
      "calibration-trip", po::value(&a.calibration_trip), "the lab trip the base model is calibrated on")(
      "bags", po::value(&a.bags), "bag values of the calibration trip, phase,start_s,end_s,co2_gkm")(
      "trip-bags", po::value(&a.trip_bags)->composing(),
      "bag values of a road trip without per-second CO2 (a lab test as the 'road'); the k-th belongs to the k-th "
      "--trip")("model", po::value(&a.model_path),
                "a calibrated model (*.model.json) instead of --vehicle and --calibration-trip")(
      "trip", po::value(&a.trip_files)->composing()->required(),
      "a road trip with measured CO2 or fuel per second (an electric car: drive_battery_voltage_v and "
      "drive_battery_current_a; a hybrid: both, its CO2 corrected for the charge change); repeatable")(
      "report", po::value(&a.report_dir)->required(),
      "output directory: report.json, report.md, residuals.csv, model.json, plots")(
      "min-explained-share", po::value(&diagnosis.min_explained_share)->default_value(0.5),
      "share of the held-out residual an effect must explain to be named")(
      "step-s", po::value(&diagnosis.simulation.step_s)->default_value(0.0), "step length, s (0: one step per sample)");
}

}  // namespace

int diagnose_command(int argc, const char* const* argv) {
  po::options_description options(
      "lab2road diagnose: where a calibrated model and road trips disagree, and which effect explains it\n\n"
      "usage: lab2road diagnose --vehicle V.vehicle.json --calibration-trip LAB.csv [--bags B.csv]\n"
      "                         --trip ROAD1.csv [--trip ROAD2.csv ...] --report DIR\n"
      "       lab2road diagnose --model M.model.json --trip ROAD1.csv [...] --report DIR\n\noptions");
  DiagnoseArguments a;
  DiagnosisOptions diagnosis;
  RoadLoadArguments road_load_arguments;
  add_diagnose_options(options, a, diagnosis);
  add_road_load_options(options, road_load_arguments);
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, options), vm);
  if (vm.count("help")) {
    std::cout << options << "\nCandidates: " << effect_names()
              << " (an electric car: those that act on it, without cold_start, altitude_engine and high_load; "
                 "battery_cold and cabin_heating only for one; a hybrid: the combustion car's but high_load)"
              << ".\nEach is fitted (one strength) and scored by 5-fold cross-validation over interleaved minutes of "
                 "the trips; the best is named "
                 "when it explains at least --min-explained-share of the held-out CO2-rate residual, else none.\n"
                 "--mass-kg and --road-load set the road trips' conditions (the PEMS equipment's mass, say).\n";
    return kExitOk;
  }
  po::notify(vm);
  check_arguments(a, diagnosis);
  const RoadLoadOverride road_load = road_load_override(vm, road_load_arguments);

  const StageProgress progress("diagnose");
  diagnosis.on_stage = progress;
  progress(a.model_path.empty() ? "calibrating the base model on " + a.calibration_trip : "reading the base model");
  // 1. The base model: calibrated here, or given.
  BaseModel base;
  try {
    base = a.model_path.empty() ? calibrated_model(a, diagnosis.simulation, progress) : given_model(a.model_path);
  } catch (const CalibrationRefused& refused) {
    std::cerr << "lab2road diagnose: the calibration trip was refused: " << refused.what() << "\n";
    return kExitBadInput;
  }
  apply_road_load_override(base.params.road_load, road_load);

  // 2–6. The gap, where it is, which effect, the model with it, the gap after.
  progress("reading the road trips");
  const std::vector<MeasuredTrip> road = load_measured_trips(a.trip_files, a.trip_bags);
  for (const MeasuredTrip& m : road) {
    for (const std::string& w : m.trip.warnings) std::cerr << "lab2road diagnose: warning: " << w << "\n";
  }
  const DiagnosisResult result = diagnose(base.params, road, diagnosis);
  write_report(a, result, base, diagnosis.min_explained_share);

  std::printf("%s\n\neffect   %s", result.evidence.c_str(), result.effect.c_str());
  if (result.effect != "none") std::printf(" = %s", strength_text(result.strength, result.unit).c_str());
  std::printf("\nreport   %s (report.md, report.json, model.json)\n", a.report_dir.c_str());
  return kExitOk;
}

}  // namespace lab2road::cli
