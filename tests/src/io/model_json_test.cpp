// The calibrated model file: written, read back into the same model; bad files name the key.
#include "io/model_json.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <fstream>

#include "../test_vehicles.hpp"
#include "generic_calibration.hpp"
#include "io/input_error.hpp"
#include "io/vehicle_json.hpp"

namespace lab2road {
namespace {

using nlohmann::json;

CalibrationResult some_calibration(const VehicleParams& generic) {
  CalibrationResult result;
  CalibratedValues& v = result.values;
  WillansParams w = generic.willans;
  w.a *= 1.05;
  w.l *= 0.9;
  v.willans = w;
  v.idle_speed_rpm = 780.0;
  GearStrategy gears;
  gears.ratios = {3.8, 2.0, 1.3, 0.95, 0.75};
  gears.upshift_speed_mps = {4.0, 7.0, 10.0, 14.0, 1e9};
  gears.downshift_speed_mps = {0.0, 3.0, 6.0, 9.0, 12.0};
  gears.shift_load_gain = 0.3;
  v.gears = gears;
  ThermalParams t = generic.thermal;
  t.thermostat_c = 91.0;
  v.thermal = t;
  v.electric_load_w = 250.0;
  v.start_stop = StartStopFit{true, 45.0, 60.0};
  v.trace_acceleration_smoothing = 0.5;
  v.converter_stall_speed_rpm = 1700.0;
  v.converter_standstill_torque_nm = 3.5;
  result.params = generic;
  apply_calibration(v, result.params);
  result.fitted.push_back({"willans", "a, l", "co2_gps of x.csv", "a ..."});
  result.not_fitted.push_back({"electrics", "no currents measured"});
  result.quality.push_back({"x.csv", "co2_gps", "g/s", 0.2, 0.4});
  return result;
}

std::filesystem::path write_model(const std::string& name, const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("lab2road_model_json_" + std::to_string(::getpid()) + name);
  std::ofstream(path) << text;
  return path;
}

TEST(ModelJson, RoundTripsTheFittedValues) {
  const std::string spec_file = test::source_file("calibrations/paper_vehicle_4.vehicle.json");
  const LoadedVehicle generic = load_vehicle(spec_file);
  std::ifstream in(spec_file);
  const json spec = json::parse(in);
  const CalibrationResult calibration = some_calibration(generic.params);
  const std::string text =
      calibrated_model_json(spec, spec_file, calibration, {{"trip", "x.csv", fnv1a64_hex("abc"), 3}}, "9.9.9");
  const json document = json::parse(text);
  EXPECT_TRUE(is_model_document(document));
  EXPECT_EQ(document["program"], "lab2road 9.9.9");
  EXPECT_EQ(document["data"][0]["fnv1a64"].get<std::string>().size(), 16u);
  EXPECT_EQ(document["not_fitted"][0]["component"], "electrics");

  const LoadedVehicle loaded = load_vehicle(write_model("roundtrip.model.json", text));
  const VehicleParams& p = loaded.params;
  const VehicleParams& expected = calibration.params;
  EXPECT_DOUBLE_EQ(p.willans.a, expected.willans.a);
  EXPECT_DOUBLE_EQ(p.willans.l, expected.willans.l);
  EXPECT_DOUBLE_EQ(p.engine.idle_speed_rpm, 780.0);
  EXPECT_EQ(p.gearbox.gear_count, 5);
  EXPECT_DOUBLE_EQ(p.gearbox.ratios[0], 3.8);
  EXPECT_NEAR(p.gearbox.upshift_speed_mps[1], 7.0, 1e-9);
  EXPECT_GT(p.gearbox.upshift_speed_mps[4], 1e8);  // none from top gear
  EXPECT_TRUE(p.gearbox.shift_by_speed_table);
  EXPECT_DOUBLE_EQ(p.gearbox.shift_load_gain, 0.3);
  EXPECT_DOUBLE_EQ(p.thermal.thermostat_c, 91.0);
  EXPECT_DOUBLE_EQ(p.electrics.electric_load_w, 250.0);
  EXPECT_TRUE(p.electrics.start_stop);
  EXPECT_DOUBLE_EQ(p.electrics.start_stop_activation_s, 45.0);
  EXPECT_DOUBLE_EQ(p.trace_acceleration_smoothing, 0.5);
  EXPECT_DOUBLE_EQ(p.drivetrain.converter_stall_speed_rpm, 1700.0);
  EXPECT_DOUBLE_EQ(p.drivetrain.converter_standstill_torque_nm, 3.5);
  // Everything not fitted is the spec's generic model.
  EXPECT_DOUBLE_EQ(p.road_load.f0_n, generic.params.road_load.f0_n);
  EXPECT_DOUBLE_EQ(p.road_load.mass_kg, generic.params.road_load.mass_kg);
  ASSERT_FALSE(loaded.derived.empty());
  EXPECT_NE(loaded.derived.front().find("calibrated willans"), std::string::npos);
}

TEST(ModelJson, TheManualRuleRoundTrips) {
  const std::string spec_file = test::source_file("calibrations/paper_vehicle_4.vehicle.json");
  const LoadedVehicle generic = load_vehicle(spec_file);
  std::ifstream in(spec_file);
  CalibrationResult calibration = some_calibration(generic.params);
  calibration.values.gears->manual_min_drive_share = 0.17;
  const std::string text = calibrated_model_json(json::parse(in), spec_file, calibration, {}, "1");
  const VehicleParams p = load_vehicle(write_model("manual.model.json", text)).params;
  EXPECT_FALSE(p.gearbox.shift_by_speed_table);
  EXPECT_DOUBLE_EQ(p.gearbox.manual_min_drive_share, 0.17);
}

TEST(ModelJson, BadFittedValuesNameTheKey) {
  const std::string spec_file = test::source_file("calibrations/paper_vehicle_4.vehicle.json");
  std::ifstream in(spec_file);
  json document = json::parse(
      calibrated_model_json(json::parse(in), spec_file, some_calibration(load_vehicle(spec_file).params), {}, "1"));
  const auto expect_error = [&](json doc, const std::string& key) {
    const auto path = write_model("bad.model.json", doc.dump());
    try {
      load_vehicle(path);
      FAIL() << "expected an error for " << key;
    } catch (const InputError& error) {
      const std::string what = error.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
  };
  json nan_a = document;
  nan_a["fitted"]["willans"]["a"] = "0.4";
  expect_error(nan_a, "fitted.willans.a");
  json unknown = document;
  unknown["fitted"]["turbo_lag"] = 1.0;
  expect_error(unknown, "fitted.turbo_lag");
  json short_table = document;
  short_table["fitted"]["gears"]["upshift_speed_kmh"] = json::array({10.0});
  expect_error(short_table, "fitted.gears.upshift_speed_kmh");
  json no_spec = document;
  no_spec.erase("spec");
  expect_error(no_spec, "spec");
  json bad_spec = document;
  bad_spec["spec"]["engine"]["capacity_cc"] = 1.4;  // litres
  expect_error(bad_spec, "engine.capacity_cc");
}

// A hybrid's model file: its spec's hybrid sections come back with the spec, its fitted ECMS price,
// battery resistance and motor loss scale with the fitted values, each range-checked.
TEST(ModelJson, AHybridsFittedValuesRoundTrip) {
  const json spec = json::parse(R"({"id": "prius", "powertrain": "hybrid", "fuel": "gasoline",
      "engine": {"capacity_cc": 1798, "rated_power_kw": 72}, "transmission": {"type": "cvt"},
      "vehicle": {"test_mass_kg": 1590}, "battery": {"capacity_kwh": 1.3}, "hybrid": {"target_soc": 0.55}})");
  const LoadedVehicle generic = {
      generic_calibration(parse_vehicle_spec(spec.dump(), "prius.json").spec).params, {}, {}};
  CalibrationResult calibration;
  // The target SOC not fitted: the spec's stays. The voltage fitted: the pack's charge in Ah stays.
  calibration.values.hybrid = HybridFit{.equivalence_factor = 2.9,
                                        .battery_resistance_ohm = 0.35,
                                        .motor_loss_scale = 1.2,
                                        .target_soc = std::nullopt,
                                        .penalty_gain = 2.0,
                                        .battery_nominal_voltage_v = 210.0,
                                        .engine_load_bmep_bar = 6.5,
                                        .warmup_engine_on_until_s = 90.0,
                                        .warmup_load_until_s = 36.0,
                                        .warmup_load_bmep_bar = 0.4};
  calibration.params = generic.params;
  apply_calibration(calibration.values, calibration.params);
  const std::string text = calibrated_model_json(spec, "prius.json", calibration, {}, "1");
  const auto path = write_model("hybrid.model.json", text);
  const VehicleParams p = load_vehicle(path).params;
  EXPECT_EQ(p.powertrain, Powertrain::hybrid);
  EXPECT_DOUBLE_EQ(p.hybrid.ecms.target_soc, 0.55);
  EXPECT_DOUBLE_EQ(p.hybrid.ecms.equivalence_factor, 2.9);
  EXPECT_DOUBLE_EQ(p.hybrid.battery.resistance_ohm, 0.35);
  EXPECT_DOUBLE_EQ(p.hybrid.motor.loss_scale, 1.2);
  EXPECT_DOUBLE_EQ(p.hybrid.ecms.penalty_gain, 2.0);
  EXPECT_DOUBLE_EQ(p.hybrid.battery.nominal_voltage_v, 210.0);
  EXPECT_DOUBLE_EQ(p.hybrid.engine_load_bmep_bar, 6.5);
  EXPECT_DOUBLE_EQ(p.hybrid.warmup_engine_on_until_s, 90.0);
  EXPECT_DOUBLE_EQ(p.hybrid.warmup_load_until_s, 36.0);
  EXPECT_DOUBLE_EQ(p.hybrid.warmup_load_bmep_bar, 0.4);
  EXPECT_NEAR(p.hybrid.battery.capacity_kwh / p.hybrid.battery.nominal_voltage_v,
              generic.params.hybrid.battery.capacity_kwh / generic.params.hybrid.battery.nominal_voltage_v, 1e-12);
  EXPECT_FALSE(json::parse(text)["fitted"]["hybrid"].contains("target_soc"));
  json bad = json::parse(text);
  bad["fitted"]["hybrid"]["battery_resistance_ohm"] = 350.0;  // milliohms
  const auto bad_path = write_model("bad_hybrid.model.json", bad.dump());
  try {
    load_vehicle(bad_path);
    FAIL() << "expected an error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("fitted.hybrid.battery_resistance_ohm"), std::string::npos)
        << error.what();
  }
}

TEST(ModelJson, TheHighLoadExtraRoundTripsAndIsChecked) {
  const std::string spec_file = test::source_file("calibrations/paper_vehicle_4.vehicle.json");
  const LoadedVehicle generic = load_vehicle(spec_file);
  std::ifstream in(spec_file);
  const json spec = json::parse(in);
  CalibrationResult calibration = some_calibration(generic.params);
  HighLoadParams high_load = generic.params.high_load;
  high_load.transient_max = 0.21;
  high_load.turbo_lag_s = 3.0;
  calibration.values.high_load = high_load;
  const std::string text = calibrated_model_json(spec, spec_file, calibration, {}, "1");
  const VehicleParams p = load_vehicle(write_model("high_load.model.json", text)).params;
  EXPECT_DOUBLE_EQ(p.high_load.transient_max, 0.21);
  EXPECT_DOUBLE_EQ(p.high_load.turbo_lag_s, 3.0);
  EXPECT_DOUBLE_EQ(p.high_load.knock_max, generic.params.high_load.knock_max);
  // An onset of 1 would divide by zero in the ramp: out of range, naming the key.
  json document = json::parse(text);
  document["fitted"]["high_load"]["knock_onset_load"] = 1.0;
  const auto path = write_model("bad_high_load.model.json", document.dump());
  try {
    load_vehicle(path);
    FAIL() << "expected an error for fitted.high_load.knock_onset_load";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("fitted.high_load.knock_onset_load"), std::string::npos) << error.what();
  }
}

TEST(ModelJson, HashChangesWithTheContent) {
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");  // the FNV-1a offset basis
  EXPECT_NE(fnv1a64_hex("time_s,speed_kmh\n0,0\n"), fnv1a64_hex("time_s,speed_kmh\n0,1\n"));
}

}  // namespace
}  // namespace lab2road
