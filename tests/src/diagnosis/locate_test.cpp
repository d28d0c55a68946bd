// Locating the gap on hand-made residuals: a residual that grows with speed is found against speed,
// its bins rise with it; a bump of known grams in time is the largest window, with those grams.
#include "diagnosis/locate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lab2road::diagnosis {
namespace {

constexpr std::size_t kSamples = 600;  // 1 Hz

struct Fixture {
  Trip trip;
  std::vector<PreparedRoadTrip> prepared;
  std::vector<Simulated> before;
  std::vector<TripDiagnosis> signals;
};

// Measured 2 g/s throughout; simulated 2 g/s plus `extra_gps(i)`. Speed ramps from 0 to 119.8 km/h.
template <typename Extra>
Fixture fixture(Extra extra_gps) {
  Fixture f;
  for (std::size_t i = 0; i < kSamples; ++i) {
    f.trip.time_s.push_back(static_cast<double>(i));
    f.trip.speed_kmh.push_back(0.2 * static_cast<double>(i));
  }
  f.trip.source = "made_up";
  PreparedRoadTrip p{&f.trip, {}, {}, {}, std::vector<double>(kSamples, 2.0), std::vector<double>(kSamples, 2.0)};
  Simulated s;
  for (std::size_t i = 0; i < kSamples; ++i) s.signals.co2_gps.push_back(2.0 + extra_gps(i));
  s.smooth = s.signals.co2_gps;
  f.prepared.push_back(std::move(p));
  f.before.push_back(std::move(s));
  TripDiagnosis t;
  t.speed_kmh = f.trip.speed_kmh;
  for (auto* v : {&t.accel_mps2, &t.grade_pct, &t.altitude_m, &t.ambient_c, &t.powertrain_temp_c, &t.powertrain_load}) {
    v->assign(kSamples, kNaN);  // unknown: left out of the sums
  }
  f.signals.push_back(std::move(t));
  return f;
}

TEST(Locate, AResidualGrowingWithSpeedIsFoundAgainstSpeed) {
  Fixture f = fixture([](std::size_t i) { return 0.001 * static_cast<double>(i); });
  const std::vector<ConditionAnalysis> conditions = locate_in_conditions(f.prepared, f.before, f.signals);
  ASSERT_EQ(conditions.size(), 7u);  // one per signal, the strongest first
  EXPECT_EQ(conditions.front().signal, "speed_kmh");
  EXPECT_NEAR(conditions.front().correlation, 1.0, 1e-9);  // the residual is linear in speed
  const std::vector<ConditionBin>& bins = conditions.front().bins;
  ASSERT_GE(bins.size(), 3u);
  std::size_t samples = 0;
  for (std::size_t b = 0; b < bins.size(); ++b) {
    samples += bins[b].samples;
    if (b > 0) {
      EXPECT_GT(bins[b].mean_residual_gps, bins[b - 1].mean_residual_gps);
    }
    EXPECT_GT(bins[b].relative_residual, 0.0);
  }
  EXPECT_EQ(samples, kSamples);  // 0 to 119.8 km/h lie inside the edges
  for (std::size_t c = 1; c < conditions.size(); ++c) EXPECT_TRUE(conditions[c].bins.empty());
}

TEST(Locate, TheLargestWindowHoldsTheBumpsGrams) {
  // 1 g/s too much from 300 to 359 s: 60 g, within one 120-s window.
  Fixture f = fixture([](std::size_t i) { return i >= 300 && i < 360 ? 1.0 : 0.0; });
  const std::vector<ErrorWindow> windows = locate_in_time(f.prepared, f.before, 120.0);
  ASSERT_FALSE(windows.empty());
  ASSERT_LE(windows.size(), 3u);  // three per trip at most
  const ErrorWindow& top = windows.front();
  EXPECT_LE(top.from_s, 300.0);
  EXPECT_GE(top.to_s, 360.0);
  EXPECT_NEAR(top.error_g, 60.0, 1e-9);
  EXPECT_NEAR(top.measured_g, 2.0 * (top.to_s - top.from_s), 1e-9);
  EXPECT_EQ(top.file, "made_up");
  for (std::size_t a = 0; a < windows.size(); ++a) {
    for (std::size_t b = a + 1; b < windows.size(); ++b) {
      EXPECT_FALSE(windows[a].from_s < windows[b].to_s && windows[b].from_s < windows[a].to_s) << "overlap";
    }
  }
}

TEST(Locate, TripsMeasuredByBagsAreLeftOut) {
  Fixture f = fixture([](std::size_t i) { return i >= 300 && i < 360 ? 1.0 : 0.0; });
  f.prepared.front().bags.push_back({"whole", 0.0, 599.0, 200.0});  // bags say nothing per second
  EXPECT_TRUE(locate_in_time(f.prepared, f.before, 120.0).empty());
  for (const ConditionAnalysis& c : locate_in_conditions(f.prepared, f.before, f.signals)) {
    EXPECT_TRUE(c.bins.empty()) << c.signal;
  }
}

}  // namespace
}  // namespace lab2road::diagnosis
