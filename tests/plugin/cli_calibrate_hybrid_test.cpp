// `lab2road calibrate` on the CO2MPAS hybrid demo car (its WLTP-H test with the drive battery's voltage
// and current), as a user runs it: the model it writes, `cycle` on that model, and the errors for a
// trip without the drive battery's current and for a plug-in hybrid started charge-depleting.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

using lab2road::test::CliRun;
using lab2road::test::contains;
using lab2road::test::read_file;
using lab2road::test::temp_path;
using nlohmann::json;
namespace fs = std::filesystem;

CliRun run(const std::string& arguments, bool with_stderr = true) {
  return lab2road::test::run_cli(arguments, with_stderr);
}

std::string calibration(const std::string& file) { return lab2road::test::calibration_path(file); }
std::string data(const std::string& relative) { return lab2road::test::data_path(relative); }

const std::string kSpec = calibration("co2mpas_hybrid_wltp_h.vehicle.json");
const std::string kBags = calibration("co2mpas_hybrid_wltp_h.bags.csv");
const std::string kTrip = data("co2mpas_demo/hybrid_wltp_h.csv");

// The bags file's phases: name and g/km.
std::vector<std::pair<std::string, double>> bag_values() {
  std::vector<std::pair<std::string, double>> bags;
  std::istringstream in(read_file(kBags));
  std::string line;
  std::getline(in, line);  // header: phase,start_s,end_s,co2_gkm
  while (std::getline(in, line)) {
    const std::string phase = line.substr(0, line.find(','));
    bags.emplace_back(phase, std::stod(line.substr(line.rfind(',') + 1)));
  }
  return bags;
}

TEST(CalibrateHybrid, WritesAModelWhoseCycleReproducesTheDemosPhases) {
  const fs::path out = temp_path("hybrid_demo.model.json");
  fs::remove(out);
  const CliRun r =
      run("calibrate --vehicle " + kSpec + " --trip " + kTrip + " --bags " + kBags + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json model = json::parse(read_file(out));
  const json& hybrid = model.at("fitted").at("hybrid");
  for (const char* key : {"equivalence_factor", "target_soc", "motor_loss_scale", "engine_load_bmep_bar",
                          "warmup_engine_on_until_s", "warmup_load_until_s", "warmup_load_bmep_bar"}) {
    EXPECT_TRUE(hybrid.contains(key)) << key << " in " << hybrid.dump(2);
  }
  // The conventional fits a hybrid does not have yet are said, with their reasons.
  std::vector<std::string> refused;
  for (const json& n : model.at("not_fitted")) refused.push_back(n.at("component").get<std::string>());
  EXPECT_NE(std::find(refused.begin(), refused.end(), "thermal"), refused.end()) << model.at("not_fitted").dump(2);
  // The battery's and the 12 V load's fits (from the demo's DC/DC current) are kept only where they
  // lower the test's error (src/calibration/hybrid_guard.hpp): in the model, or refused.
  const auto in_refused = [&refused](const char* c) {
    return std::find(refused.begin(), refused.end(), c) != refused.end();
  };
  EXPECT_TRUE(hybrid.contains("battery_resistance_ohm") || in_refused("battery")) << model.dump(2);
  EXPECT_TRUE(model.at("fitted").contains("electric_load_w") || in_refused("electrics")) << model.dump(2);

  // `cycle` on the written model drives the WLTC's own trace (the dyno followed it within 2 km/h), from
  // the lab's 23 °C, its battery from the spec's 52.5 %. The goal, each phase within 2 %, is NOT
  // MET (docs/validation.md): on the WLTC's trace the phases are within 15 % of the bags (reached, each
  // fit kept only where it lowers the test's error: the low phase +8.9 %, the medium −11.7 %, the high
  // +12.8 %; the energy management's engine starts move with the trace), the test's CO2 within 4 %
  // (reached: +2.9 %; +3.7 % before that rule, +2.2 % before the held engine load).
  const CliRun c = run("cycle --vehicle " + out.string() + " --cycle wltc3b --json", false);
  ASSERT_EQ(c.status, 0) << c.out;
  const json cycle = json::parse(c.out);
  const auto bags = bag_values();
  ASSERT_EQ(cycle.at("phases").size(), bags.size()) << cycle.dump(2);
  for (std::size_t b = 0; b < bags.size(); ++b) {
    const json& phase = cycle.at("phases")[b];
    EXPECT_EQ(phase.at("name"), bags[b].first);
    EXPECT_NEAR(phase.at("co2_gkm").get<double>(), bags[b].second, 0.15 * bags[b].second) << bags[b].first;
  }
  // The bags' distance-weighted mean, with the WLTC's phase distances.
  double co2_g = 0.0, km = 0.0;
  for (std::size_t b = 0; b < bags.size(); ++b) {
    const double d = cycle.at("phases")[b].at("distance_km").get<double>();
    co2_g += bags[b].second * d;
    km += d;
  }
  EXPECT_NEAR(cycle.at("co2_gkm").get<double>(), co2_g / km, 0.04 * co2_g / km);
}

TEST(CalibrateHybrid, ATripWithoutTheDriveBatterysCurrentNamesTheFileAndTheColumn) {
  // The demo's trip without its drive_battery_currents_A column.
  std::istringstream in(read_file(kTrip));
  const fs::path trip = temp_path("hybrid_no_current.csv");
  std::ofstream file(trip);
  std::string line;
  std::size_t drop = std::string::npos;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (drop == std::string::npos) {
      drop =
          static_cast<std::size_t>(std::find(cells.begin(), cells.end(), "drive_battery_currents_A") - cells.begin());
      ASSERT_LT(drop, cells.size());
    }
    std::string kept;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i != drop) kept += (kept.empty() ? "" : ",") + cells[i];
    }
    file << kept << "\n";
  }
  file.close();
  const fs::path out = temp_path("hybrid_no_current.model.json");
  fs::remove(out);
  const CliRun r =
      run("calibrate --vehicle " + kSpec + " --trip " + trip.string() + " --bags " + kBags + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, trip.string())) << r.out;
  EXPECT_TRUE(contains(r.out, "drive_battery_current_a")) << r.out;
  EXPECT_TRUE(contains(r.out, "drive_battery_currents_A")) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// A plug-in is calibrated on a charge-sustaining test only (tests/src/calibration/hybrid_demo_test.cpp,
