// Vehicles and cycles the tests share: built from specifications (as a user would), never from the
// model's output.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "generic_calibration.hpp"
#include "io/cycles.hpp"
#include "io/vehicle_json.hpp"

namespace lab2road::test {

inline std::string shared_data(const std::string& relative) { return std::string(LAB2ROAD_DATA_DIR) + "/" + relative; }
inline std::string source_file(const std::string& relative) {
  return std::string(LAB2ROAD_SOURCE_DIR) + "/" + relative;
}

// Every passenger-car spec in calibrations/, sorted. The generic class specs (generic_<vClass>: vans,
// buses, trucks, two-wheelers) are not cars: tests/src/io/vehicle_classes_test.cpp holds them to their
// classes' bounds.
inline std::vector<std::filesystem::path> calibration_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(source_file("calibrations"))) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".vehicle.json") && !name.starts_with("generic_")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A compact electric car as a user gives it (the EPA list's 2022 Bolt: road load, test mass, motor
// and reduction; the rest generic).
inline VehicleSpec electric_compact_spec() {
  VehicleSpec spec;
  spec.id = "bolt";
  spec.powertrain = Powertrain::electric;
  spec.vehicle.test_mass_kg = 1757.7;
  spec.vehicle.road_load = RoadLoadSpec{135.7, 0.042, 0.0369};
  spec.motor.rated_power_kw = 149.0;
  spec.motor.reduction_ratio = 7.05;
  return spec;
}

inline TestProcedure cycle(const std::string& name) { return load_procedure(name, shared_data("cycles")); }

inline VehicleParams calibration(const std::string& file) {
  return load_vehicle(source_file("calibrations/" + file)).params;
}

// The reference car: a 1.4 L gasoline of 1300 kg, 5-speed manual, nothing else known.
inline VehicleSpec small_gasoline_spec() {
  VehicleSpec spec;
  spec.id = "gasoline_1.4_1300kg";
  spec.fuel = FuelType::gasoline;
  spec.engine.capacity_cc = 1398;
  spec.engine.rated_power_kw = 74;
  spec.transmission.type = TransmissionType::manual;
  spec.transmission.gears = 5;
  spec.vehicle.test_mass_kg = 1300;
  spec.vehicle.tyre = "195/65 R15";
  return spec;
}

inline VehicleParams small_gasoline() { return generic_calibration(small_gasoline_spec()).params; }

}  // namespace lab2road::test
