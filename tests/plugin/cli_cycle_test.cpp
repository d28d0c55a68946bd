// `lab2road cycle` as a user runs it: the real executable, real files, exit codes and messages.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

using lab2road::test::CliRun;
using lab2road::test::temp_file;

CliRun run(const std::string& arguments, bool with_stderr = true) {
  return lab2road::test::run_cli(arguments, with_stderr);
}

std::string calibration(const std::string& file) { return std::string(LAB2ROAD_SOURCE_DIR) + "/calibrations/" + file; }

const std::string kVehicle = calibration("paper_vehicle_4.vehicle.json");

TEST(CliCycle, JsonHasTheDocumentedFields) {
  const CliRun r = run("cycle --vehicle " + kVehicle + " --cycle wltc3b --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  for (const char* key : {"co2_gkm", "fuel_l_per_100km", "distance_km", "phases"})
    EXPECT_TRUE(json.contains(key)) << key;
  ASSERT_EQ(json["phases"].size(), 4u);
  EXPECT_EQ(json["phases"][0]["name"], "low");
  EXPECT_TRUE(json["phases"][0].contains("co2_gkm"));
  EXPECT_NEAR(json["distance_km"].get<double>(), 23.27, 0.05);
  // CO2 and fuel agree through the fuel's constants: 3.17 g CO2 per g gasoline at 745 g/L.
  const double co2_from_fuel_gkm = json["fuel_l_per_100km"].get<double>() / 100.0 * 745.0 * 3.17;
  EXPECT_NEAR(co2_from_fuel_gkm / json["co2_gkm"].get<double>(), 1.0, 1e-6);
}

TEST(CliCycle, EveryNamedCycleRuns) {
  for (const char* name : {"wltc3b", "wltc3a", "wltc2", "wltc1", "nedc", "udds", "hwfet", "us06", "ftp75"}) {
    const CliRun r = run("cycle --vehicle " + kVehicle + " --cycle " + name + " --json", false);
    ASSERT_EQ(r.status, 0) << name << ": " << r.out;
    EXPECT_GT(nlohmann::json::parse(r.out)["co2_gkm"].get<double>(), 50.0) << name;
  }
}

TEST(CliCycle, ReadsATripByPathAndWritesTheTimeseries) {
  const std::string trip = std::string(LAB2ROAD_DATA_DIR) + "/real/anl_d3_2018_toyota_camry/61811013_hwfet_x2.trip.csv";
  const auto timeseries = std::filesystem::temp_directory_path() / "lab2road_cli_test_timeseries.csv";
  std::filesystem::remove(timeseries);
  const CliRun r = run("cycle --vehicle " + calibration("camry_2018_xle.vehicle.json") + " --cycle " + trip +
                           " --timeseries " + timeseries.string() + " --json",
                       false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["start_coolant_c"].get<double>(), 88.0);  // the trip's first-row start temperature
  std::ifstream in(timeseries);
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("co2_gps"), std::string::npos);
  EXPECT_NE(header.find("engine_speed_rpm"), std::string::npos);
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 1574u);  // one row per sample interval of the 1575-sample trip
}

TEST(CliCycle, OptionsChangeTheResultTheExpectedWay) {
  const auto gkm = [](const std::string& extra) {
    const CliRun r = run("cycle --vehicle " + kVehicle + " --cycle wltc3b --json " + extra, false);
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out)["co2_gkm"].get<double>();
  };
  const double base = gkm("");
  EXPECT_GT(gkm("--effect payload_mass=200"), base);
  EXPECT_GT(gkm("--ambient-c -7"), base);
  EXPECT_LT(gkm("--start-coolant-c 85"), base);
  EXPECT_NEAR(gkm("--step-s 0.1") / base, 1.0, 0.01);
}

