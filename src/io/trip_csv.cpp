#include "io/trip_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include "io/csv_line.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/range.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// How a CO2MPAS column is converted to the trip format's unit or sign.
enum class Conversion { none, angle_rad_to_grade_pct, negate };

struct Column {
  const char* name;
  std::vector<double> Trip::*values;
  bool required;
  Range range;  // in the trip format's unit, after the conversion of a CO2MPAS column
  // The name in CO2MPAS's time series (JRCSTU/CO2MPAS-TA input files, e.g. the demo's
  // conventional_wltp_h.csv), read as this column; nullptr: none. Its obd_velocities_kmh is not an alias:
  // the dyno's velocities_kmh is the speed (an unknown column, ignored).
  const char* co2mpas_alias = nullptr;
  Conversion alias_conversion = Conversion::none;
};

// Currents: the trip format counts a current that charges the battery negative. CO2MPAS's alternator
// current already does (alternator_currents_A <= 0, negative while the alternator delivers), its
// service_battery_currents_A does the opposite (positive while the battery is charged), so the battery
// current is negated. Evidence, the demo's conventional_wltp_h.csv: for the first 494 s the alternator
// is off (0 A) and the battery current is -6.72 A, the battery alone feeding the consumers (discharging
// negative); alternator + battery current is -6.73 A +- 0.30 A over the whole test (the consumers'
// load: the two are the two sources of one load, correlation -0.999); on overrun (decelerating above
// 10 km/h) the alternator delivers more (mean -7.6 A against -4.4 A while accelerating) and the
// battery current turns positive (mean +0.8 A against -2.3 A): brake-energy recuperation charges the
// battery. CO2MPAS's own code agrees: identify_max_battery_charging_current takes the maximum of
// service_battery_currents, and the state of charge grows with it.
// CO2MPAS's drive_battery_currents_A counts charging positive too, and is negated: in the hybrid demo's
// hybrid_wltp_h.csv the voltage rises with it (least squares over the test: V = 240.85 V + 0.0898 Ω·I,
// a pack's V = V_oc + R·I while charged) and with its running integral (8.6 V per Ah taken in: the
// open-circuit voltage rising with the charge).
// The ranges: what a passenger car on a road or a dyno can show, with margin. Time: seconds, from 0
// up to a Unix time (a logger's clock); its steps and span are checked apart (kTimeStep, kMaxSpan_s).
// Speed to 500 km/h (the fastest road cars reach 490); altitude from the Dead Sea's shore (-430 m) to
// above the highest road (5800 m); ambient as on Earth's roads; coolant from a cold start at -60 °C to
// a boiling pressurised system; fuel and CO2 to the full load of a 1500 kW engine (about 100 g/s of
// fuel); currents: the CO2MPAS plug-in demo's battery reaches -1049 A.
const Column kColumns[] = {
    {"time_s", &Trip::time_s, true, {0, 1e10, "s"}, "times_s"},
    {"speed_kmh", &Trip::speed_kmh, true, {0, 500, "km/h"}, "velocities_kmh"},
    {"altitude_m", &Trip::altitude_m, false, {-500, 9000, "m"}},
    {"grade_pct", &Trip::grade_pct, false, {-50, 50, "%"}, "angle_slopes_rad", Conversion::angle_rad_to_grade_pct},
    {"ambient_temp_c", &Trip::ambient_temp_c, false, {-60, 60, "°C"}},
    {"engine_speed_rpm", &Trip::engine_speed_rpm, false, {0, 12000, "rpm"}, "engine_speeds_out_rpm"},
    {"coolant_temp_c", &Trip::coolant_temp_c, false, {-60, 150, "°C"}, "engine_coolant_temperatures_degC"},
    {"gear", &Trip::gear, false, {0, 10, "-"}},
    {"co2_gps", &Trip::co2_gps, false, {0, 350, "g/s"}},
    {"fuel_gps", &Trip::fuel_gps, false, {0, 110, "g/s"}},
    {"fuel_ccps", &Trip::fuel_ccps, false, {0, 150, "cm³/s"}},
    {"alternator_current_a", &Trip::alternator_current_a, false, {-500, 500, "A"}, "alternator_currents_A"},
    {"battery_current_a",
     &Trip::battery_current_a,
     false,
     {-2000, 2000, "A"},
     "service_battery_currents_A",
     Conversion::negate},
    // The drive battery of an electrified car, at its terminals: a 48 V mild hybrid to an 800 V car;
    // the current as the service battery's, CO2MPAS's counted the other way (positive charging: in
    // the hybrid demo's hybrid_wltp_h.csv it is +38 A on average decelerating above 20 km/h, -29 A
    // accelerating) and negated.
    {"drive_battery_voltage_v", &Trip::drive_battery_voltage_v, false, {0, 1200, "V"}, "drive_battery_voltages_V"},
    {"drive_battery_current_a",
     &Trip::drive_battery_current_a,
     false,
     {-2000, 2000, "A"},
     "drive_battery_currents_A",
     Conversion::negate},
    // CO2MPAS's dcdc_converter_currents_A is <= 0 as its alternator's, negative while the converter
    // delivers to the 12 V side: in the hybrid demo it is -116 to 0 A in bursts while the service battery's
    // current (charging positive) rises by about the same, their difference steady at 23-37 A per 100 s,
    // the consumers' load. Read as it is, delivering negative as the trip format's alternator.
    {"dcdc_current_a", &Trip::dcdc_current_a, false, {-2000, 2000, "A"}, "dcdc_converter_currents_A"},
};

