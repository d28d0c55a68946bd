#include "io/bags_csv.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "io/trip_csv.hpp"

namespace lab2road {
namespace {

const char* const kSource = "test.bags.csv";
const char* const kHeader = "phase,start_s,end_s,co2_gkm\n";

std::string error_of(const std::string& text) {
  try {
    parse_bags_csv(text, kSource);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string shared(const std::string& relative) { return std::string(LAB2ROAD_DATA_DIR) + "/" + relative; }

std::string check_error(const std::vector<Bag>& bags, const Trip& trip) {
  try {
    check_bags_within_trip(bags, trip, kSource);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// 0 to 100 s at a constant 36 km/h (10 m/s), standing still from 100 to 200 s.
Trip cruise_then_stop() {
  Trip trip;
  trip.source = "trip.csv";
  for (int t = 0; t <= 200; ++t) {
    trip.time_s.push_back(t);
    trip.speed_kmh.push_back(t <= 100 ? 36.0 : 0.0);
  }
  return trip;
}

TEST(BagsCsv, ReadsThePhasesInOrder) {
  const auto bags = parse_bags_csv(std::string(kHeader) + "low,0,589,201.8\nmedium,589,1022,164.75\n", kSource);
  ASSERT_EQ(bags.size(), 2u);
  EXPECT_EQ(bags[0].phase, "low");
  EXPECT_DOUBLE_EQ(bags[0].start_s, 0.0);
  EXPECT_DOUBLE_EQ(bags[0].end_s, 589.0);
  EXPECT_DOUBLE_EQ(bags[0].co2_gkm, 201.8);
  EXPECT_EQ(bags[1].phase, "medium");
  EXPECT_DOUBLE_EQ(bags[1].start_s, 589.0);
  EXPECT_DOUBLE_EQ(bags[1].co2_gkm, 164.75);
}

TEST(BagsCsv, ColumnOrderIsFreeAndGapsBetweenPhasesAreAllowed) {
  // FTP-75-like: a soak between bag 2 and bag 3 is no bag.
  const auto bags = parse_bags_csv(
      "co2_gkm,end_s,phase,start_s,note\r\n250,505,bag1,0,cold\r\n210,1369,bag2,505,\r\n215,2474,bag3,1969,hot\r\n",
      kSource);
  ASSERT_EQ(bags.size(), 3u);
  EXPECT_EQ(bags[2].phase, "bag3");
  EXPECT_DOUBLE_EQ(bags[2].start_s, 1969.0);
  EXPECT_DOUBLE_EQ(bags[2].end_s, 2474.0);
}

TEST(BagsCsv, ReadsTheCalibrationsBagsAndTheyFitTheDemoTrips) {
  for (const char* test : {"wltp_h", "wltp_l"}) {
    SCOPED_TRACE(test);
    const std::string bags_path = std::string(LAB2ROAD_SOURCE_DIR) + "/calibrations/co2mpas_demo_" + test + ".bags.csv";
    const auto bags = read_bags_csv(bags_path);
    // The WLTC class 3b's four phases (GTR 15), each in the range of a diesel car's g/km.
    ASSERT_EQ(bags.size(), 4u);
    EXPECT_EQ(bags.front().phase, "low");
    EXPECT_DOUBLE_EQ(bags.front().start_s, 0.0);
    EXPECT_DOUBLE_EQ(bags.back().end_s, 1800.0);
    for (const Bag& bag : bags) {
      EXPECT_GT(bag.co2_gkm, 80.0) << bag.phase;
      EXPECT_LT(bag.co2_gkm, 400.0) << bag.phase;
    }
    const Trip trip = read_trip_csv(shared(std::string("co2mpas_demo/conventional_") + test + ".csv"));
    EXPECT_NO_THROW(check_bags_within_trip(bags, trip, bags_path));
  }
}

TEST(BagsCsv, MissingColumnNamesItAndTheExpectedHeader) {
  const std::string message = error_of("phase,start_s,end_s,co2_gpkm\nlow,0,589,200\n");
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "line 1")) << message;
  EXPECT_TRUE(contains(message, "'co2_gkm'")) << message;
  EXPECT_TRUE(contains(message, "phase,start_s,end_s,co2_gkm")) << message;
}

TEST(BagsCsv, NonNumbersAndNanNameTheLineAndColumn) {
  for (const char* cell : {"abc", "NaN", "nan", "inf", "", "200g", "1.5.2"}) {
    SCOPED_TRACE(cell);
    const std::string message = error_of(std::string(kHeader) + "low,0,589,200\nmedium,589,1022," + cell + "\n");
    EXPECT_TRUE(contains(message, kSource)) << message;
    EXPECT_TRUE(contains(message, "line 3")) << message;
    EXPECT_TRUE(contains(message, "co2_gkm")) << message;
  }
  const std::string start = error_of(std::string(kHeader) + "low,zero,589,200\n");
  EXPECT_TRUE(contains(start, "line 2, column 'start_s'")) << start;
  const std::string end = error_of(std::string(kHeader) + "low,0,nan,200\n");
  EXPECT_TRUE(contains(end, "line 2, column 'end_s'")) << end;
}

TEST(BagsCsv, EndNotAfterStartIsAnError) {
  for (const char* row : {"low,589,589,200\n", "low,589,0,200\n"}) {
    const std::string message = error_of(std::string(kHeader) + row);
    EXPECT_TRUE(contains(message, "line 2")) << message;
    EXPECT_TRUE(contains(message, "end_s")) << message;
    EXPECT_TRUE(contains(message, "'low'")) << message;
  }
  EXPECT_TRUE(contains(error_of(std::string(kHeader) + "low,-10,589,200\n"), "start_s"));
}

TEST(BagsCsv, OverlappingPhasesAreAnError) {
  const std::string message = error_of(std::string(kHeader) + "low,0,589,200\nmedium,500,1022,160\n");
  EXPECT_TRUE(contains(message, "line 3")) << message;
  EXPECT_TRUE(contains(message, "'medium'")) << message;
  EXPECT_TRUE(contains(message, "'low'")) << message;
  EXPECT_TRUE(contains(message, "overlap")) << message;
}

TEST(BagsCsv, UnorderedPhasesAreAnError) {
  const std::string message = error_of(std::string(kHeader) + "medium,589,1022,160\nlow,0,589,200\n");
  EXPECT_TRUE(contains(message, "line 3")) << message;
  EXPECT_TRUE(contains(message, "'low'")) << message;
  EXPECT_TRUE(contains(message, "time order")) << message;
}

TEST(BagsCsv, RepeatedPhaseNameIsAnError) {
  const std::string message = error_of(std::string(kHeader) + "low,0,589,200\nlow,589,1022,160\n");
  EXPECT_TRUE(contains(message, "line 3")) << message;
  EXPECT_TRUE(contains(message, "line 2")) << message;
}

TEST(BagsCsv, NonPositiveCo2IsAnError) {
  for (const char* value : {"0", "-150"}) {
    const std::string message = error_of(std::string(kHeader) + "low,0,589," + value + "\n");
    EXPECT_TRUE(contains(message, "line 2, column 'co2_gkm'")) << message;
    EXPECT_TRUE(contains(message, "g/km")) << message;
  }
}

TEST(BagsCsv, ImplausibleCo2NamesTheLikelyUnitMistake) {
  // 4600 g: a WLTC's 23 km at 200 g/km, the whole test's mass.
  const std::string message = error_of(std::string(kHeader) + "low,0,589,200\nall,589,1800,4600\n");
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "line 3, column 'co2_gkm'")) << message;
  EXPECT_TRUE(contains(message, "expected g/km; g/mi or g/test?")) << message;
  EXPECT_NO_THROW(parse_bags_csv(std::string(kHeader) + "low,0,589,999\n", kSource)) << "just below the limit";
}

TEST(BagsCsv, NoRowsOrEmptyFileIsAnError) {
  const std::string no_rows = error_of(kHeader);
  EXPECT_TRUE(contains(no_rows, kSource)) << no_rows;
  EXPECT_TRUE(contains(no_rows, "no phases")) << no_rows;
  EXPECT_TRUE(contains(error_of(std::string(kHeader) + "\n\n"), "no phases"));
  EXPECT_TRUE(contains(error_of(""), "empty file"));
}

TEST(BagsCsv, ShortRowIsAnError) {
  const std::string message = error_of(std::string(kHeader) + "low,0,589\n");
  EXPECT_TRUE(contains(message, "line 2")) << message;
}

TEST(BagsCsv, MissingFileIsAnInputErrorNamingThePath) {
  const std::string path = "/nonexistent/dir/test.bags.csv";
  try {
    read_bags_csv(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_TRUE(contains(error.what(), path)) << error.what();
  }
}

TEST(BagsWithinTrip, BagsInsideTheTripPass) {
  EXPECT_EQ(check_error({{"drive", 0, 50, 150}, {"more", 50, 150, 150}}, cruise_then_stop()), "");
  // One sampling interval beyond the last sample (200 s) is still the trip's: the last sample's interval.
  EXPECT_EQ(check_error({{"all", 0, 201, 150}}, cruise_then_stop()), "");
}

TEST(BagsWithinTrip, BagBeyondTheTripNamesThePhaseAndBothFiles) {
  const std::string message = check_error({{"low", 0, 100, 150}, {"extra", 100, 300, 150}}, cruise_then_stop());
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "'extra'")) << message;
  EXPECT_TRUE(contains(message, "trip.csv")) << message;
  EXPECT_TRUE(contains(message, "300")) << message;
  Trip late = cruise_then_stop();
  for (double& t : late.time_s) t += 50.0;  // samples from 50 to 250 s
  const std::string before = check_error({{"low", 0, 100, 150}}, late);
  EXPECT_TRUE(contains(before, "'low'")) << before;
  EXPECT_TRUE(contains(before, "before")) << before;
}

TEST(BagsWithinTrip, BagWithoutDistanceIsAnError) {
  // The vehicle stands still from 100 s on.
  const std::string message = check_error({{"drive", 0, 100, 150}, {"idle", 120, 200, 150}}, cruise_then_stop());
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "'idle'")) << message;
  EXPECT_TRUE(contains(message, "g/km")) << message;
  // 100.5 to 101 s: the speed falls from 36 to 0 km/h between 100 and 101 s, so 1.25 m; not a distance.
  EXPECT_FALSE(check_error({{"edge", 100.5, 150, 150}}, cruise_then_stop()).empty());
  // 99 to 150 s covers the last 10 m of driving plus the 5 m of the braking second: 15 m.
  EXPECT_EQ(check_error({{"edge", 99, 150, 150}}, cruise_then_stop()), "");
}

}  // namespace
}  // namespace lab2road
