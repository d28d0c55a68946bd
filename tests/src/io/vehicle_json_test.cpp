#include "io/vehicle_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "io/vehicle_classes.hpp"
#include "vehicle_model.hpp"

#include "../test_vehicles.hpp"

namespace lab2road {
namespace {

using test::calibration_files;

using nlohmann::json;

const char* const kSource = "car.vehicle.json";

json minimal_json() {
  return json::parse(R"({
    "id": "minimal",
    "fuel": "gasoline",
    "engine": {"capacity_cc": 1598, "rated_power_kw": 85},
    "transmission": {"type": "manual"},
    "vehicle": {"mass_kg": 1300}
  })");
}

// The InputError message for a spec ("" when it parses).
std::string error_of_text(const std::string& text) {
  try {
    parse_vehicle_spec(text, kSource);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}
std::string error_of(const json& spec) { return error_of_text(spec.dump(2)); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(VehicleJson, CalibrationFilesParse) {
  const auto files = calibration_files();
  ASSERT_GE(files.size(), 7u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    VehicleSpecFile spec;
    EXPECT_NO_THROW(spec = read_vehicle_spec(file));
    EXPECT_FALSE(spec.spec.id.empty());
    EXPECT_GT(spec.spec.engine.capacity_cc, 500.0);
    EXPECT_GT(spec.spec.engine.rated_power_kw, 20.0);
    EXPECT_TRUE(spec.spec.vehicle.mass_kg || spec.spec.vehicle.test_mass_kg);
  }
}

TEST(VehicleJson, SharedDataVehicleFileParses) {
  const VehicleSpecFile file =
      read_vehicle_spec(std::string(LAB2ROAD_DATA_DIR) + "/real/anl_d3_2018_toyota_camry/camry_2018_xle.vehicle.json");
  EXPECT_EQ(file.spec.fuel, FuelType::gasoline);
  EXPECT_EQ(file.spec.transmission.type, TransmissionType::automatic);
}

TEST(VehicleJson, CalibrationFileValuesAreRead) {
  const VehicleSpecFile file =
      read_vehicle_spec(std::string(LAB2ROAD_SOURCE_DIR) + "/calibrations/paper_vehicle_1.vehicle.json");
  const VehicleSpec& spec = file.spec;
  EXPECT_EQ(spec.id, "paper_vehicle_1");
  EXPECT_EQ(spec.fuel, FuelType::diesel);
  EXPECT_DOUBLE_EQ(spec.engine.capacity_cc, 1968.0);
  EXPECT_DOUBLE_EQ(spec.engine.rated_power_kw, 103.0);
  EXPECT_EQ(spec.engine.rated_speed_rpm, 4200.0);
  EXPECT_EQ(spec.engine.peak_torque_nm, 320.0);
  EXPECT_EQ(spec.engine.turbo, true);
  EXPECT_EQ(spec.transmission.type, TransmissionType::dct);
  EXPECT_EQ(spec.transmission.gears, 6);
  EXPECT_EQ(spec.vehicle.mass_kg, 1599.0);
  EXPECT_EQ(spec.vehicle.tyre, "205/50 R17");
  EXPECT_EQ(spec.vehicle.driven_axles, DrivenAxles::front);
  EXPECT_FALSE(spec.vehicle.road_load.has_value());
}

TEST(VehicleJson, FullExampleOfTheFormatParses) {
  // The example of the format description.
  const VehicleSpecFile file = parse_vehicle_spec(R"({
    "id": "example_diesel_hatchback",
    "fuel": "diesel",
    "engine": {
      "capacity_cc": 1968, "rated_power_kw": 110, "rated_speed_rpm": 3500,
      "peak_torque_nm": 340, "idle_speed_rpm": 800, "stroke_mm": 95.5,
      "cylinders": 4, "turbo": true
    },
    "transmission": {
      "type": "dct", "gears": 6, "ratios": [3.56, 2.53, 1.68, 1.14, 0.86, 0.69],
      "final_drive": 3.45, "torque_converter": false
    },
    "vehicle": {
      "mass_kg": 1413, "test_mass_kg": 1520, "max_mass_kg": 1880, "driven_axles": "front", "tyre": "225/40 R18",
      "dynamic_radius_mm": 304, "start_stop": true, "max_speed_kmh": 216,
      "f0_n": 110.0, "f1_n_per_kmh": 0.35, "f2_n_per_kmh2": 0.031,
      "cd": 0.29, "frontal_area_m2": 2.2, "n_v_ratio_rpm_per_kmh": 22.1
    }
  })",
                                                  kSource);
  const VehicleSpec& spec = file.spec;
  EXPECT_TRUE(file.warnings.empty());
  EXPECT_EQ(spec.transmission.ratios, (std::vector<double>{3.56, 2.53, 1.68, 1.14, 0.86, 0.69}));
  EXPECT_EQ(spec.transmission.final_drive, 3.45);
  EXPECT_EQ(spec.transmission.torque_converter, false);
  ASSERT_TRUE(spec.vehicle.road_load.has_value());
  EXPECT_DOUBLE_EQ(spec.vehicle.road_load->f0_n, 110.0);
  EXPECT_DOUBLE_EQ(spec.vehicle.road_load->f1_n_per_kmh, 0.35);
  EXPECT_DOUBLE_EQ(spec.vehicle.road_load->f2_n_per_kmh2, 0.031);
  EXPECT_EQ(spec.vehicle.test_mass_kg, 1520.0);
  EXPECT_EQ(spec.vehicle.max_mass_kg, 1880.0);
  EXPECT_EQ(spec.vehicle.dynamic_radius_mm, 304.0);
  EXPECT_EQ(spec.vehicle.start_stop, true);
  EXPECT_EQ(spec.vehicle.n_v_ratio_rpm_per_kmh, 22.1);
  EXPECT_EQ(spec.engine.stroke_mm, 95.5);
  EXPECT_EQ(spec.engine.cylinders, 4);
  EXPECT_EQ(spec.engine.idle_speed_rpm, 800.0);
}

TEST(VehicleJson, MinimalSpecLeavesOptionalValuesEmpty) {
  const VehicleSpecFile file = parse_vehicle_spec(minimal_json().dump(), kSource);
  EXPECT_TRUE(file.warnings.empty());
  EXPECT_FALSE(file.spec.engine.rated_speed_rpm.has_value());
  EXPECT_FALSE(file.spec.engine.turbo.has_value());
  EXPECT_FALSE(file.spec.transmission.gears.has_value());
  EXPECT_TRUE(file.spec.transmission.ratios.empty());
  EXPECT_FALSE(file.spec.vehicle.test_mass_kg.has_value());
  EXPECT_FALSE(file.spec.vehicle.road_load.has_value());
}

TEST(VehicleJson, TestMassAloneIsEnough) {
  json spec = minimal_json();
  spec["vehicle"] = {{"test_mass_kg", 1450}};
  EXPECT_EQ(error_of(spec), "");
}

TEST(VehicleJson, MissingRequiredKeyIsNamed) {
  json spec = minimal_json();
  spec["engine"].erase("capacity_cc");
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "engine.capacity_cc")) << message;
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "missing")) << message;
}

