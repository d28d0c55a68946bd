// The study file and the comparison's statistics (SUMO-free).
#include "study.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <vector>

#include "io/input_error.hpp"
#include "process.hpp"

namespace lab2road {
namespace {

const std::filesystem::path kStudy =
    std::filesystem::path(LAB2ROAD_SOURCE_DIR) / "tests/plugin/scenarios/hill_road/study.json";

std::string error_of(const std::string& text) {
  try {
    parse_study(text, kStudy);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// The example studies a user starts from (scenarios/*/studies/) are read as study files are: a change
// of the rules (a key refused, a combination that cannot take effect) must not leave one unusable.
TEST(Study, EveryExampleStudyIsAValidStudy) {
  std::size_t studies = 0;
  for (const auto& scenario :
       std::filesystem::directory_iterator(std::filesystem::path(LAB2ROAD_SOURCE_DIR) / "scenarios")) {
    const std::filesystem::path dir = scenario.path() / "studies";
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& file : std::filesystem::directory_iterator(dir)) {
      if (file.path().extension() != ".json") continue;
      std::ifstream in(file.path());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (text.find("\"variants\"") == std::string::npos) continue;  // a vehicle spec beside the studies
      ++studies;
      try {
        EXPECT_GE(parse_study(text, file.path()).variants.size(), 2u) << file.path();
      } catch (const InputError& error) {
        ADD_FAILURE() << error.what();
      }
    }
  }
  EXPECT_GE(studies, 5u);  // hot_day_ac, town_centre_30, fleet_renewal, mountain_town, electrification
}

TEST(Study, VariantsInheritTheBaselineAndBecomeRunArguments) {
  const Study study = parse_study(R"({"scenario": "hill.sumocfg", "seeds": [1, 2], "end_s": 300,
      "baseline": {"ambient_c": 30},
      "variants": [{"name": "ac", "effects": {"auxiliary_load_ambient": 0.1}}]})",
                                  kStudy);
  ASSERT_EQ(study.variants.size(), 2u);
  EXPECT_EQ(study.variants[0].name, "baseline");
  EXPECT_EQ(study.variants[1].changes.ambient_c, 30.0);  // inherited
  const std::vector<StudyRun> runs = study_runs(study, "/tmp/out");
  ASSERT_EQ(runs.size(), 4u);
  const std::vector<std::string>& a = runs[3].arguments;
  EXPECT_EQ(runs[3].out_dir, std::filesystem::path("/tmp/out/ac/seed_2"));
  for (const std::string word :
       {"--seed", "2", "--ambient-c", "30", "--effect", "auxiliary_load_ambient=0.1", "--end", "300"}) {
    EXPECT_NE(std::find(a.begin(), a.end(), word), a.end()) << word;
  }
}

TEST(Study, BadInputIsNamedBeforeAnythingRuns) {
  const std::string scenario = R"("scenario": "hill.sumocfg", )";
  EXPECT_NE(error_of("{" + scenario + R"("variants": [{"name": "x", "ambient": 30}]})").find("variants[0].ambient"),
            std::string::npos);
  EXPECT_NE(error_of("{" + scenario + R"("variants": [{"name": "x", "effects": {"winter_tyres": 1}}]})")
                .find("unknown effect"),
            std::string::npos);
  EXPECT_NE(error_of("{" + scenario + R"("variants": [{"name": "same"}]})").find("changes nothing"), std::string::npos);
  EXPECT_NE(error_of("{" + scenario + R"("variants": [{"name": "f", "fleet": "no_such_fleet.csv"}]})")
                .find("no_such_fleet.csv"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"scenario": "missing.sumocfg", "variants": [{"name": "x", "ambient_c": 1}]})")
                .find("missing.sumocfg"),
            std::string::npos);
  EXPECT_NE(error_of("{" + scenario + R"("seeds": [1, 1], "variants": [{"name": "x", "ambient_c": 1}]})").find("twice"),
            std::string::npos);
  EXPECT_NE(error_of("{" + scenario + R"("variant": []})").find("'variant'"), std::string::npos);
  EXPECT_NE(error_of("{" + scenario + R"("variants": [{"name": "x", "ambient_c": 400}]})").find("ambient_c"),
            std::string::npos);
}

