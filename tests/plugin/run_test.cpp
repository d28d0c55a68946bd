// `lab2road run` on real SUMO (libsumo, embedded) and small real scenarios: nothing is mocked.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_support.hpp"

namespace lab2road::test {
namespace {

const std::string kHill = source_path("tests/plugin/scenarios/hill_road/hill.sumocfg");
const std::string kUnmapped = source_path("tests/plugin/scenarios/hill_road/unmapped.sumocfg");
const std::string kTown = source_path("scenarios/hilly_town/hilly_town.sumocfg");

// Runs a scenario into a fresh directory; returns the directory.
std::filesystem::path run_scenario(const std::string& name, const std::string& arguments) {
  const auto out = temp_path("run_" + name);
  std::filesystem::remove_all(out);
  const CliRun r = run_cli("run " + arguments + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  return out;
}

nlohmann::json summary(const std::filesystem::path& out) {
  return nlohmann::json::parse(read_file(out / "summary.json"));
}

// Column sums of a CSV by column name.
std::map<std::string, double> column_sums(const std::filesystem::path& file) {
  const auto rows = read_csv(file);
  std::map<std::string, double> sums;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) {
      char* end = nullptr;
      const double value = std::strtod(rows[r][c].c_str(), &end);
      if (end != rows[r][c].c_str() && *end == '\0') sums[rows[0][c]] += value;
    }
  }
  return sums;
}

double co2_gkm_of_edge(const std::filesystem::path& out, const std::string& edge) {
  double co2_g = 0, distance_km = 0;
  for (const auto& row : read_csv(out / "edges.csv")) {
    if (row.size() > 5 && row[2] == edge) {
      co2_g += std::stod(row[3]);
      distance_km += std::stod(row[5]);
    }
  }
  return co2_g / distance_km;
}

void expect_conserved(const std::filesystem::path& out) {
  const auto edges = column_sums(out / "edges.csv");
  const auto vehicles = column_sums(out / "vehicles.csv");
  const auto network = column_sums(out / "network.csv");
  const auto totals = summary(out)["totals"];
  for (const char* column : {"co2_g", "fuel_g", "distance_km"}) {
    const double total = totals[column].get<double>();
    ASSERT_GT(total, 0.0) << column;
    EXPECT_NEAR(edges.at(column) / total, 1.0, 1e-9) << column << ": edges.csv";
    EXPECT_NEAR(vehicles.at(column) / total, 1.0, 1e-9) << column << ": vehicles.csv";
    EXPECT_NEAR(network.at(column) / total, 1.0, 1e-9) << column << ": network.csv";
  }
}

TEST(Run, EdgesVehiclesAndNetworkAddUpToTheSameTotals) {
  expect_conserved(run_scenario("hill", kHill));
  expect_conserved(run_scenario("town", kTown + " --end 400 --interval 120"));
}

TEST(Run, TheSummaryCountsTheVehicleSecondsAtFullLoad) {
  // 5 t of payload up the hill's 5 % climb: beyond the small car's power somewhere; none without it.
  const auto base = summary(run_scenario("full_load_base", kHill));
  const auto loaded = summary(run_scenario("full_load", kHill + " --effect payload_mass=5000"));
  const double dt_s = loaded["parameters"]["step_length_s"].get<double>();
  EXPECT_GE(base["power_limited_s"].get<double>(), 0.0);
  EXPECT_GT(loaded["power_limited_s"].get<double>(), base["power_limited_s"].get<double>());
  EXPECT_LE(loaded["power_limited_s"].get<double>(), loaded["vehicle_steps"].get<double>() * dt_s + 1e-9);
}

TEST(Run, UphillEmitsMoreThanTheSameRoadDownhill) {
  const auto out = run_scenario("hill", kHill);
  // AB climbs 50 m over 1 km, BA is the same road the other way; likewise CB and BC.
  EXPECT_GT(co2_gkm_of_edge(out, "AB"), 2.0 * co2_gkm_of_edge(out, "BA"));
  EXPECT_GT(co2_gkm_of_edge(out, "CB"), 2.0 * co2_gkm_of_edge(out, "BC"));
}

TEST(Run, AHeavierCalibrationEmitsMore) {
  // The same car 500 kg heavier, mapped to the scenario's vType through --fleet.
  auto spec = nlohmann::json::parse(read_file(source_path("calibrations/paper_vehicle_6.vehicle.json")));
  spec["vehicle"]["mass_kg"] = spec["vehicle"]["mass_kg"].get<double>() + 500.0;
  spec["vehicle"]["max_mass_kg"] = spec["vehicle"]["max_mass_kg"].get<double>() + 500.0;
  const auto heavy = temp_file("heavy.vehicle.json", spec.dump());
  const auto light_fleet = temp_file(
      "light_fleet.csv", "vtype,model\nunmapped," + source_path("calibrations/paper_vehicle_6.vehicle.json") + "\n");
  const auto heavy_fleet = temp_file("heavy_fleet.csv", "vtype,model\nunmapped," + heavy.string() + "\n");
  const double light_g =
      summary(run_scenario("light", kUnmapped + " --fleet " + light_fleet.string()))["totals"]["co2_g"];
  const double heavy_g =
      summary(run_scenario("heavy", kUnmapped + " --fleet " + heavy_fleet.string()))["totals"]["co2_g"];
  EXPECT_GT(heavy_g, 1.05 * light_g);
}

TEST(Run, TakesACalibratedModelAndTheTestConditions) {
  // A calibrated model file in --fleet, as a vType would name it; then a heavier car, a higher road load.
  const auto fleet = temp_file(
      "model_fleet.csv", "vtype,model\nunmapped," + source_path("calibrations/co2mpas_demo_wltp_h.model.json") + "\n");
  const std::string run = kUnmapped + " --fleet " + fleet.string();
  const auto base = summary(run_scenario("model", run));
  const double base_g = base["totals"]["co2_g"];
  EXPECT_GT(base_g, 0.0);
  const auto heavier = summary(run_scenario("model_heavy", run + " --mass-kg 2300"));
  EXPECT_GT(heavier["totals"]["co2_g"].get<double>(), base_g);
  EXPECT_EQ(heavier["parameters"]["mass_kg_override"].get<double>(), 2300.0);
  const auto draggier = summary(run_scenario("model_drag", run + " --road-load 250,1.2,0.06"));
  EXPECT_GT(draggier["totals"]["co2_g"].get<double>(), base_g);
  EXPECT_EQ(draggier["parameters"]["road_load_override"]["f2_n_per_kmh2"].get<double>(), 0.06);
  const CliRun bad = run_cli("run " + run + " --road-load 250,1.2 --out " + temp_path("model_bad").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("--road-load"), std::string::npos) << bad.out;
}

TEST(Run, FleetEffectsChangeTheTotalsTheExpectedWay) {
  const double base = summary(run_scenario("base", kHill))["totals"]["co2_g"];
  EXPECT_GT(summary(run_scenario("payload", kHill + " --effect payload_mass=300"))["totals"]["co2_g"].get<double>(),
            base);
  EXPECT_GT(
      summary(run_scenario("ac", kHill + " --ambient-c 35 --effect auxiliary_load_ambient=0.1"))["totals"]["co2_g"]
          .get<double>(),
      summary(run_scenario("hot", kHill + " --ambient-c 35"))["totals"]["co2_g"].get<double>());
  EXPECT_LT(summary(run_scenario("warm", kHill + " --start-coolant-c 85"))["totals"]["co2_g"].get<double>(), base);
}

TEST(Run, TheAcTakesItsLoadFromTheAmbientAndTheHumidity) {
  auto co2_g = [](const std::filesystem::path& out) { return summary(out)["totals"]["co2_g"].get<double>(); };
  const double hot = co2_g(run_scenario("hot_no_ac", kHill + " --ambient-c 35"));
  const auto ac = run_scenario("hot_ac", kHill + " --ambient-c 35 --ac automatic");
  EXPECT_GT(co2_g(ac), hot * 1.01);  // the compressor's kilowatt on a small car's light load
  EXPECT_EQ(summary(ac)["parameters"]["ac"], "automatic");
  EXPECT_DOUBLE_EQ(summary(ac)["parameters"]["humidity_pct"].get<double>(), 40.0);
  // Wetter air condenses on the coil: more latent heat, more compressor work.
  EXPECT_GT(co2_g(run_scenario("hot_ac_humid", kHill + " --ambient-c 35 --ac automatic --humidity-pct 80")), co2_g(ac));
  // Automatic waits for 25 °C; on runs whenever the ambient is above the cabin's set point.
  const double mild = co2_g(run_scenario("mild_no_ac", kHill + " --ambient-c 24"));
  EXPECT_DOUBLE_EQ(co2_g(run_scenario("mild_ac_auto", kHill + " --ambient-c 24 --ac automatic")), mild);
  EXPECT_GT(co2_g(run_scenario("mild_ac_on", kHill + " --ambient-c 24 --ac on")), mild);
}

TEST(Run, OptionsFromAConfigFileEqualTheCommandLine) {
  const auto config =
      temp_file("hot_day.cfg", "ambient-c = 35\neffect = auxiliary_load_ambient=0.1\neffect = payload_mass=100\n");
  const auto from_file = run_scenario("config_file", kHill + " --config " + config.string());
  const auto from_line = run_scenario(
      "config_line", kHill + " --ambient-c 35 --effect auxiliary_load_ambient=0.1 --effect payload_mass=100");
  EXPECT_EQ(read_file(from_file / "edges.csv"), read_file(from_line / "edges.csv"));
  EXPECT_EQ(summary(from_file)["parameters"]["ambient_c"].get<double>(), 35.0);
}

TEST(Run, ATeleportEmitsNothingForTheJumpAndIsCounted) {
  // A car stopped on the one-lane climb; the ten behind it teleport past after 30 s.
  const auto out = run_scenario("teleport", source_path("tests/plugin/scenarios/hill_road/teleport.sumocfg"));
  EXPECT_EQ(summary(out)["counts"]["teleports"].get<int>(), 10);
  const auto rows = read_csv(out / "vehicles.csv");
  int teleported = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][11] != "1") continue;
    ++teleported;
    const double distance_km = std::stod(rows[r][5]), co2_gkm = std::stod(rows[r][7]);
    EXPECT_LT(distance_km, 1.95) << rows[r][0] << ": the jump is no distance";
    EXPECT_GT(distance_km, 1.0) << rows[r][0];
    EXPECT_LT(co2_gkm, 400.0) << rows[r][0] << ": no spike from the discontinuity";
  }
  EXPECT_EQ(teleported, 10);
  expect_conserved(out);
}

