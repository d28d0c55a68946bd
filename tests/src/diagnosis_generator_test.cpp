// The truth cars of diagnosis_generator.hpp: physics sanity of the independent formulation and the
// hidden effects' signatures, so a diagnosis tested on these trips is tested on something sound.
#include "diagnosis_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace lab2road::test::truth {
namespace {

std::vector<TrueCar> all_cars() { return {gasoline_manual(), diesel_automatic(), gasoline_automatic()}; }

double total_g(const std::vector<double>& gps) { return std::accumulate(gps.begin(), gps.end(), 0.0); }  // 1 Hz

double distance_km(const Trip& trip) {
  double m = 0.0;
  for (std::size_t k = 1; k < trip.size(); ++k)
    m += (trip.speed_kmh[k] + trip.speed_kmh[k - 1]) / 7.2 * (trip.time_s[k] - trip.time_s[k - 1]);
  return m / 1000.0;
}

double road_total_g(const std::vector<Trip>& trips) {
  double g = 0.0;
  for (const Trip& trip : trips) g += total_g(trip.co2_gps);
  return g;
}

// Road-trip indices by plan (road_plans order).
constexpr std::size_t kCity8 = 0, kMountain18 = 1, kMixed26 = 2, kHighway33 = 3, kCity36 = 4;

// Relative CO2 increase of each road trip with the effect over the same trip without it.
std::vector<double> increase_per_trip(const TrueCar& car, const HiddenEffect& effect) {
  const std::vector<Trip> base = road_trips(car, {}, 7), with = road_trips(car, effect, 7);
  std::vector<double> increase;
  for (std::size_t i = 0; i < base.size(); ++i)
    increase.push_back(total_g(with[i].co2_gps) / total_g(base[i].co2_gps) - 1.0);
  return increase;
}

// Relative increase over the given trips together.
double increase_over(const TrueCar& car, const HiddenEffect& effect, const std::vector<std::size_t>& which) {
  const std::vector<Trip> base = road_trips(car, {}, 7), with = road_trips(car, effect, 7);
  double base_g = 0.0, with_g = 0.0;
  for (std::size_t i : which) base_g += total_g(base[i].co2_gps), with_g += total_g(with[i].co2_gps);
  return with_g / base_g - 1.0;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = total_g(a) / n, mb = total_g(b) / n;
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ab += (a[k] - ma) * (b[k] - mb);
    aa += (a[k] - ma) * (a[k] - ma);
    bb += (b[k] - mb) * (b[k] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

TEST(TruthCar, LabWltcCo2IsPlausibleAndWarmsUp) {
  for (const TrueCar& car : all_cars()) {
    const Trip lab = lab_test(car, 1);
    const double g_per_km = total_g(lab.co2_gps) / distance_km(lab);
    EXPECT_GT(g_per_km, 110.0) << car.name;
    EXPECT_LT(g_per_km, 200.0) << car.name;
    EXPECT_NEAR(lab.start_coolant_c.value(), 23.0, 1.0) << car.name;
    // A WLTC warms any engine to the thermostat, which then holds it.
    EXPECT_GT(lab.coolant_temp_c.back(), 85.0) << car.name;
    EXPECT_LT(*std::max_element(lab.coolant_temp_c.begin(), lab.coolant_temp_c.end()), 96.0) << car.name;
    EXPECT_EQ(lab.source, "truth_" + car.name + "_lab_wltc3b_x2.csv");
    EXPECT_NEAR(lab.time_s.back(), 3601.0, 1.0) << car.name;  // two WLTCs back to back
  }
}

// The hidden high load costs most on the trips with hard driving (the two with a US06) and least in
// the city, on every car; it costs the lab test nothing (it is hidden in the road trips only).
TEST(TruthCar, HighLoadCostsMostOnHardDriving) {
  const HiddenEffect high_load{"high_load", kHighLoadHiddenStrength};
  for (const TrueCar& car : all_cars()) {
    const double hard = increase_over(car, high_load, {kMixed26, kHighway33});
    const double city = increase_over(car, high_load, {kCity8, kCity36});
    EXPECT_GT(hard, 0.02) << car.name;
    EXPECT_GT(hard, 2.0 * city) << car.name;
    EXPECT_LT(hard, 0.3) << car.name;
  }
}

TEST(TruthCar, ColdLabStartCostsFuelOverAWarmOne) {
  for (const TrueCar& car : all_cars()) {
    Trip warm = lab_route();
    warm.start_coolant_c = 88.0;
    // Over the first WLTC, the cold one (the second runs warm either way).
    const auto first_wltc_g = [](const std::vector<double>& co2_gps) {
      return total_g(std::vector<double>(co2_gps.begin(), co2_gps.begin() + 1800));
    };
    const double cold_g = first_wltc_g(drive(car, lab_route(), {}).co2_gps),
                 warm_g = first_wltc_g(drive(car, warm, {}).co2_gps);
    EXPECT_GT(cold_g / warm_g, 1.02) << car.name;  // cold-start penalties of a 23 °C WLTC are a few %
    EXPECT_LT(cold_g / warm_g, 1.10) << car.name;
  }
}

TEST(TruthCar, RoadTripsSpanTheConditions) {
  const std::vector<Trip> trips = road_trips(gasoline_manual(), {}, 3);
  ASSERT_EQ(trips.size(), 5u);
  const double ambient_c[] = {8, 18, 26, 33, 36};
  const bool cold[] = {true, false, true, false, false};
  for (std::size_t i = 0; i < trips.size(); ++i) {
    const Trip& t = trips[i];
    const std::size_t n = t.size();
    EXPECT_GE(t.time_s.back() - t.time_s.front(), 20 * 60.0) << t.source;
    EXPECT_LE(t.time_s.back() - t.time_s.front(), 40 * 60.0) << t.source;
    for (std::size_t k = 1; k < n; ++k) ASSERT_DOUBLE_EQ(t.time_s[k] - t.time_s[k - 1], 1.0) << t.source;
    for (const auto* signal :
         {&t.speed_kmh, &t.altitude_m, &t.ambient_temp_c, &t.engine_speed_rpm, &t.coolant_temp_c, &t.co2_gps})
      EXPECT_EQ(signal->size(), n) << t.source;
    EXPECT_TRUE(t.grade_pct.empty()) << "altitude only, as a GPS gives";
    EXPECT_EQ(t.ambient_temp_c.front(), ambient_c[i]) << t.source;
    EXPECT_NEAR(t.start_coolant_c.value(), cold[i] ? ambient_c[i] : 88.0, 1.0) << t.source;
    EXPECT_EQ(t.start_coolant_c.value(), t.coolant_temp_c.front());
    // Grades over 100 m of road: hills of a few %, nothing a road would not have.
    double max_grade_pct = 0.0, distance_m = 0.0, last_m = 0.0;
    std::size_t last_k = 0;
    for (std::size_t k = 1; k < n; ++k) {
      distance_m += (t.speed_kmh[k] + t.speed_kmh[k - 1]) / 7.2;
      if (distance_m - last_m < 100.0) continue;
      max_grade_pct =
          std::max(max_grade_pct, std::abs(t.altitude_m[k] - t.altitude_m[last_k]) / (distance_m - last_m) * 100);
      last_m = distance_m, last_k = k;
    }
    EXPECT_GT(max_grade_pct, 1.5) << t.source;
    EXPECT_LT(max_grade_pct, i == kMountain18 ? 10.0 : 7.0) << t.source;  // a mountain road is steeper
    const auto [low, high] = std::minmax_element(t.altitude_m.begin(), t.altitude_m.end());
    if (i == kMountain18) {
      EXPECT_GT(*low, 880.0);
      EXPECT_LT(*low, 950.0);
      EXPECT_GT(*high, 1850.0);
      EXPECT_LT(*high, 1920.0);
    } else {
      EXPECT_LT(*high, 300.0) << t.source;
    }
  }
}

TEST(TruthCar, EachEffectRaisesRoadCo2) {
  for (const TrueCar& car : all_cars()) {
    const double none_g = road_total_g(road_trips(car, {}, 7));
    for (const auto& [id, strength] : hidden_strengths()) {
      const HiddenEffect effect{id, strength};
      // The cold-start effect acts on the two cold starts only: judged on them (the five together: ~1 %).
      const double increase = effect.id == "cold_start" ? increase_over(car, effect, {kCity8, kMixed26})
                                                        : road_total_g(road_trips(car, effect, 7)) / none_g - 1.0;
      EXPECT_GT(increase, 0.02) << car.name << " " << effect.id;
      // Half the strength, less than the full one: the truth is monotonic in the strength.
      const double half_g = road_total_g(road_trips(car, {effect.id, effect.strength / 2}, 7));
      EXPECT_GT(half_g, none_g) << car.name << " " << effect.id;
      EXPECT_LT(half_g, road_total_g(road_trips(car, effect, 7))) << car.name << " " << effect.id;
    }
  }
}

TEST(TruthCar, AmbientAuxiliaryLoadOnlyAboveTwentyDegrees) {
  for (const TrueCar& car : all_cars()) {
    const HiddenEffect ac{"auxiliary_load_ambient", 0.12};
    const std::vector<double> increase = increase_per_trip(car, ac);
    EXPECT_EQ(increase[kCity8], 0.0) << car.name;
    EXPECT_EQ(increase[kMountain18], 0.0) << car.name;
    for (std::size_t i : {kMixed26, kHighway33, kCity36}) EXPECT_GT(increase[i], 0.01) << car.name << " trip " << i;
    // The compressor's power grows with the ambient: more extra CO2 per second on hotter trips.
    const std::vector<Trip> base = road_trips(car, {}, 7), with = road_trips(car, ac, 7);
    std::vector<double> extra_gps;
    for (std::size_t i : {kMixed26, kHighway33, kCity36})
      extra_gps.push_back((total_g(with[i].co2_gps) - total_g(base[i].co2_gps)) / static_cast<double>(base[i].size()));
    EXPECT_LT(extra_gps[0], extra_gps[1]) << car.name;
    EXPECT_LT(extra_gps[1], extra_gps[2]) << car.name;
  }
}

TEST(TruthCar, AltitudeEffectMainlyOnTheMountain) {
  for (const TrueCar& car : all_cars()) {
    const std::vector<double> increase = increase_per_trip(car, {"altitude_engine", 0.08});
    EXPECT_GT(increase[kMountain18], 0.05) << car.name;  // ~1.4 km mean altitude
    for (std::size_t i : {kCity8, kMixed26, kHighway33, kCity36})
      EXPECT_LT(increase[i], 0.012) << car.name << " trip " << i;
  }
}

TEST(TruthCar, ColdStartEffectOnlyOnColdStarts) {
  for (const TrueCar& car : all_cars()) {
    const std::vector<double> increase = increase_per_trip(car, {"cold_start", 1.0});
    EXPECT_GT(increase[kCity8], 0.02) << car.name;
    EXPECT_GT(increase[kMixed26], 0.01) << car.name;
    EXPECT_GT(increase[kCity8], increase[kMixed26]) << car.name;  // colder start, longer warm-up
    for (std::size_t i : {kMountain18, kHighway33, kCity36}) EXPECT_LT(increase[i], 0.002) << car.name << " trip " << i;
  }
}

TEST(TruthCar, MeasurementHasNoiseAndLag) {
  const TrueCar car = diesel_automatic();
  const Trip lab = lab_test(car, 5);
  const TrueSignals truth = drive(car, lab_route(), {});
  const std::size_t n = lab.size();
  double squared = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    squared += std::pow(lab.co2_gps[k] - truth.co2_gps[k], 2);
    EXPECT_LE(std::abs(lab.engine_speed_rpm[k] - truth.engine_speed_rpm[k]), 15.0);
    EXPECT_LT(std::abs(lab.coolant_temp_c[k] - truth.coolant_c[k]), 2.0);
    EXPECT_EQ(lab.coolant_temp_c[k], std::round(lab.coolant_temp_c[k])) << "1 °C quantisation";
  }
  EXPECT_GT(std::sqrt(squared / static_cast<double>(n)), 0.02);
  EXPECT_NE(lab.engine_speed_rpm, truth.engine_speed_rpm);
  // The analyser lags: the measurement resembles the truth a second before more than a second after.
  const std::vector<double> measured(lab.co2_gps.begin() + 1, lab.co2_gps.end() - 1);
  const std::vector<double> before(truth.co2_gps.begin(), truth.co2_gps.end() - 2);
  const std::vector<double> after(truth.co2_gps.begin() + 2, truth.co2_gps.end());
  EXPECT_GT(correlation(measured, before), correlation(measured, after) + 0.02);
  // The noise averages out: the total within 1 % of the truth.
  EXPECT_NEAR(total_g(lab.co2_gps) / total_g(truth.co2_gps), 1.0, 0.01);
}

TEST(TruthCar, DeterministicForASeed) {
  const TrueCar car = gasoline_manual();
  EXPECT_EQ(lab_test(car, 11).co2_gps, lab_test(car, 11).co2_gps);
  EXPECT_NE(lab_test(car, 11).co2_gps, lab_test(car, 12).co2_gps);
  const std::vector<Trip> a = road_trips(car, {"aero_drag", 0.2}, 11), b = road_trips(car, {"aero_drag", 0.2}, 11),
                          c = road_trips(car, {"aero_drag", 0.2}, 12);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].co2_gps, b[i].co2_gps);
    EXPECT_EQ(a[i].altitude_m, b[i].altitude_m);
    EXPECT_NE(a[i].altitude_m, c[i].altitude_m) << "the seed places the hills";
  }
}

