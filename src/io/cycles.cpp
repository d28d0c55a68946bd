#include "io/cycles.hpp"

#include <algorithm>
#include <array>
#include <system_error>

#include "io/input_error.hpp"
#include "io/trip_csv.hpp"

namespace lab2road {

namespace {

struct NamedCycle {
  const char* name;
  const char* file;
  std::vector<Phase> phases;
};

// Phase boundaries: WLTC per UNECE GTR 15, NEDC per UNECE R83, UDDS bags per 40 CFR 86.
const std::vector<NamedCycle>& named_cycles() {
  static const std::vector<NamedCycle> cycles{
      {"wltc3b",
       "wltc_class3b.csv",
       {{"low", 0, 589}, {"medium", 589, 1022}, {"high", 1022, 1477}, {"extra_high", 1477, 1800}}},
      {"wltc3a",
       "wltc_class3a.csv",
       {{"low", 0, 589}, {"medium", 589, 1022}, {"high", 1022, 1477}, {"extra_high", 1477, 1800}}},
      {"wltc2",
       "wltc_class2.csv",
       {{"low", 0, 589}, {"medium", 589, 1022}, {"high", 1022, 1477}, {"extra_high", 1477, 1800}}},
      {"wltc1", "wltc_class1.csv", {{"low", 0, 589}, {"medium", 589, 1022}, {"low_2", 1022, 1611}}},
      {"nedc", "nedc.csv", {{"udc", 0, 780}, {"eudc", 780, 1180}}},
      {"udds", "udds.csv", {{"bag1", 0, 505}, {"bag2", 505, 1369}}},
      {"hwfet", "hwfet.csv", {{"hwfet", 0, 765}}},
      {"us06", "us06.csv", {{"us06", 0, 600}}},
      {"sc03", "sc03.csv", {{"sc03", 0, 600}}},
  };
  return cycles;
}

Trip first_seconds(const Trip& trip, double end_s) {
  Trip part;
  part.source = trip.source;
  for (std::size_t i = 0; i < trip.size() && trip.time_s[i] <= end_s; ++i) {
    part.time_s.push_back(trip.time_s[i]);
    part.speed_kmh.push_back(trip.speed_kmh[i]);
  }
  return part;
}

}  // namespace

std::string cycle_names() {
  std::string names;
  for (const auto& cycle : named_cycles()) names += std::string(names.empty() ? "" : ", ") + cycle.name;
  return names + ", ftp75";
}

TestProcedure load_procedure(const std::string& name_or_path, const std::filesystem::path& cycles_dir) {
  TestProcedure procedure;
  procedure.name = name_or_path;
  const auto load_named = [&cycles_dir](const NamedCycle& cycle) {
    const std::filesystem::path path = cycles_dir / cycle.file;
    if (!std::filesystem::exists(path)) {
      throw InputError(path.string(), "",
                       std::string("cycle '") + cycle.name +
                           "' not found; set LAB2ROAD_CYCLES_DIR or --cycles-dir to the directory "
                           "of the cycle CSVs (data/cycles of the sources, share/lab2road/data/cycles of an install)");
    }
    Trip trip = read_trip_csv(path);
    trip.phases = cycle.phases;
    return trip;
  };
  if (name_or_path == "ftp75") {
    // Cold UDDS (bags 1, 2), a 10-minute soak, the hot first 505 s (bag 3).
    const auto& udds = *std::find_if(named_cycles().begin(), named_cycles().end(),
                                     [](const NamedCycle& c) { return std::string(c.name) == "udds"; });
    const Trip cold = load_named(udds);
    Trip hot = first_seconds(cold, 505.0);
    hot.phases = {{"bag3", 0, 505}};
    procedure.segments.push_back({cold, 0.0});
    procedure.segments.push_back({std::move(hot), 600.0});
    procedure.weighting = Weighting::epa_ftp75;
    return procedure;
  }
  for (const auto& cycle : named_cycles()) {
    if (name_or_path == cycle.name) {
      procedure.segments.push_back({load_named(cycle), 0.0});
      procedure.hot_start = name_or_path == "hwfet" || name_or_path == "us06" || name_or_path == "sc03";
      if (name_or_path == "sc03") {
        // 40 CFR 86.161: 95 °F, 100 grains of water per pound of dry air (40 % at 35 °C), A/C on.
        procedure.ambient_c = kSc03Ambient_c;
        procedure.relative_humidity = kSc03RelativeHumidity;
        procedure.air_conditioning = AcMode::on;
      }
      return procedure;
    }
  }
  const std::filesystem::path path(name_or_path);
  if (std::error_code error; !std::filesystem::exists(path, error)) {
    throw InputError(name_or_path, "", "neither a cycle name (" + cycle_names() + ") nor an existing trip CSV file");
  }
  procedure.name = path.stem().string();
  procedure.segments.push_back({read_trip_csv(path), 0.0});
  return procedure;
}

}  // namespace lab2road
