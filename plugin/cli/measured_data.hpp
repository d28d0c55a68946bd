// Measured trips and their bag values as `calibrate` and `validate` take them: --trip T (repeatable)
// and --bags B (repeatable), the k-th bags file belonging to the k-th trip; and the validation report
// (validation.json, a time series per trip, and the plots of scripts/plot_validation.py).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "validation.hpp"

namespace lab2road::cli {

// Throws InputError for a bad file, std::invalid_argument for more bags files than trips.
std::vector<MeasuredTrip> load_measured_trips(const std::vector<std::string>& trip_files,
                                              const std::vector<std::string>& bags_files);

struct ValidationReport {
  std::string vehicle_id;
  std::vector<TripValidation> trips;
  ValidationSummary summary;
};

nlohmann::json validation_json(const ValidationReport& report, bool with_report_files);

// Writes validation.json and one <stem>.timeseries.csv per trip into `dir`, atomically, then runs the
// plotting script; returns the warnings (a missing Python, say) rather than failing: the numbers stand.
std::vector<std::string> write_validation_report(const std::filesystem::path& dir, const ValidationReport& report,
                                                 const std::vector<MeasuredTrip>& measured);

// A trip's name for report files: the file name without .trip.csv / .csv; unique within the list
// (a second trip of the same name gets _2, _3).
std::vector<std::string> unique_trip_names(const std::vector<std::string>& files);

// A CSV cell: the number in the format, empty when not finite (not measured).
std::string csv_number(double value, const char* format);

// The plotting scripts: $LAB2ROAD_SCRIPTS_DIR, scripts/ of the build tree, share/lab2road/scripts (install_paths.hpp).
std::filesystem::path scripts_dir();

// Runs the plot script scripts_dir()/NAME on `paths` (made absolute, so that none reads as an option)
// from an argument vector, no shell. Empty when the plots were made; else the warning, with the
// command as a person would type it and the script's last line of output.
std::string run_plot_script(const std::string& name, const std::vector<std::filesystem::path>& paths);

}  // namespace lab2road::cli