TEST(Study, TheGridIntensityIsARunArgumentAndOutOfRangeNamesTheKey) {
  const Study study = parse_study(R"({"scenario": "hill.sumocfg", "baseline": {"grid_co2_g_per_kwh": 251},
      "variants": [{"name": "coal", "grid_co2_g_per_kwh": 1000}]})",
                                  kStudy);
  const std::vector<StudyRun> runs = study_runs(study, "/tmp/out");
  ASSERT_EQ(runs.size(), 2u);
  for (const auto& [run, value] : {std::pair{runs[0], "251"}, std::pair{runs[1], "1000"}}) {
    const auto at = std::find(run.arguments.begin(), run.arguments.end(), "--grid-co2-g-per-kwh");
    ASSERT_NE(at, run.arguments.end()) << run.variant;
    EXPECT_EQ(*(at + 1), value) << run.variant;
  }
  for (const char* bad : {"-1", "2500", "\"high\""}) {
    const std::string error = error_of(
        R"({"scenario": "hill.sumocfg", "variants": [{"name": "x", "grid_co2_g_per_kwh": )" + std::string(bad) + "}]}");
    EXPECT_NE(error.find("variants[0].grid_co2_g_per_kwh"), std::string::npos) << bad << ": " << error;
  }
}

TEST(Study, TheAcAndTheHumidityAreRunArgumentsAndTheHumidityNeedsTheAc) {
  const Study study = parse_study(R"({"scenario": "hill.sumocfg", "baseline": {"ambient_c": 32, "ac": "automatic"},
      "variants": [{"name": "humid", "humidity_pct": 80}, {"name": "off", "ac": "off"}]})",
                                  kStudy);
  const std::vector<StudyRun> runs = study_runs(study, "/tmp/out");
  ASSERT_EQ(runs.size(), 3u);
  auto after = [](const StudyRun& run, const char* option) {
    const auto at = std::find(run.arguments.begin(), run.arguments.end(), option);
    return at == run.arguments.end() || at + 1 == run.arguments.end() ? std::string("(none)") : *(at + 1);
  };
  EXPECT_EQ(after(runs[0], "--ac"), "automatic");
  EXPECT_EQ(after(runs[0], "--humidity-pct"), "(none)");
  EXPECT_EQ(after(runs[1], "--ac"), "automatic");  // the baseline's, under the variant's humidity
  EXPECT_EQ(after(runs[1], "--humidity-pct"), "80");
  EXPECT_EQ(after(runs[2], "--ac"), "off");
  const struct {
    const char* study;
    const char* key;
  } bad[] = {
      {R"("variants": [{"name": "x", "ac": "sometimes"}])", "variants[0].ac"},
      {R"("variants": [{"name": "x", "ac": true}])", "variants[0].ac"},
      {R"("variants": [{"name": "x", "humidity_pct": 60}])", "variants[0].humidity_pct"},
      {R"("baseline": {"humidity_pct": 60}, "variants": [{"name": "x", "ac": "on"}])", "baseline.humidity_pct"},
      {R"("baseline": {"ac": "on"}, "variants": [{"name": "x", "humidity_pct": 60, "ac": "off"}])",
       "variants[0].humidity_pct"},
      {R"("variants": [{"name": "x", "ac": "on", "humidity_pct": 101}])", "variants[0].humidity_pct"},
      {R"("baseline": {"effects": {"auxiliary_load_ambient": 0.1}}, "variants": [{"name": "x", "ac": "on"}])",
       "variants[0].effects.auxiliary_load_ambient"},
  };
  for (const auto& c : bad) {
    const std::string error = error_of(std::string(R"({"scenario": "hill.sumocfg", )") + c.study + "}");
    EXPECT_NE(error.find(c.key), std::string::npos) << c.study << ": " << error;
  }
}

// The fuzzer's finding (tests/fuzz/corpus/fuzz_study/file_name_too_long.json): a file name longer
// than the file system allows made std::filesystem::exists throw, not an InputError naming the key.
TEST(Study, AFileNameTooLongIsAnInputErrorNamingTheKey) {
  const std::string long_name(5000, 'a');
  const std::string fleet =
      error_of(R"({"scenario": "hill.sumocfg", "variants": [{"name": "f", "fleet": ")" + long_name + R"("}]})");
  EXPECT_NE(fleet.find("variants[0].fleet"), std::string::npos) << fleet;
  EXPECT_NE(fleet.find("File name too long"), std::string::npos) << fleet;
  const std::string scenario =
      error_of(R"({"scenario": ")" + long_name + R"(", "variants": [{"name": "x", "ambient_c": 1}]})");
  EXPECT_NE(scenario.find("key 'scenario'"), std::string::npos) << scenario;
}