TEST(Run, ArrivalsMatchSumosOwnCount) {
  const auto out = run_scenario("hill", kHill);
  const auto tripinfo = temp_path("tripinfo.xml");
  const CliRun sumo = run_cli_command("SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} sumo -c " + kHill +
                                      " --tripinfo-output " + tripinfo.string() + " --no-step-log true");
  ASSERT_EQ(sumo.status, 0) << sumo.out;
  const std::string trips = read_file(tripinfo);
  std::size_t sumo_arrivals = 0;
  for (std::size_t at = trips.find("<tripinfo "); at != std::string::npos; at = trips.find("<tripinfo ", at + 1))
    ++sumo_arrivals;
  EXPECT_EQ(summary(out)["counts"]["arrived"].get<std::size_t>(), sumo_arrivals);
  EXPECT_EQ(sumo_arrivals, 80u);
}

TEST(Run, TwoRunsGiveIdenticalOutputs) {
  const auto first = run_scenario("first", kTown + " --end 300");
  const auto second = run_scenario("second", kTown + " --end 300");
  for (const char* file : {"edges.csv", "vehicles.csv", "network.csv", "edgedata.xml"}) {
    EXPECT_EQ(read_file(first / file), read_file(second / file)) << file;
  }
  EXPECT_EQ(summary(first)["totals"], summary(second)["totals"]);
}

