#include "air_conditioning.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

const AirConditioningParams kGeneric = generic_air_conditioning();

double compressor_kw(double ambient_c, double relative_humidity, AcMode mode = AcMode::on) {
  return ac_load(kGeneric, ambient_c, relative_humidity, mode).compressor_kw;
}

TEST(AirConditioning, SaturationPressureMatchesTheSteamTables) {
  // Steam-table values: 0.6112 kPa at 0 °C, 2.339 kPa at 20 °C, 5.629 kPa at 35 °C.
  EXPECT_NEAR(saturation_vapour_pressure_kpa(0.0), 0.6112, 0.005);
  EXPECT_NEAR(saturation_vapour_pressure_kpa(20.0), 2.339, 0.01);
  EXPECT_NEAR(saturation_vapour_pressure_kpa(35.0), 5.629, 0.03);
}

TEST(AirConditioning, Sc03HumidityIsAHundredGrainsPerPound) {
  // 40 CFR 86.161's 100 grains of water per pound of dry air is 14.3 g/kg: 40 % at 35 °C.
  EXPECT_NEAR(humidity_ratio(35.0, 0.40), 100.0 / 7000.0, 0.0005);
}

TEST(AirConditioning, NoLoadAtOrBelowTheSetPoint) {
  for (const double ambient_c : {-10.0, 10.0, 20.0, kGeneric.cabin_set_point_c}) {
    const AcLoad load = ac_load(kGeneric, ambient_c, 0.9, AcMode::on);
    EXPECT_EQ(load.compressor_kw, 0.0) << ambient_c;
    EXPECT_EQ(load.electric_w, 0.0) << ambient_c;
  }
}

TEST(AirConditioning, OffAndAutomaticBelowItsThresholdCostNothing) {
  EXPECT_EQ(compressor_kw(40.0, 0.5, AcMode::off), 0.0);
  EXPECT_EQ(compressor_kw(kGeneric.auto_on_ambient_c - 0.5, 0.5, AcMode::automatic), 0.0);
  EXPECT_GT(compressor_kw(kGeneric.auto_on_ambient_c, 0.5, AcMode::automatic), 0.0);
  EXPECT_EQ(compressor_kw(30.0, 0.5, AcMode::automatic), compressor_kw(30.0, 0.5, AcMode::on));
}

TEST(AirConditioning, LoadRisesWithAmbientTemperature) {
  double previous_kw = 0.0;
  // Up to where the compressor reaches its capacity (about 42 °C at 40 %).
  for (double ambient_c = 23.0; ambient_c <= 40.0; ambient_c += 1.0) {
    const double kw = compressor_kw(ambient_c, 0.4);
    EXPECT_GT(kw, previous_kw) << ambient_c;
    previous_kw = kw;
  }
}

TEST(AirConditioning, LoadRisesWithHumidityOnceWaterCondenses) {
  // Dry air condenses nothing on the coil: the load is the sensible part alone, flat in humidity.
  EXPECT_DOUBLE_EQ(compressor_kw(35.0, 0.0), compressor_kw(35.0, 0.05));
  double previous_kw = compressor_kw(35.0, 0.2);
  for (double humidity = 0.3; humidity <= 1.0; humidity += 0.1) {
    const double kw = compressor_kw(35.0, humidity);
    EXPECT_GT(kw, previous_kw) << humidity;
    previous_kw = kw;
  }
}

TEST(AirConditioning, Sc03LoadIsWithinTheCompressorsRange) {
  // A passenger car's A/C at 35 °C with full cooling: an evaporator duty of 2 to 5 kW, the compressor
  // between the steady state's 1 kW and its capacity (docs/model.md, "Air conditioning").
  const AcLoad load = ac_load(kGeneric, 35.0, 0.40, AcMode::on);
  EXPECT_GT(load.compressor_kw, 1.0);
  EXPECT_LT(load.compressor_kw, 0.8 * kGeneric.max_compressor_kw);
  EXPECT_GT(load.evaporator_w, 2000.0);
  EXPECT_LT(load.evaporator_w, 5000.0);
  EXPECT_LE(compressor_kw(60.0, 1.0), kGeneric.max_compressor_kw);
}

TEST(AirConditioning, AHumidityOrTheStandInConflictsOnlyWhereItCannotTakeEffect) {
  // Every mode against both flags: the humidity needs an A/C that can run, the stand-in an A/C that is off.
  for (const AcMode mode : {AcMode::off, AcMode::automatic, AcMode::on}) {
    const bool off = mode == AcMode::off;
    EXPECT_EQ(climate_conflict(mode, false, false), ClimateConflict::none);
    EXPECT_EQ(climate_conflict(mode, true, false), off ? ClimateConflict::humidity_without_ac : ClimateConflict::none);
    EXPECT_EQ(climate_conflict(mode, false, true),
              off ? ClimateConflict::none : ClimateConflict::ac_beside_ambient_effect);
  }
  EXPECT_TRUE(climate_conflict_reason(ClimateConflict::none).empty());
  EXPECT_NE(climate_conflict_reason(ClimateConflict::ac_beside_ambient_effect).find("twice"), std::string_view::npos);
}

}  // namespace
}  // namespace lab2road
