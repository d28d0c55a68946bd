// `lab2road run` on scenarios in the forms SUMO reads that nobody here wrote them in: a
// <sumoConfiguration> root, a gzipped network, no end time, SUMO's shipped bs3d with heights. Real
// SUMO, copies in temporary folders; every what-if argument takes effect or is an error.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.hpp"

namespace lab2road::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(read_file(out / "summary.json")); }

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

void gzip_file(const fs::path& from, const fs::path& to) {
  const std::string text = read_file(from);
  gzFile out = gzopen(to.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(gzwrite(out, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  gzclose(out);
}

// scenarios/urban_corridor copied with a <sumoConfiguration> root and its network gzipped (the plain
// one removed, so that nothing can read it by accident); the fleet's model paths made absolute.
fs::path corridor_copy() {
  const fs::path dir = temp_path("corridor_forms");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path source = source_path("scenarios/urban_corridor");
  gzip_file(source / "urban_corridor.net.xml", dir / "urban_corridor.net.xml.gz");
  fs::copy_file(source / "urban_corridor.rou.xml", dir / "urban_corridor.rou.xml");
  write_text(dir / "fleet.add.xml",
             std::regex_replace(read_file(source / "fleet.add.xml"), std::regex("\\.\\./\\.\\./calibrations/"),
                                source_path("calibrations/")));
  write_text(dir / "corridor.sumocfg",
             "<sumoConfiguration>\n  <input>\n    <net-file value=\"urban_corridor.net.xml.gz\"/>\n"
             "    <route-files value=\"urban_corridor.rou.xml\"/>\n    <additional-files value=\"fleet.add.xml\"/>\n"
             "  </input>\n  <time><end value=\"600\"/></time>\n  <random_number><seed value=\"1\"/></random_number>\n"
             "</sumoConfiguration>\n");
  return dir / "corridor.sumocfg";
}

CliRun run_into(const fs::path& out, std::vector<std::string> arguments) {
  fs::remove_all(out);
  arguments.insert(arguments.begin(), "run");
  arguments.insert(arguments.end(), {"--out", out.string()});
  return run_cli_words(arguments);
}

// Mean travel time of the vehicles that arrived, and their number.
std::pair<double, std::size_t> mean_travel_time_s(const fs::path& out) {
  const auto rows = read_csv(out / "vehicles.csv");
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < rows[0].size(); ++c) column[rows[0][c]] = c;
  double total_s = 0.0;
  std::size_t arrived = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][column.at("status")] != "arrived") continue;
    total_s += std::stod(rows[r][column.at("arrival_s")]) - std::stod(rows[r][column.at("depart_s")]);
    ++arrived;
  }
  return {arrived > 0 ? total_s / static_cast<double>(arrived) : 0.0, arrived};
}