// A sample's step and the trip's span: from a 100 Hz logger to a minute's gap, and at most a week.
constexpr Range kTimeStep{0.01, 60, "s"};
constexpr double kMaxSpan_s = 7 * 86400.0;

// A road slope steeper than this is not one: atan(0.5), a 50 % grade, beyond the steepest public streets
// (about 35 %). A slope in degrees (2 for a 3.5 % grade) is caught by it.
constexpr double kMaxSlopeAngle_rad = 0.4636;

// A column of the file and what it fills.
struct UsedColumn {
  const Column* column;
  std::string name_in_file;  // the canonical name or the CO2MPAS alias, for messages
  Conversion conversion;
};

// The column's index, header.size() when absent. A name twice is an error: which one is meant?
std::size_t find_header(const std::vector<std::string_view>& header, const char* name, const std::string& source,
                        const std::string& where) {
  std::size_t found = header.size();
  if (name == nullptr) return found;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != name) continue;
    if (found != header.size()) {
      throw InputError(source, where,
                       std::string("column '") + name + "' appears twice (columns " + std::to_string(found + 1) +
                           " and " + std::to_string(i + 1) + "); expected each column once");
    }
    found = i;
  }
  return found;
}

// The step to the previous sample within kTimeStep, the span from the first within kMaxSpan_s.
void check_time_step(const Trip& trip, std::size_t row, const std::string& time_name, const std::string& source,
                     const std::string& where) {
  const double step_s = trip.time_s[row] - trip.time_s[row - 1];
  if (!kTimeStep.contains(step_s)) {
    throw InputError(source, where,
                     outside_range(time_name + " step", step_s, kTimeStep) + " (from " +
                         number_text(trip.time_s[row - 1]) + " to " + number_text(trip.time_s[row]) + " s)");
  }
  const double span_s = trip.time_s[row] - trip.time_s[0];
  if (span_s > kMaxSpan_s) {
    throw InputError(source, where,
                     time_name + " " + number_text(trip.time_s[row]) + " is " + number_text(span_s) +
                         " s after the first sample; expected a trip of at most 7 days (" + number_text(kMaxSpan_s) +
                         " s)");
  }
}

// The file's columns that fill the trip: column index -> what it fills.
using UsedColumns = std::map<std::size_t, UsedColumn>;