TEST(VehicleJson, EveryRequiredKeyIsChecked) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> required{
      {{"id"}, "id"},
      {{"fuel"}, "fuel"},
      {{"engine"}, "engine"},
      {{"engine", "rated_power_kw"}, "engine.rated_power_kw"},
      {{"transmission"}, "transmission"},
      {{"transmission", "type"}, "transmission.type"},
      {{"vehicle"}, "vehicle"},
      {{"vehicle", "mass_kg"}, "vehicle.mass_kg"},
  };
  for (const auto& [path, key] : required) {
    json spec = minimal_json();
    if (path.size() == 1) {
      spec.erase(path[0]);
    } else {
      spec[path[0]].erase(path[1]);
    }
    const std::string message = error_of(spec);
    EXPECT_TRUE(contains(message, "'" + key + "'")) << key << ": " << message;
  }
}

TEST(VehicleJson, WrongTypeIsReported) {
  json spec = minimal_json();
  spec["engine"]["capacity_cc"] = "1598";
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "engine.capacity_cc")) << message;
  EXPECT_TRUE(contains(message, "expected a number")) << message;

  json flag = minimal_json();
  flag["vehicle"]["start_stop"] = "yes";
  EXPECT_TRUE(contains(error_of(flag), "vehicle.start_stop"));
  json section = minimal_json();
  section["engine"] = 1598;
  EXPECT_TRUE(contains(error_of(section), "expected an object"));
  json count = minimal_json();
  count["engine"]["cylinders"] = 4.5;
  EXPECT_TRUE(contains(error_of(count), "expected an integer"));
}

