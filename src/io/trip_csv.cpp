#include "io/trip_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include "io/input_error.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string_view> split_csv_line(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  for (auto& cell : cells) {
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '"')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '"' || cell.back() == '\r')) cell.remove_suffix(1);
  }
  return cells;
}

struct Column {
  const char* name;
  std::vector<double> Trip::*values;
  bool required;
};

const Column kColumns[] = {
    {"time_s", &Trip::time_s, true},
    {"speed_kmh", &Trip::speed_kmh, true},
    {"altitude_m", &Trip::altitude_m, false},
    {"grade_pct", &Trip::grade_pct, false},
    {"ambient_temp_c", &Trip::ambient_temp_c, false},
    {"engine_speed_rpm", &Trip::engine_speed_rpm, false},
    {"coolant_temp_c", &Trip::coolant_temp_c, false},
    {"gear", &Trip::gear, false},
    {"co2_gps", &Trip::co2_gps, false},
    {"fuel_gps", &Trip::fuel_gps, false},
    {"fuel_ccps", &Trip::fuel_ccps, false},
    {"alternator_current_a", &Trip::alternator_current_a, false},
    {"battery_current_a", &Trip::battery_current_a, false},
};

}  // namespace

Trip parse_trip_csv(const std::string& text, const std::string& source) {
  Trip trip;
  trip.source = source;
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  while (line.empty() || line == "\r") {
    if (!std::getline(in, line)) throw InputError(source, "", "empty file; expected a header row with time_s,speed_kmh");
    ++line_number;
  }
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte-order mark
  const auto header = split_csv_line(line);

  // Column index in the file → the trip's vector it fills.
  std::map<std::size_t, const Column*> used;
  for (const Column& column : kColumns) {
    std::size_t found = header.size();
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == column.name) found = i;
    }
    if (found == header.size()) {
      if (column.required) {
        throw InputError(source, "line " + std::to_string(line_number), std::string("missing column '") + column.name +
                                               "'; expected a header with at least time_s,speed_kmh");
      }
      continue;
    }
    used[found] = &column;
  }

  std::vector<std::size_t> coolant_rows;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const auto cells = split_csv_line(line);
    const std::string where = "line " + std::to_string(line_number);
    if (cells.size() < header.size()) {
      throw InputError(source, where, "expected " + std::to_string(header.size()) + " cells as in the header, got " +
                                          std::to_string(cells.size()));
    }
    for (const auto& [index, column] : used) {
      const std::string_view cell = cells[index];
      double value = kNotMeasured;
      if (cell.empty()) {
        if (column->required) {
          throw InputError(source, where + ", column '" + column->name + "'", "empty; a value is required in every row");
        }
      } else {
        const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
        if (error != std::errc{} || end != cell.data() + cell.size() || !std::isfinite(value)) {
          throw InputError(source, where + ", column '" + column->name + "'",
                           "'" + std::string(cell) + "' is not a finite number ('.' as decimal point)");
        }
      }
      (trip.*(column->values)).push_back(value);
    }
    const std::size_t row = trip.time_s.size() - 1;
    if (trip.speed_kmh[row] < 0.0) {
      std::ostringstream what;
      what << "negative speed " << trip.speed_kmh[row] << "; expected km/h >= 0";
      throw InputError(source, where + ", column 'speed_kmh'", what.str());
    }
    if (row > 0 && !(trip.time_s[row] > trip.time_s[row - 1])) {
      std::ostringstream what;
      what << "time_s " << trip.time_s[row] << " does not increase (previous row " << trip.time_s[row - 1]
           << "); expected strictly increasing times";
      throw InputError(source, where, what.str());
    }
    if (row > 0) {
      const double accel_mps2 = kmh_to_mps(trip.speed_kmh[row] - trip.speed_kmh[row - 1]) /
                                (trip.time_s[row] - trip.time_s[row - 1]);
      if (std::abs(accel_mps2) > kImplausibleAccel_mps2) {
        std::ostringstream warning;
        warning.precision(3);
        warning << source << ": " << where << ": acceleration " << accel_mps2 << " m/s² is implausible (above "
                << kImplausibleAccel_mps2 << " m/s²); used as given";
        trip.warnings.push_back(warning.str());
      }
    }
    if (!trip.coolant_temp_c.empty() && !std::isnan(trip.coolant_temp_c[row])) coolant_rows.push_back(row);
  }
  if (trip.size() < 2) throw InputError(source, "", "expected at least two samples");

  // Coolant only in the first row: the start temperature, not a trace.
  if (coolant_rows.size() == 1 && coolant_rows[0] == 0) {
    trip.start_coolant_c = trip.coolant_temp_c[0];
    trip.coolant_temp_c.clear();
  } else if (!coolant_rows.empty()) {
    trip.start_coolant_c = trip.coolant_temp_c[coolant_rows[0]];
  }
  return trip;
}

Trip read_trip_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the trip file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_trip_csv(text.str(), path.string());
}

}  // namespace lab2road