TEST(Run, EdgedataIsSumoMeandataInMilligrams) {
  const auto out = run_scenario("hill_edgedata", kHill + " --compare-sumo HBEFA4/PC_petrol_Euro-4");
  // Valid against SUMO's own schema, ours and SUMO's model's (in files of their own).
  for (const char* file : {"edgedata.xml", "edgedata_total.xml", "edgedata_sumo.xml", "edgedata_sumo_total.xml"}) {
    const ProcessResult lint =
        run_program({"xmllint", "--noout", "--schema", sumo_schema("meandata_file.xsd"), (out / file).string()});
    EXPECT_TRUE(lint.started && lint.exit_code == 0) << file << ": " << lint.output;
  }
  const std::string xml = read_file(out / "edgedata.xml");
  EXPECT_NE(xml.find("<interval begin=\"0\" end=\"300\" id=\"lab2road\">"), std::string::npos);
  // One edge in the first interval: CO2_abs (mg) is 1000 × edges.csv's co2_g; *_perVeh is the CO2 of
  // one vehicle over the edge (co2_gkm × length), *_normed per km of edge and hour.
  const auto at = xml.find("<edge id=\"AB\"");
  ASSERT_NE(at, std::string::npos);
  const auto attribute = [&](const std::string& name) {
    const auto start = xml.find(" " + name + "=\"", at) + name.size() + 3;
    return std::stod(xml.substr(start, xml.find('"', start) - start));
  };
  const auto rows = read_csv(out / "edges.csv");
  ASSERT_GT(rows.size(), 1u);
  ASSERT_EQ(rows[1][0], "0");
  ASSERT_EQ(rows[1][2], "AB");
  const double co2_g = std::stod(rows[1][3]), distance_km = std::stod(rows[1][5]);
  EXPECT_NEAR(attribute("CO2_abs"), 1000.0 * co2_g, 1e-9 * attribute("CO2_abs"));
  const double length_m = attribute("CO2_perVeh") / (co2_g / distance_km);  // mg / (g/km) = m
  EXPECT_GT(length_m, 10.0);
  EXPECT_NEAR(attribute("CO2_normed"), co2_g * 1000.0 * 3600.0 / (300.0 * length_m), 1e-6 * attribute("CO2_normed"));
  EXPECT_NEAR(attribute("speed"), distance_km * 1000.0 / attribute("sampledSeconds"), 1e-9);

  // Beside it, sumo-gui's settings to colour the edges by CO2_normed, thresholds rising; well-formed
  // (sumo-gui silently ignores a settings file that is not).
  const ProcessResult well_formed = run_program({"xmllint", "--noout", (out / "view.xml").string()});
  EXPECT_TRUE(well_formed.started && well_formed.exit_code == 0) << well_formed.output;
  const std::string view = read_file(out / "view.xml");
  EXPECT_NE(view.find("edgeData=\"CO2_normed\""), std::string::npos) << view;
  EXPECT_NE(view.find("showColorLegend=\"1\""), std::string::npos) << view;
  std::vector<double> thresholds;
  for (auto t = view.find("threshold=\""); t != std::string::npos; t = view.find("threshold=\"", t + 1))
    thresholds.push_back(std::stod(view.substr(t + 11)));
  ASSERT_EQ(thresholds.size(), 3u);
  EXPECT_LT(thresholds[0], thresholds[1]);
  EXPECT_LT(thresholds[1], thresholds[2]);
}