TEST(VehicleJson, UnknownFuelListsTheAllowedValues) {
  json spec = minimal_json();
  spec["fuel"] = "petrol";
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "petrol")) << message;
  EXPECT_TRUE(contains(message, "gasoline")) << message;
  EXPECT_TRUE(contains(message, "diesel")) << message;
}

TEST(VehicleJsonPowertrain, ConventionalByDefaultAndByName) {
  EXPECT_EQ(parse_vehicle_spec(minimal_json().dump(), kSource).spec.powertrain, Powertrain::conventional);
  json spec = minimal_json();
  spec["powertrain"] = "conventional";
  EXPECT_EQ(parse_vehicle_spec(spec.dump(), kSource).spec.powertrain, Powertrain::conventional);
}

// An electric spec: no fuel, engine or gearbox of its own; the vehicle section as for any spec.
json electric_json() {
  return json::parse(R"({"id": "ev", "powertrain": "electric", "category": "delivery", "vehicle": {"mass_kg": 2100}})");
}

TEST(VehicleJsonPowertrain, AnElectricSpecBurnsNoFuel) {
  const VehicleSpecFile file = parse_vehicle_spec(electric_json().dump(), kSource);
  EXPECT_EQ(file.spec.powertrain, Powertrain::electric);
  EXPECT_EQ(file.spec.category, VehicleCategory::delivery);
  EXPECT_TRUE(file.warnings.empty()) << file.warnings.front();
  EXPECT_DOUBLE_EQ(*file.spec.vehicle.mass_kg, 2100.0);
  // Its model keeps a state for the batch (the class's stand-in engine) and emits nothing, even
  // climbing hard at full speed.
  const VehicleParams params = generic_calibration(file.spec).params;
  EXPECT_EQ(params.powertrain, Powertrain::electric);
  VehicleState state = initial_state(params, 20.0);
  for (int t = 0; t < 60; ++t) {
    const StepOutput out = step(params, state, {20.0, 1.0, 6.0, 0.0, 20.0}, 1.0);
    EXPECT_EQ(out.co2_gps, 0.0) << t;
    EXPECT_EQ(out.fuel_gps, 0.0) << t;
  }
  // The same spec conventional does burn fuel there: the zero is the powertrain's.
  const VehicleParams burning = generic_calibration(generic_class_spec(VehicleCategory::delivery)).params;
  VehicleState burning_state = initial_state(burning, 20.0);
  EXPECT_GT(step(burning, burning_state, {20.0, 1.0, 6.0, 0.0, 20.0}, 1.0).co2_gps, 1.0);
}

TEST(VehicleJsonPowertrain, AnUnknownPowertrainNamesTheKeyAndTheAllowedValues) {
  json spec = minimal_json();
  spec["powertrain"] = "hydrogen";
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "key 'powertrain'")) << message;
  EXPECT_TRUE(contains(message, "hydrogen")) << message;
  for (const char* name : kPowertrainNames) EXPECT_TRUE(contains(message, name)) << message;
  spec["powertrain"] = 1;
  EXPECT_TRUE(contains(error_of(spec), "key 'powertrain'")) << error_of(spec);
}

