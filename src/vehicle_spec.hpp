// What a user knows about a car from public sources: the vehicle-spec JSON as a typed struct.
// Optional fields are filled by the generic calibration (generic_calibration.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fuel.hpp"
#include "gearbox.hpp"

namespace lab2road {

struct EngineSpec {
  double capacity_cc = 0.0;
  double rated_power_kw = 0.0;
  std::optional<double> rated_speed_rpm;
  std::optional<double> peak_torque_nm;
  std::optional<double> idle_speed_rpm;
  std::optional<double> stroke_mm;
  std::optional<int> cylinders;
  std::optional<bool> turbo;
};

struct TransmissionSpec {
  TransmissionType type = TransmissionType::manual;
  std::optional<int> gears;
  std::vector<double> ratios;
  std::optional<double> final_drive;
  std::optional<bool> torque_converter;
};

enum class DrivenAxles { front, rear, awd };

struct RoadLoadSpec {
  double f0_n, f1_n_per_kmh, f2_n_per_kmh2;
};

struct BodySpec {
  std::optional<double> mass_kg;       // in running order
  std::optional<double> test_mass_kg;
  std::optional<double> max_mass_kg;
  std::optional<DrivenAxles> driven_axles;
  std::optional<std::string> tyre;
  std::optional<std::string> body;
  std::optional<double> dynamic_radius_mm;
  std::optional<bool> start_stop;
  std::optional<double> max_speed_kmh;
  std::optional<RoadLoadSpec> road_load;
  std::optional<double> cd;
  std::optional<double> frontal_area_m2;
  std::optional<double> n_v_ratio_rpm_per_kmh;
  std::optional<double> alternator_nominal_power_kw;
  std::optional<double> battery_capacity_ah;
  std::optional<double> battery_voltage_v;
};

struct VehicleSpec {
  std::string id;
  FuelType fuel = FuelType::gasoline;
  EngineSpec engine;
  TransmissionSpec transmission;
  BodySpec vehicle;
};

}  // namespace lab2road
