// `lab2road calibrate`: a vehicle's model fitted to measured trips (lab or road), written as a
// calibrated model file that cycle, run and validate take wherever they take a spec.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "calibration.hpp"
#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/json_text.hpp"
#include "io/model_json.hpp"
#include "io/vehicle_json.hpp"
#include "measured_data.hpp"
#include "option_ranges.hpp"
#include "progress.hpp"

#ifndef LAB2ROAD_VERSION
#define LAB2ROAD_VERSION "0.0.0"
#endif

namespace lab2road::cli {

namespace po = boost::program_options;

namespace {

struct SpecInput {
  nlohmann::json document;  // the spec as written, kept in the model file
  VehicleSpecFile spec;
};

// A spec file, or a model file's spec (a recalibration starts from the spec again).
SpecInput read_spec_input(const std::string& path) {
  const std::string text = read_input_file(path, "vehicle file");
  nlohmann::json document = parse_json_text(text, path);  // names the line of a JSON syntax error
  if (is_model_document(document)) {
    if (!document.contains("spec") || !document.at("spec").is_object()) {
      throw InputError(path, "key 'spec'", "missing; a model file holds the vehicle spec it was calibrated from");
    }
    nlohmann::json spec = document.at("spec");
    return {spec, parse_vehicle_spec(spec.dump(), path + " (spec)")};
  }
  VehicleSpecFile spec = parse_vehicle_spec(text, path);
  return {document, std::move(spec)};
}

void print_result(const CalibrationResult& result, const std::string& out) {
  std::printf("vehicle  %s\n\nfitted\n", result.params.id.c_str());
  for (const FitRecord& r : result.fitted) {
    std::printf("  %-12s %s\n  %-12s   from %s\n", r.component.c_str(), r.detail.c_str(), "", r.signals.c_str());
  }
  if (!result.not_fitted.empty()) std::printf("\nnot fitted (the generic values stay)\n");
  for (const NotFitted& n : result.not_fitted) std::printf("  %-12s %s\n", n.component.c_str(), n.reason.c_str());
  std::printf("\nfit quality (mean absolute error)   %-28s %12s %12s\n", "trip", "calibrated", "generic");
  for (const SignalFitQuality& q : result.quality) {
    std::printf("  %-33s %-28s %12.3f %12.3f  %s\n", q.signal.c_str(), q.trip.substr(0, 28).c_str(), q.calibrated_mae,
                q.generic_mae, q.unit.c_str());
  }
  std::printf("\nmodel written to %s\n", out.c_str());
}

struct CalibrateArguments {
  std::string vehicle_path, out_path, report_dir, willans_shape;
  std::vector<std::string> trip_files, bags_files;
};

void add_calibrate_options(po::options_description& options, CalibrateArguments& a, CalibrationOptions& calibration) {
  options.add_options()("help,h", "show this help")(
      "vehicle", po::value(&a.vehicle_path)->required(),
      "vehicle spec (*.vehicle.json), or a model file (its spec is used)")(
      "trip", po::value(&a.trip_files)->composing()->required(),
      "a measured trip CSV (trip format, or CO2MPAS time-series columns); repeatable")(
      "bags", po::value(&a.bags_files)->composing(),
      "per-phase CO2 of a lab test, phase,start_s,end_s,co2_gkm; the k-th --bags belongs to the k-th --trip")(
      "out", po::value(&a.out_path)->required(), "the calibrated model file to write (*.model.json)")(
      "report", po::value(&a.report_dir),
      "also validate the calibrated model on its trips into this directory (plots)")(
      "step-s", po::value(&calibration.simulation.step_s)->default_value(0.0),
      "step length, s (0: one step per sample)")("max-time-shift-s",
                                                 po::value(&calibration.max_time_shift_s)->default_value(10.0),
                                                 "largest delay between signals searched, s")(
      "willans-shape", po::value(&a.willans_shape)->default_value("classic"),
      "classic: one efficiency a, friction l + l2·Cm² (b, c, a2 = 0); extended: CO2MPAS's six terms, "
      "for data that span the engine's speeds and loads")(
      "json", "print the model file's content on stdout instead of the summary");
}

void check_arguments(const CalibrateArguments& a, CalibrationOptions& calibration) {
  if (!kTimeShiftOption.contains(calibration.max_time_shift_s)) {
    throw std::invalid_argument("--max-time-shift-s: expected 0 to 60 s");
  }
  if (!kModelStepOption.contains(calibration.simulation.step_s)) {
    throw std::invalid_argument("--step-s: expected 0 (as sampled) or a step length up to 10 s");
  }
  if (a.willans_shape != "classic" && a.willans_shape != "extended") {
    throw std::invalid_argument("--willans-shape: expected classic or extended, got '" + a.willans_shape + "'");
  }
  calibration.extended_willans_shape = a.willans_shape == "extended";
}

// A hybrid's calibration searches no time shifts and fits the classic Willans line on its bags
// (docs/calibration.md, *Hybrids*): asking for either otherwise could not take effect.
void check_hybrid_arguments(const po::variables_map& vm, const VehicleSpec& spec) {
  if (!is_hybrid(spec.powertrain)) return;
  if (!vm["max-time-shift-s"].defaulted()) {
    throw std::invalid_argument(
        "--max-time-shift-s: a hybrid's calibration searches no time shifts (its engine speed follows the "
        "car's only while the engine runs); remove the option");
  }
  if (vm["willans-shape"].as<std::string>() == "extended") {
    throw std::invalid_argument(
        "--willans-shape extended: a hybrid's calibration fits the classic line on its bags; remove the option");
  }
}

// The model file: the spec, the fitted values and the data they came from.
std::string model_file_text(const CalibrateArguments& a, const SpecInput& input,
                            const std::vector<MeasuredTrip>& measured, const CalibrationResult& result) {
  std::vector<DataFileRecord> data;
  for (std::size_t k = 0; k < measured.size(); ++k) {
    data.push_back(describe_data_file("trip", a.trip_files[k], measured[k].trip.size()));
    if (k < a.bags_files.size()) data.push_back(describe_data_file("bags", a.bags_files[k], measured[k].bags.size()));
  }
  return calibrated_model_json(input.document, a.vehicle_path, result, data, LAB2ROAD_VERSION);
}

// --report: the calibrated model validated on the trips it was fitted on, with plots.
void write_report(const std::string& report_dir, const CalibrationResult& result,
                  const std::vector<MeasuredTrip>& measured, const SimulationOptions& simulation) {
  ValidationReport report;
  report.vehicle_id = result.params.id;
  ValidationOptions validation;
  validation.simulation = simulation;
  for (const MeasuredTrip& m : measured) report.trips.push_back(validate_trip(result.params, m, validation));
  report.summary = summarize(report.trips);
  for (const std::string& w : write_validation_report(report_dir, report, measured)) {
    std::cerr << "lab2road calibrate: warning: " << w << "\n";
  }
}

}  // namespace

int calibrate_command(int argc, const char* const* argv) {
  po::options_description options(
      "lab2road calibrate: fit a vehicle's model to measured trips (a lab test or road trips)\n\n"
      "usage: lab2road calibrate --vehicle V.vehicle.json --trip T.trip.csv [--bags B.csv] [--trip T2.csv ...]\n"
      "                          --out calibrations/NAME.model.json [--report DIR]\n\noptions");
  CalibrateArguments a;
  CalibrationOptions calibration;
  add_calibrate_options(options, a, calibration);
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, options), vm);
  if (vm.count("help")) {
    std::cout
        << options
        << "\nFits what the data supports, in this order: time shifts (cross-correlation), idle speed and gears\n"
           "(engine_speed_rpm), electric load (currents), start-stop (engine-off at standstill), thermal model\n"
           "(coolant_temp_c), then the Willans line on the hot part, the cold-start exponent on the cold part and\n"
           "all together (co2_gps, fuel_gps, fuel_ccps or bags). What is not fitted is said, with the reason.\n"
           "A hybrid (\"powertrain\": \"hybrid\"): gears (engine_speed_rpm where the engine runs), the drive\n"
           "battery's resistance and voltage, the 12 V load (dcdc_current_a, battery_current_a), the motor's loss\n"
           "scale, the engine's held load and warm-up hold, the ECMS's equivalence factor, target SOC and penalty\n"
           "gain (drive_battery_current_a, drive_battery_voltage_v, engine on), then the Willans line on the bags;\n"
           "no time shifts. A plug-in hybrid the same way, on a charge-sustaining test only (hybrid.initial_soc\n"
           "within 0.05 of its target); its charge-depleting part is not fitted.\n";
    return kExitOk;
  }
  po::notify(vm);
  check_arguments(a, calibration);

  const StageProgress progress("calibrate");
  calibration.on_stage = progress;
  progress("reading the spec and the trips");
  const SpecInput input = read_spec_input(a.vehicle_path);
  check_hybrid_arguments(vm, input.spec.spec);
  for (const std::string& w : input.spec.warnings) std::cerr << "lab2road calibrate: warning: " << w << "\n";
  const std::vector<MeasuredTrip> measured = load_measured_trips(a.trip_files, a.bags_files);
  for (const MeasuredTrip& m : measured) {
    for (const std::string& w : m.trip.warnings) std::cerr << "lab2road calibrate: warning: " << w << "\n";
  }

  CalibrationResult result;
  try {
    result = calibrate_spec(input.spec.spec, measured, calibration);
  } catch (const CalibrationRefused& refused) {
    std::cerr << "lab2road calibrate: refused: " << refused.what() << "\n";
    return kExitBadInput;
  }
  const std::string model = model_file_text(a, input, measured, result);
  write_file_atomically(a.out_path, model);
  progress("model written");

  if (!a.report_dir.empty()) write_report(a.report_dir, result, measured, calibration.simulation);
  if (vm.count("json")) {
    std::cout << model;
  } else {
    print_result(result, a.out_path);
    if (!a.report_dir.empty()) std::printf("report in %s\n", a.report_dir.c_str());
  }
  return kExitOk;
}

}  // namespace lab2road::cli
