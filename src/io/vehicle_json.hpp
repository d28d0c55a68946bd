// Reads the vehicle-spec JSON (`*.vehicle.json`, docs/input_formats.md) into a VehicleSpec, and
// loads a vehicle model from a file the user names.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "generic_calibration.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

struct VehicleSpecFile {
  VehicleSpec spec;
  std::vector<std::string> warnings;  // unknown keys: kept going, but named
};

// Throws InputError naming the file and the key (or line, for JSON syntax) and what was expected.
VehicleSpecFile read_vehicle_spec(const std::filesystem::path& path);
VehicleSpecFile parse_vehicle_spec(const std::string& text, const std::string& source_name);

struct LoadedVehicle {
  VehicleParams params;
  std::vector<std::string> derived;  // what the generic calibration supplied
  std::vector<std::string> warnings;
};

// A vehicle model from a vehicle spec, completed by the generic calibration.
LoadedVehicle load_vehicle(const std::filesystem::path& path);

}  // namespace lab2road