TEST(VehicleJsonPowertrain, CombustionKeysInAnElectricSpecAreErrors) {
  for (const char* key : {"fuel", "engine", "transmission"}) {
    json spec = electric_json();
    spec[key] = minimal_json()[key];
    const std::string message = error_of(spec);
    EXPECT_TRUE(contains(message, std::string("key '") + key + "'")) << message;
    EXPECT_TRUE(contains(message, "electric")) << message;
  }
  json no_vehicle = electric_json();
  no_vehicle.erase("vehicle");
  EXPECT_TRUE(contains(error_of(no_vehicle), "vehicle")) << "the vehicle section stays required";
}

TEST(VehicleJsonPowertrain, AnElectricSpecsBatteryMotorAndChargerAreRead) {
  json spec = electric_json();
  spec["battery"] = {{"capacity_kwh", 65.0},   {"chemistry", "lfp"},        {"voltage_v", 350.0},
                     {"resistance_ohm", 0.09}, {"max_discharge_kw", 160.0}, {"max_charge_kw", 70.0}};
  spec["motor"] = {
      {"rated_power_kw", 150.0}, {"peak_torque_nm", 360.0}, {"max_speed_rpm", 8800.0}, {"reduction_ratio", 7.05}};
  spec["charger"] = {{"efficiency", 0.9}, {"power_kw", 11.0}};
  const VehicleSpecFile file = parse_vehicle_spec(spec.dump(), kSource);
  EXPECT_TRUE(file.warnings.empty()) << file.warnings.front();
  EXPECT_EQ(*file.spec.battery.capacity_kwh, 65.0);
  EXPECT_EQ(*file.spec.battery.chemistry, BatteryChemistry::lfp);
  EXPECT_EQ(*file.spec.battery.resistance_ohm, 0.09);
  EXPECT_EQ(*file.spec.motor.reduction_ratio, 7.05);
  EXPECT_EQ(*file.spec.charger.power_kw, 11.0);
  // And they reach the model.
  const VehicleParams params = generic_calibration(file.spec).params;
  EXPECT_EQ(params.electric_drive.battery.capacity_kwh, 65.0);
  EXPECT_EQ(params.electric_drive.battery.max_charge_kw, 70.0);
  EXPECT_EQ(params.electric_drive.machine.peak_torque_nm, 360.0);
  EXPECT_EQ(params.electric_drive.charger.efficiency, 0.9);
}

// motor_count: an integer 1–4, in an electric spec only (a hybrid's machines are its architecture's).
TEST(VehicleJsonPowertrain, AnElectricSpecsMotorCountIsReadAndChecked) {
  json spec = electric_json();
  spec["motor"] = {{"motor_count", 2}};
  const VehicleSpecFile file = parse_vehicle_spec(spec.dump(), kSource);
  EXPECT_EQ(*file.spec.motor.motor_count, 2);
  EXPECT_EQ(generic_calibration(file.spec).params.electric_drive.machine.machine_count, 2);
  for (const json& bad : {json(0), json(5), json(1.5)}) {
    spec["motor"] = {{"motor_count", bad}};
    const std::string message = error_of(spec);
    EXPECT_TRUE(contains(message, "motor.motor_count")) << message;
    EXPECT_TRUE(contains(message, "integer")) << message;
  }
  json hybrid = minimal_json();
  hybrid["powertrain"] = "hybrid";
  hybrid["motor"] = {{"motor_count", 2}};
  const std::string message = error_of(hybrid);
  EXPECT_TRUE(contains(message, "motor.motor_count")) << message;
  EXPECT_TRUE(contains(message, "electric")) << message;
}

TEST(VehicleJsonPowertrain, AnElectricSpecsCabinHeatingIsReadAndChecked) {
  json spec = electric_json();
  EXPECT_EQ(
      generic_calibration(parse_vehicle_spec(spec.dump(), kSource).spec).params.electric_drive.cabin_climate.heating,
      CabinHeating::resistive);
  spec["climate"] = {{"heating", "heat_pump"}};
  const VehicleSpecFile file = parse_vehicle_spec(spec.dump(), kSource);
  EXPECT_EQ(*file.spec.climate.heating, CabinHeating::heat_pump);
  EXPECT_EQ(generic_calibration(file.spec).params.electric_drive.cabin_climate.heating, CabinHeating::heat_pump);
  spec["climate"] = {{"heating", "seat_heaters"}};
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "climate.heating")) << message;
  EXPECT_TRUE(contains(message, "resistive, heat_pump")) << message;
}

