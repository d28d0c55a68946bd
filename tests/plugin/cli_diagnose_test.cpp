// `lab2road diagnose` run as a user runs it, on the real CO2MPAS demo car and the Camry.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../src/diagnosis_hybrid_generator.hpp"  // the hybrid generator's trips, written as a user's files
#include "cli_support.hpp"

namespace lab2road::test {
namespace {

const std::string kDemo = std::string(LAB2ROAD_DATA_DIR) + "/co2mpas_demo/";
const std::string kCamry = std::string(LAB2ROAD_DATA_DIR) + "/real/anl_d3_2018_toyota_camry/";
const std::string kModelH = source_path("calibrations/co2mpas_demo_wltp_h.model.json");
const std::string kWltpL = "--trip " + kDemo + "conventional_wltp_l.csv --trip-bags " +
                           source_path("calibrations/co2mpas_demo_wltp_l.bags.csv");

double cycle_gkm(const std::string& vehicle) {
  const CliRun r = run_cli("cycle --vehicle " + vehicle + " --cycle wltc3b --json", false);
  EXPECT_EQ(r.status, 0) << r.out;
  return nlohmann::json::parse(r.out)["co2_gkm"].get<double>();
}

TEST(Diagnose, TheLighterWltpLCarIsFoundAsLessMassAndTheGapCloses) {
  // The WLTP-H model on the WLTP-L test at the WLTP-H conditions: the L car is 360 kg lighter.
  const auto dir = temp_path("diagnose_demo");
  std::filesystem::remove_all(dir);
  const CliRun r = run_cli("diagnose --model " + kModelH + " " + kWltpL + " --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(report["effect"], "payload_mass") << report["evidence"];
  EXPECT_LT(report["strength"].get<double>(), -200.0);
  const auto& trip = report["trips"][0];
  EXPECT_GT(trip["before_error_pct"].get<double>(), 5.0);
  EXPECT_LT(std::abs(trip["after_error_pct"].get<double>()), 0.3 * trip["before_error_pct"].get<double>());
  EXPECT_EQ(report["candidates"].size(), 8u);  // the catalogue's combustion effects: seven and high_load
  for (const char* key : {"measured_gkm", "before_gkm", "after_gkm", "before_error_pct", "after_error_pct"}) {
    EXPECT_TRUE(trip.contains(key)) << key;
  }
  for (const char* file : {"report.md", "residuals.csv", "model.json", "cumulative_error.png", "candidates.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  // The strength is fitted again in each of the five folds: lighter in every one, and report.md shows the spread.
  const auto& folds = report["candidates"][0]["fold_strengths"];
  ASSERT_EQ(folds.size(), 5u);
  for (const auto& s : folds) EXPECT_LT(s.get<double>(), -100.0);
  EXPECT_NE(read_file(dir / "report.md").find("| strength in the folds |"), std::string::npos);
  // model.json is a model file with the effect: lighter, so less CO2 on any cycle.
  const auto model = nlohmann::json::parse(read_file(dir / "model.json"));
  EXPECT_LT(model["effects"]["payload_mass"].get<double>(), -200.0);
  EXPECT_LT(cycle_gkm((dir / "model.json").string()), cycle_gkm(kModelH));
}

TEST(Diagnose, AtTheTestsOwnConditionsThereIsNothingToName) {
  const auto dir = temp_path("diagnose_demo_conditions");
  const CliRun r = run_cli("diagnose --model " + kModelH + " " + kWltpL +
                           " --mass-kg 1455 --road-load 103.9578375,0.879,0.04175625 --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(report["effect"], "none") << report["evidence"];
  EXPECT_LT(std::abs(report["trips"][0]["before_error_pct"].get<double>()), 1.0);
}

TEST(Diagnose, CalibratesOnTheLabTripWhenGivenASpec) {
  const auto dir = temp_path("diagnose_camry");
  const CliRun r = run_cli("diagnose --vehicle " + source_path("calibrations/camry_2018_xle.vehicle.json") +
                           " --calibration-trip " + kCamry + "61811012_udds_warm.trip.csv --trip " + kCamry +
                           "61811013_hwfet_x2.trip.csv --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto model = nlohmann::json::parse(read_file(dir / "model.json"));
  EXPECT_TRUE(model["format"].get<std::string>().starts_with("lab2road.model"));
  EXPECT_TRUE(model["fitted"].contains("willans"));
  const auto report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_LT(std::abs(report["trips"][0]["before_error_pct"].get<double>()), 3.0);  // the calibration's own goal
}

TEST(Diagnose, ATripWithoutMeasuredCo2IsRefusedNotReportedAsNan) {
  // A trip whose fuel reads 0 throughout: its gap in percent has no base (it would be inf or nan %).
  std::string csv = "time_s,speed_kmh,fuel_gps\n";
  for (int t = 0; t <= 600; ++t) {
    const double speed_kmh = t < 60 ? t * 0.8 : (t < 540 ? 48.0 : (600 - t) * 0.8);
    csv += std::to_string(t) + "," + std::to_string(speed_kmh) + ",0\n";
  }
  const auto trip = temp_file("zero_fuel_trip.csv", csv);
  const auto dir = temp_path("diagnose_zero_fuel");
  std::filesystem::remove_all(dir);
  const CliRun r = run_cli("diagnose --model " + kModelH + " --trip " + trip.string() + " --report " + dir.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(trip.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not a number"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf %"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "report.md"));
}

TEST(Diagnose, BadArgumentsExitTwoAndSayWhy) {
  const std::string out = " --report " + temp_path("diagnose_bad").string();
  const std::string trip = " --trip " + kCamry + "61811013_hwfet_x2.trip.csv";
  CliRun r = run_cli("diagnose --model " + kModelH + " --vehicle x.vehicle.json" + trip + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("either --model"), std::string::npos) << r.out;
  r = run_cli("diagnose --vehicle " + source_path("calibrations/camry_2018_xle.vehicle.json") + trip + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--calibration-trip"), std::string::npos) << r.out;
  // A road trip without any CO2 measurement: nothing to diagnose.
  r = run_cli("diagnose --model " + kModelH + " --trip " + kDemo + "conventional_wltp_l.csv" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no road trip measures"), std::string::npos) << r.out;
}

// An electric car (issue 16): its spec's generic model, road trips measuring the drive battery's voltage
// and current. A trip at −5 °C whose consumers draw 1.5 kW more than the generic car's (a heated seat,
// lights, a fridge box): the battery's energy is compared, the engine's effects are not candidates,
// and the report and model.json run end to end.
TEST(Diagnose, AnElectricCarsTripsAreComparedInBatteryEnergy) {
  const std::string spec = source_path("scenarios/hilly_town/studies/electric_compact.vehicle.json");
  std::string csv = "time_s,speed_kmh,ambient_temp_c,drive_battery_voltage_v,drive_battery_current_a\n";
  for (int t = 0; t <= 1200; ++t) {
    // Three 400-s blocks: a launch to 50 km/h, a cruise, a stop; the power a 1758 kg car asks of its battery.
    const int s = t % 400;
    const double speed_kmh = s < 50 ? s * 1.0 : (s < 350 ? 50.0 : (400 - s) * 1.0);
    const double accel_mps2 = s < 50 ? 1.0 / 3.6 : (s < 350 ? 0.0 : -1.0 / 3.6);
    const double force_n = 115.2 + 0.95 * speed_kmh + 0.0334 * speed_kmh * speed_kmh + 1758.0 * 1.03 * accel_mps2;
    const double wheel_w = speed_kmh > 0.0 ? force_n * speed_kmh / 3.6 : 0.0;
    const double terminal_w = (wheel_w > 0 ? wheel_w / 0.88 : 0.6 * wheel_w) + 2100.0 + 2500.0;  // consumers, heater
    csv += std::to_string(t) + "," + std::to_string(speed_kmh) + ",-5,360," + std::to_string(terminal_w / 360.0) + "\n";
  }
  const auto trip = temp_file("electric_winter_trip.csv", csv);
  const auto dir = temp_path("diagnose_electric");
  std::filesystem::remove_all(dir);
  const CliRun r = run_cli("diagnose --vehicle " + spec + " --trip " + trip.string() + " --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(report["quantity"]["per_km_unit"], "Wh/km");
  const auto& t = report["trips"][0];
  EXPECT_GT(t["measured_gkm"].get<double>(), 100.0) << "Wh/km of a car in winter";
  EXPECT_LT(t["measured_gkm"].get<double>(), 600.0);
  std::set<std::string> candidates;
  for (const auto& c : report["candidates"]) candidates.insert(c["effect"].get<std::string>());
  for (const char* engine_only : {"cold_start", "altitude_engine", "high_load"})
    EXPECT_FALSE(candidates.count(engine_only)) << engine_only;
  for (const char* electric : {"battery_cold", "cabin_heating", "auxiliary_load_constant"})
    EXPECT_TRUE(candidates.count(electric)) << electric;
  for (const char* file : {"report.md", "residuals.csv", "model.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  EXPECT_NE(read_file(dir / "residuals.csv").find("battery_c,motor_load"), std::string::npos);
  // model.json is a model file: `cycle` takes it, the named effect in it.
  const CliRun cycled = run_cli("cycle --vehicle " + (dir / "model.json").string() + " --cycle udds --json", false);
  EXPECT_EQ(cycled.status, 0) << cycled.out;
  // An electric car is not calibrated: a calibration trip is refused, saying so.
  const CliRun refused = run_cli("diagnose --vehicle " + spec + " --calibration-trip " + trip.string() + " --trip " +
                                 trip.string() + " --report " + dir.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.out.find("cannot be calibrated yet"), std::string::npos) << refused.out;
}

// A trip of the hybrid generator as a user's CSV file: the columns a PEMS and a battery logger record
// (a stopped engine's speed as 0: the generator's ±15 rpm of noise goes below it).
std::filesystem::path write_hybrid_trip(const Trip& trip, const std::string& name) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "time_s,speed_kmh,altitude_m,ambient_temp_c,co2_gps,engine_speed_rpm,coolant_temp_c,drive_battery_voltage_v,"
         "drive_battery_current_a\n";
  for (std::size_t k = 0; k < trip.size(); ++k) {
    csv << trip.time_s[k] << ',' << trip.speed_kmh[k] << ',' << trip.altitude_m[k] << ',' << trip.ambient_temp_c[k]
        << ',' << trip.co2_gps[k] << ',' << std::max(0.0, trip.engine_speed_rpm[k]) << ',' << trip.coolant_temp_c[k]
        << ',' << trip.drive_battery_voltage_v[k] << ',' << trip.drive_battery_current_a[k] << '\n';
  }
  return temp_file(name, csv.str());
}

// The generator's Prius-like car as its public spec (diagnosis_hybrid_generator.hpp, prius_like()).
std::filesystem::path write_prius_like_spec() {
  return temp_file("prius_like.vehicle.json", R"({
  "id": "truth_prius_like", "powertrain": "hybrid", "fuel": "gasoline", "category": "passenger",
  "engine": {"capacity_cc": 1798, "rated_power_kw": 72, "rated_speed_rpm": 5200, "peak_torque_nm": 142,
             "idle_speed_rpm": 1000, "stroke_mm": 88.3, "cylinders": 4, "turbo": false},
  "transmission": {"type": "cvt", "final_drive": 3.267, "torque_converter": false},
  "vehicle": {"mass_kg": 1380, "test_mass_kg": 1474, "f0_n": 82, "f1_n_per_kmh": 0.45, "f2_n_per_kmh2": 0.0215,
              "tyre": "195/65 R15", "electric_load_w": 350},
  "battery": {"capacity_kwh": 1.3, "voltage_v": 201.6},
  "motor": {"rated_power_kw": 53},
  "hybrid": {"architecture": "power_split"}
})");
}

// A hybrid (issue 16): calibrated on the generator's lab test (two WLTCs, the battery's voltage and
// current, its bags), asked about five road trips whose consumers draw 1 kW more: the CO2 is compared
// corrected for the charge change and the extra load is the best candidate, at its strength within
// 30 %. In process (Diagnosis.AHybridsHiddenExtraLoadIsNamedAndShrinksTheGap) it is named, explaining
// 50 % of the held-out residual, just the 50 % needed; through the CSV files' rounding that margin is
// not asserted here (docs/diagnosis.md, Hybrids).
TEST(Diagnose, AHybridsExtraLoadIsTheBestCandidateOnGeneratedTrips) {
  const truth::TrueHybridCar car = truth::prius_like();
  const Trip lab = truth::hybrid_lab_test(car, truth::kLabSeed);
  std::ostringstream bags;
  bags << "phase,start_s,end_s,co2_gkm\n";
  bags.precision(10);
  for (const Bag& bag : truth::hybrid_lab_bags(lab))
    bags << bag.phase << ',' << bag.start_s << ',' << bag.end_s << ',' << bag.co2_gkm << '\n';
  std::string trips;
  for (const Trip& trip : truth::hybrid_road_trips(car, {"auxiliary_load_constant", 1.0}, truth::kRoadSeed))
    trips += " --trip " + write_hybrid_trip(trip, trip.source).string();
  const auto dir = temp_path("diagnose_hybrid");
  std::filesystem::remove_all(dir);
  const CliRun r =
      run_cli("diagnose --vehicle " + write_prius_like_spec().string() + " --calibration-trip " +
              write_hybrid_trip(lab, "prius_like_lab.csv").string() + " --bags " +
              temp_file("prius_like_lab.bags.csv", bags.str()).string() + trips + " --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto report = nlohmann::json::parse(read_file(dir / "report.json"));
  EXPECT_EQ(report["quantity"]["name"], "charge-corrected CO2");
  ASSERT_FALSE(report["candidates"].empty()) << report["evidence"];
  EXPECT_EQ(report["candidates"][0]["effect"], "auxiliary_load_constant") << report["evidence"];
  EXPECT_NEAR(report["candidates"][0]["strength"].get<double>(), 1.0, 0.3) << report["evidence"];
  std::set<std::string> candidates;
  for (const auto& c : report["candidates"]) candidates.insert(c["effect"].get<std::string>());
  for (const char* not_offered : {"high_load", "battery_cold", "cabin_heating"})
    EXPECT_FALSE(candidates.count(not_offered)) << not_offered;
  EXPECT_TRUE(candidates.count("cold_start"));
  for (const auto& trip : report["trips"]) {
    EXPECT_LT(trip["k_co2_g_per_wh"].get<double>(), 0.0) << "a trip that drew on the battery burnt less";
    EXPECT_TRUE(trip.contains("measured_battery_wh"));
  }
  // A hybrid's trip without the battery's current: refused, naming the file and the columns.
  std::string csv = read_file(write_hybrid_trip(lab, "prius_like_no_current.csv"));
  csv = csv.substr(0, csv.find(",drive_battery_voltage_v")) + "\n" + "0,0,0,23,0,0,23\n" + "1,0,0,23,0,0,23\n";
  const CliRun refused = run_cli("diagnose --vehicle " + write_prius_like_spec().string() + " --trip " +
                                 temp_file("prius_like_no_current.csv", csv).string() + " --report " + dir.string());
  EXPECT_EQ(refused.status, 2) << refused.out;
  EXPECT_NE(refused.out.find("drive_battery_current_a"), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("prius_like_no_current.csv"), std::string::npos) << refused.out;
}

}  // namespace
}  // namespace lab2road::test
