// The goals for the diagnosis, measured on every case of tests/src/diagnosis_test.cpp: for each
// hidden effect on a gasoline manual and a diesel automatic, is it named, is its strength within 30 %
// of the truth, does the mean absolute trip error shrink by at least 70 %; and `none` without a hidden
// effect on three cars; high_load (named, gap) on three cars. Prints a Markdown table (docs/validation.md):
// `build/diagnosis_goals`. `build/diagnosis_goals --seed N` draws other measurement noise and hills (lab seed N, road
// seed N + 6; the tests' cases are N = 1). Beside each case, the trip MAE of the base model with the hidden effect
// added at its TRUE strength, and how much of the gap that closes: what a diagnosis that finds the truth exactly
// achieves. The base model's own error on the trips stays; a fitted strength closes more only by absorbing some of it.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "diagnosis_cases.hpp"

using namespace lab2road;
namespace truth = lab2road::test::truth;

int main(int argc, char** argv) {
  std::uint32_t lab_seed = truth::kLabSeed;
  if (argc == 3 && std::strcmp(argv[1], "--seed") == 0) {
    lab_seed = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
  } else if (argc != 1) {
    std::fprintf(stderr, "usage: diagnosis_goals [--seed N]\n");
    return 2;
  }
  const std::uint32_t road_seed = lab_seed + (truth::kRoadSeed - truth::kLabSeed);
  int met = 0, cases = 0;
  std::printf(
      "| car | hidden | best candidate (held-out share) | rank of the hidden | named | strength / truth | trip MAE "
      "before → after | gap shrinks | all three goals | trip MAE with the true strength (gap shrinks) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& car : {truth::gasoline_manual(), truth::diesel_automatic()}) {
    const VehicleParams base = test::calibrated_on_lab(car, lab_seed);
    for (const auto& [effect, strength] : truth::hidden_strengths()) {
      const std::vector<MeasuredTrip> road = test::measured_road_trips(car, {effect, strength}, road_seed);
      const DiagnosisResult r = diagnose(base, road, {});
      const double true_mae_pct = test::mae_with_effect_pct(base, road, effect, strength);
      const bool named = r.effect == effect;
      const double ratio = named ? r.strength / strength : 0.0;
      const double shrink = 1.0 - r.after_mae_pct / r.before_mae_pct;
      const bool goals = named && std::abs(ratio - 1.0) <= 0.3 && shrink >= 0.7;
      met += goals;
      ++cases;
      std::size_t rank = 1;
      while (rank <= r.candidates.size() && r.candidates[rank - 1].effect != effect) ++rank;
      std::printf("| %s | %s | %s (%.0f %%) | %zu | %s | %s | %.1f %% → %.1f %% | %.0f %% | %s | %.1f %% (%.0f %%) |\n",
                  car.name.c_str(), effect.c_str(), r.candidates.front().effect.c_str(),
                  100.0 * r.candidates.front().explained_share, rank, r.effect.c_str(),
                  named ? std::to_string(ratio).substr(0, 4).c_str() : "–", r.before_mae_pct, r.after_mae_pct,
                  100.0 * shrink, goals ? "yes" : "**no**", true_mae_pct,
                  100.0 * (1.0 - true_mae_pct / r.before_mae_pct));
    }
  }
  // high_load hides the generator's own high-load shape (diagnosis_generator.hpp): its strength is not on the
  // model's scale, so its goals are the name and the gap (HighLoadHiddenEffectTest).
  for (const auto& car : {truth::gasoline_manual(), truth::gasoline_automatic(), truth::diesel_automatic()}) {
    const DiagnosisResult r =
        test::diagnose_hidden(car, {"high_load", truth::kHighLoadHiddenStrength}, lab_seed, road_seed);
    const double shrink = 1.0 - r.after_mae_pct / r.before_mae_pct;
    const bool goals = r.effect == "high_load" && shrink >= 0.7;
    met += goals;
    ++cases;
    std::size_t rank = 1;
    while (rank <= r.candidates.size() && r.candidates[rank - 1].effect != "high_load") ++rank;
    std::printf(
        "| %s | high_load | %s (%.0f %%) | %zu | %s | %.2f (fitted; truth of its own shape) | %.1f %% → %.1f %% | "
        "%.0f %% | %s | – |\n",
        car.name.c_str(), r.candidates.front().effect.c_str(), 100.0 * r.candidates.front().explained_share, rank,
        r.effect.c_str(), r.strength, r.before_mae_pct, r.after_mae_pct, 100.0 * shrink, goals ? "yes" : "**no**");
  }
  for (const auto& car : {truth::gasoline_manual(), truth::diesel_automatic(), truth::gasoline_automatic()}) {
    const auto start = std::chrono::steady_clock::now();
    const DiagnosisResult r = test::diagnose_hidden(car, {"none", 0.0}, lab_seed, road_seed);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool goals = r.effect == "none";
    met += goals;
    ++cases;
    std::printf("| %s | none | %s (%.0f %%) | – | %s | – | %.1f %% | – | %s (%.1f s) | – |\n", car.name.c_str(),
                r.candidates.front().effect.c_str(), 100.0 * r.candidates.front().explained_share, r.effect.c_str(),
                r.before_mae_pct, goals ? "yes" : "**no**", seconds);
  }
  std::printf("\n%d of %d cases meet every goal.\n", met, cases);
  return 0;
}
