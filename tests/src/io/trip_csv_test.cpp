#include "io/trip_csv.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "validation.hpp"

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

std::string shared(const std::string& relative) { return std::string(LAB2ROAD_DATA_DIR) + "/" + relative; }

TEST(TripCsv, ReadsAFileThroughAPipeLineByLine) {
  // A pipe has no size: the reader streams it (a fifo written by another process, as `<(zcat ...)`).
  const std::string fifo =
      std::filesystem::temp_directory_path() / ("lab2road_trip_fifo_" + std::to_string(::getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&fifo] {
    std::ofstream out(fifo);
    out << "time_s,speed_kmh\n";
    for (int i = 0; i <= 100000; ++i) out << i << "," << (i % 120) << "\n";
  });
  const Trip trip = read_trip_csv(fifo);
  writer.join();
  std::filesystem::remove(fifo);
  ASSERT_EQ(trip.size(), 100001u);
  EXPECT_EQ(trip.time_s.back(), 100000.0);
  EXPECT_EQ(trip.speed_kmh.back(), 100000.0 - 833 * 120);
  EXPECT_EQ(trip.source, fifo);
}

TEST(TripCsv, ALineOfAMegabyteIsNotATripsRow) {
  const std::string message = error_of("time_s,speed_kmh\n0,0\n" + std::string(LineReader::kMaxLineBytes + 1, '7'));
  EXPECT_EQ(message, "trip.csv: line 3: longer than 1 MiB without a line break; expected a text file");
}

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
  for (const char* relative : {"cycles/wltc_class3b.csv", "cycles/nedc.csv", "cycles/udds.csv", "cycles/hwfet.csv",
                               "cycles/us06.csv", "real/anl_d3_2018_toyota_camry/61811013_hwfet_x2.trip.csv",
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

TEST(TripCsv, ReadsTheCo2mpasColumnNames) {
  // The obd_velocities_kmh differ from the dyno's: the dyno speed is the speed.
  const Trip trip = parse_trip_csv(
      "times_s,velocities_kmh,obd_velocities_kmh,engine_speeds_out_rpm,engine_coolant_temperatures_degC,"
      "alternator_currents_A,service_battery_currents_A\n"
      "0,0,0,800,20,0,-6.5\n"
      "1,10,11,1500,20.5,-16,9.5\n",
      kSource);
  EXPECT_EQ(trip.time_s, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(trip.speed_kmh, (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(trip.engine_speed_rpm, (std::vector<double>{800.0, 1500.0}));
  EXPECT_EQ(trip.coolant_temp_c, (std::vector<double>{20.0, 20.5}));
  ASSERT_TRUE(trip.start_coolant_c.has_value());
  EXPECT_DOUBLE_EQ(*trip.start_coolant_c, 20.0);
  // Charging negative in the trip format: CO2MPAS's alternator current already is, its battery current
  // (positive while charging) is negated.
  EXPECT_EQ(trip.alternator_current_a, (std::vector<double>{0.0, -16.0}));
  EXPECT_EQ(trip.battery_current_a, (std::vector<double>{6.5, -9.5}));
  EXPECT_FALSE(std::signbit(parse_trip_csv("times_s,velocities_kmh,service_battery_currents_A\n0,0,0\n1,1,0\n", kSource)
                                .battery_current_a[0]))
      << "0 A stays +0";
}

TEST(TripCsv, ReadsTheDriveBatteryAndCo2mpasCountsItsChargingPositive) {
  const Trip trip = parse_trip_csv(
      "time_s,speed_kmh,drive_battery_voltage_v,drive_battery_current_a\n0,0,360,2\n1,5,355.5,40\n", kSource);
  EXPECT_EQ(trip.drive_battery_voltage_v, (std::vector<double>{360.0, 355.5}));
  EXPECT_EQ(trip.drive_battery_current_a, (std::vector<double>{2.0, 40.0}));
  EXPECT_EQ(measured_drive_battery_kw(trip), (std::vector<double>{0.72, 14.22}));
  // CO2MPAS's drive battery current, positive while charging (its hybrid demo: +38 A braking), negated.
  const Trip co2mpas = parse_trip_csv(
      "times_s,velocities_kmh,drive_battery_voltages_V,drive_battery_currents_A\n0,0,200,30\n1,1,201,-5\n", kSource);
  EXPECT_EQ(co2mpas.drive_battery_current_a, (std::vector<double>{-30.0, 5.0}));
}

TEST(TripCsv, ReadsCo2mpasDcdcCurrentAsItIsDeliveringNegative) {
  // CO2MPAS's converter current is <= 0 as its alternator's (the hybrid demo's: -116 to 0 A).
  const Trip trip = parse_trip_csv("times_s,velocities_kmh,dcdc_converter_currents_A\n0,0,-98.5\n1,1,0\n", kSource);
  EXPECT_EQ(trip.dcdc_current_a, (std::vector<double>{-98.5, 0.0}));
  EXPECT_EQ(parse_trip_csv("time_s,speed_kmh,dcdc_current_a\n0,0,-3\n1,1,-4\n", kSource).dcdc_current_a,
            (std::vector<double>{-3.0, -4.0}));
}

TEST(TripCsv, ADriveBatteryVoltageWithoutItsCurrentIsAnErrorNamingIt) {
  const std::string message = error_of("time_s,speed_kmh,drive_battery_voltage_v\n0,0,360\n1,5,355\n");
  EXPECT_NE(message.find("drive_battery_current_a"), std::string::npos) << message;
  EXPECT_NE(message.find("line 1"), std::string::npos) << message;
}

TEST(TripCsv, Co2mpasSlopeAngleBecomesAGrade) {
  // grade = 100·tan(angle): 0.05 rad is 5.004 %, a small angle not quite its own percentage.
  const Trip trip = parse_trip_csv("times_s,velocities_kmh,angle_slopes_rad\n0,0,0\n1,5,0.05\n2,9,-0.1\n", kSource);
  ASSERT_EQ(trip.grade_pct.size(), 3u);
  EXPECT_DOUBLE_EQ(trip.grade_pct[0], 0.0);
  EXPECT_NEAR(trip.grade_pct[1], 5.0042, 1e-4);
  EXPECT_NEAR(trip.grade_pct[2], -10.0335, 1e-4);
  EXPECT_GT(trip.grade_pct[1], 5.0) << "tan(x) > x";
}

TEST(TripCsv, Co2mpasSlopeInDegreesIsAnError) {
  const std::string message = error_of("times_s,velocities_kmh,angle_slopes_rad\n0,0,0\n1,5,2.5\n");
  EXPECT_TRUE(contains(message, kSource)) << message;
  EXPECT_TRUE(contains(message, "line 3")) << message;
  EXPECT_TRUE(contains(message, "angle_slopes_rad")) << message;
  EXPECT_TRUE(contains(message, "degrees")) << message;
  EXPECT_NO_THROW(parse_trip_csv("times_s,velocities_kmh,angle_slopes_rad\n0,0,0\n1,5,-0.3\n", kSource))
      << "a 31 % downhill is steep but a road's";
}

TEST(TripCsv, ACanonicalNameAndItsCo2mpasAliasTogetherAreAnError) {
  for (const auto& [canonical, alias] :
       std::vector<std::pair<std::string, std::string>>{{"time_s", "times_s"},
                                                        {"speed_kmh", "velocities_kmh"},
                                                        {"grade_pct", "angle_slopes_rad"},
                                                        {"engine_speed_rpm", "engine_speeds_out_rpm"},
                                                        {"coolant_temp_c", "engine_coolant_temperatures_degC"},
                                                        {"alternator_current_a", "alternator_currents_A"},
                                                        {"battery_current_a", "service_battery_currents_A"},
                                                        {"drive_battery_voltage_v", "drive_battery_voltages_V"},
                                                        {"drive_battery_current_a", "drive_battery_currents_A"},
                                                        {"dcdc_current_a", "dcdc_converter_currents_A"}}) {
    std::string header = "time_s,speed_kmh";
    if (canonical == "time_s" || canonical == "speed_kmh") {
      header += "," + alias;
    } else {
      header += "," + canonical + "," + alias;
    }
    const int cells = static_cast<int>(std::count(header.begin(), header.end(), ',')) + 1;
    std::string zeros;
    for (int i = 1; i < cells; ++i) zeros += ",0";
    const std::string message = error_of(header + "\n0" + zeros + "\n1" + zeros + "\n");
    EXPECT_TRUE(contains(message, kSource)) << message;
    EXPECT_TRUE(contains(message, "line 1")) << message;
    EXPECT_TRUE(contains(message, "'" + canonical + "'")) << message;
    EXPECT_TRUE(contains(message, "'" + alias + "'")) << message;
  }
}

TEST(TripCsv, ErrorsNameTheCo2mpasColumnAsInTheFile) {
  const std::string speed = error_of("times_s,velocities_kmh\n0,0\n1,-2\n");
  EXPECT_TRUE(contains(speed, "line 3, column 'velocities_kmh'")) << speed;
  const std::string current = error_of("times_s,velocities_kmh,alternator_currents_A\n0,0,0\n1,2,x\n");
  EXPECT_TRUE(contains(current, "column 'alternator_currents_A'")) << current;
  const std::string missing = error_of("times_s,speed\n0,0\n1,2\n");
  EXPECT_TRUE(contains(missing, "speed_kmh")) << missing;
  EXPECT_TRUE(contains(missing, "velocities_kmh")) << missing;
}

TEST(TripCsv, ReadsTheCo2mpasDemoWltpTests) {
  for (const char* relative : {"co2mpas_demo/conventional_wltp_h.csv", "co2mpas_demo/conventional_wltp_l.csv"}) {
    SCOPED_TRACE(relative);
    Trip trip;
    ASSERT_NO_THROW(trip = read_trip_csv(shared(relative)));
    // WLTC class 3b at 1 Hz: 0 to 1800 s, top speed 131.3 km/h; the dyno's measured speed follows the
    // trace within GTR 15's tolerance of 2 km/h.
    ASSERT_EQ(trip.size(), 1801u);
    EXPECT_DOUBLE_EQ(trip.time_s.back(), 1800.0);
    EXPECT_NEAR(*std::max_element(trip.speed_kmh.begin(), trip.speed_kmh.end()), 131.3, 2.0);
    ASSERT_EQ(trip.engine_speed_rpm.size(), trip.size());
    ASSERT_EQ(trip.coolant_temp_c.size(), trip.size());
    ASSERT_EQ(trip.alternator_current_a.size(), trip.size());
    ASSERT_EQ(trip.battery_current_a.size(), trip.size());
    EXPECT_TRUE(trip.grade_pct.empty());
    for (std::size_t i = 0; i < trip.size(); ++i) {
      EXPECT_GT(trip.engine_speed_rpm[i], 500.0) << "a diesel runs above 500 rpm; at " << trip.time_s[i];
      EXPECT_LT(trip.engine_speed_rpm[i], 4500.0) << trip.time_s[i];
      EXPECT_GT(trip.coolant_temp_c[i], 15.0) << trip.time_s[i];
      EXPECT_LT(trip.coolant_temp_c[i], 110.0) << trip.time_s[i];
      // An alternator only delivers: charging negative.
      EXPECT_LE(trip.alternator_current_a[i], 0.0) << trip.time_s[i];
    }
    // A cold start: the coolant warms from the 23 °C of the test cell.
    EXPECT_NEAR(trip.coolant_temp_c.front(), 23.0, 1.0);
    EXPECT_GT(trip.coolant_temp_c.back(), 70.0);
    // Sign check in the trip convention: with the alternator off (0 A) the battery alone feeds the
    // consumers and discharges, a positive current; when the alternator delivers more than the
    // consumers draw, the battery charges, a negative one. Alternator + battery current is then minus
    // the consumers' load, the same at every sample (alternator current = battery charge + load).
    bool saw_battery_feeding = false;
    bool saw_battery_charging = false;
    for (std::size_t i = 0; i < trip.size(); ++i) {
      if (trip.alternator_current_a[i] == 0.0) {
        EXPECT_GT(trip.battery_current_a[i], 0.0) << "alternator off, battery discharging at " << trip.time_s[i];
        saw_battery_feeding = true;
      }
      if (trip.alternator_current_a[i] < -20.0) {
        EXPECT_LT(trip.battery_current_a[i], 0.0)
            << "alternator at " << trip.alternator_current_a[i] << " A at " << trip.time_s[i];
        saw_battery_charging = true;
      }
    }
    EXPECT_TRUE(saw_battery_feeding);
    EXPECT_TRUE(saw_battery_charging);
  }
}

// The hybrid demo's drive battery: the trip format counts discharging positive, and a pack's terminal
// voltage falls below its open-circuit voltage while it discharges. Least squares of the voltage on
// the current over the test must then find a falling line (a resistance), which with CO2MPAS's own
// sign (charging positive) it would not.
TEST(TripCsv, ReadsTheHybridDemosDriveBatteryDischargingPositive) {
  for (const char* relative : {"co2mpas_demo/hybrid_wltp_h.csv", "co2mpas_demo/plugin_wltp_h.csv"}) {
    SCOPED_TRACE(relative);
    const Trip trip = read_trip_csv(shared(relative));
    ASSERT_EQ(trip.drive_battery_current_a.size(), trip.size());
    ASSERT_EQ(trip.drive_battery_voltage_v.size(), trip.size());
    double si = 0.0, sv = 0.0, sii = 0.0, siv = 0.0;
    for (std::size_t k = 0; k < trip.size(); ++k) {
      const double i = trip.drive_battery_current_a[k], v = trip.drive_battery_voltage_v[k];
      si += i, sv += v, sii += i * i, siv += i * v;
    }
    const double n = static_cast<double>(trip.size());
    const double slope_v_per_a = (siv - si * sv / n) / (sii - si * si / n);
    EXPECT_LT(slope_v_per_a, -0.01) << "the voltage sags as the pack discharges: -R, tens of milliohms";
    EXPECT_GT(slope_v_per_a, -0.5);
  }
}

TEST(TripCsv, ReadsTheCo2mpasRoadTripWithSlope) {
  const Trip trip = read_trip_csv(shared("co2mpas_demo/simplan_road_trip_with_slope.csv"));
  ASSERT_GT(trip.size(), 3000u);
  ASSERT_EQ(trip.grade_pct.size(), trip.size());
  double min_grade_pct = 0.0;
  double max_grade_pct = 0.0;
  for (const double grade_pct : trip.grade_pct) {
    ASSERT_TRUE(std::isfinite(grade_pct));
    min_grade_pct = std::min(min_grade_pct, grade_pct);
    max_grade_pct = std::max(max_grade_pct, grade_pct);
  }
  // A road: grades within ±10 %, and both up- and downhill.
  EXPECT_LT(max_grade_pct, 10.0);
  EXPECT_GT(min_grade_pct, -10.0);
  EXPECT_GT(max_grade_pct, 0.5);
  EXPECT_LT(min_grade_pct, -0.5);
  // The first row's slope, 2.6971e-3 rad, as a grade.
  EXPECT_NEAR(trip.grade_pct[0], 100.0 * std::tan(2.6971301657342369e-3), 1e-9);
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

namespace lab2road {
namespace {

std::string range_error_of(const std::string& text) {
  try {
    parse_trip_csv(text, "trip.csv");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(TripCsvRanges, ACellOutsideItsColumnsRangeNamesLineColumnValueAndRange) {
  EXPECT_EQ(range_error_of("time_s,speed_kmh\n0,0\n1,1e300\n"),
            "trip.csv: line 3, column 'speed_kmh': speed_kmh 1e+300 is outside 0..500 km/h");
  const struct {
    const char* column;
    const char* value;
    const char* range;
  } cases[] = {
      {"altitude_m", "12000", "-500..9000 m"},
      {"grade_pct", "-80", "-50..50 %"},
      {"ambient_temp_c", "75", "-60..60 °C"},
      {"engine_speed_rpm", "-5", "0..12000 rpm"},
      {"coolant_temp_c", "-300", "-60..150 °C"},
      {"gear", "11", "0..10"},
      {"co2_gps", "-0.1", "0..350 g/s"},
      {"fuel_gps", "1e300", "0..110 g/s"},
      {"fuel_ccps", "200", "0..150 cm³/s"},
      {"alternator_current_a", "900", "-500..500 A"},
      {"battery_current_a", "-5000", "-2000..2000 A"},
  };
  for (const auto& c : cases) {
    const std::string message =
        range_error_of(std::string("time_s,speed_kmh,") + c.column + "\n0,0,\n1,5," + c.value + "\n");
    EXPECT_TRUE(contains(message, std::string("line 3, column '") + c.column + "'")) << message;
    EXPECT_TRUE(contains(message, std::string(" is outside ") + c.range)) << message;
  }
  // At the bounds: read.
  EXPECT_EQ(range_error_of("time_s,speed_kmh,grade_pct,gear\n0,0,-50,0\n1,500,50,10\n"), "");
}

TEST(TripCsvRanges, ACO2mpasColumnIsCheckedInTheTripsUnit) {
  // The battery current is negated: a CO2MPAS 2500 A is a trip-format -2500 A.
  const std::string message = range_error_of("times_s,velocities_kmh,service_battery_currents_A\n0,0,1\n1,5,2500\n");
  EXPECT_TRUE(contains(message, "column 'service_battery_currents_A'")) << message;
  EXPECT_TRUE(contains(message, "-2500 is outside -2000..2000 A (converted from service_battery_currents_A)"))
      << message;
}

TEST(TripCsvRanges, AColumnNamedTwiceIsAnError) {
  // The last one was used: a trip of 0 km with the real speeds beside it.
  const std::string message = range_error_of("time_s,speed_kmh,speed_kmh\n0,50,0\n1,50,0\n");
  EXPECT_EQ(message, "trip.csv: line 1: column 'speed_kmh' appears twice (columns 2 and 3); expected each column once");
  EXPECT_TRUE(contains(range_error_of("times_s,time_s,times_s,speed_kmh\n0,0,0,0\n"), "'times_s' appears twice"));
}

TEST(TripCsvRanges, TimeStepsAndTheSpanArePlausible) {
  EXPECT_EQ(range_error_of("time_s,speed_kmh\n0,0\n0.01,0\n60.01,0\n"), "");  // 100 Hz, then a minute's gap
  const std::string tiny = range_error_of("time_s,speed_kmh\n0,0\n0.001,0\n");
  EXPECT_TRUE(contains(tiny, "line 3: time_s step 0.001 is outside 0.01..60 s")) << tiny;
  const std::string gap = range_error_of("time_s,speed_kmh\n0,0\n1e12,0\n");
  EXPECT_TRUE(contains(gap, "line 3")) << gap;
  EXPECT_TRUE(contains(gap, "outside")) << gap;
  std::string week = "time_s,speed_kmh\n";
  for (int i = 0; i <= 10081; ++i) week += std::to_string(60 * i) + ",0\n";  // 604 860 s
  const std::string message = range_error_of(week);
  EXPECT_TRUE(contains(message, "line 10083: time_s 604860 is 604860 s after the first sample")) << message;
  EXPECT_TRUE(contains(message, "at most 7 days")) << message;
  EXPECT_TRUE(contains(range_error_of("time_s,speed_kmh\n-1,0\n0,0\n"), "time_s -1 is outside 0..1e+10 s"));
}

TEST(TripCsvRanges, TheDataTripsAreInRange) {
  for (const char* file : {"real/anl_d3_2018_toyota_camry/61811012_udds_warm.trip.csv",
                           "real/kit_obd_seat_leon_diesel/2017-08-03_Seat_Leon_S_RT_Normal.trip.csv",
                           "co2mpas_demo/conventional_wltp_h.csv", "co2mpas_demo/plugin_wltp_h.csv",
                           "co2mpas_demo/simplan_road_trip_with_slope.csv"}) {
    EXPECT_NO_THROW(read_trip_csv(shared(file))) << file;
  }
}

}  // namespace
}  // namespace lab2road
