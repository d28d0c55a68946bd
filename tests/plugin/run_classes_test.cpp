// `lab2road run` on scenarios with every vehicle class, on real SUMO: SUMO's own shipped A10KW motorway
// (cars and trucks, copied to a temporary folder) and the project's mixed_city (cars, vans, a bus line,
// trucks, a tractor-trailer, two-wheelers, an electric car, bicycles, pedestrians). Each scenario runs
// once per option set; the tests share the run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"
#include "process.hpp"

namespace lab2road::test {
namespace {

const std::filesystem::path kSumoGame = sumo_home() / "tools/game";
const std::string kMixedCity = source_path("scenarios/mixed_city/mixed_city.sumocfg");

struct ClassRun {
  std::filesystem::path out;
  CliRun cli;
  nlohmann::json summary;
  std::vector<std::map<std::string, std::string>> vehicles;  // vehicles.csv rows by column
};

ClassRun run_into(const std::string& name, const std::string& arguments) {
  ClassRun run;
  run.out = temp_path("classes_" + name);
  std::filesystem::remove_all(run.out);
  run.cli = run_cli("run " + arguments + " --quiet --out " + run.out.string());
  if (run.cli.status != 0) return run;
  run.summary = nlohmann::json::parse(read_file(run.out / "summary.json"));
  const auto rows = read_csv(run.out / "vehicles.csv");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) row[rows[0][c]] = rows[r][c];
    run.vehicles.push_back(std::move(row));
  }
  return run;
}

// SUMO's A10KW as shipped, in a folder of its own (SUMO writes its outputs beside the configuration).
const std::filesystem::path& a10kw_scenario() {
  static const std::filesystem::path sumocfg = [] {
    const auto scenario = temp_path("a10kw_scenario");
    std::filesystem::remove_all(scenario);
    std::filesystem::create_directories(scenario);
    std::filesystem::copy(kSumoGame / "A10KW", scenario / "A10KW", std::filesystem::copy_options::recursive);
    std::filesystem::copy_file(kSumoGame / "A10KW.sumocfg", scenario / "A10KW.sumocfg");
    std::filesystem::copy_file(kSumoGame / "input_additional.add.xml", scenario / "input_additional.add.xml");
    return scenario / "A10KW.sumocfg";
  }();
  return sumocfg;
}

const ClassRun& a10kw() {
  static const ClassRun run = run_into("a10kw", a10kw_scenario().string() + " --on-missing generic --end 200");
  return run;
}

const ClassRun& mixed_city_generic() {
  static const ClassRun run = run_into("mixed_generic", kMixedCity + " --on-missing generic");
  return run;
}

const ClassRun& mixed_city_sumo() {
  static const ClassRun run = run_into("mixed_sumo", kMixedCity + " --on-missing sumo");
  return run;
}

const ClassRun& mixed_city_limited() {
  static const ClassRun run = run_into("mixed_limited", kMixedCity + " --on-missing generic --speed-limit all=20");
  return run;
}

double sum_of(const std::vector<std::map<std::string, std::string>>& rows, const std::string& column) {
  double total = 0.0;
  for (const auto& row : rows) total += std::strtod(row.at(column).c_str(), nullptr);
  return total;
}

