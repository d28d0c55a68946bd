// Every entry point that starts a program (the plot scripts of validate, diagnose and study; sumo-gui;
// a study's runs) with file names a shell would read as code: nothing is executed, the plots are made.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "io/output_text.hpp"

namespace lab2road::test {
namespace {

namespace fs = std::filesystem;

const std::string kData = LAB2ROAD_DATA_DIR;
const std::string kHillDir = source_path("tests/plugin/scenarios/hill_road/");

// A folder of its own per test, and the files that a shell reading a hostile name would create: in
// the working directory, which lab2road and every program it starts inherit from the test.
struct Sandbox {
  fs::path dir;
  std::string tag;
  explicit Sandbox(const std::string& name) : dir(temp_path(name)), tag(std::to_string(getpid()) + "_" + name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  std::string marker(int k) const { return "PWNED_" + tag + "_" + std::to_string(k); }
  // Quotes, `;`, `$( )`, backquotes, spaces, a leading '-' and, unless in XML, a newline.
  std::string hostile(const std::string& stem, bool newline = true) const {
    return "-" + stem + " x';touch " + marker(1) + ";'$(touch " + marker(2) + ")`touch " + marker(3) + "`" +
           (newline ? "\nend" : " end");
  }
  void expect_nothing_executed() const {
    for (int k = 1; k <= 3; ++k) {
      EXPECT_FALSE(fs::exists(fs::current_path() / marker(k))) << marker(k);
      EXPECT_FALSE(fs::exists(dir / marker(k))) << marker(k);
    }
  }
};

void expect_png(const fs::path& path) {
  const std::string bytes = read_file(path);
  EXPECT_GT(bytes.size(), 5'000u) << path;
  EXPECT_EQ(bytes.substr(1, 3), "PNG") << path;
}

// The hill road with its network and configuration under hostile names (no newline: an XML attribute
// turns it into a space); the routes stay where they are, their model paths relative to them.
fs::path hostile_hill_scenario(const Sandbox& box, const std::string& routes = kHillDir + "hill.rou.xml") {
  const std::string net = box.hostile("net", false) + ".net.xml";
  fs::copy_file(kHillDir + "hill.net.xml", box.dir / net);
  const fs::path sumocfg = box.dir / (box.hostile("scenario", false) + ".sumocfg");
  std::ofstream(sumocfg) << "<configuration>\n  <input>\n    <net-file value=\"" << xml_attribute(net)
                         << "\"/>\n    <route-files value=\"" << xml_attribute(routes)
                         << "\"/>\n  </input>\n  <time>\n    <step-length value=\"1\"/>\n  </time>\n</configuration>\n";
  return sumocfg;
}

// `lab2road gui ...` without a display: under xvfb-run (package xvfb), from an argument vector.
CliRun run_gui_words(const std::vector<std::string>& arguments) {
  std::vector<std::string> command{"xvfb-run", "-a", "-s", "-screen 0 1600x1200x24", LAB2ROAD_BINARY, "gui"};
  command.insert(command.end(), arguments.begin(), arguments.end());
  const ProcessResult result = run_program(command);
  return {result.started ? result.exit_code : -1, result.output};
}

TEST(HostileNames, ValidateReportRunsNothingAndPlots) {
  const Sandbox box("hostile_validate");
  const fs::path report = box.dir / box.hostile("report");
  const CliRun r = run_cli_words({"validate", "--vehicle", source_path("calibrations/camry_2018_xle_udds.model.json"),
                                  "--trip", kData + "/real/anl_d3_2018_toyota_camry/61811013_hwfet_x2.trip.csv",
                                  "--report=" + report.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("plots failed"), std::string::npos) << r.out;
  box.expect_nothing_executed();
  expect_png(report / "61811013_hwfet_x2.png");
  expect_png(report / "scatter.png");
}

TEST(HostileNames, DiagnoseReportRunsNothingAndPlots) {
  const Sandbox box("hostile_diagnose");
  const fs::path report = box.dir / box.hostile("report");
  const CliRun r =
      run_cli_words({"diagnose", "--model", source_path("calibrations/co2mpas_demo_wltp_h.model.json"), "--trip",
                     kData + "/co2mpas_demo/conventional_wltp_l.csv", "--trip-bags",
                     source_path("calibrations/co2mpas_demo_wltp_l.bags.csv"), "--report=" + report.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("plots failed"), std::string::npos) << r.out;
  box.expect_nothing_executed();
  expect_png(report / "cumulative_error.png");
  expect_png(report / "candidates.png");
}

TEST(HostileNames, StudyOfAHostileScenarioRunsNothingAndPlotsItsMap) {
  // The network's name comes from a scenario downloaded from anywhere: no user typed anything odd.
  const Sandbox box("hostile_study");
  const fs::path sumocfg = hostile_hill_scenario(box);
  const fs::path study = box.dir / (box.hostile("study") + ".json");
  std::ofstream(study) << nlohmann::json{{"scenario", sumocfg.filename().string()},
                                         {"seeds", {1}},
                                         {"end_s", 120},
                                         {"variants", {{{"name", "payload"}, {"effects", {{"payload_mass", 300}}}}}}}
                              .dump();
  const fs::path out = box.dir / box.hostile("out");
  const CliRun r = run_cli_words({"study", "--study=" + study.string(), "--out=" + out.string(), "--jobs", "2"});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("plots failed"), std::string::npos) << r.out;
  box.expect_nothing_executed();
  EXPECT_TRUE(fs::exists(out / "payload" / "seed_1" / "summary.json"));
  expect_png(out / "variants.png");
  expect_png(out / "map_payload.png");
}

TEST(HostileNames, GuiStartsSumoGuiOnAHostileScenarioAndRunsNothing) {
  // libtraci's own start goes through popen(), a shell; ours starts sumo-gui from its argument vector.
  const Sandbox box("hostile_gui");
  const fs::path sumocfg = hostile_hill_scenario(box);
  const fs::path out = box.dir / box.hostile("out");
  const CliRun r = run_gui_words({"--scenario=" + sumocfg.string(), "--end", "60", "--quiet", "--out=" + out.string()});
  ASSERT_EQ(r.status, 0) << r.out;
  box.expect_nothing_executed();
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_GT(summary["totals"]["co2_g"].get<double>(), 0.0);
}

TEST(HostileNames, GuiNamesTheScenarioSumoGuiCannotLoadWithoutWaitingAMinute) {
  // A network we read, and a route file that only sumo-gui finds missing.
  const Sandbox box("hostile_gui_bad");
  const fs::path sumocfg = hostile_hill_scenario(box, "missing.rou.xml");
  const CliRun r = run_gui_words({sumocfg.string(), "--quiet", "--out", (box.dir / "out").string()});
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("sumo-gui could not load the scenario"), std::string::npos) << r.out;
  box.expect_nothing_executed();
}

}  // namespace
}  // namespace lab2road::test
