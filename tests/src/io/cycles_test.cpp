#include "io/cycles.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "io/input_error.hpp"
#include "units.hpp"

namespace lab2road {
namespace {

const std::filesystem::path kCyclesDir = std::string(LAB2ROAD_DATA_DIR) + "/cycles";

double distance_km(const Trip& trip) {
  double metres = 0.0;
  for (std::size_t i = 1; i < trip.size(); ++i) {
    metres += kmh_to_mps(0.5 * (trip.speed_kmh[i] + trip.speed_kmh[i - 1])) * (trip.time_s[i] - trip.time_s[i - 1]);
  }
  return metres / 1000.0;
}

double max_speed_kmh(const Trip& trip) {
  double top = 0.0;
  for (double v : trip.speed_kmh) top = std::max(top, v);
  return top;
}

// The trip of a one-segment procedure (a copy: the procedure is often a temporary).
Trip only_trip(const TestProcedure& procedure) {
  EXPECT_EQ(procedure.segments.size(), 1u) << procedure.name;
  return procedure.segments.front().trip;
}

TEST(Cycles, EveryNamedCycleLoads) {
  for (const char* name : {"wltc3b", "wltc3a", "wltc2", "wltc1", "nedc", "udds", "hwfet", "us06", "ftp75"}) {
    SCOPED_TRACE(name);
    TestProcedure procedure;
    ASSERT_NO_THROW(procedure = load_procedure(name, kCyclesDir));
    EXPECT_EQ(procedure.name, name);
    ASSERT_FALSE(procedure.segments.empty());
    for (const ProcedureSegment& segment : procedure.segments) {
      EXPECT_GT(segment.trip.size(), 500u);
      EXPECT_FALSE(segment.trip.phases.empty());
      EXPECT_DOUBLE_EQ(segment.trip.time_s.front(), 0.0);
      EXPECT_DOUBLE_EQ(segment.trip.speed_kmh.front(), 0.0) << "a cycle starts at rest";
      EXPECT_DOUBLE_EQ(segment.trip.speed_kmh.back(), 0.0) << "a cycle ends at rest";
    }
  }
}

TEST(Cycles, PhasesAreContiguousAndCoverTheCycle) {
  for (const char* name : {"wltc3b", "wltc3a", "wltc2", "wltc1", "nedc", "udds", "hwfet", "us06"}) {
    const Trip trip = only_trip(load_procedure(name, kCyclesDir));
    ASSERT_FALSE(trip.phases.empty()) << name;
    EXPECT_DOUBLE_EQ(trip.phases.front().start_s, trip.time_s.front()) << name;
    for (std::size_t i = 1; i < trip.phases.size(); ++i) {
      EXPECT_DOUBLE_EQ(trip.phases[i].start_s, trip.phases[i - 1].end_s) << name << " phase " << i;
    }
    EXPECT_DOUBLE_EQ(trip.phases.back().end_s, trip.time_s.back()) << name;
  }
}

TEST(Cycles, DurationsAreTheRegulations) {
  const std::pair<const char*, double> durations[] = {{"wltc3b", 1800.0}, {"wltc3a", 1800.0}, {"wltc2", 1800.0},
                                                      {"wltc1", 1611.0},  {"nedc", 1180.0},   {"udds", 1369.0},
                                                      {"hwfet", 765.0},   {"us06", 600.0}};
  for (const auto& [name, duration_s] : durations) {
    const Trip trip = only_trip(load_procedure(name, kCyclesDir));
    EXPECT_DOUBLE_EQ(trip.time_s.back() - trip.time_s.front(), duration_s) << name;
  }
}

TEST(Cycles, Wltc3bDistanceAndTopSpeed) {
  const Trip trip = only_trip(load_procedure("wltc3b", kCyclesDir));
  EXPECT_NEAR(distance_km(trip), 23.27, 0.05);
  EXPECT_NEAR(max_speed_kmh(trip), 131.3, 0.1);
  ASSERT_EQ(trip.phases.size(), 4u);
  EXPECT_EQ(trip.phases[0].name, "low");
  EXPECT_EQ(trip.phases[3].name, "extra_high");
}

TEST(Cycles, DistancesAreThePublishedOnes) {
  // GTR 15, R83 and 40 CFR 86/600: WLTC 2 22.65 km, WLTC 1 11.43 km, NEDC 11.0 km, UDDS 7.45 mi,
  // HWFET 10.26 mi, US06 8.01 mi.
  const std::pair<const char*, double> distances[] = {{"wltc2", 22.65}, {"wltc1", 11.43}, {"nedc", 11.01},
                                                      {"udds", 11.99},  {"hwfet", 16.51}, {"us06", 12.89}};
  for (const auto& [name, km] : distances) {
    EXPECT_NEAR(distance_km(only_trip(load_procedure(name, kCyclesDir))), km, 0.005 * km) << name;
  }
  EXPECT_NEAR(distance_km(only_trip(load_procedure("wltc3a", kCyclesDir))), 23.2, 0.15);
}

TEST(Cycles, TopSpeedsAreThePublishedOnes) {
  const std::pair<const char*, double> speeds[] = {{"nedc", 120.0}, {"udds", 91.2}, {"hwfet", 96.4}, {"us06", 129.2}};
  for (const auto& [name, kmh] : speeds) {
    EXPECT_NEAR(max_speed_kmh(only_trip(load_procedure(name, kCyclesDir))), kmh, 0.2) << name;
  }
}

TEST(Cycles, Ftp75IsColdUddsSoakAndHotStart) {
  const TestProcedure ftp = load_procedure("ftp75", kCyclesDir);
  ASSERT_EQ(ftp.segments.size(), 2u);
  EXPECT_EQ(ftp.weighting, Weighting::epa_ftp75);
  EXPECT_FALSE(ftp.hot_start);
  EXPECT_DOUBLE_EQ(ftp.segments[0].soak_before_s, 0.0);
  EXPECT_DOUBLE_EQ(ftp.segments[1].soak_before_s, 600.0);

  const Trip& cold = ftp.segments[0].trip;
  const Trip& hot = ftp.segments[1].trip;
  ASSERT_EQ(cold.phases.size(), 2u);
  EXPECT_EQ(cold.phases[0].name, "bag1");
  EXPECT_EQ(cold.phases[1].name, "bag2");
  EXPECT_DOUBLE_EQ(cold.phases[0].end_s, 505.0);
  ASSERT_EQ(hot.phases.size(), 1u);
  EXPECT_EQ(hot.phases[0].name, "bag3");

  // Bag 3 repeats the first 505 s of the UDDS.
  EXPECT_DOUBLE_EQ(hot.time_s.back(), 505.0);
  ASSERT_LE(hot.size(), cold.size());
  for (std::size_t i = 0; i < hot.size(); ++i) EXPECT_DOUBLE_EQ(hot.speed_kmh[i], cold.speed_kmh[i]);
  // FTP-75: 11.04 mi = 17.77 km in all.
  EXPECT_NEAR(distance_km(cold) + distance_km(hot), 17.77, 0.05);
}

TEST(Cycles, OnlyHighwayAndUs06StartHot) {
  EXPECT_TRUE(load_procedure("hwfet", kCyclesDir).hot_start);
  EXPECT_TRUE(load_procedure("us06", kCyclesDir).hot_start);
  for (const char* name : {"wltc3b", "nedc", "udds"}) {
    const TestProcedure procedure = load_procedure(name, kCyclesDir);
    EXPECT_FALSE(procedure.hot_start) << name;
    EXPECT_EQ(procedure.weighting, Weighting::distance) << name;
  }
}

TEST(Cycles, UnknownNameListsTheKnownOnes) {
  try {
    load_procedure("wltc4", kCyclesDir);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("wltc4"), std::string::npos) << message;
    for (const char* name : {"wltc3b", "nedc", "udds", "hwfet", "us06", "ftp75"}) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
}

TEST(Cycles, CycleNamesListsAllNine) {
  const std::string names = cycle_names();
  for (const char* name : {"wltc3b", "wltc3a", "wltc2", "wltc1", "nedc", "udds", "hwfet", "us06", "ftp75"}) {
    EXPECT_NE(names.find(name), std::string::npos) << name;
  }
}

TEST(Cycles, TripFileByPathIsOneSegmentNamedByItsStem) {
  const std::string path =
      std::string(LAB2ROAD_DATA_DIR) + "/real/anl_d3_2018_toyota_camry/61811012_udds_warm.trip.csv";
  const TestProcedure procedure = load_procedure(path, kCyclesDir);
  EXPECT_EQ(procedure.name, "61811012_udds_warm.trip");
  ASSERT_EQ(procedure.segments.size(), 1u);
  EXPECT_TRUE(procedure.segments[0].trip.phases.empty());
  EXPECT_EQ(procedure.weighting, Weighting::distance);
  EXPECT_TRUE(procedure.segments[0].trip.start_coolant_c.has_value());
}

TEST(Cycles, MissingCyclesDirectoryIsAnInputErrorSayingWhereToLook) {
  try {
    load_procedure("wltc3b", "/nonexistent/cycles");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("/nonexistent/cycles"), std::string::npos) << message;
    EXPECT_NE(message.find("LAB2ROAD_CYCLES_DIR"), std::string::npos) << message;
  }
}

TEST(Cycles, Sc03IsTheEpaAcTestInItsHotHumidCell) {
  // EPA: 596 s, 3.6 mi (5.8 km), top 54.8 mph (88.2 km/h), mean 21.6 mph (34.8 km/h); 40 CFR 86.161's
  // cell: 95 °F, 100 grains of water per pound of dry air, the A/C on.
  const TestProcedure sc03 = load_procedure("sc03", kCyclesDir);
  ASSERT_EQ(sc03.segments.size(), 1u);
  const Trip& trip = sc03.segments[0].trip;
  EXPECT_GE(trip.time_s.back(), 596.0);
  EXPECT_LE(trip.time_s.back(), 600.0);
  EXPECT_NEAR(distance_km(trip), 5.8, 0.06);
  EXPECT_NEAR(max_speed_kmh(trip), 88.2, 0.1);
  EXPECT_NEAR(distance_km(trip) / (596.0 / 3600.0), 34.8, 0.3);
  EXPECT_TRUE(sc03.hot_start);
  EXPECT_EQ(sc03.ambient_c, kSc03Ambient_c);
  EXPECT_EQ(sc03.relative_humidity, kSc03RelativeHumidity);
  EXPECT_EQ(sc03.air_conditioning, AcMode::on);
  EXPECT_NE(cycle_names().find("sc03"), std::string::npos);
  // Every other cycle leaves the test cell to the trip or the run.
  for (const char* name : {"udds", "hwfet", "us06", "ftp75"}) {
    const TestProcedure procedure = load_procedure(name, kCyclesDir);
    EXPECT_FALSE(procedure.ambient_c.has_value()) << name;
    EXPECT_FALSE(procedure.air_conditioning.has_value()) << name;
  }
}

}  // namespace
}  // namespace lab2road