TEST(Run, ComparesWithSumosOwnModel) {
  const auto out = run_scenario("compare", kHill + " --compare-sumo HBEFA4/PC_petrol_Euro-4");
  const auto totals = summary(out)["totals"];
  EXPECT_GT(totals["sumo_co2_g"].get<double>(), 0.0);
  const auto header = read_csv(out / "vehicles.csv")[0];
  // SUMO's two after ours, then the electricity's: readers by column number keep working.
  ASSERT_GE(header.size(), 3u);
  EXPECT_EQ(header[header.size() - 3], "sumo_co2_gkm");
  EXPECT_EQ(header.back(), "electricity_co2_g");
  // HBEFA takes the slope and ignores it: our uphill/downhill contrast is far stronger than SUMO's.
  const auto sumo_gkm = [&](const std::string& edge) {
    double co2 = 0, km = 0;
    for (const auto& row : read_csv(out / "edges.csv")) {
      if (row.size() > 8 && row[2] == edge) {
        co2 += std::stod(row[8]);
        km += std::stod(row[5]);
      }
    }
    return co2 / km;
  };
  EXPECT_GT(co2_gkm_of_edge(out, "AB") / co2_gkm_of_edge(out, "BA"), 1.5 * sumo_gkm("AB") / sumo_gkm("BA"));
  expect_conserved(out);
}

