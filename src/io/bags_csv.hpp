// Reads the per-phase results of a lab test (bag values) of docs/input_formats.md: a CSV with the
// columns phase,start_s,end_s,co2_gkm, one row per phase, e.g. calibrations/co2mpas_demo_wltp_h.bags.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "trip.hpp"

namespace lab2road {

struct Bag {
  std::string phase;
  double start_s;
  double end_s;
  double co2_gkm;
};

// The bags in time order. Throws InputError naming the file, the line and column, and what was expected:
// a missing column, a cell that is not a finite number, end_s <= start_s, phases out of order or
// overlapping, a repeated phase name, co2_gkm <= 0 or above 1000 g/km (a unit mistake), no rows.
std::vector<Bag> read_bags_csv(const std::filesystem::path& path);
std::vector<Bag> parse_bags_csv(const std::string& text, const std::string& source_name);

// Throws InputError (naming `bags_source` and the phase) when a bag starts before or ends after the
// trip's samples, or when the trip covers no distance in it (a g/km value needs one).
void check_bags_within_trip(const std::vector<Bag>& bags, const Trip& trip, const std::string& bags_source);

}  // namespace lab2road