TEST(VehicleJsonPowertrain, ElectricKeysOutOfRangeNameTheKeyAndTheUnit) {
  const std::pair<const char*, const char*> cases[] = {{"battery", "capacity_kwh"},
                                                       {"battery", "voltage_v"},
                                                       {"motor", "rated_power_kw"},
                                                       {"motor", "reduction_ratio"},
                                                       {"charger", "efficiency"}};
  for (const auto& [section, key] : cases) {
    json spec = electric_json();
    spec[section] = {{key, 60000.0}};  // Wh for kWh, W for kW, percent for a fraction: all out of range
    const std::string message = error_of(spec);
    EXPECT_TRUE(contains(message, std::string(section) + "." + key)) << message;
    EXPECT_TRUE(contains(message, "expected")) << message;
  }
  json chemistry = electric_json();
  chemistry["battery"] = {{"chemistry", "lead_acid"}};
  EXPECT_TRUE(contains(error_of(chemistry), "nmc, nca, lfp")) << error_of(chemistry);
}

TEST(VehicleJsonPowertrain, ElectricSectionsInACombustionSpecAreErrors) {
  for (const char* key : {"battery", "motor", "charger", "climate"}) {
    json spec = minimal_json();
    spec[key] = json::object();
    const std::string message = error_of(spec);
    EXPECT_TRUE(contains(message, std::string("key '") + key + "'")) << message;
    EXPECT_TRUE(contains(message, "electric")) << message;
  }
  // And an alternator or start-stop in an electric one could not take effect either.
  for (const char* key : {"alternator_nominal_power_kw", "start_stop", "battery_capacity_ah"}) {
    json spec = electric_json();
    const std::string name = key;
    spec["vehicle"][key] = name == "start_stop" ? json(true) : json(name == "battery_capacity_ah" ? 60.0 : 2.0);
    const std::string message = error_of(spec);
    EXPECT_TRUE(contains(message, std::string("vehicle.") + key)) << message;
  }
}

TEST(VehicleJson, UnknownGearboxTypeListsTheAllowedValues) {
  json spec = minimal_json();
  spec["transmission"]["type"] = "sequential";
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "transmission.type")) << message;
  for (const char* type : {"manual", "automatic", "dct"}) EXPECT_TRUE(contains(message, type)) << message;
}

TEST(VehicleJson, NegativeMassIsRejected) {
  json spec = minimal_json();
  spec["vehicle"]["mass_kg"] = -1300;
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "vehicle.mass_kg")) << message;
  EXPECT_TRUE(contains(message, "kg")) << message;
}

TEST(VehicleJson, UnreadableTyreCodeIsNamed) {
  json spec = minimal_json();
  spec["vehicle"]["tyre"] = "big wheels";
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "vehicle.tyre")) << message;
  EXPECT_TRUE(contains(message, "225/40 R18")) << message;
}

TEST(VehicleJson, CapacityInLitresIsRejectedAskingForCubicCentimetres) {
  json spec = minimal_json();
  spec["engine"]["capacity_cc"] = 1.6;
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "engine.capacity_cc")) << message;
  EXPECT_TRUE(contains(message, "cm³")) << message;
  EXPECT_TRUE(contains(message, "litres")) << message;
}

TEST(VehicleJson, OutOfRangeValuesAreRejected) {
  const std::vector<std::pair<std::string, json>> cases{
      {"rated_power_kw", 0}, {"rated_speed_rpm", 200}, {"idle_speed_rpm", 3000}, {"stroke_mm", 8.5}};
  for (const auto& [key, value] : cases) {
    json spec = minimal_json();
    spec["engine"][key] = value;
    EXPECT_TRUE(contains(error_of(spec), "engine." + key)) << key;
  }
  json f2 = minimal_json();
  f2["vehicle"].update({{"f0_n", 120}, {"f1_n_per_kmh", 0.5}, {"f2_n_per_kmh2", 0.4}});
  EXPECT_TRUE(contains(error_of(f2), "12.96")) << "F2 in N/(m/s)² is spotted";
}