TEST(CliCycle, TheAcAndHumidityOptionsSetTheTestCell) {
  const auto run_json = [](const std::string& extra) {
    const CliRun r = run("cycle --vehicle " + kVehicle + " --json " + extra, false);
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out);
  };
  // SC03 runs its own cell (35 °C, A/C on); --ac off takes the compressor away, humidity adds to it.
  const double sc03 = run_json("--cycle sc03")["co2_gkm"].get<double>();
  EXPECT_EQ(run_json("--cycle sc03")["ambient_c"].get<double>(), 35.0);
  EXPECT_LT(run_json("--cycle sc03 --ac off")["co2_gkm"].get<double>(), sc03);
  EXPECT_GT(run_json("--cycle sc03 --humidity-pct 80")["co2_gkm"].get<double>(), sc03);
  // Any cycle: off by default, automatic turns it on in the heat only.
  const double hot = run_json("--cycle udds --ambient-c 35")["co2_gkm"].get<double>();
  EXPECT_GT(run_json("--cycle udds --ambient-c 35 --ac automatic")["co2_gkm"].get<double>(), hot);
  EXPECT_EQ(run_json("--cycle udds --ac automatic")["co2_gkm"].get<double>(),
            run_json("--cycle udds")["co2_gkm"].get<double>());
  // Bad values name the option and what was expected.
  const CliRun bad_mode = run("cycle --vehicle " + kVehicle + " --cycle udds --ac max");
  EXPECT_EQ(bad_mode.status, 2);
  EXPECT_NE(bad_mode.out.find("--ac: unknown mode 'max'; expected one of: off, automatic, on"), std::string::npos)
      << bad_mode.out;
  const CliRun bad_humidity = run("cycle --vehicle " + kVehicle + " --cycle udds --humidity-pct 140");
  EXPECT_EQ(bad_humidity.status, 2);
  EXPECT_NE(bad_humidity.out.find("--humidity-pct"), std::string::npos) << bad_humidity.out;
  // What cannot take effect on the mode the cycle runs with is refused, as run refuses it: a humidity
  // with the A/C off (the UDDS's default), the stand-in beside the A/C (SC03's own).
  const CliRun humidity_no_ac = run("cycle --vehicle " + kVehicle + " --cycle udds --humidity-pct 80");
  EXPECT_EQ(humidity_no_ac.status, 2);
  EXPECT_NE(humidity_no_ac.out.find("--humidity-pct: takes effect only through the A/C"), std::string::npos)
      << humidity_no_ac.out;
  const CliRun twice = run("cycle --vehicle " + kVehicle + " --cycle sc03 --effect auxiliary_load_ambient=0.1");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.out.find("count the compressor twice"), std::string::npos) << twice.out;
  EXPECT_EQ(run("cycle --vehicle " + kVehicle + " --cycle sc03 --ac off --effect auxiliary_load_ambient=0.1").status,
            0);
}