UsedColumns used_columns(const std::vector<std::string_view>& header, const std::string& source,
                         const std::string& header_where) {
  UsedColumns used;
  for (const Column& column : kColumns) {
    const std::size_t canonical = find_header(header, column.name, source, header_where);
    const std::size_t alias = find_header(header, column.co2mpas_alias, source, header_where);
    if (canonical != header.size() && alias != header.size()) {
      throw InputError(source, header_where,
                       std::string("both '") + column.name + "' and its CO2MPAS name '" + column.co2mpas_alias +
                           "' are columns; expected one of them");
    }
    if (canonical == header.size() && alias == header.size()) {
      if (column.required) {
        throw InputError(source, header_where,
                         std::string("missing column '") + column.name + "' (CO2MPAS: '" + column.co2mpas_alias +
                             "'); expected a header with at least time_s,speed_kmh");
      }
      continue;
    }
    if (canonical != header.size()) {
      used[canonical] = UsedColumn{&column, column.name, Conversion::none};
    } else {
      used[alias] = UsedColumn{&column, column.co2mpas_alias, column.alias_conversion};
    }
  }
  return used;
}

std::string name_in_file(const UsedColumns& used, std::vector<double> Trip::*values) {
  for (const auto& [index, use] : used) {
    if (use.column->values == values) return use.name_in_file;
  }
  return std::string();
}

// One cell as the trip format's value (converted from a CO2MPAS column), checked against its range.
double cell_value(std::string_view cell, const UsedColumn& use, const std::string& source,
                  const std::string& cell_where) {
  const Column& column = *use.column;
  double value = kNotMeasured;
  if (cell.empty()) {
    if (column.required) throw InputError(source, cell_where, "empty; a value is required in every row");
    return value;
  }
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc{} || end != cell.data() + cell.size() || !std::isfinite(value)) {
    throw InputError(source, cell_where, "'" + std::string(cell) + "' is not a finite number ('.' as decimal point)");
  }
  if (use.conversion == Conversion::angle_rad_to_grade_pct) {
    if (std::abs(value) > kMaxSlopeAngle_rad) {
      std::ostringstream what;
      what << "slope angle " << value << " rad is not a road's (steeper than " << kMaxSlopeAngle_rad
           << " rad, a 50 % grade); expected radians, not degrees";
      throw InputError(source, cell_where, what.str());
    }
    value = 100.0 * std::tan(value);
  } else if (use.conversion == Conversion::negate) {
    value = 0.0 - value;  // not -value: a 0 A stays +0, not -0 in outputs
  }
  // A negative speed keeps its own message (check_row, beside the other row checks).
  const bool negative_speed = column.values == &Trip::speed_kmh && value < 0.0;
  if (!negative_speed && !column.range.contains(value)) {
    throw InputError(source, cell_where,
                     outside_range(column.name, value, column.range) +
                         (use.conversion == Conversion::none ? "" : " (converted from " + use.name_in_file + ")"));
  }
  return value;
}

// The checks between a row and the one before it: speed >= 0, times increasing in steps within
// kTimeStep; an implausible acceleration is a warning.
void check_row(Trip& trip, const std::string& speed_name, const std::string& time_name, const std::string& where) {
  const std::size_t row = trip.time_s.size() - 1;
  const std::string& source = trip.source;
  if (trip.speed_kmh[row] < 0.0) {
    std::ostringstream what;
    what << "negative speed " << trip.speed_kmh[row] << "; expected km/h >= 0";
    throw InputError(source, where + ", column '" + speed_name + "'", what.str());
  }
  if (row == 0) return;
  if (!(trip.time_s[row] > trip.time_s[row - 1])) {
    std::ostringstream what;
    what << time_name << " " << trip.time_s[row] << " does not increase (previous row " << trip.time_s[row - 1]
         << "); expected strictly increasing times";
    throw InputError(source, where, what.str());
  }
  check_time_step(trip, row, time_name, source, where);
  const double accel_mps2 =
      kmh_to_mps(trip.speed_kmh[row] - trip.speed_kmh[row - 1]) / (trip.time_s[row] - trip.time_s[row - 1]);
  if (std::abs(accel_mps2) > kImplausibleAccel_mps2) {
    std::ostringstream warning;
    warning.precision(3);
    warning << source << ": " << where << ": acceleration " << accel_mps2 << " m/s² is implausible (above "
            << kImplausibleAccel_mps2 << " m/s²); used as given";
    trip.warnings.push_back(warning.str());
  }
}