TEST(VehicleJson, IdleAboveRatedSpeedIsRejected) {
  json spec = minimal_json();
  spec["engine"]["rated_speed_rpm"] = 1200;
  spec["engine"]["idle_speed_rpm"] = 1300;
  EXPECT_TRUE(contains(error_of(spec), "engine.idle_speed_rpm"));
}

TEST(VehicleJson, PartialRoadLoadIsRejected) {
  json spec = minimal_json();
  spec["vehicle"]["f0_n"] = 120.0;
  spec["vehicle"]["f2_n_per_kmh2"] = 0.03;
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "vehicle.f1_n_per_kmh")) << message;
  EXPECT_TRUE(contains(message, "f0_n")) << message;
}

TEST(VehicleJson, RatiosMustDecreaseAndMatchTheGearCount) {
  json rising = minimal_json();
  rising["transmission"]["ratios"] = {3.5, 2.0, 2.4, 1.0};
  EXPECT_TRUE(contains(error_of(rising), "transmission.ratios[2]"));
  json mismatch = minimal_json();
  mismatch["transmission"]["gears"] = 6;
  mismatch["transmission"]["ratios"] = {3.5, 2.0, 1.4, 1.0, 0.8};
  EXPECT_TRUE(contains(error_of(mismatch), "transmission.ratios"));
  json empty = minimal_json();
  empty["transmission"]["ratios"] = json::array();
  EXPECT_TRUE(contains(error_of(empty), "transmission.ratios"));
}

TEST(VehicleJson, TestMassFarBelowRunningOrderMassIsRejected) {
  json spec = minimal_json();
  spec["vehicle"]["test_mass_kg"] = 1000;
  EXPECT_TRUE(contains(error_of(spec), "vehicle.test_mass_kg"));
}

TEST(VehicleJson, JsonSyntaxErrorNamesTheLine) {
  const std::string text =
      "{\n"
      "  \"id\": \"broken\",\n"
      "  \"fuel\": \"gasoline\"\n"
      "  \"engine\": {\"capacity_cc\": 1598, \"rated_power_kw\": 85}\n"
      "}\n";
  const std::string message = error_of_text(text);
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "line 4")) << message;
  EXPECT_TRUE(contains(message, "JSON")) << message;
}

TEST(VehicleJson, TopLevelMustBeAnObject) { EXPECT_TRUE(contains(error_of_text("[1, 2]"), "object")); }

TEST(VehicleJson, UnknownKeysAreWarningsNotErrors) {
  json spec = minimal_json();
  spec["engine"]["horsepower"] = 115;
  spec["vehicle"]["colour"] = "red";
  VehicleSpecFile file;
  ASSERT_NO_THROW(file = parse_vehicle_spec(spec.dump(), kSource));
  ASSERT_EQ(file.warnings.size(), 2u);
  const std::string all = file.warnings[0] + "\n" + file.warnings[1];
  EXPECT_TRUE(contains(all, "engine.horsepower")) << all;
  EXPECT_TRUE(contains(all, "vehicle.colour")) << all;
  EXPECT_DOUBLE_EQ(file.spec.engine.capacity_cc, 1598.0);
}

TEST(VehicleJson, MissingFileIsAnInputErrorNamingThePath) {
  const std::string path = "/nonexistent/dir/car.vehicle.json";
  try {
    read_vehicle_spec(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_TRUE(contains(error.what(), path)) << error.what();
  }
}

TEST(VehicleJson, LoadVehicleCompletesTheModel) {
  const LoadedVehicle vehicle =
      load_vehicle(std::string(LAB2ROAD_SOURCE_DIR) + "/calibrations/paper_vehicle_1.vehicle.json");
  EXPECT_EQ(vehicle.params.id, "paper_vehicle_1");
  EXPECT_EQ(vehicle.params.gearbox.gear_count, 6);
  EXPECT_GT(vehicle.params.road_load.mass_kg, 1599.0);
  EXPECT_FALSE(vehicle.derived.empty());
}

}  // namespace
}  // namespace lab2road

