#include "signal_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "io/input_error.hpp"
#include "io/trip_csv.hpp"

namespace lab2road {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string shared(const std::string& relative) { return std::string(LAB2ROAD_DATA_DIR) + "/" + relative; }

// 0 to duration_s at 1 Hz, the speed always changing: up and down between 20 and 80 km/h at 2 km/h/s.
// Engine speed follows it in one gear (30 rpm per km/h), so a healthy engine speed never holds a value.
Trip driving_trip(int duration_s) {
  Trip trip;
  trip.source = "synthetic.trip.csv";
  for (int t = 0; t <= duration_s; ++t) {
    const int phase_s = t % 60;
    const double speed_kmh = 20.0 + 2.0 * (phase_s < 30 ? phase_s : 60 - phase_s);
    trip.time_s.push_back(t);
    trip.speed_kmh.push_back(speed_kmh);
    trip.engine_speed_rpm.push_back(700.0 + 30.0 * speed_kmh + 0.01 * t);
  }
  return trip;
}

std::optional<std::string> reason_for(const Trip& trip, const std::string& name, const std::vector<double>& values) {
  return unusable_reason(assess_signal(trip, name, values), default_signal_limits(name));
}

std::optional<std::string> reason_for(const Trip& trip, const std::string& name) {
  const std::vector<double>* values = trip_signal(trip, name);
  EXPECT_NE(values, nullptr) << name;
  return reason_for(trip, name, *values);
}

TEST(SignalQuality, AFullVaryingSignalIsUsable) {
  const Trip trip = driving_trip(1800);
  const SignalQuality quality = assess_signal(trip, "engine_speed_rpm", trip.engine_speed_rpm);
  EXPECT_EQ(quality.signal, "engine_speed_rpm");
  EXPECT_DOUBLE_EQ(quality.coverage, 1.0);
  EXPECT_DOUBLE_EQ(quality.span_coverage, 1.0);
  EXPECT_DOUBLE_EQ(quality.longest_gap_s, 1.0);
  EXPECT_DOUBLE_EQ(quality.longest_stuck_s, 0.0);
  EXPECT_DOUBLE_EQ(quality.measured_from_s, 0.0);
  EXPECT_DOUBLE_EQ(quality.measured_to_s, 1800.0);
  EXPECT_EQ(unusable_reason(quality, default_signal_limits("engine_speed_rpm")), std::nullopt);
}

TEST(SignalQuality, AnAbsentSignalIsNotMeasured) {
  const Trip trip = driving_trip(600);
  for (const std::vector<double>& values : {std::vector<double>{}, std::vector<double>(trip.size(), kNaN)}) {
    const SignalQuality quality = assess_signal(trip, "coolant_temp_c", values);
    EXPECT_DOUBLE_EQ(quality.coverage, 0.0);
    const auto reason = unusable_reason(quality, default_signal_limits("coolant_temp_c"));
    ASSERT_TRUE(reason.has_value());
    EXPECT_TRUE(contains(*reason, "coolant_temp_c: not measured")) << *reason;
  }
}

TEST(SignalQuality, LowCoverageNamesTheShareAndTheSpans) {
  // Two samples of every five measured over the whole trip: 40 %.
  const Trip trip = driving_trip(1800);
  std::vector<double> coolant_c(trip.size(), kNaN);
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (i % 5 < 2) coolant_c[i] = 20.0 + 0.04 * static_cast<double>(i);
  }
  const SignalQuality quality = assess_signal(trip, "coolant_temp_c", coolant_c);
  EXPECT_NEAR(quality.coverage, 0.4, 0.001);
  const auto reason = unusable_reason(quality, default_signal_limits("coolant_temp_c"));
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "coolant_temp_c: measured in only 40 % of the samples")) << *reason;
  EXPECT_TRUE(contains(*reason, "of 0 to 1800 s")) << *reason;
  EXPECT_TRUE(contains(*reason, "expected at least 80 %")) << *reason;
}

