// The goals for the diagnosis, measured on every case of tests/src/diagnosis_test.cpp: for each
// hidden effect on a gasoline manual and a diesel automatic, is it named, is its strength within 30 %
// of the truth, does the mean absolute trip error shrink by at least 70 %; and `none` without a hidden
// effect on three cars; high_load (named, gap) on three cars. Prints a Markdown table
// (docs/validation.md): `build/diagnosis_goals`. `build/diagnosis_goals --seed N` draws other
// measurement noise and hills (lab seed N, road seed N + 6; the tests' cases are N = 1).
// `build/diagnosis_goals --winter` runs only the winter rows (issue 15), `--electric` only the electric
// cars' (issue 16), `--hybrid` only the hybrids'.
// Beside each case, the trip MAE of the base model with the hidden effect added at its TRUE strength,
// and how much of the gap that closes: what a diagnosis that finds the truth exactly achieves. The base
// model's own error on the trips stays; a fitted strength closes more only by absorbing some of it.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "diagnosis_cases.hpp"
#include "io/text_format.hpp"

using namespace lab2road;
namespace truth = lab2road::test::truth;

namespace {

// The goals of one case, `effect` hidden at `strength` (or "none"): named, the strength within 30 % of
// the truth and the gap down by at least 70 %; without a hidden effect, `none` named.
struct CaseScore {
  bool hidden, named;
  double ratio, shrink;  // fitted over true strength (0 unless named), 1 − MAE after / before
  bool goals;
};
CaseScore score_case(const DiagnosisResult& r, const std::string& effect, double strength) {
  CaseScore c{effect != "none", r.effect == effect, 0.0, 0.0, false};
  c.shrink = c.hidden ? 1.0 - r.after_mae_pct / r.before_mae_pct : 0.0;
  c.ratio = c.named && c.hidden ? r.strength / strength : 0.0;
  c.goals = c.hidden ? c.named && std::abs(c.ratio - 1.0) <= 0.3 && c.shrink >= 0.7 : c.named;
  return c;
}

// Winter (issue 15): cold starts at −10 to 0 °C with the heater on and a warm winter trip. The hidden
// cold_start (truth::hidden_strengths().at("cold_start")) is to be named with the gap at least halved (its strength is
// not the truth's: model and generator formulate winter differently, the effect absorbs it); without
// a hidden effect the row shows what the base model's own winter error is named (not a goal).
void winter_rows(std::uint32_t lab_seed, std::uint32_t road_seed, int& met, int& cases) {
  for (const auto& car : {truth::gasoline_manual(), truth::diesel_automatic(), truth::gasoline_automatic()}) {
    const VehicleParams base = test::calibrated_on_lab(car, lab_seed);
    for (const auto& [effect, strength] :
         std::map<std::string, double>{{"cold_start", truth::hidden_strengths().at("cold_start")}, {"none", 0.0}}) {
      const DiagnosisResult r = diagnose(base, test::measured_winter_trips(car, {effect, strength}, road_seed), {});
      const bool hidden = effect != "none", named = r.effect == effect;
      const double shrink = 1.0 - r.after_mae_pct / r.before_mae_pct;
      const bool goals = named && shrink >= 0.5;
      if (hidden) met += goals, ++cases;
      std::size_t rank = 1;
      while (rank <= r.candidates.size() && r.candidates[rank - 1].effect != "cold_start") ++rank;
      std::printf(
          "| %s | %s, winter | %s (%.0f %%) | %zu (cold_start) | %s | %s | %.1f %% → %.1f %% | %.0f %% | %s | – |\n",
          car.name.c_str(), effect.c_str(), r.candidates.front().effect.c_str(),
          100.0 * r.candidates.front().explained_share, rank, r.effect.c_str(),
          named && hidden ? std::to_string(r.strength / strength).substr(0, 4).c_str() : "–", r.before_mae_pct,
          r.after_mae_pct, 100.0 * shrink,
          !hidden ? "(base error)"
          : goals ? "yes"
                  : "**no**");
      std::fflush(stdout);
    }
  }
}

// Electric cars (issue 16): the generic model from the spec (no electric calibration exists) asked about
// road trips of the electric generator (diagnosis_electric_generator.hpp) with one effect hidden: named,
// strength within 30 % of the truth, the gap down by at least 70 %; `none` without a hidden effect.
// Also the generic model's own error on the generator's lab WLTC.
// The base model with the hidden effect at its true strength, diagnosed: what a diagnosis that found the
// truth exactly would leave of the gap (the base model's own error on these trips).
DiagnosisResult with_true_strength(const VehicleParams& base, const truth::TrueElectricCar& car,
                                   const std::string& effect, double strength, std::uint32_t road_seed) {
  VehicleParams with_truth = base;
  set_effect(with_truth.effects, effect, strength);
  return diagnose(with_truth, test::measured_electric_trips(car, {effect, strength}, road_seed), {});
}

struct TripErrors {
  std::string label;
  DiagnosisResult found, with_truth;
};

// Per trip: the base model's error, after the diagnosis, and with the true strength (docs/diagnosis.md,
// Electric cars: why payload_mass stops short of the gap's 70 %).
void print_electric_trips(const std::vector<TripErrors>& cases) {
  for (const TripErrors& c : cases) {
    std::printf("\n%s, per trip: base model, after the diagnosis, with the true strength\n\n", c.label.c_str());
    for (std::size_t j = 0; j < c.found.trips.size(); ++j) {
      const TripDiagnosis& t = c.found.trips[j];
      std::printf("  %-40s %+6.1f %%  %+6.1f %%  %+6.1f %%\n", t.file.c_str(), t.before_error_pct, t.after_error_pct,
                  c.with_truth.trips[j].before_error_pct);
    }
  }
}

void electric_rows(std::uint32_t road_seed, int& met, int& cases) {
  std::vector<TripErrors> per_trip;
  for (const auto& car : {truth::bolt_like(), truth::model3_like()}) {
    const VehicleParams base = test::electric_base_model(car);
    const MeasuredTrip lab{truth::electric_lab_test(car, truth::kLabSeed), {}};
    const DiagnosisResult on_lab = diagnose(base, std::vector<MeasuredTrip>{lab}, {});
    std::printf("| %s | (lab WLTC, base error %+.1f %%) | | | | | | | | | |\n", car.name.c_str(),
                on_lab.trips.front().before_error_pct);
    std::map<std::string, double> effects = truth::electric_hidden_strengths();
    effects["none"] = 0.0;
    for (const auto& [effect, strength] : effects) {
      const auto start = std::chrono::steady_clock::now();
      const DiagnosisResult r = test::diagnose_electric_hidden(car, {effect, strength}, road_seed);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto [hidden, named, ratio, shrink, goals] = score_case(r, effect, strength);
      met += goals, ++cases;
      const DiagnosisResult truth_r = hidden ? with_true_strength(base, car, effect, strength, road_seed) : r;
      const double truth_mae_pct = truth_r.before_mae_pct;
      if (effect == "payload_mass" || !hidden) per_trip.push_back({car.name + ", " + effect, r, truth_r});
      std::printf(
          "| %s | %s | %s (%.0f %%) | %s (%.0f %%) | %s | %s | %.1f %% → %.1f %% | %.0f %% | %.1f %% (%.0f %%) | %s | "
          "%.1f s |\n",
          car.name.c_str(), effect.c_str(), r.candidates.front().effect.c_str(),
          100.0 * r.candidates.front().explained_share, r.candidates[1].effect.c_str(),
          100.0 * r.candidates[1].explained_share, r.effect.c_str(),
          ratio != 0.0 ? std::to_string(ratio).substr(0, 4).c_str() : "–", r.before_mae_pct, r.after_mae_pct,
          100.0 * shrink, truth_mae_pct, hidden ? 100.0 * (1.0 - truth_mae_pct / r.before_mae_pct) : 0.0,
          goals ? "yes" : "**no**", seconds);
      std::fflush(stdout);
    }
  }
  print_electric_trips(per_trip);
}

// The strength / truth column: the named effect's, or in parentheses the best candidate's when it is
// the hidden effect but not named (how near the fit came).
std::string strength_over_truth(const DiagnosisResult& r, const std::string& effect, double strength) {
  if (effect == "none") return "–";
  const double fitted = r.effect == effect ? r.strength : r.candidates.front().strength;
  const std::string ratio = format("%.2f", fitted / strength);
  if (r.effect == effect) return ratio;
  return r.candidates.front().effect == effect ? "(" + ratio + ")" : "–";
}

// Per road trip without a hidden effect: where the base model's own error is, and the charge
// correction's slope and the measured charge change (docs/diagnosis.md, Hybrids).
void print_hybrid_trips(const std::string& car, const DiagnosisResult& r) {
  std::printf("\n%s without a hidden effect, per trip: error, K_CO2, measured battery energy out\n\n", car.c_str());
  for (const TripDiagnosis& t : r.trips)
    std::printf("  %-40s %+6.1f %%  K_CO2 %6.3f g/Wh  ΔE %+7.0f Wh\n", t.file.c_str(), t.before_error_pct,
                t.k_co2_g_per_wh, t.measured_battery_wh);
}

// Hybrids (issue 16): the generic hybrid from the spec asked about road trips of the hybrid generator
// (diagnosis_hybrid_generator.hpp: its own rule-based energy management) with one effect hidden, the
// CO2 compared corrected for the charge change: named, strength within 30 % of the truth, the gap down
// by at least 70 %; `none` without a hidden effect. Also the generic model's own error on the lab WLTCs.
void hybrid_rows(std::uint32_t road_seed, int& met, int& cases) {
  std::vector<std::pair<std::string, DiagnosisResult>> without_effect;
  for (const auto& car : {truth::prius_like(), truth::p2_like()}) {
    const VehicleParams base = test::hybrid_base_model(car);
    const MeasuredTrip lab{truth::hybrid_lab_test(car, truth::kLabSeed), {}};
    const DiagnosisResult on_lab = diagnose(base, std::vector<MeasuredTrip>{lab}, {});
    std::printf("| %s | (lab WLTC ×2, base error %+.1f %%) | | | | | | | | |\n", car.car.name.c_str(),
                on_lab.trips.front().before_error_pct);
    std::map<std::string, double> effects = truth::hybrid_hidden_strengths();
    effects["none"] = 0.0;
    for (const auto& [effect, strength] : effects) {
      const auto start = std::chrono::steady_clock::now();
      const DiagnosisResult r = test::diagnose_hybrid_hidden(car, {effect, strength}, road_seed);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const CaseScore score = score_case(r, effect, strength);
      if (!score.hidden) without_effect.emplace_back(car.car.name, r);
      met += score.goals, ++cases;
      std::printf("| %s | %s | %s (%.0f %%) | %s (%.0f %%) | %s | %s | %.1f %% → %.1f %% | %.0f %% | %s | %.1f s |\n",
                  car.car.name.c_str(), effect.c_str(), r.candidates.front().effect.c_str(),
                  100.0 * r.candidates.front().explained_share, r.candidates[1].effect.c_str(),
                  100.0 * r.candidates[1].explained_share, r.effect.c_str(),
                  strength_over_truth(r, effect, strength).c_str(), r.before_mae_pct, r.after_mae_pct,
                  100.0 * score.shrink, score.goals ? "yes" : "**no**", seconds);
      std::fflush(stdout);
    }
  }
  for (const auto& [car, r] : without_effect) print_hybrid_trips(car, r);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t lab_seed = truth::kLabSeed;
  bool winter_only = false;
  if (argc == 3 && std::strcmp(argv[1], "--seed") == 0) {
    lab_seed = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
  } else if (argc == 2 && std::strcmp(argv[1], "--winter") == 0) {
    winter_only = true;
  } else if (argc == 2 && std::strcmp(argv[1], "--electric") == 0) {
    int met = 0, cases = 0;
    std::printf(
        "| car | hidden | best (held-out share) | next | named | strength / truth | trip MAE | gap shrinks | "
        "trip MAE with the true strength (gap shrinks) | goals | time |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n");
    electric_rows(truth::kRoadSeed, met, cases);
    std::printf("\n%d of %d electric cases meet every goal.\n", met, cases);
    return met == cases ? EXIT_SUCCESS : EXIT_FAILURE;
  } else if (argc == 2 && std::strcmp(argv[1], "--hybrid") == 0) {
    int met = 0, cases = 0;
    std::printf(
        "| car | hidden | best (held-out share) | next | named | strength / truth | trip MAE | gap shrinks | goals | "
        "time |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
    hybrid_rows(truth::kRoadSeed, met, cases);
    std::printf("\n%d of %d hybrid cases meet every goal.\n", met, cases);
    return met == cases ? EXIT_SUCCESS : EXIT_FAILURE;
  } else if (argc != 1) {
    std::fprintf(stderr, "usage: diagnosis_goals [--seed N | --winter | --electric | --hybrid]\n");
    return 2;
  }
  const std::uint32_t road_seed = lab_seed + (truth::kRoadSeed - truth::kLabSeed);
  int met = 0, cases = 0;
  std::printf(
      "| car | hidden | best candidate (held-out share) | rank of the hidden | named | strength / truth | trip MAE "
      "before → after | gap shrinks | all three goals | trip MAE with the true strength (gap shrinks) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  if (winter_only) {
    winter_rows(lab_seed, road_seed, met, cases);
    std::printf("\n%d of %d winter cases meet every goal.\n", met, cases);
    return 0;
  }
  for (const auto& car : {truth::gasoline_manual(), truth::diesel_automatic()}) {
    const VehicleParams base = test::calibrated_on_lab(car, lab_seed);
    for (const auto& [effect, strength] : truth::hidden_strengths()) {
      const std::vector<MeasuredTrip> road = test::measured_road_trips(car, {effect, strength}, road_seed);
      const DiagnosisResult r = diagnose(base, road, {});
      const double true_mae_pct = test::mae_with_effect_pct(base, road, effect, strength);
      const auto [hidden, named, ratio, shrink, goals] = score_case(r, effect, strength);  // every effect hidden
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
  winter_rows(lab_seed, road_seed, met, cases);
  std::printf("\nElectric cars (issue 16):\n\n");
  electric_rows(road_seed, met, cases);
  std::printf("\nHybrids (issue 16):\n\n");
  hybrid_rows(road_seed, met, cases);
  std::printf("\n%d of %d cases meet every goal.\n", met, cases);
  return 0;
}
