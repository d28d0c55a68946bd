// The study file and the comparison's statistics (SUMO-free).
#include "study.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/input_error.hpp"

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

TEST(Study, AVariantNamedDotDotCannotWriteOutsideTheStudyDirectory) {
  // Its runs would go to OUT/../seed_N: seen while writing the fuzz target of parse_study.
  const std::string scenario = R"("scenario": "hill.sumocfg", )";
  for (const std::string name : {"..", "."}) {
    const std::string error =
        error_of("{" + scenario + R"("variants": [{"name": ")" + name + R"(", "ambient_c": 1}]})");
    EXPECT_NE(error.find("variants[0].name"), std::string::npos) << error;
    EXPECT_NE(error.find("not . or .."), std::string::npos) << error;
  }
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