TEST(SignalQuality, CoverageJustBelowTheLimitIsNotRoundedUpToIt) {
  // 79.6 % of the samples, spread over the trip.
  Trip trip = driving_trip(999);
  std::vector<double> rpm = trip.engine_speed_rpm;
  SignalLimits limits;
  limits.max_gap_s = 100.0;
  std::size_t removed = 0;
  for (std::size_t i = 1; i < rpm.size() && removed < 204; i += 4, ++removed) rpm[i] = kNaN;
  const SignalQuality quality = assess_signal(trip, "engine_speed_rpm", rpm, limits);
  ASSERT_LT(quality.coverage, 0.8);
  ASSERT_GT(quality.coverage, 0.79);
  const auto reason = unusable_reason(quality, limits);
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "only 79 %")) << *reason;
}

TEST(SignalQuality, ASignalEndingEarlyHasADifferentLength) {
  Trip trip = driving_trip(1800);
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (trip.time_s[i] > 900.0) trip.engine_speed_rpm[i] = kNaN;
  }
  const auto reason = reason_for(trip, "engine_speed_rpm");
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "engine_speed_rpm: ends at 900 s, the trip at 1800 s: signals of different lengths"))
      << *reason;
}

TEST(SignalQuality, ASignalStartingLateHasADifferentLength) {
  Trip trip = driving_trip(1800);
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (trip.time_s[i] < 120.0) trip.engine_speed_rpm[i] = kNaN;
  }
  // 93 % measured: the coverage alone would pass.
  const auto reason = reason_for(trip, "engine_speed_rpm");
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "starts at 120 s, the trip at 0 s: signals of different lengths")) << *reason;
  // A few seconds late is within the gap a signal may have.
  Trip slightly_late = driving_trip(1800);
  for (std::size_t i = 0; i < 5; ++i) slightly_late.engine_speed_rpm[i] = kNaN;
  EXPECT_EQ(reason_for(slightly_late, "engine_speed_rpm"), std::nullopt);
}

TEST(SignalQuality, ALongGapIsUnusableForAFastSignalNotForASlowOne) {
  Trip trip = driving_trip(1800);
  std::vector<double> coolant_c(trip.size());
  for (std::size_t i = 0; i < trip.size(); ++i) {
    coolant_c[i] = 20.0 + 0.04 * static_cast<double>(i);
    // 45 s without a value: from 300 s to 345 s.
    if (trip.time_s[i] > 300.0 && trip.time_s[i] < 345.0) {
      trip.engine_speed_rpm[i] = kNaN;
      coolant_c[i] = kNaN;
    }
  }
  const SignalQuality quality = assess_signal(trip, "engine_speed_rpm", trip.engine_speed_rpm);
  EXPECT_DOUBLE_EQ(quality.longest_gap_s, 45.0);
  EXPECT_DOUBLE_EQ(quality.gap_from_s, 300.0);
  const auto reason = unusable_reason(quality, default_signal_limits("engine_speed_rpm"));
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "engine_speed_rpm: gap of 45 s without a value (from 300 s)")) << *reason;
  // The coolant's time constant is minutes: 45 s interpolated loses little.
  EXPECT_EQ(reason_for(trip, "coolant_temp_c", coolant_c), std::nullopt);
}

TEST(SignalQuality, AFrozenEngineSpeedIsUnusable) {
  Trip trip = driving_trip(1800);
  // Stuck at 2000 rpm from 400 to 712 s while the speed goes up and down.
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (trip.time_s[i] >= 400.0 && trip.time_s[i] <= 712.0) trip.engine_speed_rpm[i] = 2000.0;
  }
  const SignalQuality quality = assess_signal(trip, "engine_speed_rpm", trip.engine_speed_rpm);
  EXPECT_DOUBLE_EQ(quality.longest_stuck_s, 312.0);
  EXPECT_DOUBLE_EQ(quality.stuck_value, 2000.0);
  EXPECT_DOUBLE_EQ(quality.stuck_from_s, 400.0);
  const auto reason = unusable_reason(quality, default_signal_limits("engine_speed_rpm"));
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "engine_speed_rpm: stuck at 2000 for 312 s while the speed changes")) << *reason;
  EXPECT_TRUE(contains(*reason, "frozen sensor")) << *reason;
}

TEST(SignalQuality, AHeldValueCountsOnlyWhileTheSpeedChanges) {
  // Idling at 800 rpm for 250 s at a standstill, then 50 s more of it while moving off.
  Trip trip = driving_trip(600);
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (trip.time_s[i] <= 250.0) trip.speed_kmh[i] = 0.0;
    if (trip.time_s[i] <= 300.0) trip.engine_speed_rpm[i] = 800.0;
  }
  const SignalQuality quality = assess_signal(trip, "engine_speed_rpm", trip.engine_speed_rpm);
  EXPECT_DOUBLE_EQ(quality.longest_stuck_s, 50.0);
  EXPECT_EQ(unusable_reason(quality, default_signal_limits("engine_speed_rpm")), std::nullopt);
}