TEST(TruthCar, GearChoiceIsNotPlainHighestGear) {
  for (const TrueCar& car : all_cars()) {
    const Trip route = lab_route();
    const TrueSignals truth = drive(car, route, {});
    const int top = static_cast<int>(car.spec.transmission.ratios.size());
    std::size_t moving = 0, below_highest = 0;
    int max_gear = 0;
    for (std::size_t k = 0; k < route.size(); ++k) {
      if (route.speed_kmh[k] < 20.0) continue;
      // The plain rule: the highest gear that keeps the engine above idle.
      int highest = 1;
      for (int g = top; g >= 1; --g) {
        if (detail::gear_rpm(car, g, route.speed_kmh[k] / 3.6) >= 1.05 * car.engine.idle_rpm) {
          highest = g;
          break;
        }
      }
      ++moving;
      below_highest += truth.gear[k] < highest ? 1 : 0;
      max_gear = std::max(max_gear, static_cast<int>(truth.gear[k]));
    }
    EXPECT_GT(static_cast<double>(below_highest) / static_cast<double>(moving), 0.2) << car.name;
    EXPECT_EQ(max_gear, top) << car.name << ": the top gear is used on the extra-high phase";
  }
}

TEST(TruthCar, RejectsAnUnknownEffect) {
  EXPECT_THROW(road_trips(gasoline_manual(), {"payload", 100}, 1), std::invalid_argument);
}