TEST(CliCycle, HelpListsTheOptions) {
  const CliRun r = run("cycle --help");
  EXPECT_EQ(r.status, 0);
  for (const char* option :
       {"--vehicle", "--cycle", "--ambient-c", "--start-coolant-c", "--timeseries", "--json", "--effect"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
  EXPECT_EQ(run("--help").status, 0);
}

TEST(CliCycle, BadInputFailsWithAMessageNamingTheProblem) {
  const struct {
    std::string arguments, expected;
  } cases[] = {
      {"cycle --cycle wltc3b", "--vehicle"},
      {"cycle --vehicle /nonexistent.vehicle.json --cycle wltc3b", "/nonexistent.vehicle.json"},
      {"cycle --vehicle " + kVehicle + " --cycle wltc9", "wltc9"},
      {"cycle --vehicle " + kVehicle + " --cycle wltc3b --effect bogus=1", "payload_mass"},
      {"cycle --vehicle " + kVehicle + " --cycle wltc3b --step-s -1", "--step-s"},
      {"frobnicate", "unknown subcommand"},
      {"cycle --vehicle " +
           temp_file("no_capacity.vehicle.json",
                     R"({"id":"x","fuel":"gasoline","engine":{"rated_power_kw":70},
                                          "transmission":{"type":"manual"},"vehicle":{"mass_kg":1200}})")
               .string() +
           " --cycle wltc3b",
       "engine.capacity_cc"},
      {"cycle --vehicle " + kVehicle + " --cycle " +
           temp_file("backwards.trip.csv", "time_s,speed_kmh\n0,0\n1,5\n1,6\n").string(),
       "line 4"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.arguments << "\n" << r.out;
  }
}

TEST(CliCycle, ImplausibleAccelerationIsReported) {
  const auto trip = temp_file("jumpy.trip.csv", "time_s,speed_kmh\n0,0\n1,0\n2,30\n3,30\n4,0\n");
  const CliRun r = run("cycle --vehicle " + kVehicle + " --cycle " + trip.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("line 4: acceleration"), std::string::npos) << r.out;
}

TEST(CliCycle, AnElectricSpecDrivesTheCycleWithoutTailpipeCo2) {
  const auto spec = temp_file("cycle_ev.vehicle.json",
                              R"({"id": "city_ev", "powertrain": "electric", "vehicle": {"mass_kg": 1700}})");
  const CliRun r = run("cycle --vehicle " + spec.string() + " --cycle wltc3b --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_GT(json["distance_km"].get<double>(), 20.0) << "it drives the whole cycle";
  EXPECT_EQ(json["co2_gkm"].get<double>(), 0.0);
  EXPECT_EQ(json["fuel_l_per_100km"].get<double>(), 0.0);
  const CliRun text = run("cycle --vehicle " + spec.string() + " --cycle wltc3b", false);
  EXPECT_NE(text.out.find("electric"), std::string::npos) << "not the stand-in's gasoline engine: " << text.out;
  EXPECT_NE(text.out.find("wall_wh_per_km"), std::string::npos) << text.out;
}

TEST(CliCycle, AnElectricCarReportsItsEnergyAndStateOfCharge) {
  const auto spec = temp_file("cycle_ev_energy.vehicle.json",
                              R"({"id": "ev", "powertrain": "electric", "vehicle": {"test_mass_kg": 1800},
                                  "battery": {"capacity_kwh": 60}, "motor": {"rated_power_kw": 150}})");
  const auto series = std::filesystem::temp_directory_path() / "cycle_ev_energy.csv";
  const CliRun r =
      run("cycle --vehicle " + spec.string() + " --cycle ftp75 --json --timeseries " + series.string(), false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  const double battery_wh = json["battery_wh"].get<double>(), wall_wh = json["wall_wh"].get<double>();
  EXPECT_GT(battery_wh, 0.0);
  EXPECT_GT(wall_wh, battery_wh) << "the wall gives the charger's and the charging's losses too";
  // The state of charge falls by the cells' energy over the capacity.
  EXPECT_NEAR(json["start_soc"].get<double>() - json["end_soc"].get<double>(), battery_wh / 60000.0, 1e-9);
  EXPECT_GT(json["wall_wh_per_km"].get<double>(), 80.0);
  EXPECT_LT(json["wall_wh_per_km"].get<double>(), 300.0);
  ASSERT_EQ(json["phases"].size(), 3u);
  for (const auto& phase : json["phases"]) EXPECT_GT(phase["wall_wh_per_km"].get<double>(), 0.0);
  // The time series' state of charge: the drive battery's, falling over the test, recuperation
  // raising it now and then.
  std::ifstream csv(series);
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("soc_pct"), std::string::npos);
  EXPECT_NE(header.find("battery_kw"), std::string::npos);
  EXPECT_NE(header.find("wall_kw"), std::string::npos);
  // The column of soc_pct: commas before it in the header.
  const std::size_t soc_column =
      static_cast<std::size_t>(std::count(header.begin(), header.begin() + header.find("soc_pct"), ','));
  std::size_t rows = 0, rises = 0;
  double first_soc = -1.0, last_soc = -1.0;
  for (std::string line; std::getline(csv, line);) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c <= soc_column; ++c) std::getline(cells, cell, ',');
    const double soc = std::stod(cell);
    if (first_soc < 0.0) first_soc = soc;
    if (last_soc >= 0.0 && soc > last_soc) ++rises;
    last_soc = soc;
    ++rows;
  }
  EXPECT_LT(last_soc, first_soc);
  EXPECT_GT(rises, 50u) << "braking recuperates";
  // One row per 1 s step: as many as the test's seconds (its three bags, the soak not driven).
  EXPECT_EQ(rows, static_cast<std::size_t>(json["duration_s"].get<double>()));
  std::filesystem::remove(series);
}

}  // namespace

