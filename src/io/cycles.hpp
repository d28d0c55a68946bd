// Driving cycles by name (wltc3b, …, ftp75) or by path, as test procedures: one or more trips with
// soaks between them and a rule that weights their phases into the result.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "air_conditioning.hpp"
#include "trip.hpp"

namespace lab2road {

enum class Weighting {
  distance,   // total CO2 / total distance
  epa_ftp75,  // 0.43·(bag1 + bag2)/(d1 + d2) + 0.57·(bag3 + bag2)/(d3 + d2)
};

// The SC03 (A/C) test cell: 35 °C and 100 grains of water per pound of dry air, about 40 % at 35 °C.
inline constexpr double kSc03Ambient_c = 35.0;
inline constexpr double kSc03RelativeHumidity = 0.40;

struct ProcedureSegment {
  Trip trip;
  double soak_before_s = 0.0;  // engine off, parked, before this segment
};

struct TestProcedure {
  std::string name;
  std::vector<ProcedureSegment> segments;
  Weighting weighting = Weighting::distance;
  bool hot_start = false;  // the procedure starts with a warm engine (HWFET, US06 follow a warm-up)
  // The test cell a procedure prescribes (SC03: 35 °C, 40 % humidity, A/C on at full cooling); none: the
  // trip's or the run's own. SimulationOptions override them.
  std::optional<double> ambient_c;
  std::optional<double> relative_humidity;
  std::optional<AcMode> air_conditioning;
};

// The names `load_procedure` knows, for --help and messages.
std::string cycle_names();

// A named cycle from `cycles_dir` (the caller says where: the library has no built-in place; the CLI's
// is plugin/cli/install_paths.hpp), or any trip CSV by path (one segment, its own phases: none).
// Throws InputError for an unknown name or a bad file.
TestProcedure load_procedure(const std::string& name_or_path, const std::filesystem::path& cycles_dir);

}  // namespace lab2road