namespace lab2road {
namespace {

TEST(VehicleJsonRanges, GearRatiosAndFinalDriveMustBeACars) {
  json ratios = minimal_json();
  ratios["transmission"]["ratios"] = {24.0, 23.0, 22.0};  // inside the old 0.2..25
  const std::string message = error_of(ratios);
  EXPECT_TRUE(contains(message, "key 'transmission.ratios[0]'")) << message;
  EXPECT_TRUE(contains(message, "between 0.3 and 7, got number 24")) << message;
  json spread = minimal_json();
  spread["transmission"]["ratios"] = {6.5, 3.0, 1.0, 0.5};  // 13 times
  EXPECT_TRUE(contains(error_of(spread), "spreads more than 12 times")) << error_of(spread);
  json drive = minimal_json();
  drive["transmission"]["final_drive"] = 0.5;
  EXPECT_TRUE(contains(error_of(drive), "key 'transmission.final_drive'")) << error_of(drive);
  json camry = minimal_json();  // a real 8-speed: 8.4 times
  camry["transmission"]["ratios"] = {5.519, 3.184, 2.050, 1.492, 1.235, 1.000, 0.801, 0.659};
  camry["transmission"]["final_drive"] = 2.80;
  EXPECT_EQ(error_of(camry), "");
}

TEST(VehicleJsonRanges, ARoadLoadMustStayAResistance) {
  json spec = minimal_json();
  spec["vehicle"]["f0_n"] = 100.0;
  spec["vehicle"]["f1_n_per_kmh"] = -9.0;
  spec["vehicle"]["f2_n_per_kmh2"] = 0.03;  // minimum at 150 km/h: 100 - 9·150 + 0.03·150² = -575 N
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "key 'vehicle.f1_n_per_kmh'")) << message;
  EXPECT_TRUE(contains(message, "is -575 N at 150 km/h")) << message;
  // A real negative f1 (EPA 2022's lowest, -2.04 N/(km/h), with its car's f0 and a small f2) is fine.
  spec["vehicle"]["f1_n_per_kmh"] = -2.04;
  spec["vehicle"]["f2_n_per_kmh2"] = 0.0196;
  EXPECT_EQ(error_of(spec), "");
}

TEST(VehicleJsonRanges, TheFuzzersNumberOverflowIsAnInputError) {
  // libFuzzer's finding (fuzz_vehicle_json): a ratio of 1e492 made nlohmann throw out_of_range out of
  // parse_vehicle_spec; now kept in the target's corpus.
  const std::string path =
      std::string(LAB2ROAD_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_vehicle_json/number_overflow_1e492.json";
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty()) << path;
  try {
    parse_vehicle_spec(text.str(), "found.vehicle.json");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_TRUE(contains(error.what(), "found.vehicle.json: line ")) << error.what();
  }
}

TEST(VehicleJsonRanges, JsonErrorsNameTheFile) {
  EXPECT_TRUE(contains(error_of_text("{\"id\": 1e400}"), "car.vehicle.json: line 1"))
      << error_of_text("{\"id\": 1e400}");
  const std::string deep = std::string(100000, '{');
  EXPECT_TRUE(contains(error_of_text(deep), "car.vehicle.json: line 1, column 65: JSON nested deeper than 64 levels"));
  json listed = minimal_json();
  listed["engine"]["capacity_cc"] = json::array();
  for (int i = 0; i < 50000; ++i) listed["engine"]["capacity_cc"].push_back(i);
  const std::string message = error_of(listed);
  EXPECT_TRUE(contains(message, "got array of 50000 values")) << message.substr(0, 200);
  EXPECT_LT(message.size(), 200u);
}

}  // namespace
}  // namespace lab2road