namespace {

// A hybrid's cycle: the CO2 raw and corrected for its battery's charge change, the correction's
// direction that of the battery's energy (a test that drew on the battery burnt too little).
TEST(CliCycle, AHybridReportsItsChargeBalance) {
  const auto spec = temp_file("cycle_hybrid.vehicle.json", R"({"id": "prius", "powertrain": "hybrid",
      "fuel": "gasoline", "engine": {"capacity_cc": 1798, "rated_power_kw": 72}, "transmission": {"type": "cvt"},
      "vehicle": {"test_mass_kg": 1590}, "battery": {"capacity_kwh": 1.3}})");
  const CliRun r = run("cycle --vehicle " + spec.string() + " --cycle ftp75 --json", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto json = nlohmann::json::parse(r.out);
  const auto& b = json["charge_balance"];
  EXPECT_DOUBLE_EQ(b["raw_co2_gkm"].get<double>(), json["co2_gkm"].get<double>());
  EXPECT_GT(json["co2_gkm"].get<double>(), 0.0);
  const double shift = b["corrected_co2_gkm"].get<double>() - b["raw_co2_gkm"].get<double>();
  EXPECT_EQ(shift > 0.0, b["battery_wh"].get<double>() > 0.0) << b.dump();
  EXPECT_EQ(b["correction_required"].get<bool>(), b["net_energy_change"].get<double>() > 0.01);
  const CliRun text = run("cycle --vehicle " + spec.string() + " --cycle ftp75", false);
  EXPECT_NE(text.out.find("charge-balance corrected"), std::string::npos) << text.out;
}

// A generic hybrid from an EPA row (the Corolla Hybrid the electrification study uses, as
// scripts/bench-epa writes it): its charge-balanced CO2 lies below its conventional twin's (the same
// spec without the drive battery and motor) on both cycles, and above 40 g/km on the FTP-75, a floor
// well below every hybrid the list measured (its lowest: 68 g/km).
TEST(CliCycle, AGenericHybridFromAnEpaRowBeatsItsConventionalTwin) {
  const std::string hybrid =
      std::string(LAB2ROAD_SOURCE_DIR) + "/scenarios/hilly_town/studies/hybrid_compact.vehicle.json";
  std::ifstream in(hybrid);
  auto twin = nlohmann::json::parse(in);
  twin["powertrain"] = "conventional";
  twin["transmission"].erase("torque_converter");
  const auto twin_path = temp_file("cycle_hybrid_twin.vehicle.json", twin.dump());
  for (const std::string cycle : {"ftp75", "hwfet"}) {
    const CliRun h = run("cycle --vehicle " + hybrid + " --cycle " + cycle + " --json", false);
    const CliRun c = run("cycle --vehicle " + twin_path.string() + " --cycle " + cycle + " --json", false);
    ASSERT_EQ(h.status, 0) << h.out;
    ASSERT_EQ(c.status, 0) << c.out;
    const double hybrid_gkm = nlohmann::json::parse(h.out)["charge_balance"]["corrected_co2_gkm"].get<double>();
    const double conventional_gkm = nlohmann::json::parse(c.out)["co2_gkm"].get<double>();
    EXPECT_LT(hybrid_gkm, conventional_gkm) << cycle;
    if (cycle == "ftp75") {
      EXPECT_GT(hybrid_gkm, 40.0);
    }
  }
}

}  // namespace
