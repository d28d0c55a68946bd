#include "cabin_climate.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

TEST(CabinClimate, NothingInMildWeatherWithTheAcOff) {
  const ThermalParams thermal;
  CabinClimateParams climate;
  for (CabinHeating heating : {CabinHeating::resistive, CabinHeating::heat_pump}) {
    climate.heating = heating;
    const CabinClimateLoad load = cabin_climate_load(climate, thermal, {}, 23.0);
    EXPECT_EQ(load.total_w(), 0.0);
  }
}

TEST(CabinClimate, TheHeatPumpTakesLessThanTheResistiveHeaterAndNeverMore) {
  const ThermalParams thermal;
  CabinClimateParams resistive, pump;
  pump.heating = CabinHeating::heat_pump;
  double previous_cop = pump.max_heat_pump_cop;
  for (double ambient_c : {10.0, 0.0, -7.0, -15.0, -25.0, -40.0}) {
    const double heat_w = cabin_heat_demand_w(resistive, thermal, ambient_c);
    const double resistive_w = cabin_climate_load(resistive, thermal, {}, ambient_c).heating_w;
    const double pump_w = cabin_climate_load(pump, thermal, {}, ambient_c).heating_w;
    // The resistive heater gives its electric power as heat, less its driver's loss; the blower adds.
    EXPECT_GE(resistive_w, heat_w) << ambient_c;
    EXPECT_LE(pump_w, resistive_w) << ambient_c;
    const double cop = heat_pump_cop(pump, ambient_c);
    EXPECT_LE(cop, previous_cop) << ambient_c;  // the colder, the worse
    EXPECT_GE(cop, pump.resistive_efficiency) << ambient_c;
    previous_cop = cop;
  }
  // Published heat-pump COPs of electric cars: about 2 near 0 °C, 1.5–2 at −7 °C (docs/model.md).
  EXPECT_GT(heat_pump_cop(pump, 0.0), 1.7);
  EXPECT_LT(heat_pump_cop(pump, 0.0), 2.5);
  EXPECT_GT(heat_pump_cop(pump, -7.0), 1.4);
  EXPECT_LT(heat_pump_cop(pump, -7.0), 2.1);
}

TEST(CabinClimate, AnElectricCarHeatsLessAirThanACombustionCar) {
  const ThermalParams thermal;
  const CabinClimateParams climate;
  for (double ambient_c : {5.0, -7.0, -20.0}) {
    EXPECT_GT(cabin_heat_demand_w(climate, thermal, ambient_c), 0.0) << ambient_c;
    EXPECT_LT(cabin_heat_demand_w(climate, thermal, ambient_c), heater_demand_w(thermal, ambient_c)) << ambient_c;
  }
  EXPECT_EQ(cabin_heat_demand_w(climate, thermal, 15.0), 0.0);
}

TEST(CabinClimate, CoolingDrivesTheCompressorElectrically) {
  const ThermalParams thermal;
  const CabinClimateParams climate;
  const AirConditioningParams ac = generic_air_conditioning();
  const AcLoad hot = ac_load(ac, 35.0, 0.4, AcMode::on);
  ASSERT_GT(hot.compressor_kw, 0.0);
  const CabinClimateLoad load = cabin_climate_load(climate, thermal, hot, 35.0);
  EXPECT_EQ(load.heating_w, 0.0);
  EXPECT_NEAR(load.cooling_w, 1000.0 * hot.compressor_kw / climate.compressor_motor_efficiency + hot.electric_w,
              1e-9 * load.cooling_w);
}

}  // namespace
}  // namespace lab2road