namespace lab2road {
namespace {

TEST(VehicleJsonRanges, AHugeIntegerIsSaidAsWrittenNotWrapped) {
  json spec = minimal_json();
  spec["engine"]["cylinders"] = 18446744073709551615ULL;
  const std::string message = error_of(spec);
  EXPECT_TRUE(contains(message, "key 'engine.cylinders'")) << message;
  EXPECT_TRUE(contains(message, "between 1 and 16, got 18446744073709551615")) << message;
}

}  // namespace
}  // namespace lab2road

namespace lab2road {
namespace {

// A hybrid: the combustion car's sections with the drive battery, motor and "hybrid" ones.
json hybrid_json() {
  json spec = minimal_json();
  spec["powertrain"] = "hybrid";
  spec["transmission"] = {{"type", "dct"}, {"gears", 6}};
  spec["battery"] = {{"capacity_kwh", 1.56}, {"resistance_ohm", 0.3}};
  spec["motor"] = {{"rated_power_kw", 32}};
  spec["hybrid"] = {{"architecture", "parallel"},
                    {"motor_position", "P2"},
                    {"equivalence_factor", 2.4},
                    {"min_soc", 0.3},
                    {"max_soc", 0.8},
                    {"target_soc", 0.55}};
  return spec;
}

TEST(VehicleJsonHybrid, AHybridSpecReadsItsSections) {
  const VehicleSpecFile file = parse_vehicle_spec(hybrid_json().dump(), kSource);
  EXPECT_TRUE(file.warnings.empty()) << file.warnings.front();
  EXPECT_EQ(file.spec.powertrain, Powertrain::hybrid);
  EXPECT_EQ(file.spec.hybrid.architecture, HybridArchitecture::parallel);
  EXPECT_EQ(file.spec.hybrid.motor_position, MotorPosition::p2);
  EXPECT_DOUBLE_EQ(*file.spec.hybrid.equivalence_factor, 2.4);
  const VehicleParams params = generic_calibration(file.spec).params;
  EXPECT_DOUBLE_EQ(params.hybrid.battery.min_soc, 0.3);
  EXPECT_DOUBLE_EQ(params.hybrid.ecms.target_soc, 0.55);
  json plugin = hybrid_json();
  plugin["powertrain"] = "plugin_hybrid";
  plugin["charger"] = {{"efficiency", 0.9}};
  EXPECT_EQ(parse_vehicle_spec(plugin.dump(), kSource).spec.powertrain, Powertrain::plugin_hybrid);
}

// Each key that could not take effect, or is out of its range, is an error naming it.
TEST(VehicleJsonHybrid, KeysThatCannotTakeEffectAreErrors) {
  const auto error_with = [](const std::function<void(json&)>& change) {
    json spec = hybrid_json();
    change(spec);
    return error_of(spec);
  };
  EXPECT_TRUE(contains(error_with([](json& s) { s["charger"] = json::object(); }), "key 'charger'"));
  EXPECT_TRUE(contains(error_with([](json& s) { s["hybrid"]["architecture"] = "power_split"; }),
                       "key 'hybrid.motor_position'"));
  EXPECT_TRUE(
      contains(error_with([](json& s) { s["hybrid"]["generator_power_kw"] = 40; }), "key 'hybrid.generator_power_kw'"));
  EXPECT_TRUE(contains(error_with([](json& s) { s["hybrid"]["motor_position"] = "P5"; }), "P0, P1, P2, P3, P4"));
  EXPECT_TRUE(contains(error_with([](json& s) { s["hybrid"]["target_soc"] = 60; }), "percent"));
  EXPECT_TRUE(contains(error_with([](json& s) { s["hybrid"]["target_soc"] = 0.9; }), "key 'hybrid.target_soc'"));
  EXPECT_TRUE(contains(error_with([](json& s) { s["transmission"]["torque_converter"] = true; }),
                       "key 'transmission.torque_converter'"));
  EXPECT_TRUE(contains(error_with([](json& s) { s["vehicle"]["start_stop"] = true; }), "key 'vehicle.start_stop'"));
  json conventional = minimal_json();
  conventional["hybrid"] = json::object();
  EXPECT_TRUE(contains(error_of(conventional), "key 'hybrid'")) << error_of(conventional);
}

}  // namespace
}  // namespace lab2road