// SUMO's trajectory of a scenario, for the offline coupling.
std::filesystem::path write_fcd(const std::string& scenario, const std::string& name, const std::string& attributes) {
  const auto fcd = temp_path(name);
  const CliRun sumo = run_cli_command("SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} sumo -c " + scenario + " --fcd-output " +
                                      fcd.string() + " --fcd-output.attributes " + attributes + " --no-step-log true");
  EXPECT_EQ(sumo.status, 0) << sumo.out;
  return fcd;
}

TEST(Replay, GivesTheLiveRunsTotalsFromSumosTrajectory) {
  for (const std::string& scenario : {kHill, kTown + " --end 300"}) {
    const std::string cfg = scenario.substr(0, scenario.find(' '));
    const std::string end = scenario.size() > cfg.size() ? scenario.substr(cfg.size()) : "";
    const auto live = run_scenario("live", scenario);
    const auto fcd =
        write_fcd(cfg + (end.empty() ? "" : " --end 300"), "trajectory.xml", "speed,acceleration,slope,z,type,lane");
    const auto replayed = temp_path("run_replayed");
    std::filesystem::remove_all(replayed);
    const CliRun r = run_cli("replay --fcd " + fcd.string() + " --scenario " + cfg + " --out " + replayed.string());
    ASSERT_EQ(r.status, 0) << r.out;
    const auto live_totals = summary(live)["totals"], replay_totals = summary(replayed)["totals"];
    for (const char* key : {"co2_g", "fuel_g", "distance_km"}) {
      EXPECT_NEAR(replay_totals[key].get<double>() / live_totals[key].get<double>(), 1.0, 0.01) << cfg << " " << key;
    }
    EXPECT_EQ(summary(replayed)["counts"]["arrived"], summary(live)["counts"]["arrived"]) << cfg;
    expect_conserved(replayed);
  }
}

// The attribute names of each <edge> of a meandata file, by edge id.
std::map<std::string, std::vector<std::string>> edge_attributes(const std::filesystem::path& file) {
  std::map<std::string, std::vector<std::string>> edges;
  const std::string xml = read_file(file);
  for (auto at = xml.find("<edge id=\""); at != std::string::npos; at = xml.find("<edge id=\"", at + 1)) {
    const std::string element = xml.substr(at, xml.find("/>", at) - at);
    const std::string id = element.substr(10, element.find('"', 10) - 10);
    for (auto eq = element.find("=\""); eq != std::string::npos; eq = element.find("=\"", eq + 1))
      edges[id].push_back(element.substr(element.rfind(' ', eq) + 1, eq - element.rfind(' ', eq) - 1));
  }
  return edges;
}

void expect_valid_meandata(const std::filesystem::path& file) {
  const ProcessResult lint =
      run_program({"xmllint", "--noout", "--schema", "/usr/share/sumo/data/xsd/meandata_file.xsd", file.string()});
  EXPECT_TRUE(lint.started && lint.exit_code == 0) << file << ": " << lint.output;
}

