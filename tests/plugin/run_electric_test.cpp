// `lab2road run` with electric vehicles on real SUMO: the hill with combustion cars, SUMO's electric
// vClass, an Energy-class van with SUMO's battery capacity and a zero-emission bus
// (tests/plugin/scenarios/hill_road/electric.sumocfg). Electricity at the wall in every output,
// conserved over edges, trips and network; its grid CO2 apart from the tailpipe's.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "process.hpp"

namespace lab2road::test {
namespace {

const std::string kElectricHill = source_path("tests/plugin/scenarios/hill_road/electric.sumocfg");
constexpr double kGrid_g_per_kwh = 412.5;

struct ElectricRun {
  std::filesystem::path out;
  CliRun cli;
  nlohmann::json summary;
};

using Rows = std::vector<std::map<std::string, std::string>>;

// A CSV's rows by column name.
Rows rows_of(const std::filesystem::path& file) {
  const auto table = read_csv(file);
  Rows rows;
  for (std::size_t r = 1; r < table.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < table[0].size() && c < table[r].size(); ++c) row[table[0][c]] = table[r][c];
    rows.push_back(std::move(row));
  }
  return rows;
}

double value(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::stod(row.at(column));
}

ElectricRun run_into(const std::string& name, const std::string& arguments) {
  ElectricRun run;
  run.out = temp_path("electric_" + name);
  std::filesystem::remove_all(run.out);
  run.cli = run_cli("run " + kElectricHill + " " + arguments + " --quiet --out " + run.out.string());
  if (run.cli.status == 0) run.summary = nlohmann::json::parse(read_file(run.out / "summary.json"));
  return run;
}

const ElectricRun& tank_to_wheel() {
  static const ElectricRun run = run_into("ttw", "--end 240 --interval 60");
  return run;
}

const ElectricRun& with_grid() {
  static const ElectricRun run = run_into("grid", "--end 240 --interval 60 --grid-co2-g-per-kwh 412.5");
  return run;
}

TEST(RunElectric, ElectricVehiclesDrawElectricityAndCombustionCarsNone) {
  const ElectricRun& run = tank_to_wheel();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  std::size_t electric = 0, combustion = 0;
  for (const auto& vehicle : rows_of(run.out / "vehicles.csv")) {
    const std::string& id = vehicle.at("vehicle");
    if (vehicle.at("class").rfind("electric_", 0) == 0) {
      ++electric;
      // Over the whole hill (up and down, 2 km) the motor's and consumers' losses exceed what the
      // descent gives back: net energy drawn, and no tailpipe.
      if (vehicle.at("status") == "arrived") {
        EXPECT_GT(value(vehicle, "electricity_wh"), 0.0) << id;
      }
      EXPECT_EQ(value(vehicle, "co2_g"), 0.0) << id;
      EXPECT_EQ(value(vehicle, "fuel_g"), 0.0) << id;
      EXPECT_EQ(vehicle.at("model").rfind("generic:electric_", 0), 0u) << id << ": " << vehicle.at("model");
    } else {
      ++combustion;
      EXPECT_EQ(value(vehicle, "electricity_wh"), 0.0) << id;
      EXPECT_GT(value(vehicle, "co2_g"), 0.0) << id;
    }
  }
  EXPECT_EQ(electric, 17u);
  EXPECT_EQ(combustion, 12u);
  const auto& classes = run.summary["classes"];
  for (const char* name : {"electric_passenger", "electric_delivery", "electric_bus"}) {
    ASSERT_TRUE(classes.contains(name)) << classes.dump();
    EXPECT_GT(classes[name]["electricity_wh"].get<double>(), 0.0) << name;
    EXPECT_EQ(classes[name]["co2_g"].get<double>(), 0.0) << name;
  }
  // Physics, not a copied number: a 14.5 t bus draws more per km than a 1.35 t car.
  const auto wh_per_km = [&](const char* name) {
    return classes[name]["electricity_wh"].get<double>() / classes[name]["distance_km"].get<double>();
  };
  EXPECT_GT(wh_per_km("electric_bus"), 3.0 * wh_per_km("electric_passenger"));
  // A car's energy at the wall over a hill at 80 km/h: 100 to 400 Wh/km (the EPA's electric cars
  // use 150-250 Wh/km on the highway test).
  EXPECT_GT(wh_per_km("electric_passenger"), 100.0);
  EXPECT_LT(wh_per_km("electric_passenger"), 400.0);
  EXPECT_EQ(classes["passenger"]["electricity_wh"].get<double>(), 0.0);
}

TEST(RunElectric, TheAcOfAnElectricCarDrawsFromItsBattery) {
  // On a hot day the electric compressor's load comes out of the drive battery: more kWh for every
  // electric class, more CO2 for the combustion cars, whose compressor is on the crankshaft.
  const ElectricRun hot = run_into("hot", "--end 240 --interval 60 --ambient-c 35");
  const ElectricRun ac = run_into("hot_ac", "--end 240 --interval 60 --ambient-c 35 --ac on");
  ASSERT_EQ(hot.cli.status, 0) << hot.cli.out;
  ASSERT_EQ(ac.cli.status, 0) << ac.cli.out;
  for (const char* name : {"electric_passenger", "electric_delivery", "electric_bus"}) {
    EXPECT_GT(ac.summary["classes"][name]["electricity_wh"].get<double>(),
              hot.summary["classes"][name]["electricity_wh"].get<double>())
        << name;
  }
  EXPECT_GT(ac.summary["classes"]["passenger"]["co2_g"].get<double>(),
            hot.summary["classes"]["passenger"]["co2_g"].get<double>());
}

TEST(RunElectric, SumosBatteryCapacityIsTheModelsPack) {
  const ElectricRun& run = tank_to_wheel();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  for (const auto& vehicle : rows_of(run.out / "vehicles.csv")) {
    if (vehicle.at("vtype") == "ev_van") {
      EXPECT_EQ(vehicle.at("model"), "generic:electric_delivery:80kWh");
    }
    if (vehicle.at("vtype") == "ev_car") {
      EXPECT_EQ(vehicle.at("model"), "generic:electric_passenger");
    }
  }
}

// Down the hill's 5 % the electric vehicles recuperate: per km they draw less on the descents than on
// the climbs, and a descent's edge can be negative; the sums stay exact.
TEST(RunElectric, RecuperationDownhillMakesTheDescentCheaper) {
  const ElectricRun& run = tank_to_wheel();
  ASSERT_EQ(run.cli.status, 0) << run.cli.out;
  std::map<std::string, double> wh;
  for (const auto& edge : rows_of(run.out / "edges.csv")) wh[edge.at("edge")] += value(edge, "electricity_wh");
  // East: AB climbs, BC descends; west: CB climbs, BA descends.
  EXPECT_LT(wh["BC"], wh["AB"]);
  EXPECT_LT(wh["BA"], wh["CB"]);
  EXPECT_GT(wh["AB"], 0.0);
  for (const char* file : {"edgedata.xml", "edgedata_total.xml"}) {
    const ProcessResult lint =
        run_program({"xmllint", "--noout", "--schema", sumo_schema("meandata_file.xsd"), (run.out / file).string()});
    EXPECT_TRUE(lint.started && lint.exit_code == 0) << file << ": " << lint.output;
  }
  EXPECT_NE(read_file(run.out / "edgedata_total.xml").find("electricity_abs=\""), std::string::npos);
}

double column_sum(const Rows& rows, const std::string& column) {
  double sum = 0.0;
  for (const auto& row : rows) sum += value(row, column);
  return sum;
}

// Every vehicle-step adds the same energy to its edge, its trip and the network's interval.
TEST(RunElectric, ElectricityIsConservedOverEdgesTripsAndNetwork) {
  for (const ElectricRun* run : {&tank_to_wheel(), &with_grid()}) {
    ASSERT_EQ(run->cli.status, 0) << run->cli.out;
    const auto& totals = run->summary["totals"];
    for (const char* column : {"electricity_wh", "electricity_co2_g", "co2_g", "distance_km"}) {
      const double total = totals[column].get<double>();
      if (std::string(column) == "electricity_co2_g" && run == &tank_to_wheel()) {
        EXPECT_EQ(total, 0.0) << "no grid intensity given: none";
        continue;
      }
      ASSERT_GT(total, 0.0) << column;
      for (const char* file : {"edges.csv", "vehicles.csv", "network.csv"})
        EXPECT_NEAR(column_sum(rows_of(run->out / file), column) / total, 1.0, 1e-9) << column << ": " << file;
      double classes = 0.0;
      for (const auto& [name, c] : run->summary["classes"].items()) classes += c[column].get<double>();
      EXPECT_NEAR(classes / total, 1.0, 1e-9) << column << ": classes";
    }
  }
}

TEST(RunElectric, GridCo2IsTheIntensityTimesTheKwhAndApartFromTheTailpipe) {
  const ElectricRun& ttw = tank_to_wheel();
  const ElectricRun& grid = with_grid();
  ASSERT_EQ(ttw.cli.status, 0) << ttw.cli.out;
  ASSERT_EQ(grid.cli.status, 0) << grid.cli.out;
  EXPECT_EQ(grid.summary["parameters"]["grid_co2_g_per_kwh"].get<double>(), kGrid_g_per_kwh);
  EXPECT_EQ(ttw.summary["parameters"]["grid_co2_g_per_kwh"].get<double>(), 0.0);
  for (const char* file : {"edges.csv", "vehicles.csv", "network.csv"}) {
    for (const auto& row : rows_of(grid.out / file)) {
      const double expected_g = kGrid_g_per_kwh * value(row, "electricity_wh") / 1000.0;
      EXPECT_NEAR(value(row, "electricity_co2_g"), expected_g, 1e-12 * std::abs(expected_g) + 1e-12) << file;
    }
  }
  const auto& t = grid.summary["totals"];
  EXPECT_DOUBLE_EQ(t["electricity_co2_g"].get<double>(), kGrid_g_per_kwh * t["electricity_wh"].get<double>() / 1000.0);
  // Never added into the tailpipe's: the same run's co2_g and electricity as without a grid intensity.
  EXPECT_EQ(t["co2_g"].get<double>(), ttw.summary["totals"]["co2_g"].get<double>());
  EXPECT_EQ(t["electricity_wh"].get<double>(), ttw.summary["totals"]["electricity_wh"].get<double>());
}

TEST(RunElectric, ABadGridIntensityIsAnErrorNamingTheOption) {
  for (const char* bad : {"-1", "nan", "inf", "5000"}) {
    const auto out = temp_path("electric_bad_grid");
    const CliRun r = run_cli("run " + kElectricHill + " --end 10 --quiet --grid-co2-g-per-kwh " + std::string(bad) +
                             " --out " + out.string());
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.out.find("--grid-co2-g-per-kwh"), std::string::npos) << bad << ": " << r.out;
  }
}

}  // namespace
}  // namespace lab2road::test