TEST(RunScenarioForms, ASpeedLimitTakesEffectOnASumoConfigurationRootedGzippedScenario) {
  const fs::path cfg = corridor_copy();
  const fs::path base = temp_path("forms_base"), limited = temp_path("forms_limited");
  ASSERT_EQ(run_into(base, {cfg.string(), "--quiet"}).status, 0);
  const CliRun run = run_into(limited, {cfg.string(), "--quiet", "--speed-limit", "all=20"});
  ASSERT_EQ(run.status, 0) << run.out;
  const auto base_summary = summary_of(base), limited_summary = summary_of(limited);
  ASSERT_GT(base_summary["counts"]["vehicles"].get<int>(), 100) << "the scenario was read: its demand ran";
  EXPECT_GT(base_summary["network"]["edges"].get<int>(), 0) << "the network came from SUMO";

  const auto [base_s, base_arrived] = mean_travel_time_s(base);
  const auto [limited_s, limited_arrived] = mean_travel_time_s(limited);
  ASSERT_GT(base_arrived, 50u);
  ASSERT_GT(limited_arrived, 20u);
  // 20 km/h on a 50 km/h arterial: trips take longer (those that arrive within the 600 s are the
  // shorter ones, so less than the speeds say), and the network's mean speed is held below the limit
  // times SUMO's largest speed factor (1.2: speedDev 0.1, cut at 2 deviations).
  EXPECT_GT(limited_s, 1.05 * base_s) << base_s << " s without the limit";
  const auto mean_speed_kmh = [](const nlohmann::json& s) {
    return s["totals"]["distance_km"].get<double>() / (s["totals"]["vehicle_s"].get<double>() / 3600.0);
  };
  EXPECT_LT(mean_speed_kmh(limited_summary), 20.0 * 1.2);
  EXPECT_LT(mean_speed_kmh(limited_summary), 0.8 * mean_speed_kmh(base_summary));
  const double base_co2_g = base_summary["totals"]["co2_g"].get<double>();
  const double limited_co2_g = limited_summary["totals"]["co2_g"].get<double>();
  EXPECT_GT(std::abs(limited_co2_g / base_co2_g - 1.0), 0.01) << "CO2 changes with the limit";

  // The summary records what applied: the spec and the edges it set (all the network's).
  const auto& limits = limited_summary["parameters"]["speed_limits"];
  ASSERT_EQ(limits.size(), 1u) << limits.dump();
  EXPECT_EQ(limits[0]["spec"], "all=20");
  EXPECT_EQ(limits[0]["edges"].get<int>(), limited_summary["network"]["edges"].get<int>());
  EXPECT_TRUE(base_summary["parameters"]["speed_limits"].empty());
}

TEST(RunScenarioForms, AnUnknownEdgeOrVTypeIsAnErrorAndAVTypeDistributionMapsItsMembers) {
  const fs::path cfg = corridor_copy();
  const CliRun edge =
      run_into(temp_path("forms_no_edge"), {cfg.string(), "--quiet", "--speed-limit", "edge:NO_SUCH_EDGE=30"});
  EXPECT_NE(edge.status, 0);
  EXPECT_NE(edge.out.find("edge 'NO_SUCH_EDGE': no such edge"), std::string::npos) << edge.out;

  const fs::path unknown =
      temp_file("forms_unknown.csv", "nope," + source_path("calibrations/paper_vehicle_4.vehicle.json") + "\n");
  const CliRun type = run_into(temp_path("forms_no_type"), {cfg.string(), "--quiet", "--fleet", unknown.string()});
  EXPECT_NE(type.status, 0);
  EXPECT_NE(type.out.find("vType 'nope' is not in the scenario"), std::string::npos) << type.out;

  // The scenario's vehicles are of vTypeDistribution corridor_fleet: a mapping of it reaches all.
  const fs::path mapping =
      temp_file("forms_fleet.csv", "corridor_fleet," + source_path("calibrations/paper_vehicle_4.vehicle.json") + "\n");
  const fs::path out = temp_path("forms_fleet");
  const CliRun mapped = run_into(out, {cfg.string(), "--quiet", "--end", "120", "--fleet", mapping.string()});
  ASSERT_EQ(mapped.status, 0) << mapped.out;
  const auto rows = read_csv(out / "vehicles.csv");
  ASSERT_GT(rows.size(), 10u);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(fs::path(rows[r][2]).filename(), "paper_vehicle_4.vehicle.json") << rows[r][0];
  }
}

