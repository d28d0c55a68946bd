// What a user knows about a car from public sources: the vehicle-spec JSON as a typed struct.
// Optional fields are filled by the generic calibration (generic_calibration.hpp).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "battery.hpp"
#include "cabin_climate.hpp"
#include "enum_names.hpp"
#include "fuel.hpp"
#include "gearbox.hpp"
#include "hybrid_drive.hpp"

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

// The kind of road vehicle a spec describes, named as SUMO's vClasses: it sets the ranges the spec
// reader accepts (a 40 t truck's mass is a unit mistake for a car) and is the class a run counts the
// vehicle under (docs/sumo.md). delivery: a van (N1); trailer: a tractor with semitrailer.
enum class VehicleCategory { passenger, delivery, bus, coach, truck, trailer, motorcycle, moped };

// The names, in the enum's order: the spec's "category" and the class a run reports a vehicle under.
inline constexpr std::array<const char*, 8> kCategoryNames{"passenger", "delivery", "bus",        "coach",
                                                           "truck",     "trailer",  "motorcycle", "moped"};

inline std::string_view to_string(VehicleCategory category) { return enum_name(kCategoryNames, category); }

inline std::optional<VehicleCategory> category_from_name(std::string_view name) {
  return enum_from_name<VehicleCategory>(kCategoryNames, name);
}

// What drives the vehicle: a combustion engine ("conventional", the default), an electric motor
// ("electric": no tailpipe CO2, no fuel), or both: "hybrid" (charge-sustaining, its battery charged
// only by its engine and brakes) and "plugin_hybrid" (charged at the wall: charge-depleting, then
// charge-sustaining). Parsed in one place (src/io/vehicle_json.cpp).
enum class Powertrain { conventional, electric, hybrid, plugin_hybrid };

// The names, in the enum's order: the spec's "powertrain".
inline constexpr std::array<const char*, 4> kPowertrainNames{"conventional", "electric", "hybrid", "plugin_hybrid"};

// Whether a powertrain has both an engine and a drive battery (hybrid_step.hpp steps it).
inline bool is_hybrid(Powertrain powertrain) {
  return powertrain == Powertrain::hybrid || powertrain == Powertrain::plugin_hybrid;
}

inline std::string_view to_string(Powertrain powertrain) { return enum_name(kPowertrainNames, powertrain); }

inline std::optional<Powertrain> powertrain_from_name(std::string_view name) {
  return enum_from_name<Powertrain>(kPowertrainNames, name);
}

struct BodySpec {
  std::optional<double> mass_kg;  // in running order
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
  // Loads the car defaults do not describe: a bus's HVAC, doors and compressor at the crank, a
  // motorcycle's small electrics.
  std::optional<double> auxiliary_power_kw;
  std::optional<double> electric_load_w;
};

// An electric car's drive battery, traction motor and charger, as its maker or the EPA list gives
// them; every key optional (docs/formats.md: the generic value when missing).
struct BatterySpec {
  std::optional<double> capacity_kwh;  // usable
  std::optional<BatteryChemistry> chemistry;
  std::optional<double> voltage_v;  // nominal
  std::optional<double> resistance_ohm;
  std::optional<double> max_discharge_kw;
  std::optional<double> max_charge_kw;
};

struct MotorSpec {
  std::optional<double> rated_power_kw;  // peak
  std::optional<double> peak_torque_nm;
  std::optional<double> max_speed_rpm;
  std::optional<double> reduction_ratio;  // motor over wheel speed (the EPA list's axle ratio)
  std::optional<int> motor_count;         // electric only: machines sharing the rated power (one per driven axle)
};

// A hybrid's own keys (the section "hybrid"): its architecture, where its motor sits, the energy
// management's parameters and the engine's start cost; every key optional (docs/formats.md).
struct HybridSpec {
  std::optional<HybridArchitecture> architecture;
  std::optional<MotorPosition> motor_position;  // parallel only
  std::optional<double> motor_ratio;
  std::optional<double> generator_power_kw;  // MG1, power split only
  std::optional<double> equivalence_factor;
  std::optional<double> target_soc, min_soc, max_soc;
  std::optional<double> engine_start_fuel_g;
  std::optional<double> min_engine_on_s;
  std::optional<double> initial_soc;
};

struct ChargerSpec {
  std::optional<double> efficiency;  // fraction, socket to battery terminals
  std::optional<double> power_kw;
};

// An electric car's cabin climate (the section "climate").
struct ClimateSpec {
  std::optional<CabinHeating> heating;  // resistive (PTC) or heat_pump
};

struct VehicleSpec {
  std::string id;
  VehicleCategory category = VehicleCategory::passenger;
  Powertrain powertrain = Powertrain::conventional;
  FuelType fuel = FuelType::gasoline;  // electric: the class's generic (its stand-in engine's)
  EngineSpec engine;                   // electric: the class's generic stand-in, never burning fuel
  TransmissionSpec transmission;
  BodySpec vehicle;
  BatterySpec battery;  // electric and hybrids only
  MotorSpec motor;
  ChargerSpec charger;  // electric and plug-in hybrids
  ClimateSpec climate;  // electric only
  HybridSpec hybrid;    // hybrids only
};

}  // namespace lab2road