TEST(Study, VariantNamesAreSafeDirectoryAndFieldNames) {
  const std::string scenario = R"("scenario": "hill.sumocfg", )";
  const auto error_for_name = [&](const std::string& name_json) {
    return error_of("{" + scenario + R"("variants": [{"name": )" + name_json + R"(, "ambient_c": 1}]})");
  };
  for (const std::string& bad :
       std::vector<std::string>{R"("..")", R"(".")", R"("a,b\"<x>&")", R"("a/b")", R"("with space")", R"("é")",
                                std::string("\"").append(65, 'x').append("\"")}) {
    const std::string error = error_for_name(bad);
    EXPECT_NE(error.find(kStudy.string()), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find("variants[0].name"), std::string::npos) << bad << ": " << error;
  }
  for (const std::string& good :
       std::vector<std::string>{R"("hot_day-2.5")", R"("...")", std::string("\"").append(64, 'x').append("\"")}) {
    EXPECT_EQ(error_for_name(good), "") << good;
  }
  EXPECT_NE(error_of("{" + scenario + R"("variants": [{"name": "a", "ambient_c": 1}, {"name": "a", "ambient_c": 2}]})")
                .find("twice"),
            std::string::npos);
}

TEST(Study, WrittenFieldsAreQuotedAndEscaped) {
  // Edge ids come from the network: a comma or markup in one must not break a row or an attribute.
  const std::map<std::string, EdgeTotals> means = {{"baseline", {{"e,1\"<&>", {10.0, 1.0}}}},
                                                   {"v", {{"e,1\"<&>", {12.0, 1.0}}}}};
  const std::string xml = edge_difference_xml(means, "baseline", "v");
  EXPECT_NE(xml.find(R"(id="e,1&quot;&lt;&amp;&gt;")"), std::string::npos) << xml;
  Study study;
  study.variants = {{"baseline", {}}, {"v", {}}};
  const std::string csv = edge_comparison_csv(study, means);
  EXPECT_NE(csv.find("\n\"e,1\"\"<&>\",v,"), std::string::npos) << csv;
}

TEST(Study, DifferenceFilesAreSumoMeandataAndADivergingView) {
  // One edge up by 2 g, one down by 3 g, one only in the variant (its baseline is 0).
  const std::map<std::string, EdgeTotals> means = {
      {"baseline", {{"up", {10.0, 1.0}}, {"down", {5.0, 1.0}}}},
      {"v", {{"up", {12.0, 1.0}}, {"down", {2.0, 1.0}}, {"new", {1.0, 0.5}}}}};
  // diff_NAME.xml: valid against SUMO's schema (taken from the SUMO installed), each run its interval.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("lab2road_diff_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << edge_difference_xml(means, "baseline", "v");
  const char* sumo_home = std::getenv("SUMO_HOME");
  const std::string xsd = std::string(sumo_home ? sumo_home : "/usr/share/sumo") + "/data/xsd/meandata_file.xsd";
  const ProcessResult lint = run_program({"xmllint", "--noout", "--schema", xsd, file.string()});
  EXPECT_TRUE(lint.started && lint.exit_code == 0) << lint.output;
  std::filesystem::remove(file);
  const std::string runs = edge_difference_xml(means, "baseline", "v");
  EXPECT_NE(runs.find("id=\"baseline\">"), std::string::npos) << runs;
  EXPECT_NE(runs.find("id=\"v\">"), std::string::npos) << runs;
  // The signed file: CO2_abs the difference in mg, both signs.
  const std::string signed_xml = edge_difference_signed_xml(means, "baseline", "v");
  const auto attribute = [&](const std::string& edge, const std::string& name) {
    const auto at = signed_xml.find("<edge id=\"" + edge + "\"");
    const auto start = signed_xml.find(" " + name + "=\"", at) + name.size() + 3;
    return std::stod(signed_xml.substr(start, signed_xml.find('"', start) - start));
  };
  EXPECT_DOUBLE_EQ(attribute("up", "CO2_abs"), 2000.0);
  EXPECT_DOUBLE_EQ(attribute("down", "CO2_abs"), -3000.0);
  EXPECT_DOUBLE_EQ(attribute("new", "CO2_abs"), 1000.0);
  EXPECT_DOUBLE_EQ(attribute("down", "co2_g_diff"), -3.0);
  // The view: green below, grey at no change, red above, symmetric, within the edges' differences.
  const std::string view = edge_difference_gui_settings(means, "baseline", "v");
  EXPECT_NE(view.find("edgeData=\"CO2_abs\""), std::string::npos) << view;
  std::vector<double> thresholds;
  for (auto t = view.find("threshold=\""); t != std::string::npos; t = view.find("threshold=\"", t + 1))
    thresholds.push_back(std::stod(view.substr(t + 11)));
  ASSERT_EQ(thresholds.size(), 3u) << view;
  EXPECT_DOUBLE_EQ(thresholds[0], -thresholds[2]);
  EXPECT_EQ(thresholds[1], 0.0);
  EXPECT_GT(thresholds[2], 0.0);
  EXPECT_LE(thresholds[2], 3000.0);
  EXPECT_LT(view.find("0,150,0"), view.find("200,0,0"));
}