TEST(RunScenarioForms, WithoutAnEndTimeTheRunEndsWithItsLastVehicle) {
  // hill.sumocfg has no <end>: SUMO's end time is -1.
  const fs::path out = temp_path("forms_no_end");
  const CliRun run = run_into(out, {source_path("tests/plugin/scenarios/hill_road/hill.sumocfg")});
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_EQ(run.out.find("of -1"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("ETA"), std::string::npos) << "no ETA without an end: " << run.out;
  const auto summary = summary_of(out);
  EXPECT_TRUE(summary["parameters"]["configured_end_s"].is_null());
  EXPECT_EQ(summary["counts"]["running_at_end"].get<int>(), 0);
  double last_arrival_s = 0.0;
  const auto rows = read_csv(out / "vehicles.csv");
  for (std::size_t r = 1; r < rows.size(); ++r) last_arrival_s = std::max(last_arrival_s, std::stod(rows[r][4]));
  EXPECT_GT(last_arrival_s, 0.0);
  EXPECT_DOUBLE_EQ(summary["parameters"]["end_s"].get<double>(), last_arrival_s) << "the end reached: the last arrival";
}

// The test hill with its vTypes only in an additional file, which includes another (SUMO 1.15 follows
// includes in additional and route files): an electric lab2road spec and a calibrated car.
fs::path hill_with_included_types() {
  const fs::path dir = temp_path("included_types");
  fs::remove_all(dir);
  fs::create_directories(dir / "types");
  fs::copy_file(source_path("tests/plugin/scenarios/hill_road/hill.net.xml"), dir / "hill.net.xml");
  write_text(dir / "types/ev.vehicle.json",
             R"({"id": "ev", "powertrain": "electric", "vehicle": {"mass_kg": 1600, "test_mass_kg": 1700}})");
  write_text(dir / "types/fleet.types.xml",
             "<additional>\n  <vType id=\"ev\" vClass=\"passenger\"><param key=\"lab2road.vehicle\" "
             "value=\"ev.vehicle.json\"/></vType>\n  <vType id=\"petrol\" vClass=\"passenger\"><param "
             "key=\"lab2road.vehicle\" value=\"" +
                 source_path("calibrations/paper_vehicle_6.vehicle.json") + "\"/></vType>\n</additional>\n");
  write_text(dir / "types.add.xml", "<additional>\n  <include href=\"types/fleet.types.xml\"/>\n</additional>\n");
  write_text(dir / "hill.rou.xml",
             "<routes>\n  <flow id=\"ev\" type=\"ev\" begin=\"0\" end=\"200\" number=\"10\" from=\"AB\" "
             "to=\"BC\"/>\n  <flow id=\"petrol\" type=\"petrol\" begin=\"0\" end=\"200\" number=\"10\" "
             "from=\"AB\" to=\"BC\"/>\n</routes>\n");
  write_text(dir / "hill.sumocfg",
             "<configuration><input><net-file value=\"hill.net.xml\"/><additional-files value=\"types.add.xml\"/>"
             "<route-files value=\"hill.rou.xml\"/></input></configuration>\n");
  return dir / "hill.sumocfg";
}

TEST(RunScenarioForms, AnIncludedAdditionalVTypeGetsItsModelAndAnElectricSpecEmitsNothing) {
  const fs::path cfg = hill_with_included_types();
  const fs::path out = temp_path("included_types_out");
  // --on-missing error (the default): a vType that did not get its model would stop the run.
  const CliRun run = run_into(out, {cfg.string(), "--quiet"});
  ASSERT_EQ(run.status, 0) << run.out;
  const auto rows = read_csv(out / "vehicles.csv");
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < rows[0].size(); ++c) column[rows[0][c]] = c;
  std::size_t electric = 0, petrol = 0;
  double petrol_co2_g = 0.0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_GT(std::stod(row[column.at("distance_km")]), 0.5) << row[0] << " drove over the hill";
    if (row[column.at("vtype")] == "ev") {
      ++electric;
      EXPECT_EQ(fs::path(row[column.at("model")]), cfg.parent_path() / "types/ev.vehicle.json")
          << "the param's file relative to the included file";
      EXPECT_EQ(row[column.at("class")], "electric_passenger");
      EXPECT_EQ(std::stod(row[column.at("co2_g")]), 0.0);
      EXPECT_EQ(std::stod(row[column.at("fuel_g")]), 0.0);
    } else {
      ++petrol;
      EXPECT_EQ(fs::path(row[column.at("model")]).filename(), "paper_vehicle_6.vehicle.json");
      EXPECT_EQ(row[column.at("class")], "passenger");
      petrol_co2_g += std::stod(row[column.at("co2_g")]);
    }
  }
  EXPECT_EQ(electric, 10u);
  EXPECT_EQ(petrol, 10u);
  EXPECT_GT(petrol_co2_g, 0.0) << "the same road with a combustion engine does emit";
  const auto summary = summary_of(out);
  ASSERT_TRUE(summary["classes"].contains("electric_passenger")) << summary["classes"].dump();
  EXPECT_EQ(summary["classes"]["electric_passenger"]["vehicles"].get<int>(), 10);
  EXPECT_EQ(summary["classes"]["electric_passenger"]["co2_g"].get<double>(), 0.0);
  EXPECT_GT(summary["classes"]["electric_passenger"]["distance_km"].get<double>(), 5.0);
}

