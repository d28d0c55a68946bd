#include "electrics.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

constexpr double kLoad_w = 300.0;

ElectricsParams start_stop_car() {
  ElectricsParams electrics;
  electrics.start_stop = true;
  return electrics;
}

TEST(Electrics, AlternatorCoversTheLoadAtBalanceSoc) {
  const ElectricsParams electrics;
  EXPECT_DOUBLE_EQ(alternator_power_w(electrics, electrics.balance_soc, kLoad_w, true, false), kLoad_w);
}

TEST(Electrics, AlternatorChargesBelowBalanceAndLessAbove) {
  const ElectricsParams electrics;
  EXPECT_GT(alternator_power_w(electrics, electrics.balance_soc - 0.05, kLoad_w, true, false), kLoad_w);
  EXPECT_LT(alternator_power_w(electrics, electrics.balance_soc + 0.05, kLoad_w, true, false), kLoad_w);
  EXPECT_GE(alternator_power_w(electrics, 1.0, kLoad_w, true, false), 0.0);
}

TEST(Electrics, AlternatorChargesHarderTheEmptierTheBattery) {
  const ElectricsParams electrics;
  EXPECT_GT(alternator_power_w(electrics, 0.70, kLoad_w, true, false),
            alternator_power_w(electrics, 0.78, kLoad_w, true, false));
}

TEST(Electrics, AlternatorChargesNoMoreThanItsMaximumNorThanTheBatteryTakes) {
  ElectricsParams electrics;
  EXPECT_LE(alternator_power_w(electrics, 0.1, kLoad_w, true, false), electrics.alternator_max_power_w);
  EXPECT_DOUBLE_EQ(alternator_power_w(electrics, 0.1, kLoad_w, true, false), kLoad_w + electrics.charge_acceptance_w);
  electrics.charge_acceptance_w = 1e6;
  EXPECT_DOUBLE_EQ(alternator_power_w(electrics, 0.1, kLoad_w, true, false), electrics.alternator_max_power_w);
}

TEST(Electrics, ConsumersBeyondTheMaximumAreStillPaidForByTheEngine) {
  // Energy balance: a load above the alternator's rating is served by it, not by an endless battery.
  const ElectricsParams electrics;
  EXPECT_DOUBLE_EQ(alternator_power_w(electrics, electrics.balance_soc, 5000.0, true, false), 5000.0);
  double soc = electrics.balance_soc;
  for (int i = 0; i < 3600; ++i) {
    soc = next_soc(electrics, soc, alternator_power_w(electrics, soc, 5000.0, true, false), 5000.0, 1.0);
  }
  EXPECT_NEAR(soc, electrics.balance_soc, 1e-9);
}

TEST(Electrics, AlternatorRecuperatesAsHardAsTheBatteryTakesOnOverrun) {
  const ElectricsParams electrics;
  ASSERT_LT(kLoad_w + electrics.charge_acceptance_w, electrics.alternator_max_power_w);
  for (double soc : {0.5, 0.8, 0.95}) {
    EXPECT_DOUBLE_EQ(alternator_power_w(electrics, soc, kLoad_w, true, true), kLoad_w + electrics.charge_acceptance_w);
  }
}

TEST(Electrics, RecuperationIsBoundedByTheAlternatorsRating) {
  ElectricsParams electrics;
  electrics.charge_acceptance_w = 1e6;
  EXPECT_DOUBLE_EQ(alternator_power_w(electrics, 0.8, kLoad_w, true, true), electrics.alternator_max_power_w);
}

TEST(Electrics, AnExtraLoadOnOverrunLeavesTheBatterysChargeAlone) {
  // The battery takes what it takes; an extra consumer is served on top, for free, and so costs fuel
  // only while the engine is fired (as on a car without recuperation).
  const ElectricsParams electrics;
  const double extra_w = 1000.0;
  EXPECT_DOUBLE_EQ(alternator_power_w(electrics, 0.8, kLoad_w + extra_w, true, true) -
                       alternator_power_w(electrics, 0.8, kLoad_w, true, true),
                   extra_w);
}