// A run directory with a summary.json and the files it lists.
class RunComplete : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("lab2road_run_complete_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "edges.csv") << "header\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void summary(const std::string& text) { std::ofstream(dir_ / "summary.json") << text; }
  std::filesystem::path dir_;
};

TEST_F(RunComplete, NeedsACompleteSummaryAndTheFilesItLists) {
  EXPECT_FALSE(run_complete(dir_)) << "no summary";
  summary(R"({"partial": false, "totals": {}, "files": {"edges.csv": 7}})");
  EXPECT_TRUE(run_complete(dir_));
  summary(R"({"partial": true, "totals": {}, "files": {"edges.csv": 7}})");
  EXPECT_FALSE(run_complete(dir_)) << "partial";
  summary(R"({"partial": false, "totals": {}})");
  EXPECT_FALSE(run_complete(dir_)) << "an older summary without its file list";
  summary(R"({"partial": false, "totals": {}, "files": {"edges.csv": 8}})");
  EXPECT_FALSE(run_complete(dir_)) << "a file of another size than the summary says";
  summary(R"({"partial": false, "totals": {}, "files": {"edges.csv": 7, "vehicles.csv": 1}})");
  EXPECT_FALSE(run_complete(dir_)) << "a listed file missing";
  summary(R"({"partial": false, "totals": {}, "files": {"edges.csv": 7}})" + std::string(" trailing"));
  EXPECT_FALSE(run_complete(dir_)) << "not JSON";
}

TEST(Study, MoreRunsThanTheLimitAreRefusedNamingTheCount) {
  const std::string scenario = R"("scenario": "hill.sumocfg", )";
  std::string seeds;
  for (std::size_t s = 1; s <= kMaxStudyRuns / 2; ++s) {
    if (s > 1) seeds += ',';
    seeds += std::to_string(s);
  }
  const std::string variant = R"("variants": [{"name": "x", "ambient_c": 1}]})";
  EXPECT_EQ(error_of("{" + scenario + R"("seeds": [)" + seeds + "], " + variant), "");  // 2 x 5000: at the limit
  const std::string error =
      error_of("{" + scenario + R"("seeds": [)" + seeds + "," + std::to_string(kMaxStudyRuns) + "], " + variant);
  EXPECT_NE(error.find("key 'seeds': 2 variants x 5001 seeds = 10002 runs; expected at most 10000"), std::string::npos)
      << error;
}

TEST(Study, MeanIntervalIsStudentsT) {
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_NEAR(m.half_width_95, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);  // sd 1, t(2) = 4.303
  EXPECT_EQ(mean_interval({5.0}).half_width_95, 0.0);
}

}  // namespace
}  // namespace lab2road

namespace lab2road {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StudyRanges, ASeedOutsideSumosIntIsAnErrorNotAWrappedSeed) {
  const auto with_seeds = [](const std::string& seeds) {
    return R"({"scenario": "hill.sumocfg", "seeds": )" + seeds + R"(, "variants": [{"name": "hot", "ambient_c": 35}]})";
  };
  const std::string message = error_of(with_seeds("[1, 3000000000]"));
  EXPECT_TRUE(contains(message, "key 'seeds[1]'")) << message;
  EXPECT_TRUE(contains(message, "seed 3000000000 is outside 0..2147483647")) << message;
  EXPECT_TRUE(contains(error_of(with_seeds("[-1]")), "outside 0..2147483647")) << error_of(with_seeds("[-1]"));
  EXPECT_TRUE(contains(error_of(with_seeds("[18446744073709551615]")), "outside"))
      << error_of(with_seeds("[18446744073709551615]"));
  EXPECT_EQ(error_of(with_seeds("[0, 2147483647]")), "");
}

TEST(StudyRanges, AnEffectStrengthOutsideItsRangeNamesTheKey) {
  const std::string message =
      error_of(R"({"scenario": "hill.sumocfg", "variants": [{"name": "x", "effects": {"cold_start": -1e300}}]})");
  EXPECT_TRUE(contains(message, "key 'variants[0].effects.cold_start'")) << message;
  EXPECT_TRUE(contains(message, "is outside -1..20")) << message;
}

TEST(StudyRanges, JsonErrorsAndDeepNestingNameTheFile) {
  const std::string deep =
      R"({"scenario": "hill.sumocfg", "seeds": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_TRUE(contains(error_of(deep), "nested deeper than 64 levels")) << error_of(deep).substr(0, 200);
  EXPECT_TRUE(contains(error_of("{\"end_s\": 1e400}"), "line 1")) << error_of("{\"end_s\": 1e400}");
}

}  // namespace
}  // namespace lab2road