TEST(RunScenarioForms, AVTypeOnlySumoCanFindGetsItsModelFromSumosParam) {
  // The additional file is named through an environment variable, which SUMO expands in a
  // configuration and our reading of the files cannot: only VehicleType::getParameter knows the
  // vType's model (a name SUMO does not place in a file: relative to the configuration's folder).
  const fs::path cfg = hill_with_included_types();
  const fs::path dir = cfg.parent_path();
  write_text(dir / "types/ev.types.xml",
             "<additional><vType id=\"ev\" vClass=\"passenger\"><param key=\"lab2road.vehicle\" "
             "value=\"types/ev.vehicle.json\"/></vType></additional>\n");
  write_text(dir / "hill.rou.xml",
             "<routes><flow id=\"ev\" type=\"ev\" begin=\"0\" end=\"100\" number=\"5\" from=\"AB\" "
             "to=\"BC\"/></routes>\n");
  write_text(cfg,
             "<configuration><input><net-file value=\"hill.net.xml\"/><additional-files "
             "value=\"${LAB2ROAD_TEST_TYPES}/ev.types.xml\"/><route-files value=\"hill.rou.xml\"/></input>"
             "</configuration>\n");
  setenv("LAB2ROAD_TEST_TYPES", (dir / "types").c_str(), 1);
  const fs::path out = temp_path("sumo_param_out");
  const CliRun run = run_into(out, {cfg.string(), "--quiet"});
  unsetenv("LAB2ROAD_TEST_TYPES");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto rows = read_csv(out / "vehicles.csv");
  ASSERT_EQ(rows.size(), 6u);
  const auto class_column = std::find(rows[0].begin(), rows[0].end(), "class") - rows[0].begin();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(fs::path(rows[r][2]), dir / "types/ev.vehicle.json") << rows[r][0];
    EXPECT_EQ(rows[r][static_cast<std::size_t>(class_column)], "electric_passenger") << rows[r][0];
  }
}

TEST(RunScenarioForms, ACyclicIncludeIsAnErrorBeforeSumoStarts) {
  // SUMO 1.15 crashes on an include of itself; the run says what is wrong instead.
  const fs::path cfg = hill_with_included_types();
  write_text(cfg.parent_path() / "types.add.xml", "<additional><include href=\"types.add.xml\"/></additional>\n");
  const CliRun run = run_into(temp_path("cyclic_include_out"), {cfg.string(), "--quiet"});
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_NE(run.out.find("cyclic include"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("types.add.xml"), std::string::npos) << run.out;
}

// A smooth hill of 25 m over SUMO's shipped bs3d (whose network in SUMO 1.15 is flat: its 3D is the
// OSG scene): every shape point gets the hill's height at its place, so junctions agree.
void add_a_hill(const fs::path& net) {
  const std::string text = read_file(net);
  const std::regex shape("shape=\"([^\"]*)\"");
  std::string result;
  auto last = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), shape), end; it != end; ++it) {
    result.append(last, (*it)[0].first);
    std::istringstream points((*it)[1].str());
    std::string point, heights;
    while (points >> point) {
      double x = 0, y = 0;
      std::sscanf(point.c_str(), "%lf,%lf", &x, &y);
      const double z = 25.0 * std::exp(-((x - 600) * (x - 600) + (y - 650) * (y - 650)) / (2 * 200.0 * 200.0));
      if (!heights.empty()) heights += ' ';
      char formatted[96];
      std::snprintf(formatted, sizeof formatted, "%.2f,%.2f,%.2f", x, y, z);
      heights += formatted;
    }
    result += "shape=\"" + heights + "\"";
    last = (*it)[0].second;
  }
  result.append(last, text.cend());
  write_text(net, result);
}