TEST(Electrics, NoRecuperationWhenDisabledOrBatteryFull) {
  ElectricsParams without = ElectricsParams{};
  without.brake_energy_recuperation = false;
  EXPECT_DOUBLE_EQ(alternator_power_w(without, without.balance_soc, kLoad_w, true, true), kLoad_w);
  const ElectricsParams electrics;
  EXPECT_LT(alternator_power_w(electrics, 1.0, kLoad_w, true, true), electrics.alternator_max_power_w);
}

TEST(Electrics, NoAlternatorPowerWithTheEngineOff) {
  const ElectricsParams electrics;
  EXPECT_EQ(alternator_power_w(electrics, 0.6, kLoad_w, false, false), 0.0);
  EXPECT_EQ(alternator_power_w(electrics, 0.6, kLoad_w, false, true), 0.0);
}

TEST(Electrics, SocFallsWithTheEngineOff) {
  const ElectricsParams electrics;
  const double soc = next_soc(electrics, 0.8, 0.0, kLoad_w, 60.0);
  EXPECT_LT(soc, 0.8);
  // 300 W for a minute out of the battery's energy.
  EXPECT_NEAR(0.8 - soc, kLoad_w * 60.0 / (electrics.battery_capacity_wh * 3600.0), 1e-12);
}

TEST(Electrics, SocIsSteadyWhenTheAlternatorCoversTheLoadAndRisesWhenCharging) {
  const ElectricsParams electrics;
  EXPECT_DOUBLE_EQ(next_soc(electrics, 0.7, kLoad_w, kLoad_w, 10.0), 0.7);
  EXPECT_GT(next_soc(electrics, 0.7, 1000.0, kLoad_w, 10.0), 0.7);
}

TEST(Electrics, SocStaysBetweenEmptyAndFull) {
  const ElectricsParams electrics;
  EXPECT_LE(next_soc(electrics, 0.99, 2000.0, 0.0, 36000.0), 1.0);
  EXPECT_GE(next_soc(electrics, 0.01, 0.0, 2000.0, 36000.0), 0.0);
}

TEST(Electrics, BalanceSocIsRestoredOverTime) {
  // Below balance with the engine on, the alternator brings the SOC back towards balance, not past it.
  const ElectricsParams electrics;
  double soc = 0.6;
  for (int i = 0; i < 20000; ++i) {
    soc = next_soc(electrics, soc, alternator_power_w(electrics, soc, kLoad_w, true, false), kLoad_w, 1.0);
  }
  EXPECT_NEAR(soc, electrics.balance_soc, 0.01);
  EXPECT_LE(soc, electrics.balance_soc + 1e-9);
}

TEST(Electrics, StartStopTurnsOffAWarmStoppedEngineAfterActivation) {
  const ElectricsParams electrics = start_stop_car();
  EXPECT_TRUE(start_stop_engine_off(electrics, true, 120.0, 88.0, 0.8));
}

TEST(Electrics, StartStopNeedsEveryCondition) {
  const ElectricsParams electrics = start_stop_car();
  const double warm_c = electrics.start_stop_min_coolant_c + 5.0;
  const double after_s = electrics.start_stop_activation_s + 10.0;
  EXPECT_FALSE(start_stop_engine_off(ElectricsParams{}, true, after_s, warm_c, 0.8)) << "no start-stop system";
  EXPECT_FALSE(start_stop_engine_off(electrics, false, after_s, warm_c, 0.8)) << "moving";
  EXPECT_FALSE(start_stop_engine_off(electrics, true, after_s, electrics.start_stop_min_coolant_c - 5.0, 0.8))
      << "cold";
  EXPECT_FALSE(start_stop_engine_off(electrics, true, electrics.start_stop_activation_s - 1.0, warm_c, 0.8))
      << "before the activation time";
  EXPECT_FALSE(start_stop_engine_off(electrics, true, after_s, warm_c, electrics.min_soc)) << "SOC at minimum";
  EXPECT_FALSE(start_stop_engine_off(electrics, true, after_s, warm_c, electrics.min_soc - 0.1)) << "SOC low";
  EXPECT_TRUE(start_stop_engine_off(electrics, true, after_s, warm_c, electrics.min_soc + 0.01));
}

}  // namespace
}  // namespace lab2road
