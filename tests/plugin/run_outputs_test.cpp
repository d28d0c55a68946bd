// What a run writes, from an accounting filled here: edges.csv has the shared column names (the study
// reads it by them) and one row per edge and interval with vehicles, its CO2 adding up to the network's;
// a name with a comma stays one cell. Pure writing, no SUMO.
#include "run_outputs.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/output_text.hpp"
#include "plugin_test_support.hpp"

namespace lab2road {
namespace {

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(RunOutputs, EdgesCsvHasTheSharedColumnsAndAddsUpToTheNetwork) {
  Accounting accounting(60.0);
  TripRecord a, b;
  a.vehicle_id = "car,1";  // a comma in an id: one quoted cell
  b.vehicle_id = "car2";
  const std::size_t up = accounting.edge_index("up"), odd = accounting.edge_index("odd,edge");
  // Electricity (the last field, Wh) drawn, then given back (recuperation, negative): sums stay signed.
  accounting.add(up, 10.0, {2.0, 0.6, 0.01, 1.0, 0.0, 40.0}, true, a);
  accounting.add(odd, 70.0, {3.0, 0.9, 0.02, 1.0, 0.0, -15.0}, false, a);
  accounting.add(up, 75.0, {5.0, 1.6, 0.03, 1.0}, false, b);
  accounting.finish_trip(std::move(a));
  accounting.finish_trip(std::move(b));
  const std::filesystem::path dir = test::fresh_test_dir();
  prepare_run_outputs(dir);
  write_run_outputs(dir, accounting, nlohmann::json::object(), RunReport{}, 0, false, 200.0);

  const std::vector<std::string> edges = lines_of(dir / "edges.csv");
  ASSERT_FALSE(edges.empty());
  // The shared columns, then the electricity's (after SUMO's when compared): readers by number keep working.
  EXPECT_EQ(edges[0], edges_csv::header() + ",electricity_wh,electricity_co2_g");
  const std::vector<std::string> header = csv_record(edges[0]);
  ASSERT_EQ(header.size(), std::size(edges_csv::kColumns) + 2);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(column(edges_csv::kCo2_g), header.size());
  // One row per edge and interval with vehicles on it: up in both intervals, odd,edge in the second.
  ASSERT_EQ(edges.size(), 4u);
  double co2_g = 0.0, km = 0.0, wh = 0.0, grid_g = 0.0;
  bool odd_seen = false;
  for (std::size_t i = 1; i < edges.size(); ++i) {
    const std::vector<std::string> cells = csv_record(edges[i]);
    ASSERT_EQ(cells.size(), header.size()) << edges[i];
    co2_g += std::stod(cells[column(edges_csv::kCo2_g)]);
    km += std::stod(cells[column(edges_csv::kDistance_km)]);
    wh += std::stod(cells[column(edges_csv::kElectricity_wh)]);
    grid_g += std::stod(cells[column(edges_csv::kElectricityCo2_g)]);
    odd_seen |= cells[column(edges_csv::kEdge)] == "odd,edge";
  }
  EXPECT_TRUE(odd_seen);
  EXPECT_NEAR(co2_g, 10.0, 1e-9);
  EXPECT_NEAR(km, 0.06, 1e-12);
  EXPECT_NEAR(wh, 25.0, 1e-12);
  EXPECT_NEAR(grid_g, 200.0 * 25.0 / 1000.0, 1e-12);           // the intensity times the kWh
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));  // written last, after the others
}

TEST(RunOutputs, TheHeaderIsTheColumnNamesInOrder) {
  std::string joined;
  for (const char* c : edges_csv::kColumns) {
    if (!joined.empty()) joined += ',';
    joined += c;
  }
  EXPECT_EQ(edges_csv::header(), joined);
  EXPECT_EQ(edges_csv::header().rfind("interval_begin_s,interval_end_s,edge,co2_g", 0), 0u);
}

}  // namespace
}  // namespace lab2road
