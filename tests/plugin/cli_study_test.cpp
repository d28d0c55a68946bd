// `lab2road study` on real SUMO: a small study on the hill road, run as a user runs it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace lab2road::test {
namespace {

const std::string kStudy = source_path("tests/plugin/scenarios/hill_road/study.json");
const std::string kHill = source_path("tests/plugin/scenarios/hill_road/hill.sumocfg");

std::map<std::string, std::vector<std::string>> comparison_rows(const std::filesystem::path& dir) {
  std::map<std::string, std::vector<std::string>> rows;
  for (const auto& row : read_csv(dir / "comparison.csv")) {
    if (!row.empty() && row[0] != "variant") rows[row[0]] = row;
  }
  return rows;
}

double change_pct(const std::vector<std::string>& row) { return std::stod(row[9]); }
double change_ci(const std::vector<std::string>& row) { return std::stod(row[10]); }

TEST(Study, RunsVariantsAndComparesThemWithKnownDirections) {
  const auto dir = temp_path("study");
  std::filesystem::remove_all(dir);
  const CliRun r = run_cli("study " + kStudy + " --out " + dir.string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  auto rows = comparison_rows(dir);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows["baseline"][1], "3");
  EXPECT_GT(change_pct(rows["hot_day_ac"]), change_ci(rows["hot_day_ac"]));        // A/C raises CO2
  EXPECT_GT(change_pct(rows["payload_300kg"]), change_ci(rows["payload_300kg"]));  // payload raises it
  EXPECT_LT(std::abs(change_pct(rows["baseline_again"])), 0.5);                    // only noise
  EXPECT_TRUE(std::filesystem::exists(dir / "comparison.md"));
  const std::string diff = read_file(dir / "diff_payload_300kg_signed.xml");
  EXPECT_NE(diff.find("co2_g_diff"), std::string::npos);
  // The runs' file is SUMO meandata, valid against SUMO's schema; the view colours the signed one.
  const ProcessResult lint =
      run_program({"xmllint", "--noout", "--schema", "/usr/share/sumo/data/xsd/meandata_file.xsd",
                   (dir / "diff_payload_300kg.xml").string()});
  EXPECT_TRUE(lint.started && lint.exit_code == 0) << lint.output;
  EXPECT_NE(read_file(dir / "diff_payload_300kg.view.xml").find("edgeData=\"CO2_abs\""), std::string::npos);
  // Per edge: every edge of the payload variant emits more than in the baseline.
  std::size_t payload_edges = 0;
  for (const auto& row : read_csv(dir / "comparison_edges.csv")) {
    if (row.size() < 5 || row[1] != "payload_300kg") continue;
    ++payload_edges;
    EXPECT_GT(std::stod(row[4]), 0.0) << row[0];
  }
  EXPECT_GT(payload_edges, 0u);
  for (const char* png : {"variants.png", "map_hot_day_ac.png", "map_payload_300kg.png"}) {
    const std::string bytes = read_file(dir / png);
    EXPECT_GT(bytes.size(), 10'000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }

  // The baseline is exactly a plain run with the same arguments.
  const auto plain = temp_path("study_plain");
  const CliRun p = run_cli("run " + kHill + " --out " + plain.string() + " --seed 2 --quiet --ambient-c 35");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(read_file(plain / "edges.csv"), read_file(dir / "baseline" / "seed_2" / "edges.csv"));
  EXPECT_EQ(read_file(plain / "vehicles.csv"), read_file(dir / "baseline" / "seed_2" / "vehicles.csv"));

  // It resumes: a second call runs nothing again and compares the same.
  const auto before = std::filesystem::last_write_time(dir / "payload_300kg" / "seed_1" / "summary.json");
  const CliRun again = run_cli("study " + kStudy + " --out " + dir.string());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("12 resumed"), std::string::npos) << again.out;
  EXPECT_EQ(std::filesystem::last_write_time(dir / "payload_300kg" / "seed_1" / "summary.json"), before);
  EXPECT_EQ(comparison_rows(dir), rows);
}

TEST(Study, UnderMpiTheRanksShareTheRunsAndTheComparisonIsTheLocalOne) {
  if (run_cli_command("command -v mpirun").status != 0) GTEST_SKIP() << "no mpirun (openmpi-bin)";
  const auto local = temp_path("study_local"), mpi = temp_path("study_mpi");
  std::filesystem::remove_all(local);
  std::filesystem::remove_all(mpi);
  ASSERT_EQ(run_cli("study " + kStudy + " --out " + local.string() + " --jobs 2").status, 0);
  const std::string as_root = geteuid() == 0 ? " --allow-run-as-root" : "";
  const CliRun r = run_cli_command("mpirun --oversubscribe" + as_root + " -np 2 " + std::string(LAB2ROAD_BINARY) +
                                   " study " + kStudy + " --out " + mpi.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("rank 0 of 2"), std::string::npos) << r.out;  // MPI was there, not two local studies
  EXPECT_EQ(read_file(mpi / "comparison.csv"), read_file(local / "comparison.csv"));
  EXPECT_EQ(read_file(mpi / "diff_payload_300kg.xml"), read_file(local / "diff_payload_300kg.xml"));
}

TEST(Study, AFailedRunIsReportedAndTheRestGoesOn) {
  const auto dir = temp_path("study_failing");
  std::filesystem::remove_all(dir);
  const auto study = temp_file("failing_study.json", R"({"scenario": ")" + kHill + R"(", "seeds": [1],
      "variants": [{"name": "crowded", "demand_scale": 2}, {"name": "lighter", "effects": {"payload_mass": -100}}]})");
  std::filesystem::create_directories(dir / "crowded" / "seed_1");
  // A directory where the run's summary.json should go: the run cannot write its outputs.
  std::filesystem::create_directories(dir / "crowded" / "seed_1" / "summary.json" / "blocked");
  const CliRun r = run_cli("study " + study.string() + " --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("failed: crowded seed 1"), std::string::npos) << r.out;
  const auto rows = comparison_rows(dir);
  EXPECT_EQ(rows.at("lighter")[1], "1");  // the others ran
  EXPECT_EQ(rows.at("crowded")[1], "0");
}

TEST(Study, AFleetOfLighterCarsLowersCo2) {
  // The hill road's vType as the heavy SUV in the baseline, as the small 1.2 L hatchback in the variant.
  const auto dir = temp_path("study_fleet");
  std::filesystem::remove_all(dir);
  const std::string calibrations = source_path("calibrations/");
  const auto heavy =
      temp_file("heavy_fleet.csv", "vtype,model\nsmall_petrol," + calibrations + "paper_vehicle_5.vehicle.json\n");
  const auto light =
      temp_file("light_fleet.csv", "vtype,model\nsmall_petrol," + calibrations + "paper_vehicle_6.vehicle.json\n");
  const auto study = temp_file("fleet_study.json", R"({"scenario": ")" + kHill + R"(", "seeds": [1, 2],
      "baseline": {"fleet": ")" + heavy.string() + R"("},
      "variants": [{"name": "lighter_fleet", "fleet": ")" +
                                                       light.string() + R"("}]})");
  const CliRun r = run_cli("study " + study.string() + " --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = comparison_rows(dir);
  EXPECT_LT(change_pct(rows.at("lighter_fleet")), -change_ci(rows.at("lighter_fleet")));
}

// The hill's cars electric in the variant: its electricity at the wall beside the tailpipe CO2, the
// grid's CO2 the study's intensity times the kWh, and tailpipe and grid together below the
// combustion baseline (a compact electric car's ~0.2 kWh/km at 250 g/kWh is ~50 g/km, a petrol
// car's tailpipe three times that).
TEST(Study, ElectricCarsShowTheirElectricityAndItsGridCo2BesideTheTailpipe) {
  const auto dir = temp_path("study_electric");
  std::filesystem::remove_all(dir);
  const auto spec = temp_file("study_ev.vehicle.json", R"({"id": "ev", "powertrain": "electric",
      "vehicle": {"test_mass_kg": 1758, "f0_n": 135.7, "f1_n_per_kmh": 0.042, "f2_n_per_kmh2": 0.0369}})");
  const auto fleet = temp_file("electric_fleet.csv", "vtype,model\nsmall_petrol," + spec.string() + "\n");
  const auto study = temp_file("electric_study.json", R"({"scenario": ")" + kHill + R"(", "seeds": [1, 2],
      "end_s": 200, "baseline": {"grid_co2_g_per_kwh": 250},
      "variants": [{"name": "electric", "fleet": ")" + fleet.string() +
                                                          R"("}]})");
  const CliRun r = run_cli("study " + study.string() + " --out " + dir.string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto table = read_csv(dir / "comparison.csv");
  ASSERT_GE(table.size(), 3u);
  std::map<std::string, std::map<std::string, double>> rows;
  for (std::size_t k = 1; k < table.size(); ++k) {
    for (std::size_t c = 1; c < table[0].size(); ++c) rows[table[k][0]][table[0][c]] = std::stod(table[k][c]);
  }
  const auto& base = rows.at("baseline");
  const auto& electric = rows.at("electric");
  EXPECT_EQ(base.at("electricity_kwh"), 0.0);
  EXPECT_GT(electric.at("electricity_kwh"), 0.0);
  EXPECT_NEAR(electric.at("electricity_co2_kg"), 250.0 * electric.at("electricity_kwh") / 1000.0,
              1e-9 * electric.at("electricity_co2_kg"));
  EXPECT_NEAR(electric.at("electricity_change_kwh"), electric.at("electricity_kwh"), 1e-9);
  EXPECT_EQ(electric.at("co2_change_pct"), -100.0);  // no tailpipe left
  EXPECT_GT(electric.at("co2_with_grid_change_pct"), -100.0);
  EXPECT_LT(electric.at("co2_with_grid_change_pct"), -40.0);
  EXPECT_NE(read_file(dir / "comparison.md").find("electricity kWh"), std::string::npos);
  // The intensity reached the runs.
  const auto summary = nlohmann::json::parse(read_file(dir / "electric" / "seed_1" / "summary.json"));
  EXPECT_EQ(summary["parameters"]["grid_co2_g_per_kwh"].get<double>(), 250.0);
}

TEST(Study, AMissingCalibrationFailsBeforeAnythingRuns) {
  const auto dir = temp_path("study_missing_model");
  std::filesystem::remove_all(dir);
  const auto fleet = temp_file("missing_model_fleet.csv", "vtype,model\nsmall_petrol,/no/such/car.vehicle.json\n");
  const auto study = temp_file(
      "missing_model_study.json",
      R"({"scenario": ")" + kHill + R"(", "variants": [{"name": "x", "fleet": ")" + fleet.string() + R"("}]})");
  const CliRun r = run_cli("study " + study.string() + " --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("/no/such/car.vehicle.json"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "baseline"));
}

TEST(Study, BadStudiesFailBeforeAnythingRuns) {
  const auto dir = temp_path("study_bad");
  std::filesystem::remove_all(dir);
  const auto study = temp_file(
      "bad_study.json", R"({"scenario": ")" + kHill + R"(", "variants": [{"name": "x", "effects": {"roof_box": 1}}]})");
  const CliRun r = run_cli("study " + study.string() + " --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("roof_box"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "baseline"));
}

}  // namespace
}  // namespace lab2road::test