TEST(Replay, WritesTheEdgedataOfRunFromTheNetworksLengths) {
  const auto live = run_scenario("live_edgedata", kHill);
  const auto fcd = write_fcd(kHill, "edgedata_trajectory.xml", "speed,acceleration,slope,z,type,lane");
  // The network from the scenario's net-file, or given with --net (here with generic models: no scenario).
  const std::string net = source_path("tests/plugin/scenarios/hill_road/hill.net.xml");
  for (const std::string& source : {" --scenario " + kHill, " --on-missing generic --net " + net}) {
    const auto replayed = temp_path("run_replayed_edgedata");
    std::filesystem::remove_all(replayed);
    const CliRun r = run_cli("replay --fcd " + fcd.string() + source + " --out " + replayed.string());
    ASSERT_EQ(r.status, 0) << r.out;
    for (const char* file : {"edgedata.xml", "edgedata_total.xml"}) {
      expect_valid_meandata(replayed / file);
      // The same attributes as run's on every edge (CO2_normed, CO2_perVeh, traveltime included).
      EXPECT_EQ(edge_attributes(replayed / file), edge_attributes(live / file)) << source << " " << file;
    }
    EXPECT_NE(read_file(replayed / "edgedata_total.xml").find("CO2_perVeh=\""), std::string::npos);
    const ProcessResult view = run_program({"xmllint", "--noout", (replayed / "view.xml").string()});
    EXPECT_TRUE(view.started && view.exit_code == 0) << view.output;
    EXPECT_NE(read_file(replayed / "view.xml").find("edgeData=\"CO2_normed\""), std::string::npos);
  }
  // A network that cannot be read is an error naming it, before any output.
  const auto out = temp_path("run_replayed_no_net");
  std::filesystem::remove_all(out);
  const CliRun bad = run_cli("replay --fcd " + fcd.string() + " --scenario " + kHill + " --net /nonexistent.net.xml" +
                             " --out " + out.string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("/nonexistent.net.xml"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
}

TEST(Replay, SaysWhichFcdAttributesAreMissing) {
  const auto fcd = write_fcd(kHill, "thin_trajectory.xml", "speed,type,lane");
  const CliRun r =
      run_cli("replay --fcd " + fcd.string() + " --scenario " + kHill + " --out " + temp_path("run_thin").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("acceleration"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--fcd-output.attributes"), std::string::npos) << r.out;
}

TEST(Replay, ATruncatedFcdGivesItsCompleteTimestepsMarkedPartial) {
  // SUMO killed while writing its fcd: the file stops mid-line, without </fcd-export>.
  const std::string full = read_file(write_fcd(kHill, "full_trajectory.xml", "speed,acceleration,slope,z,type,lane"));
  const auto truncated = temp_file("truncated_trajectory.xml", full.substr(0, full.size() / 2 + 17));
  const auto out = temp_path("run_truncated");
  std::filesystem::remove_all(out);
  const CliRun r = run_cli("replay --fcd " + truncated.string() + " --scenario " + kHill + " --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("truncated"), std::string::npos) << r.out;
  const auto s = summary(out);
  EXPECT_TRUE(s["partial"].get<bool>());
  EXPECT_NE(s["partial_reason"].get<std::string>().find(truncated.string()), std::string::npos);
  expect_conserved(out);
  // The complete timesteps are accounted: the simulated time reaches the last one before the cut.
  const std::string kept = full.substr(0, full.size() / 2 + 17);
  const std::size_t last = kept.rfind("</timestep>");
  const std::size_t open = kept.rfind("<timestep time=\"", last);
  const double last_time_s = std::stod(kept.substr(open + 16));
  EXPECT_NEAR(s["simulated_s"].get<double>(), last_time_s + 1.0, 1e-9);
}

TEST(Replay, ANonFiniteFcdValueIsAnErrorNamingTheLineAndAttribute) {
  std::string fcd = read_file(write_fcd(kHill, "nan_trajectory.xml", "speed,acceleration,slope,z,type,lane"));
  const std::size_t vehicle = fcd.find("<vehicle ", fcd.find("<timestep time=\"50"));
  const std::size_t speed = fcd.find("speed=\"", vehicle) + 7;
  fcd.replace(speed, fcd.find('"', speed) - speed, "nan");
  const auto line = 1 + std::count(fcd.begin(), fcd.begin() + static_cast<long>(vehicle), '\n');
  const auto file = temp_file("nan_trajectory_edited.xml", fcd);
  const auto out = temp_path("run_nan");
  std::filesystem::remove_all(out);
  const CliRun r = run_cli("replay --fcd " + file.string() + " --scenario " + kHill + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(file.string() + ": line " + std::to_string(line) + ", attribute 'speed'"), std::string::npos)
      << "line " << line << ": " << r.out;
  EXPECT_NE(r.out.find("got 'nan'"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
}

TEST(Gui, DrivesSumoGuiOverTraciWithTheSameResults) {
  // sumo-gui without a display: xvfb-run (package xvfb).
  const auto out = temp_path("run_gui");
  const auto screenshot = temp_path("gui_view.png");
  std::filesystem::remove_all(out);
  std::filesystem::remove(screenshot);
  const CliRun gui =
      run_cli_command("SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} xvfb-run -a -s '-screen 0 1600x1200x24' " +
                      std::string(LAB2ROAD_BINARY) + " gui " + kHill + " --end 120 --quiet --out " + out.string() +
                      " --screenshot " + screenshot.string());
  ASSERT_EQ(gui.status, 0) << gui.out;
  const std::string png = read_file(screenshot);
  ASSERT_GT(png.size(), 500u) << "no screenshot";
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // The vehicles' CO2 colours come from the settings file sumo-gui was started with: well-formed and
  // taken without a complaint in sumo-gui's log (a settings file it cannot use is an error there).
  const ProcessResult settings = run_program({"xmllint", "--noout", (out / "view_vehicles.xml").string()});
  EXPECT_TRUE(settings.started && settings.exit_code == 0) << settings.output;
  const std::string log = read_file(out / "sumo-gui.log");
  EXPECT_EQ(log.find("Error"), std::string::npos) << log;
  EXPECT_EQ(log.find("view_vehicles"), std::string::npos) << log;
  // The vehicle colour legend is drawn: each of its seven colours fills a box of the screenshot (the
  // vehicles alone, a few in a close view, are not enough for all seven).
  const ProcessResult colours =
      run_program({"python3", source_path("tests/plugin/tools/png_colours.py"), screenshot.string(), "0,170,0",
                   "110,200,0", "200,220,0", "255,200,0", "255,140,0", "240,70,0", "200,0,0"});
  ASSERT_TRUE(colours.started && colours.exit_code == 0) << colours.output;
  std::istringstream counts(colours.output);
  int pixels = 0, colour = 0;
  while (counts >> pixels) {
    EXPECT_GT(pixels, 50) << "legend colour " << colour << " of 7 barely in the screenshot";
    ++colour;
  }
  EXPECT_EQ(colour, 7) << colours.output;
  const auto embedded = run_scenario("embedded", kHill + " --end 120");
  for (const char* key : {"co2_g", "fuel_g", "distance_km"}) {
    EXPECT_NEAR(summary(out)["totals"][key].get<double>() / summary(embedded)["totals"][key].get<double>(), 1.0, 1e-9)
        << key;
  }
  expect_conserved(out);
}

TEST(Run, ModelsComeFromParamsFleetOrGeneric) {
  const auto out = run_scenario("generic", kUnmapped + " --on-missing generic");
  EXPECT_EQ(summary(out)["counts"]["generic_model_vehicles"].get<int>(), 5);
  const auto rows = read_csv(out / "vehicles.csv");
  ASSERT_GT(rows.size(), 1u);
  EXPECT_EQ(rows[1][2], "generic:passenger");
  const auto hill = run_scenario("hill", kHill);
  EXPECT_NE(read_csv(hill / "vehicles.csv")[1][2].find("paper_vehicle_6.vehicle.json"), std::string::npos);
}

TEST(Run, BadInputFailsClearly) {
  const auto out = temp_path("run_bad").string();
  const struct {
    std::string arguments, expected;
  } cases[] = {
      {"run /nonexistent.sumocfg --out " + out, "/nonexistent.sumocfg"},
      {"run " + temp_file("broken.sumocfg", "<configuration><input>").string() + " --out " + out, "broken.sumocfg"},
      {"run " + kUnmapped + " --out " + out, "vType 'unmapped'"},
      {"run " + kUnmapped + " --out " + out + " --fleet " +
           temp_file("missing_model.csv", "unmapped,/nonexistent/car.vehicle.json\n").string(),
       "/nonexistent/car.vehicle.json"},
      {"run " + kHill + " --out " + out + " --effect warp_drive=1", "warp_drive"},
      {"run " + kUnmapped + " --out " + out + " --fleet " +
           temp_file("typo_fleet.csv", "unmaped," + source_path("calibrations/paper_vehicle_4.vehicle.json") + "\n")
               .string(),
       "typo_fleet.csv: line 1: vType 'unmaped' is not in the scenario"},
      {"run " + kHill + " --out " + out + " --on-missing maybe", "--on-missing"},
      {"run " + kHill + " --out " + out + " --ac sometimes", "--ac: unknown mode 'sometimes'"},
      {"run " + kHill + " --out " + out + " --ambient-c 35 --humidity-pct 60", "--humidity-pct: takes effect only"},
      {"run " + kHill + " --out " + out + " --ac on --humidity-pct 120", "--humidity-pct: 120"},
      {"run " + kHill + " --out " + out + " --ac on --effect auxiliary_load_ambient=0.1", "count the compressor twice"},
  };
  for (const auto& c : cases) {
    const CliRun r = run_cli(c.arguments);
    EXPECT_NE(r.status, 0) << c.arguments;
    EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.arguments << "\n" << r.out;
  }
  // SUMO's own message is passed on.
  const CliRun broken = run_cli("run " + temp_path("broken.sumocfg").string() + " --out " + out);
  EXPECT_NE(broken.out.find("Error"), std::string::npos) << broken.out;
}

// True once LOG shows a progress line past t = 0 s: SUMO has loaded and the run is stepping.
bool run_is_stepping(const std::filesystem::path& log) {
  const std::string text = read_file(log);
  const std::string marker = "lab2road run: t ";
  for (std::size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
    const char digit = at + marker.size() < text.size() ? text[at + marker.size()] : '0';
    if (digit >= '1' && digit <= '9') return true;
  }
  return false;
}

TEST(Run, InterruptLeavesCompletePartialOutputs) {
  const auto out = temp_path("run_interrupted");
  const auto log = temp_path("run_interrupted.log");
  std::filesystem::remove_all(out);
  // A log left by an earlier test process of the same pid would read as stepping before the child
  // has truncated it, and the signal would come before the run's handler is in place.
  std::filesystem::remove(log);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string out_arg = out.string();
    FILE* const file = std::fopen(log.c_str(), "w");
    if (file == nullptr || dup2(fileno(file), STDERR_FILENO) < 0) _exit(126);
    execl(LAB2ROAD_BINARY, LAB2ROAD_BINARY, "run", kTown.c_str(), "--out", out_arg.c_str(), nullptr);
    _exit(127);
  }
  // Interrupted once it steps (its progress line, every second), not after a fixed time: a slow
  // build (the sanitizers') takes longer to load the scenario.
  for (int tries = 0; tries < 6000 && !run_is_stepping(log); ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << read_file(log);
  EXPECT_EQ(WEXITSTATUS(status), 1) << "a stopped run is not a success\n" << read_file(log);
  const auto s = summary(out);
  EXPECT_TRUE(s["partial"].get<bool>());
  EXPECT_GT(s["simulated_s"].get<double>(), 0.0);
  EXPECT_LT(s["simulated_s"].get<double>(), 4000.0);
  expect_conserved(out);
}

}  // namespace
}  // namespace lab2road::test