TEST(SignalQuality, EngineOffAndFuelCutAreNotFrozenSensors) {
  Trip trip = driving_trip(1800);
  std::vector<double> fuel_ccps(trip.size());
  for (std::size_t i = 0; i < trip.size(); ++i) {
    fuel_ccps[i] = 0.3 + 0.001 * trip.speed_kmh[i] * (1.0 + 0.001 * static_cast<double>(i));
    if (trip.time_s[i] >= 600.0 && trip.time_s[i] < 900.0) {
      trip.engine_speed_rpm[i] = 0.0;  // engine off while rolling (sailing)
      fuel_ccps[i] = 0.0;              // and no fuel
    }
  }
  EXPECT_EQ(reason_for(trip, "engine_speed_rpm"), std::nullopt);
  EXPECT_EQ(reason_for(trip, "fuel_ccps", fuel_ccps), std::nullopt);
  // A fuel flow held at a non-zero value while the speed changes is a frozen sensor.
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (trip.time_s[i] >= 1000.0 && trip.time_s[i] < 1100.0) fuel_ccps[i] = 0.5;
  }
  const auto reason = reason_for(trip, "fuel_ccps", fuel_ccps);
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "fuel_ccps: stuck at 0.5 for 99 s")) << *reason;
}

TEST(SignalQuality, ACoolantAtTheThermostatIsNormalAColdOneHeldIsNot) {
  const Trip trip = driving_trip(1800);
  // Warms from 20 to 90 °C in 700 s, then the thermostat holds 90 °C for the rest of the trip.
  std::vector<double> warm_c(trip.size());
  for (std::size_t i = 0; i < trip.size(); ++i) warm_c[i] = std::min(90.0, 20.0 + 0.1 * static_cast<double>(i));
  const SignalQuality warm = assess_signal(trip, "coolant_temp_c", warm_c);
  EXPECT_DOUBLE_EQ(warm.longest_stuck_s, 0.0) << "values held above 60 °C are not checked";
  EXPECT_EQ(unusable_reason(warm, default_signal_limits("coolant_temp_c")), std::nullopt);

  // Held at 40 °C for 300 s while driving: a cold engine would warm.
  std::vector<double> cold_c = warm_c;
  for (std::size_t i = 200; i <= 500; ++i) cold_c[i] = 40.0;
  const auto reason = reason_for(trip, "coolant_temp_c", cold_c);
  ASSERT_TRUE(reason.has_value());
  EXPECT_TRUE(contains(*reason, "coolant_temp_c: stuck at 40 for 300 s while the speed changes")) << *reason;
  EXPECT_TRUE(contains(*reason, "below 60")) << *reason;
}

TEST(SignalQuality, CurrentsHeldWithTheAlternatorOffAreNormal) {
  // The CO2MPAS demo's WLTP-H: the alternator off (0 A) and the battery feeding a constant load.
  const Trip trip = driving_trip(1800);
  std::vector<double> alternator_a(trip.size(), -20.0);
  std::vector<double> battery_a(trip.size(), -13.3);
  for (std::size_t i = 0; i < 500; ++i) {
    alternator_a[i] = 0.0;
    battery_a[i] = 6.7;
  }
  for (std::size_t i = 500; i < trip.size(); ++i) {
    alternator_a[i] -= 0.001 * static_cast<double>(i);
    battery_a[i] -= 0.001 * static_cast<double>(i);
  }
  EXPECT_EQ(reason_for(trip, "alternator_current_a", alternator_a), std::nullopt);
  EXPECT_EQ(reason_for(trip, "battery_current_a", battery_a), std::nullopt);
}

TEST(SignalQuality, ValuesOfAnotherLengthAreAnInputError) {
  const Trip trip = driving_trip(100);
  EXPECT_THROW(assess_signal(trip, "engine_speed_rpm", std::vector<double>(50, 800.0)), InputError);
}

