#include "io/trip_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/input_error.hpp"

namespace lab2road {
namespace {

const char* const kSource = "trip.csv";

std::string error_of(const std::string& text) {
  try {
    parse_trip_csv(text, kSource);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string shared(const std::string& relative) { return std::string(LAB2ROAD_SHARED_DATA_DIR) + "/" + relative; }

TEST(TripCsv, ReadsTheRequiredColumns) {
  const Trip trip = parse_trip_csv("time_s,speed_kmh\n0,0\n1,3.6\n2,7.2\n", kSource);
  EXPECT_EQ(trip.source, kSource);
  ASSERT_EQ(trip.size(), 3u);
  EXPECT_EQ(trip.time_s, (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(trip.speed_kmh, (std::vector<double>{0.0, 3.6, 7.2}));
  EXPECT_TRUE(trip.altitude_m.empty());
  EXPECT_TRUE(trip.coolant_temp_c.empty());
  EXPECT_TRUE(trip.co2_gps.empty());
  EXPECT_FALSE(trip.start_coolant_c.has_value());
  EXPECT_TRUE(trip.warnings.empty());
  EXPECT_TRUE(trip.phases.empty());
}

TEST(TripCsv, ColumnOrderIsFreeAndUnknownColumnsAreIgnored) {
  const Trip trip = parse_trip_csv("note,speed_kmh,maf_gps,time_s\nx,10,5.5,0\ny,12,6.0,0.5\n", kSource);
  ASSERT_EQ(trip.size(), 2u);
  EXPECT_EQ(trip.time_s, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(trip.speed_kmh, (std::vector<double>{10.0, 12.0}));
}

TEST(TripCsv, ReadsOptionalColumns) {
  const Trip trip = parse_trip_csv(
      "time_s,speed_kmh,altitude_m,grade_pct,ambient_temp_c,engine_speed_rpm,gear,co2_gps,fuel_gps\n"
      "0,0,250,1.5,12,800,0,0.9,0.3\n"
      "1,5,250.2,1.4,12,1200,1,2.1,0.7\n",
      kSource);
  EXPECT_EQ(trip.altitude_m, (std::vector<double>{250.0, 250.2}));
  EXPECT_EQ(trip.grade_pct, (std::vector<double>{1.5, 1.4}));
  EXPECT_EQ(trip.ambient_temp_c, (std::vector<double>{12.0, 12.0}));
  EXPECT_EQ(trip.engine_speed_rpm, (std::vector<double>{800.0, 1200.0}));
  EXPECT_EQ(trip.gear, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(trip.co2_gps, (std::vector<double>{0.9, 2.1}));
  EXPECT_EQ(trip.fuel_gps, (std::vector<double>{0.3, 0.7}));
}

TEST(TripCsv, EmptyOptionalCellsAreNotMeasured) {
  const Trip trip = parse_trip_csv("time_s,speed_kmh,co2_gps,altitude_m\n0,0,1.0,\n1,5,,100\n2,9,2.0,\n", kSource);
  ASSERT_EQ(trip.co2_gps.size(), 3u);
  EXPECT_DOUBLE_EQ(trip.co2_gps[0], 1.0);
  EXPECT_TRUE(std::isnan(trip.co2_gps[1]));
  EXPECT_DOUBLE_EQ(trip.co2_gps[2], 2.0);
  EXPECT_TRUE(std::isnan(trip.altitude_m[0]));
  EXPECT_DOUBLE_EQ(trip.altitude_m[1], 100.0);
  EXPECT_TRUE(std::isnan(trip.altitude_m[2]));
}

TEST(TripCsv, CoolantOnlyInTheFirstRowIsTheStartTemperature) {
  const Trip trip = parse_trip_csv("time_s,speed_kmh,coolant_temp_c\n0,0,88\n1,2,\n2,4,\n", kSource);
  ASSERT_TRUE(trip.start_coolant_c.has_value());
  EXPECT_DOUBLE_EQ(*trip.start_coolant_c, 88.0);
  EXPECT_TRUE(trip.coolant_temp_c.empty()) << "a start value is not a measured trace";
}

TEST(TripCsv, CoolantInSeveralRowsIsATrace) {
  const Trip trip = parse_trip_csv("time_s,speed_kmh,coolant_temp_c\n0,0,20\n1,2,21\n2,4,22.5\n", kSource);
  EXPECT_EQ(trip.coolant_temp_c, (std::vector<double>{20.0, 21.0, 22.5}));
  ASSERT_TRUE(trip.start_coolant_c.has_value());
  EXPECT_DOUBLE_EQ(*trip.start_coolant_c, 20.0);
}

TEST(TripCsv, ToleratesCrlfQuotesAndByteOrderMark) {
  const Trip trip = parse_trip_csv("\xEF\xBB\xBF\"time_s\",\"speed_kmh\"\r\n0,1.5\r\n1,2.5\r\n\r\n", kSource);
  EXPECT_EQ(trip.time_s, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(trip.speed_kmh, (std::vector<double>{1.5, 2.5}));
}

TEST(TripCsv, ReadsTheWarmCamryUdds) {
  const std::string path = shared("real/anl_d3_2018_toyota_camry/61811012_udds_warm.trip.csv");
  const Trip trip = read_trip_csv(path);
  EXPECT_EQ(trip.source, path);
  ASSERT_TRUE(trip.start_coolant_c.has_value());
  EXPECT_DOUBLE_EQ(*trip.start_coolant_c, 88.0);
  EXPECT_TRUE(trip.coolant_temp_c.empty());
  EXPECT_EQ(trip.fuel_ccps.size(), trip.size());
  EXPECT_GT(trip.size(), 1300u) << "a UDDS lasts 1369 s";
}

TEST(TripCsv, ReadsTheSharedCyclesAndTrips) {
  for (const char* relative :
       {"cycles/wltc_class3b.csv", "cycles/nedc.csv", "cycles/udds.csv", "cycles/hwfet.csv", "cycles/us06.csv",
        "real/anl_d3_2018_toyota_camry/61811013_hwfet_x2.trip.csv",
        "real/kit_obd_seat_leon_diesel/2017-07-27_Seat_Leon_KA_KA_Normal.trip.csv",
        "real/kit_obd_seat_leon_diesel/2017-08-03_Seat_Leon_S_RT_Normal.trip.csv"}) {
    SCOPED_TRACE(relative);
    Trip trip;
    ASSERT_NO_THROW(trip = read_trip_csv(shared(relative)));
    EXPECT_GT(trip.size(), 100u);
    for (std::size_t i = 0; i < trip.size(); ++i) {
      EXPECT_GE(trip.speed_kmh[i], 0.0);
      EXPECT_LT(trip.speed_kmh[i], 250.0);
      if (i > 0) {
        EXPECT_GT(trip.time_s[i], trip.time_s[i - 1]);
      }
    }
  }
}

TEST(TripCsv, RoadTripHasMeasuredTraces) {
  const Trip trip = read_trip_csv(shared("real/kit_obd_seat_leon_diesel/2017-07-27_Seat_Leon_KA_KA_Normal.trip.csv"));
  EXPECT_EQ(trip.engine_speed_rpm.size(), trip.size());
  EXPECT_EQ(trip.coolant_temp_c.size(), trip.size());
  EXPECT_EQ(trip.ambient_temp_c.size(), trip.size());
}

TEST(TripCsv, MissingSpeedColumnNamesTheFileAndLine) {
  const std::string message = error_of("time_s,velocity\n0,0\n1,1\n");
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "line 1")) << message;
  EXPECT_TRUE(contains(message, "speed_kmh")) << message;
}

TEST(TripCsv, NonIncreasingTimeNamesTheLine) {
  for (const char* text : {"time_s,speed_kmh\n0,0\n1,1\n1,2\n", "time_s,speed_kmh\n0,0\n1,1\n0.5,2\n"}) {
    const std::string message = error_of(text);
    EXPECT_TRUE(contains(message, kSource)) << message;
    EXPECT_TRUE(contains(message, "line 4")) << message;
    EXPECT_TRUE(contains(message, "increas")) << message;
  }
}

TEST(TripCsv, NonNumericCellsNameTheLineAndColumn) {
  for (const char* cell : {"NaN", "nan", "abc", "inf", "12km", "1.5.2"}) {
    const std::string message = error_of(std::string("time_s,speed_kmh,x\n0,0,0\n1,") + cell + ",0\n");
    EXPECT_TRUE(contains(message, kSource)) << cell << ": " << message;
    EXPECT_TRUE(contains(message, "line 3")) << cell << ": " << message;
    EXPECT_TRUE(contains(message, "speed_kmh")) << cell << ": " << message;
  }
  const std::string optional = error_of("time_s,speed_kmh,co2_gps\n0,0,1\n1,1,abc\n");
  EXPECT_TRUE(contains(optional, "co2_gps")) << optional;
  EXPECT_TRUE(contains(optional, "line 3")) << optional;
}

TEST(TripCsv, NegativeSpeedNamesTheLine) {
  const std::string message = error_of("time_s,speed_kmh\n0,0\n1,-3\n");
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "line 3")) << message;
  EXPECT_TRUE(contains(message, "negative")) << message;
}

TEST(TripCsv, EmptyRequiredCellNamesTheLineAndColumn) {
  const std::string speed = error_of("time_s,speed_kmh\n0,0\n1,\n");
  EXPECT_TRUE(contains(speed, "line 3")) << speed;
  EXPECT_TRUE(contains(speed, "speed_kmh")) << speed;
  const std::string time = error_of("time_s,speed_kmh\n0,0\n,1\n");
  EXPECT_TRUE(contains(time, "line 3")) << time;
  EXPECT_TRUE(contains(time, "time_s")) << time;
}

TEST(TripCsv, ShortRowNamesTheLine) {
  const std::string message = error_of("time_s,speed_kmh,altitude_m\n0,0,5\n1,1\n");
  EXPECT_TRUE(contains(message, "line 3")) << message;
}

TEST(TripCsv, TooFewSamplesOrEmptyTextIsAnError) {
  EXPECT_TRUE(contains(error_of("time_s,speed_kmh\n0,0\n"), "two samples"));
  EXPECT_TRUE(contains(error_of(""), kSource));
  EXPECT_THROW(parse_trip_csv("\n\n", kSource), InputError);
}

TEST(TripCsv, ImplausibleAccelerationIsAWarningNamingTheLine) {
  // 0 → 30 km/h in one second: 8.3 m/s².
  const Trip trip = parse_trip_csv("time_s,speed_kmh\n0,0\n1,0\n2,30\n3,31\n", kSource);
  ASSERT_EQ(trip.size(), 4u) << "the sample is used as given";
  ASSERT_EQ(trip.warnings.size(), 1u);
  EXPECT_TRUE(contains(trip.warnings[0], kSource)) << trip.warnings[0];
  EXPECT_TRUE(contains(trip.warnings[0], "line 4")) << trip.warnings[0];
  // Hard braking of the same size is just as implausible.
  EXPECT_EQ(parse_trip_csv("time_s,speed_kmh\n0,60\n1,30\n", kSource).warnings.size(), 1u);
}

TEST(TripCsv, PlausibleAccelerationGivesNoWarning) {
  // 5.4 m/s² over 0.5 s: strong, but within a passenger car's reach.
  EXPECT_TRUE(parse_trip_csv("time_s,speed_kmh\n0,0\n0.5,9.72\n1,19.44\n", kSource).warnings.empty());
}

TEST(TripCsv, MissingFileIsAnInputErrorNamingThePath) {
  const std::string path = "/nonexistent/dir/trip.csv";
  try {
    read_trip_csv(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_TRUE(contains(error.what(), path)) << error.what();
  }
}

}  // namespace
}  // namespace lab2road