TEST(RunScenarioForms, Bs3dWithHeightsAccountsEveryVehicleAndItsClimb) {
  const fs::path game = sumo_home() / "tools/game";
  if (!fs::exists(game / "bs3d.sumocfg")) GTEST_SKIP() << "no " << game << "/bs3d.sumocfg (sumo-tools)";
  const fs::path dir = temp_path("bs3d");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(game / "bs3d", dir / "bs3d", fs::copy_options::recursive);
  fs::copy_file(game / "input_additional.add.xml", dir / "input_additional.add.xml");
  add_a_hill(dir / "bs3d/bs.net.xml");
  // SUMO's own trajectory with heights, to check the climb against.
  write_text(dir / "bs3d.sumocfg",
             std::regex_replace(read_file(game / "bs3d.sumocfg"), std::regex("<report>"),
                                "<output><fcd-output value=\"fcd.xml\"/><fcd-output.attributes value=\"z\"/></output>"
                                "<report>"));
  const fs::path out = temp_path("bs3d_out");
  const CliRun run = run_into(out, {(dir / "bs3d.sumocfg").string(), "--quiet", "--on-missing", "generic"});
  ASSERT_EQ(run.status, 0) << run.out;
  const auto summary = summary_of(out);

  // Every vehicle SUMO ran is in vehicles.csv, arrived or still running.
  std::map<std::string, std::pair<double, double>> z_first_last;
  const std::string fcd = read_file(dir / "fcd.xml");
  const std::regex record("<vehicle id=\"([^\"]*)\"[^>]*z=\"([-0-9.]+)\"");
  for (std::sregex_iterator it(fcd.begin(), fcd.end(), record), end; it != end; ++it) {
    const double z = std::stod((*it)[2].str());
    const auto [entry, fresh] = z_first_last.try_emplace((*it)[1].str(), z, z);
    entry->second.second = z;
  }
  const int vehicles = summary["counts"]["vehicles"].get<int>();
  EXPECT_EQ(static_cast<std::size_t>(vehicles), z_first_last.size());
  EXPECT_EQ(read_csv(out / "vehicles.csv").size(), static_cast<std::size_t>(vehicles) + 1);
  EXPECT_EQ(summary["counts"]["arrived"].get<int>() + summary["counts"]["running_at_end"].get<int>(), vehicles);

  // The heights were used, and the fleet's climb (Σ grade × distance, whose m·g multiple is the
  // potential energy) is SUMO's height difference from each vehicle's first to its last position.
  // Tolerance: what we leave out, the junctions' own heights and each vehicle's departure step.
  EXPECT_GT(summary["network"]["edges_with_heights"].get<int>(), 100);
  double net_m = 0.0, gross_m = 0.0;
  for (const auto& [id, z] : z_first_last) {
    net_m += z.second - z.first;
    gross_m += std::abs(z.second - z.first);
  }
  ASSERT_GT(gross_m, 50.0) << "the vehicles climb and descend the hill";
  EXPECT_NEAR(summary["network"]["vehicle_climb_m"].get<double>(), net_m, 0.1 * gross_m);
}

}  // namespace
}  // namespace lab2road::test