TEST(SignalQuality, TripSignalFindsTheVectorsByTheirColumnNames) {
  const Trip trip = driving_trip(10);
  EXPECT_EQ(trip_signal(trip, "engine_speed_rpm"), &trip.engine_speed_rpm);
  EXPECT_EQ(trip_signal(trip, "battery_current_a"), &trip.battery_current_a);
  EXPECT_EQ(trip_signal(trip, "engine_speed"), nullptr);
}

TEST(TripLength, ShortTripsAreNamed) {
  const Trip wltc = read_trip_csv(shared("cycles/wltc_class3b.csv"));
  EXPECT_EQ(too_short_reason(wltc, 600.0, 5.0), std::nullopt) << "1800 s, 23.3 km";

  const auto short_trip = too_short_reason(driving_trip(120), 600.0, 5.0);
  ASSERT_TRUE(short_trip.has_value());
  EXPECT_TRUE(contains(*short_trip, "lasts 120 s")) << *short_trip;
  EXPECT_TRUE(contains(*short_trip, "600 s")) << *short_trip;

  // Ten minutes at a standstill: long enough, but no distance.
  Trip parked = driving_trip(600);
  for (double& speed_kmh : parked.speed_kmh) speed_kmh = 0.0;
  const auto no_distance = too_short_reason(parked, 300.0, 1.0);
  ASSERT_TRUE(no_distance.has_value());
  EXPECT_TRUE(contains(*no_distance, "covers 0 km")) << *no_distance;

  // 1800 s at a mean 50 km/h is 25 km: passes 20 km, fails 30 km.
  EXPECT_EQ(too_short_reason(driving_trip(1800), 600.0, 20.0), std::nullopt);
  EXPECT_TRUE(too_short_reason(driving_trip(1800), 600.0, 30.0).has_value());

  Trip one_sample;
  one_sample.time_s = {0.0};
  one_sample.speed_kmh = {0.0};
  EXPECT_TRUE(too_short_reason(one_sample, 1.0, 0.0).has_value());
}

// The shared measured data is what the checks must let through.
TEST(SignalQuality, TheSharedMeasuredSignalsAreUsable) {
  struct Case {
    const char* file;
    std::vector<const char*> signals;
  };
  const std::vector<Case> cases = {
      {"real/anl_d3_2018_toyota_camry/61811012_udds_warm.trip.csv", {"fuel_ccps"}},
      {"real/anl_d3_2018_toyota_camry/61811013_hwfet_x2.trip.csv", {"fuel_ccps"}},
      {"real/kit_obd_seat_leon_diesel/2017-07-27_Seat_Leon_KA_KA_Normal.trip.csv",
       {"engine_speed_rpm", "coolant_temp_c", "ambient_temp_c"}},
      {"real/kit_obd_seat_leon_diesel/2017-08-03_Seat_Leon_S_RT_Normal.trip.csv",
       {"engine_speed_rpm", "coolant_temp_c", "ambient_temp_c"}},
      {"co2mpas_demo/conventional_wltp_h.csv",
       {"engine_speed_rpm", "coolant_temp_c", "alternator_current_a", "battery_current_a"}},
      {"co2mpas_demo/conventional_wltp_l.csv",
       {"engine_speed_rpm", "coolant_temp_c", "alternator_current_a", "battery_current_a"}},
  };
  for (const Case& c : cases) {
    const Trip trip = read_trip_csv(shared(c.file));
    EXPECT_EQ(too_short_reason(trip, 600.0, 5.0), std::nullopt) << c.file;
    for (const char* signal : c.signals) {
      SCOPED_TRACE(std::string(c.file) + ": " + signal);
      const SignalQuality quality = assess_signal(trip, signal, *trip_signal(trip, signal));
      EXPECT_GT(quality.coverage, 0.99);
      EXPECT_EQ(unusable_reason(quality, default_signal_limits(signal)), std::nullopt);
    }
  }
  // The Camry's coolant is a start value, not a trace: not a signal to fit.
  const Trip camry = read_trip_csv(shared("real/anl_d3_2018_toyota_camry/61811012_udds_warm.trip.csv"));
  const auto coolant = reason_for(camry, "coolant_temp_c");
  ASSERT_TRUE(coolant.has_value());
  EXPECT_TRUE(contains(*coolant, "not measured")) << *coolant;
}

}  // namespace
}  // namespace lab2road