// Coolant only in the first row: the start temperature, not a trace.
void settle_coolant(Trip& trip, const std::vector<std::size_t>& coolant_rows) {
  if (coolant_rows.size() == 1 && coolant_rows[0] == 0) {
    trip.start_coolant_c = trip.coolant_temp_c[0];
    trip.coolant_temp_c.clear();
  } else if (!coolant_rows.empty()) {
    trip.start_coolant_c = trip.coolant_temp_c[coolant_rows[0]];
  }
}

// The drive battery's power is their product: one without the other measures nothing the diagnosis
// can compare, and most likely a column was misnamed.
void require_drive_battery_pair(const UsedColumns& used, const std::string& source, const std::string& where) {
  const std::string voltage = name_in_file(used, &Trip::drive_battery_voltage_v);
  const std::string current = name_in_file(used, &Trip::drive_battery_current_a);
  if (voltage.empty() == current.empty()) return;
  // The missing one by both its names: a CO2MPAS file spells it its own way.
  const std::string missing = voltage.empty() ? "'drive_battery_voltage_v' (CO2MPAS: drive_battery_voltages_V)"
                                              : "'drive_battery_current_a' (CO2MPAS: drive_battery_currents_A)";
  throw InputError(source, where,
                   "column '" + (voltage.empty() ? current : voltage) + "' without " + missing +
                       "; expected both (the drive battery's power is their product)");
}

}  // namespace

Trip parse_trip_csv(std::istream& in, const std::string& source) {
  Trip trip;
  trip.source = source;
  LineReader lines(in, source, "trip file");
  std::string line;
  while (line.empty() || line == "\r") {
    if (!lines.next(line)) throw InputError(source, "", "empty file; expected a header row with time_s,speed_kmh");
  }
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte-order mark
  const auto header = split_csv_line(line);                  // views into line: not used once the rows are read
  const std::size_t header_size = header.size();
  const UsedColumns used = used_columns(header, source, "line " + std::to_string(lines.line_number()));
  const std::string speed_name = name_in_file(used, &Trip::speed_kmh);
  const std::string time_name = name_in_file(used, &Trip::time_s);
  require_drive_battery_pair(used, source, "line " + std::to_string(lines.line_number()));

  std::vector<std::size_t> coolant_rows;
  while (lines.next(line)) {
    if (line.empty() || line == "\r") continue;
    const auto cells = split_csv_line(line);  // views into line: used before the next line is read
    const std::string where = "line " + std::to_string(lines.line_number());
    if (cells.size() < header_size) {
      throw InputError(
          source, where,
          "expected " + std::to_string(header_size) + " cells as in the header, got " + std::to_string(cells.size()));
    }
    for (const auto& [index, use] : used) {
      const double value = cell_value(cells[index], use, source, where + ", column '" + use.name_in_file + "'");
      (trip.*(use.column->values)).push_back(value);
    }
    check_row(trip, speed_name, time_name, where);
    const std::size_t row = trip.time_s.size() - 1;
    if (!trip.coolant_temp_c.empty() && !std::isnan(trip.coolant_temp_c[row])) coolant_rows.push_back(row);
  }
  if (trip.size() < 2) throw InputError(source, "", "expected at least two samples");
  settle_coolant(trip, coolant_rows);
  return trip;
}

Trip parse_trip_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return parse_trip_csv(in, source);
}

Trip read_trip_csv(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path, "trip file");
  return parse_trip_csv(in, path.string());
}

}  // namespace lab2road
