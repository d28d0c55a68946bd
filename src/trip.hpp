// A trip: time series of speed and, where measured, the other signals of the trip format. Optional
// signals are empty vectors when the column is absent, and NaN where a sample was not measured.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lab2road {

struct Phase {
  std::string name;
  double start_s;
  double end_s;
};

struct Trip {
  std::string source;  // file name, for messages and reports
  std::vector<double> time_s;
  std::vector<double> speed_kmh;
  std::vector<double> altitude_m;
  std::vector<double> grade_pct;
  std::vector<double> ambient_temp_c;
  std::vector<double> engine_speed_rpm;
  std::vector<double> coolant_temp_c;  // a measured trace; a start-only value goes to start_coolant_c
  std::vector<double> gear;
  std::vector<double> co2_gps;
  std::vector<double> fuel_gps;
  std::vector<double> fuel_ccps;
  std::vector<double> alternator_current_a;
  std::vector<double> battery_current_a;
  // An electrified car's drive battery at its terminals: voltage, and current (positive discharging,
  // as battery_current_a): their product is the power the diagnosis compares (drive_battery_kw()).
  std::vector<double> drive_battery_voltage_v;
  std::vector<double> drive_battery_current_a;
  // A hybrid's DC/DC converter, the drive battery to the 12 V side: its output current there, delivering
  // negative as alternator_current_a (the 12 V consumers' load is battery_current_a - dcdc_current_a).
  std::vector<double> dcdc_current_a;
  std::optional<double> start_coolant_c;
  std::vector<Phase> phases;          // empty: the whole trip is one phase
  std::vector<std::string> warnings;  // e.g. implausible accelerations, with their lines

  std::size_t size() const { return time_s.size(); }
};

// Implausible for a passenger car; reported, then used as given.
inline constexpr double kImplausibleAccel_mps2 = 6.0;

}  // namespace lab2road
