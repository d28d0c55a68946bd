#include "thermal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace lab2road {
namespace {

// A 100 kW gasoline engine.
ThermalParams engine_thermal() { return generic_thermal(100.0, false); }

// Coolant after `duration_s` of constant fuel power, ambient and speed, in steps of dt_s.
double run(const ThermalParams& thermal, double coolant_c, double fuel_power_w, double ambient_c, double speed_mps,
           double duration_s, double dt_s) {
  const long steps = std::lround(duration_s / dt_s);
  for (long i = 0; i < steps; ++i) {
    coolant_c = next_coolant_c(thermal, coolant_c, fuel_power_w, ambient_c, speed_mps, dt_s);
  }
  return coolant_c;
}

TEST(Thermal, GenericHeatCapacityFollowsTheEngineMass) {
  // 530 J/kg/K × (0.42·P_rated + 60 kg), × 1.1 for a diesel.
  EXPECT_NEAR(generic_thermal(100.0, false).heat_capacity_j_per_k, 530.0 * (0.42 * 100.0 + 60.0), 0.005 * 54000.0);
  EXPECT_NEAR(generic_thermal(100.0, true).heat_capacity_j_per_k,
              1.1 * generic_thermal(100.0, false).heat_capacity_j_per_k, 1e-6);
  EXPECT_GT(generic_thermal(200.0, false).heat_capacity_j_per_k, generic_thermal(80.0, false).heat_capacity_j_per_k);
}

TEST(Thermal, GenericDefaultsAreThePapers) {
  const ThermalParams thermal = engine_thermal();
  EXPECT_DOUBLE_EQ(thermal.thermostat_c, 85.0);
  EXPECT_DOUBLE_EQ(thermal.heat_to_coolant_share, 0.35);
}

TEST(Thermal, WarmsUpFromColdWithFuelPower) {
  const ThermalParams thermal = engine_thermal();
  double coolant_c = 20.0;
  for (int i = 0; i < 600; ++i) {
    const double next_c = next_coolant_c(thermal, coolant_c, 20000.0, 20.0, 10.0, 1.0);
    EXPECT_GT(next_c, coolant_c) << "after " << i << " s";
    coolant_c = next_c;
  }
  EXPECT_GT(coolant_c, 40.0);
}

TEST(Thermal, ClosedThermostatWarmUpMatchesTheHeatBalance) {
  // Far below the thermostat and near ambient, the losses are small: ΔT ≈ share·P·t/C.
  const ThermalParams thermal = engine_thermal();
  const double coolant_c = run(thermal, 20.0, 20000.0, 20.0, 0.0, 60.0, 1.0);
  const double adiabatic_rise_k = thermal.heat_to_coolant_share * 20000.0 * 60.0 / thermal.heat_capacity_j_per_k;
  EXPECT_LT(coolant_c - 20.0, adiabatic_rise_k);
  EXPECT_GT(coolant_c - 20.0, 0.95 * adiabatic_rise_k);
}

TEST(Thermal, SteadyStateWithClosedThermostatIsAmbientPlusHeatOverLoss) {
  const ThermalParams thermal = engine_thermal();
  const double fuel_power_w = 1000.0, speed_mps = 5.0;
  const double loss_w_per_k = thermal.block_loss_w_per_k + thermal.block_loss_w_per_k_per_mps * speed_mps;
  const double equilibrium_c = 20.0 + thermal.heat_to_coolant_share * fuel_power_w / loss_w_per_k;
  ASSERT_LT(equilibrium_c, thermal.thermostat_c);
  EXPECT_NEAR(run(thermal, 20.0, fuel_power_w, 20.0, speed_mps, 200000.0, 10.0), equilibrium_c, 0.05);
}

TEST(Thermal, RunningEngineWithoutFuelCoolsTowardsAmbient) {
  const ThermalParams thermal = engine_thermal();
  double coolant_c = 80.0;
  for (int i = 0; i < 100; ++i) {
    const double next_c = next_coolant_c(thermal, coolant_c, 0.0, 10.0, 20.0, 10.0);
    EXPECT_LT(next_c, coolant_c);
    EXPECT_GT(next_c, 10.0);
    coolant_c = next_c;
  }
}

TEST(Thermal, StaysAtTheThermostatUnderNormalLoad) {
  const ThermalParams thermal = engine_thermal();
  // 40 kW of fuel power (about 12 kW at the wheels): well within the radiator's capacity.
  for (double speed_mps : {0.0, 15.0, 35.0}) {
    double coolant_c = 20.0, max_c = 20.0;
    for (int i = 0; i < 3600; ++i) {
      coolant_c = next_coolant_c(thermal, coolant_c, 40000.0, 20.0, speed_mps, 1.0);
      max_c = std::max(max_c, coolant_c);
    }
    EXPECT_LE(max_c, thermal.thermostat_c + 1e-9) << speed_mps << " m/s";
    EXPECT_NEAR(coolant_c, thermal.thermostat_c, 0.01) << speed_mps << " m/s";
  }
}

TEST(Thermal, ExceedsTheThermostatOnlyBeyondTheRadiatorCapacity) {
  const ThermalParams thermal = engine_thermal();
  const double ambient_c = 30.0;
  const double radiator_w = thermal.radiator_w_per_k * (thermal.thermostat_c - ambient_c);  // at rest
  const double heat_w = 2.0 * radiator_w;
  const double fuel_power_w = heat_w / thermal.heat_to_coolant_share;
  const double coolant_c = run(thermal, thermal.thermostat_c, fuel_power_w, ambient_c, 0.0, 60.0, 1.0);
  EXPECT_GT(coolant_c, thermal.thermostat_c);
  // At most the heat the radiator cannot take, over the heat capacity.
  EXPECT_LT(coolant_c - thermal.thermostat_c, (heat_w - radiator_w) * 60.0 / thermal.heat_capacity_j_per_k + 1e-9);
}

TEST(Thermal, WarmUpIsIndependentOfStepLength) {
  const ThermalParams thermal = engine_thermal();
  for (double fuel_power_w : {15000.0, 60000.0}) {  // the second opens the thermostat within the 600 s
    const double fine_c = run(thermal, 20.0, fuel_power_w, 20.0, 12.0, 600.0, 0.1);
    const double coarse_c = run(thermal, 20.0, fuel_power_w, 20.0, 12.0, 600.0, 1.0);
    EXPECT_NEAR(fine_c, coarse_c, 0.5) << fuel_power_w << " W";
  }
}

TEST(Thermal, LongStepsStayStable) {
  const ThermalParams thermal = engine_thermal();
  // One step of an hour without fuel: between ambient and the start, never overshooting.
  const double coolant_c = next_coolant_c(thermal, 90.0, 0.0, 0.0, 30.0, 3600.0);
  EXPECT_GE(coolant_c, 0.0);
  EXPECT_LT(coolant_c, 90.0);
}

TEST(Thermal, ColderAmbientWarmsUpSlower) {
  const ThermalParams thermal = engine_thermal();
  const double mild_c = run(thermal, 20.0, 20000.0, 20.0, 10.0, 600.0, 1.0);
  const double cold_c = run(thermal, 20.0, 20000.0, -10.0, 10.0, 600.0, 1.0);
  EXPECT_LT(cold_c, mild_c);
}

TEST(Thermal, HigherSpeedWarmsUpSlowerBeforeTheThermostatOpens) {
  const ThermalParams thermal = engine_thermal();
  const double slow_c = run(thermal, 10.0, 20000.0, 10.0, 5.0, 600.0, 1.0);
  const double fast_c = run(thermal, 10.0, 20000.0, 10.0, 35.0, 600.0, 1.0);
  ASSERT_LT(slow_c, thermal.thermostat_c);
  EXPECT_LT(fast_c, slow_c);
}

TEST(Thermal, SoakCoolsMonotonicallyTowardsAmbient) {
  const ThermalParams thermal = engine_thermal();
  double previous_c = soak_coolant_c(thermal, 90.0, 15.0, 0.0);
  EXPECT_DOUBLE_EQ(previous_c, 90.0);
  for (double minutes = 10.0; minutes <= 24.0 * 60.0; minutes += 10.0) {
    const double coolant_c = soak_coolant_c(thermal, 90.0, 15.0, 60.0 * minutes);
    EXPECT_LT(coolant_c, previous_c) << minutes << " min";
    EXPECT_GT(coolant_c, 15.0) << minutes << " min";
    previous_c = coolant_c;
  }
  EXPECT_NEAR(soak_coolant_c(thermal, 90.0, 15.0, 24.0 * 3600.0), 15.0, 1.0);
}

TEST(Thermal, SoakOfTenMinutesKeepsMostOfTheHeat) {
  // The FTP-75's 10-minute soak: a warm engine is still warm afterwards.
  const ThermalParams thermal = engine_thermal();
  const double coolant_c = soak_coolant_c(thermal, 85.0, 23.0, 600.0);
  EXPECT_GT(coolant_c, 60.0);
  EXPECT_LT(coolant_c, 85.0);
}

TEST(Thermal, SoakIsAnExponentialDecay) {
  const ThermalParams thermal = engine_thermal();
  const double two_parts_c = soak_coolant_c(thermal, soak_coolant_c(thermal, 88.0, 5.0, 1200.0), 5.0, 3000.0);
  EXPECT_NEAR(two_parts_c, soak_coolant_c(thermal, 88.0, 5.0, 4200.0), 1e-9);
  EXPECT_DOUBLE_EQ(soak_coolant_c(thermal, 18.0, 18.0, 5000.0), 18.0);
  // A car parked in the sun warms towards a hotter ambient.
  EXPECT_GT(soak_coolant_c(thermal, 20.0, 35.0, 3600.0), 20.0);
}

// Winter: the cabin heater takes heat from the coolant in the cold, none in mild weather.
TEST(Thermal, HeaterAsksMoreTheColderItIsAndNothingWhenMild) {
  const ThermalParams thermal = engine_thermal();
  EXPECT_EQ(heater_demand_w(thermal, 23.0), 0.0);
  EXPECT_EQ(heater_demand_w(thermal, 15.0), 0.0);  // the heat gains cover a mild day
  double previous_w = 0.0;
  for (double ambient_c = 12.0; ambient_c >= -20.0; ambient_c -= 4.0) {
    const double demand_w = heater_demand_w(thermal, ambient_c);
    EXPECT_GT(demand_w, previous_w) << ambient_c << " °C";
    previous_w = demand_w;
  }
  // −7 °C: a few kW, as cabin heaters at full heat give (3–6 kW).
  EXPECT_GT(heater_demand_w(thermal, -7.0), 2000.0);
  EXPECT_LT(heater_demand_w(thermal, -7.0), 6000.0);
}

TEST(Thermal, HeaterLengthensTheWinterWarmUp) {
  // Time to the thermostat at 10 kW of fuel power and 10 m/s from −7 °C, with and without the heater.
  const auto minutes_to_thermostat = [](const ThermalParams& thermal) {
    double coolant_c = -7.0;
    for (int s = 1; s < 4 * 3600; ++s) {
      coolant_c = next_coolant_c(thermal, coolant_c, 30000.0, -7.0, 10.0, 1.0);
      if (coolant_c >= thermal.thermostat_c - 0.5) return s / 60.0;
    }
    return 240.0;
  };
  const ThermalParams with_heater = engine_thermal();
  ThermalParams without = with_heater;
  without.heater_core_w_per_k = 0.0;
  EXPECT_GT(minutes_to_thermostat(with_heater), 1.15 * minutes_to_thermostat(without));
  EXPECT_LT(minutes_to_thermostat(with_heater), 60.0);  // 10.5 kW into the coolant still warms it
}

TEST(Thermal, HeaterChangesNothingInTheLab) {
  // At the lab's 23 °C (and any mild day) the heater is off: the calibrated warm-up is the model's.
  ThermalParams without = engine_thermal();
  without.heater_core_w_per_k = 0.0;
  for (double ambient_c : {14.5, 23.0, 35.0}) {
    EXPECT_DOUBLE_EQ(run(engine_thermal(), ambient_c, 20000.0, ambient_c, 10.0, 900.0, 1.0),
                     run(without, ambient_c, 20000.0, ambient_c, 10.0, 900.0, 1.0));
  }
}

TEST(Thermal, HeaterDrawNeverExceedsTheCabinDemandNorCoolsBelowAmbient) {
  const ThermalParams thermal = engine_thermal();
  // Engine off in the heat balance (no fuel), parked: the coolant falls toward the ambient, never below.
  double coolant_c = 80.0;
  for (int s = 0; s < 7200; ++s) {
    const double next_c = next_coolant_c(thermal, coolant_c, 0.0, -7.0, 0.0, 10.0);
    // The loss over the step is at most the block's plus the cabin's demand.
    const double block_j = thermal.block_loss_w_per_k * (coolant_c + 7.0) * 10.0;
    EXPECT_LE((coolant_c - next_c) * thermal.heat_capacity_j_per_k,
              block_j + heater_demand_w(thermal, -7.0) * 10.0 + 1e-6);
    EXPECT_GE(next_c, -7.0 - 1e-9);
    coolant_c = next_c;
  }
}

}  // namespace
}  // namespace lab2road