// Winter trips (issue 15): −10 to 0 °C, three cold starts and a warm one, the heater on.
TEST(TruthCar, WinterTripsAreColdStartsWithTheHeaterOn) {
  const std::vector<RoutePlan> plans = winter_plans();
  for (const TrueCar& car : all_cars()) {
    const std::vector<Trip> trips = winter_trips(car, {}, 7);
    ASSERT_EQ(trips.size(), plans.size());
    int cold_starts = 0;
    for (std::size_t i = 0; i < trips.size(); ++i) {
      EXPECT_GE(plans[i].ambient_c, -10.0);
      EXPECT_LE(plans[i].ambient_c, 0.0);
      EXPECT_EQ(trips[i].ambient_temp_c.front(), plans[i].ambient_c);
      cold_starts += plans[i].cold_start;
      if (plans[i].cold_start) {
        EXPECT_NEAR(trips[i].start_coolant_c.value(), plans[i].ambient_c, 1.0) << trips[i].source;
      }
    }
    EXPECT_GE(cold_starts, 2);
  }
}

TEST(TruthCar, HeaterLengthensTheWinterWarmUpAndCostsFuel) {
  const RoutePlan plan = winter_plans().front();  // −10 °C, cold start
  std::mt19937 rng(7);
  const Trip route = detail::build_route(plan, rng);
  for (const TrueCar& car : all_cars()) {
    const TrueSignals heated = drive(car, route, {}, true), unheated = drive(car, route, {}, false);
    const auto seconds_below = [](const std::vector<double>& coolant_c, double limit_c) {
      return static_cast<double>(
          std::count_if(coolant_c.begin(), coolant_c.end(), [&](double c) { return c < limit_c; }));
    };
    EXPECT_GT(seconds_below(heated.coolant_c, 70.0), 1.1 * seconds_below(unheated.coolant_c, 70.0)) << car.name;
    EXPECT_GT(total_g(heated.co2_gps), total_g(unheated.co2_gps)) << car.name;
  }
}

TEST(TruthCar, ColdStartEffectActsOnWinterColdStarts) {
  const std::vector<RoutePlan> plans = winter_plans();
  for (const TrueCar& car : all_cars()) {
    const std::vector<Trip> base = winter_trips(car, {}, 7), with = winter_trips(car, {"cold_start", 1.0}, 7);
    for (std::size_t i = 0; i < plans.size(); ++i) {
      const double increase = total_g(with[i].co2_gps) / total_g(base[i].co2_gps) - 1.0;
      if (plans[i].cold_start) {
        EXPECT_GT(increase, 0.03) << car.name << " " << plans[i].name;  // a winter cold start: several %
      } else {
        // Warm: little (the heater holds a warm engine a few degrees below its warm 90 °C).
        EXPECT_LT(increase, 0.015) << car.name << " " << plans[i].name;
      }
    }
  }
}

}  // namespace
}  // namespace lab2road::test::truth
