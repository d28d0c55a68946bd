// Driving cycles by name (wltc3b, …, ftp75) or by path, as test procedures: one or more trips with
// soaks between them and a rule that weights their phases into the result.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "trip.hpp"

namespace lab2road {

enum class Weighting {
  distance,   // total CO2 / total distance
  epa_ftp75,  // 0.43·(bag1 + bag2)/(d1 + d2) + 0.57·(bag3 + bag2)/(d3 + d2)
};

struct ProcedureSegment {
  Trip trip;
  double soak_before_s = 0.0;  // engine off, parked, before this segment
};

struct TestProcedure {
  std::string name;
  std::vector<ProcedureSegment> segments;
  Weighting weighting = Weighting::distance;
  bool hot_start = false;  // the procedure starts with a warm engine (HWFET, US06 follow a warm-up)
};

// The names `load_procedure` knows, for --help and messages.
std::string cycle_names();

// A named cycle from `cycles_dir` (the caller says where: the library has no built-in place; the CLI's
// is plugin/cli/install_paths.hpp), or any trip CSV by path (one segment, its own phases: none).
// Throws InputError for an unknown name or a bad file.
TestProcedure load_procedure(const std::string& name_or_path, const std::filesystem::path& cycles_dir);

}  // namespace lab2road