// its demo from 20 %): one started full is charge-depleting, refused with the reason.
TEST(CalibrateHybrid, APlugInStartedChargeDepletingIsRefusedWithTheReason) {
  json spec = json::parse(read_file(kSpec));
  spec["powertrain"] = "plugin_hybrid";
  spec["battery"]["capacity_kwh"] = 6.6;  // the plug-in demo's 30 Ah at 220 V
  spec["hybrid"]["initial_soc"] = 0.9;
  const fs::path spec_path = temp_path("plugin_demo.vehicle.json");
  std::ofstream(spec_path) << spec.dump(2);
  const fs::path out = temp_path("plugin_demo.model.json");
  fs::remove(out);
  const CliRun r = run("calibrate --vehicle " + spec_path.string() + " --trip " +
                       data("co2mpas_demo/plugin_wltp_h.csv") + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "refused")) << r.out;
  EXPECT_TRUE(contains(r.out, "charge-depleting")) << r.out;
  EXPECT_TRUE(contains(r.out, "hybrid.initial_soc 0.90")) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// Options a hybrid's calibration cannot honour are errors before anything is read or fitted.
TEST(CalibrateHybrid, AnOptionItCannotHonourIsAnError) {
  const fs::path out = temp_path("hybrid_refused_option.model.json");
  fs::remove(out);
  const std::string base =
      "calibrate --vehicle " + kSpec + " --trip " + kTrip + " --bags " + kBags + " --out " + out.string();
  const CliRun shift = run(base + " --max-time-shift-s 5");
  EXPECT_EQ(shift.status, 2) << shift.out;
  EXPECT_TRUE(contains(shift.out, "--max-time-shift-s")) << shift.out;
  const CliRun shape = run(base + " --willans-shape extended");
  EXPECT_EQ(shape.status, 2) << shape.out;
  EXPECT_TRUE(contains(shape.out, "--willans-shape extended")) << shape.out;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