// edges.csv, vehicles.csv and network.csv add up to summary.json's totals, and the classes to the
// vehicles.
void expect_conserved(const ClassRun& run) {
  const auto totals = run.summary["totals"];
  for (const char* file : {"edges.csv", "network.csv"}) {
    const auto rows = read_csv(run.out / file);
    std::size_t co2_column = 0, km_column = 0;
    for (std::size_t c = 0; c < rows[0].size(); ++c) {
      if (rows[0][c] == "co2_g") co2_column = c;
      if (rows[0][c] == "distance_km") km_column = c;
    }
    double co2_g = 0.0, km = 0.0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      co2_g += std::stod(rows[r][co2_column]);
      km += std::stod(rows[r][km_column]);
    }
    EXPECT_NEAR(co2_g / totals["co2_g"].get<double>(), 1.0, 1e-9) << file;
    EXPECT_NEAR(km / totals["distance_km"].get<double>(), 1.0, 1e-9) << file;
  }
  EXPECT_NEAR(sum_of(run.vehicles, "co2_g") / totals["co2_g"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(sum_of(run.vehicles, "distance_km") / totals["distance_km"].get<double>(), 1.0, 1e-9);
  double class_co2_g = 0.0, class_km = 0.0;
  std::size_t class_vehicles = 0;
  for (const auto& [name, c] : run.summary["classes"].items()) {
    class_co2_g += c["co2_g"].get<double>();
    class_km += c["distance_km"].get<double>();
    class_vehicles += c["vehicles"].get<std::size_t>();
  }
  EXPECT_NEAR(class_co2_g / totals["co2_g"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(class_km / totals["distance_km"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(class_vehicles, run.summary["counts"]["vehicles"].get<std::size_t>());
  EXPECT_EQ(class_vehicles, run.vehicles.size());
}

TEST(RunClasses, SumosA10kwRunsWithTrucksModelled) {
  const ClassRun& run = a10kw();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  EXPECT_EQ(run.cli.out.find("has no model"), std::string::npos) << run.cli.out;
  const auto& classes = run.summary["classes"];
  ASSERT_TRUE(classes.contains("passenger")) << classes.dump();
  ASSERT_TRUE(classes.contains("truck")) << classes.dump();
  EXPECT_EQ(classes.size(), 2u) << "A10KW has cars and trucks only: " << classes.dump();
  // Physics, not a copied number: a 13 t truck emits several times a 1.35 t car's CO2 per km.
  EXPECT_GT(classes["truck"]["co2_gkm"].get<double>(), 2.5 * classes["passenger"]["co2_gkm"].get<double>());
  for (const auto& vehicle : run.vehicles) {
    const bool truck = vehicle.at("vclass") == "truck";
    EXPECT_EQ(vehicle.at("class"), truck ? "truck" : "passenger") << vehicle.at("vehicle");
    EXPECT_EQ(vehicle.at("model"), truck ? "generic:truck" : "generic:passenger") << vehicle.at("vehicle");
  }
  EXPECT_EQ(run.summary["counts"]["generic_model_vehicles"].get<std::size_t>(), run.vehicles.size());
  // The run's last lines say the classes.
  EXPECT_NE(run.cli.out.find("  truck: "), std::string::npos) << run.cli.out;
  EXPECT_NE(run.cli.out.find("  passenger: "), std::string::npos) << run.cli.out;
  expect_conserved(run);
}

TEST(RunClasses, WithoutAModelTheErrorOffersWhatWasNotGiven) {
  const auto out = temp_path("classes_a10kw_error");
  const CliRun r = run_cli("run " + a10kw_scenario().string() + " --end 60 --quiet --out " + out.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--on-missing generic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vType '"), std::string::npos) << r.out;
}

// A car's test mass on a truck would make it weigh as a car: the override is a car's, so a truck's
// model is an error naming its class, and the same override on a car-only scenario takes effect
// (tests/plugin/run_test.cpp, "model_heavy").
TEST(RunClasses, ACarsMassOverrideOnATruckIsAnError) {
  const auto out = temp_path("classes_a10kw_mass");
  for (const char* override_option : {"--mass-kg 1600", "--road-load 150,0.5,0.04"}) {
    const CliRun r = run_cli("run " + a10kw_scenario().string() + " --on-missing generic " + override_option +
                             " --end 60 --quiet --out " + out.string());
    EXPECT_NE(r.status, 0) << override_option;
    EXPECT_NE(r.out.find("class truck"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--mass-kg and --road-load"), std::string::npos) << r.out;
  }
}

TEST(RunClasses, MixedCityAccountsEveryVehicleByClass) {
  const ClassRun& run = mixed_city_generic();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  const auto& classes = run.summary["classes"];
  for (const char* name :
       {"passenger", "delivery", "bus", "truck", "trailer", "motorcycle", "moped", "electric_passenger"}) {
    ASSERT_TRUE(classes.contains(name)) << name << " in " << classes.dump();
    EXPECT_GT(classes[name]["vehicles"].get<std::size_t>(), 0u) << name;
    EXPECT_GT(classes[name]["distance_km"].get<double>(), 0.0) << name;
  }
  // No tailpipe: an electric car drives and emits nothing.
  EXPECT_EQ(classes["electric_passenger"]["co2_g"].get<double>(), 0.0);
  // Heavier classes emit more per km than the car, the two-wheelers less.
  const double car_gkm = classes["passenger"]["co2_gkm"].get<double>();
  for (const char* heavy : {"bus", "truck", "trailer"})
    EXPECT_GT(classes[heavy]["co2_gkm"].get<double>(), car_gkm) << heavy;
  for (const char* light : {"motorcycle", "moped"})
    EXPECT_LT(classes[light]["co2_gkm"].get<double>(), car_gkm) << light;
  // Bicycles and pedestrians are left out and counted.
  const auto& excluded = run.summary["counts"]["excluded"];
  EXPECT_GT(excluded.value("bicycle", 0u), 0u) << excluded.dump();
  EXPECT_GT(excluded.value("pedestrian", 0u), 0u) << excluded.dump();
  std::set<std::string> vclasses;
  for (const auto& vehicle : run.vehicles) {
    vclasses.insert(vehicle.at("vclass"));
    EXPECT_NE(vehicle.at("vclass"), "bicycle") << vehicle.at("vehicle");
    // The vClass-less car-shaped vType is a car by its emission class.
    if (vehicle.at("vtype") == "car_ignoring") {
      EXPECT_EQ(vehicle.at("class"), "passenger");
    }
    if (vehicle.at("vtype") == "car_petrol") {
      EXPECT_NE(vehicle.at("model").find("paper_vehicle_6.vehicle.json"), std::string::npos);
    }
  }
  EXPECT_TRUE(vclasses.count("ignoring")) << "the scenario has a vType of vClass ignoring";
  EXPECT_NE(run.cli.out.find("bicycle: "), std::string::npos) << run.cli.out;
  expect_conserved(run);
}

TEST(RunClasses, OnMissingSumoLabelsSumosModel) {
  const ClassRun& run = mixed_city_sumo();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  EXPECT_EQ(run.summary["parameters"]["on_missing"], "sumo");
  std::size_t on_sumo = 0;
  for (const auto& vehicle : run.vehicles) {
    const std::string& model = vehicle.at("model");
    if (vehicle.at("vtype") == "car_petrol") {
      EXPECT_NE(model.find("paper_vehicle_6"), std::string::npos) << "a named model stays ours";
    } else if (vehicle.at("class") == "electric_passenger") {
      EXPECT_EQ(model, "generic:electric_passenger");
    } else {
      EXPECT_EQ(model.rfind("sumo:", 0), 0u) << vehicle.at("vehicle") << ": " << model;
      EXPECT_GT(model.size(), 5u) << "the emission class is named";
      ++on_sumo;
    }
  }
  EXPECT_GT(on_sumo, 0u);
  expect_conserved(run);
}

TEST(RunClasses, MixedCityIsReadInItsPublishedFormAndWritesValidEdgedata) {
  // The form the issue asks for: a <sumoConfiguration> root and a gzipped network, nothing plain beside it.
  const std::string cfg = read_file(kMixedCity);
  EXPECT_NE(cfg.find("<sumoConfiguration>"), std::string::npos);
  EXPECT_NE(cfg.find("\"mixed_city.net.xml.gz\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(source_path("scenarios/mixed_city/mixed_city.net.xml")));
  const ClassRun& run = mixed_city_generic();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  // The 4 x 4 grid has 48 road edges; all of them came from SUMO, the grid's lane shapes included.
  EXPECT_EQ(run.summary["network"]["edges"].get<int>(), 48) << run.summary["network"].dump();
  for (const char* file : {"edgedata.xml", "edgedata_total.xml"}) {
    const ProcessResult lint =
        run_program({"xmllint", "--noout", "--schema", sumo_schema("meandata_file.xsd"), (run.out / file).string()});
    EXPECT_TRUE(lint.started && lint.exit_code == 0) << file << ": " << lint.output;
  }
}

// Per vehicle id: travel time of those that arrived.
std::map<std::string, double> travel_times_s(const ClassRun& run) {
  std::map<std::string, double> times;
  for (const auto& vehicle : run.vehicles) {
    if (vehicle.at("status") != "arrived") continue;
    times[vehicle.at("vehicle")] = std::stod(vehicle.at("arrival_s")) - std::stod(vehicle.at("depart_s"));
  }
  return times;
}

TEST(RunClasses, MixedCitysSpeedLimitTakesEffect) {
  const ClassRun& base = mixed_city_generic();
  const ClassRun& limited = mixed_city_limited();
  ASSERT_EQ(base.cli.status, 0) << base.cli.out;
  ASSERT_EQ(limited.cli.status, 0) << limited.cli.out;
  // Set on every road edge of the gzipped network SUMO loaded.
  const auto& limits = limited.summary["parameters"]["speed_limits"];
  ASSERT_EQ(limits.size(), 1u) << limits.dump();
  EXPECT_EQ(limits[0]["edges"].get<int>(), limited.summary["network"]["edges"].get<int>());
  // The same vehicles, where both runs brought them to their end, take longer at 20 km/h than at 50.
  const auto base_s = travel_times_s(base), limited_s = travel_times_s(limited);
  double base_total_s = 0.0, limited_total_s = 0.0;
  std::size_t both = 0;
  for (const auto& [id, seconds] : limited_s) {
    if (const auto it = base_s.find(id); it != base_s.end()) {
      base_total_s += it->second;
      limited_total_s += seconds;
      ++both;
    }
  }
  ASSERT_GT(both, 100u);
  EXPECT_GT(limited_total_s, 1.1 * base_total_s) << both << " vehicles";
  // The fleet's mean speed stays below the limit times SUMO's largest speed factor (1.2: speedDev
  // 0.1, cut at 2 deviations).
  const double km = limited.summary["totals"]["distance_km"].get<double>();
  const double hours = limited.summary["totals"]["vehicle_s"].get<double>() / 3600.0;
  EXPECT_LT(km / hours, 20.0 * 1.2);
  const double base_co2_g = base.summary["totals"]["co2_g"].get<double>();
  EXPECT_GT(std::abs(limited.summary["totals"]["co2_g"].get<double>() / base_co2_g - 1.0), 0.01)
      << "CO2 changes with the limit";
  expect_conserved(limited);
}

}  // namespace
}  // namespace lab2road::test
