#include "fuel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine.hpp"
#include "environment.hpp"

namespace lab2road {
namespace {

double gasoline_lhv() { return fuel_properties(FuelType::gasoline).lower_heating_value_kj_per_kg; }

// Fuel rate of a warm engine at a speed and brake power.
double hot_fuel_gps(const WillansParams& willans, FuelType fuel, double capacity_cc, double stroke_mm, double speed_rpm,
                    double power_kw) {
  const double x = fuel_mep_bar(willans, bmep_bar(power_kw, speed_rpm, capacity_cc),
                                mean_piston_speed_mps(stroke_mm, speed_rpm), 1.0);
  return fuel_rate_gps(x, speed_rpm, capacity_cc, fuel_properties(fuel).lower_heating_value_kj_per_kg);
}

// The methodology's CO2MPAS initial guesses for a gasoline turbo (methodology §4 table).
WillansParams co2mpas_gasoline_turbo() {
  WillansParams willans;
  willans.a = 0.468678;
  willans.b = 0.011859;
  willans.c = -0.00069;
  willans.a2 = -0.00266;
  willans.l = -2.14063;
  willans.l2 = -0.0025;
  return willans;
}

double check_point_fuel_gps(const WillansParams& willans) {
  // 1.6 L gasoline turbo, stroke 85 mm, hot, 2000 rpm, 20 kW.
  const double bmep = bmep_bar(20.0, 2000.0, 1600.0);
  const double x = fuel_mep_bar(willans, bmep, mean_piston_speed_mps(85.0, 2000.0), 1.0);
  return fuel_rate_gps(x, 2000.0, 1600.0, gasoline_lhv());
}

TEST(Fuel, MethodologyCheckValue) {
  // With the methodology's parameters the equations give about 1.31 g/s.
  EXPECT_NEAR(check_point_fuel_gps(co2mpas_gasoline_turbo()), 1.31, 0.02 * 1.31);
}

TEST(Fuel, FittedGasolineDefaultsStayNearTheMethodologyCheckValue) {
  // The gasoline factors fitted on the EPA cars (docs/validation.md) move the check point, within 10 %.
  EXPECT_NEAR(check_point_fuel_gps(default_willans(FuelType::gasoline, true)), 1.31, 0.10 * 1.31);
}

TEST(Fuel, SolutionSatisfiesTheWillansEquation) {
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    for (bool turbo : {false, true}) {
      const WillansParams w = default_willans(fuel, turbo);
      for (double cm : {2.0, 6.0, 10.0}) {
        for (double bmep : {0.0, 2.0, 8.0, 14.0}) {
          for (double cold : {1.0, 1.8}) {
            const double x = fuel_mep_bar(w, bmep, cm, cold);
            const double rebuilt = (w.a + w.b * cm + w.c * cm * cm) * x + w.a2 * x * x + (w.l + w.l2 * cm * cm) * cold;
            EXPECT_NEAR(rebuilt, bmep, 1e-9) << "cm " << cm << " bmep " << bmep << " cold " << cold;
          }
        }
      }
    }
  }
}

TEST(Fuel, FuelMepIncreasesWithBmep) {
  const WillansParams w = default_willans(FuelType::diesel, true);
  double previous = fuel_mep_bar(w, 0.0, 6.0, 1.0);
  for (double bmep = 0.5; bmep <= 18.0; bmep += 0.5) {
    const double x = fuel_mep_bar(w, bmep, 6.0, 1.0);
    EXPECT_GT(x, previous) << "at " << bmep << " bar";
    previous = x;
  }
}

TEST(Fuel, FuelMepIsNeverNegative) {
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    const WillansParams w = default_willans(fuel, true);
    for (double bmep : {-1.0, -5.0, -20.0, -100.0, -1e6}) {
      EXPECT_GE(fuel_mep_bar(w, bmep, 5.0, 1.0), 0.0) << "at " << bmep << " bar";
      EXPECT_GE(fuel_mep_bar(w, bmep, 5.0, 2.5), 0.0) << "cold, at " << bmep << " bar";
    }
  }
}

TEST(Fuel, BrakeEfficiencyIsPlausibleAtPartLoad) {
  // 2000 rpm, 7.5 bar: a modern engine converts 25–42 % of the fuel energy.
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    const WillansParams w = default_willans(fuel, true);
    const double power_kw = 20.0;
    const double fuel_gps = hot_fuel_gps(w, fuel, 1600.0, 85.0, 2000.0, power_kw);
    const double efficiency = power_kw / (fuel_gps * fuel_properties(fuel).lower_heating_value_kj_per_kg / 1000.0);
    EXPECT_GT(efficiency, 0.25) << to_string(fuel);
    EXPECT_LT(efficiency, 0.42) << to_string(fuel);
  }
}

TEST(Fuel, EfficiencyRisesFromLowToMediumLoad) {
  const WillansParams w = default_willans(FuelType::gasoline, false);
  const auto efficiency = [&w](double power_kw) {
    return power_kw / (hot_fuel_gps(w, FuelType::gasoline, 1600.0, 85.0, 2000.0, power_kw) * gasoline_lhv() / 1000.0);
  };
  EXPECT_LT(efficiency(3.0), efficiency(10.0));
  EXPECT_LT(efficiency(10.0), efficiency(25.0));
}

TEST(Fuel, ColdMultiplierAboveOneBelowTargetAndOneWhenWarm) {
  const WillansParams w = default_willans(FuelType::gasoline, true);
  EXPECT_GT(cold_friction_multiplier(w, -10.0, 0.0), 1.0);
  EXPECT_GT(cold_friction_multiplier(w, 20.0, 0.0), 1.0);
  EXPECT_GT(cold_friction_multiplier(w, w.target_coolant_c - 1.0, 0.0), 1.0);
  EXPECT_EQ(cold_friction_multiplier(w, w.target_coolant_c, 0.0), 1.0);
  EXPECT_EQ(cold_friction_multiplier(w, w.target_coolant_c + 10.0, 0.0), 1.0);
  EXPECT_EQ(cold_friction_multiplier(w, w.target_coolant_c + 10.0, 0.5), 1.0);
}

TEST(Fuel, ColdMultiplierIsTnToTheMinusT) {
  // Tn = (T + 273)/(T_target + 273), multiplier Tn^(−t) without the cold_start effect.
  const WillansParams w = default_willans(FuelType::diesel, true);
  const double tn = (20.0 + 273.15) / (w.target_coolant_c + 273.15);
  EXPECT_NEAR(cold_friction_multiplier(w, 20.0, 0.0), std::pow(tn, -w.cold_exponent), 1e-9);
}

// The scale k sets the penalty's size apart from its shape: 1 + k·(Tn^(−t) − 1). A small exponent
// with a large scale fades more evenly as the engine warms than CO2MPAS's form (k = 1) of the same
// size when cold.
TEST(Fuel, ColdScaleSetsTheSizeApartFromTheShape) {
  WillansParams w = default_willans(FuelType::diesel, true);
  const double tn = (20.0 + 273.15) / (w.target_coolant_c + 273.15);
  w.cold_scale = 2.5;
  EXPECT_NEAR(cold_friction_multiplier(w, 20.0, 0.0) - 1.0, 2.5 * (std::pow(tn, -w.cold_exponent) - 1.0), 1e-9);
  EXPECT_EQ(cold_friction_multiplier(w, w.target_coolant_c, 0.0), 1.0);
  WillansParams co2mpas = default_willans(FuelType::diesel, true), even = co2mpas;
  even.cold_exponent = 0.5;
  even.cold_scale = (std::pow(tn, -co2mpas.cold_exponent) - 1.0) / (std::pow(tn, -even.cold_exponent) - 1.0);
  EXPECT_NEAR(cold_friction_multiplier(even, 20.0, 0.0), cold_friction_multiplier(co2mpas, 20.0, 0.0), 1e-9);
  EXPECT_GT(cold_friction_multiplier(even, 60.0, 0.0), cold_friction_multiplier(co2mpas, 60.0, 0.0));
  EXPECT_LT(cold_friction_multiplier(even, 0.0, 0.0), cold_friction_multiplier(co2mpas, 0.0, 0.0));
}

TEST(Fuel, ColdMultiplierFallsAsTheEngineWarms) {
  const WillansParams w = default_willans(FuelType::gasoline, false);
  double previous = cold_friction_multiplier(w, -20.0, 0.0);
  for (double coolant_c = -15.0; coolant_c <= w.target_coolant_c; coolant_c += 5.0) {
    const double multiplier = cold_friction_multiplier(w, coolant_c, 0.0);
    EXPECT_LT(multiplier, previous) << "at " << coolant_c << " °C";
    previous = multiplier;
  }
}

TEST(Fuel, ColdStartFactorRaisesTheColdPenalty) {
  const WillansParams w = default_willans(FuelType::gasoline, true);
  const double base = cold_friction_multiplier(w, 20.0, 0.0);
  const double raised = cold_friction_multiplier(w, 20.0, 0.5);
  EXPECT_GT(raised, base);
  // The factor scales the penalty above 1: (m − 1)·(1 + factor).
  EXPECT_NEAR(raised - 1.0, 1.5 * (base - 1.0), 1e-9);
}

TEST(Fuel, ColdEngineBurnsMoreAtTheSameLoad) {
  const WillansParams w = default_willans(FuelType::gasoline, true);
  const double cm = mean_piston_speed_mps(85.0, 2000.0);
  const double bmep = bmep_bar(10.0, 2000.0, 1600.0);
  EXPECT_GT(fuel_mep_bar(w, bmep, cm, cold_friction_multiplier(w, 20.0, 0.0)), fuel_mep_bar(w, bmep, cm, 1.0));
}

TEST(Fuel, IdleFuelOfTypicalEnginesIsPlausible) {
  // Warm idle at zero BMEP: a 1.6–2.0 L four-cylinder burns 0.08–0.3 g/s (about 0.4–1.4 L/h).
  struct Case {
    FuelType fuel;
    bool turbo;
    double capacity_cc, stroke_mm, idle_rpm;
  };
  for (const Case& c :
       {Case{FuelType::gasoline, false, 1598.0, 81.0, 750.0}, Case{FuelType::gasoline, true, 1598.0, 85.0, 750.0},
        Case{FuelType::gasoline, true, 1998.0, 92.0, 750.0}, Case{FuelType::diesel, true, 1598.0, 90.0, 800.0},
        Case{FuelType::diesel, true, 1968.0, 95.5, 800.0}}) {
    const double fuel_gps =
        hot_fuel_gps(default_willans(c.fuel, c.turbo), c.fuel, c.capacity_cc, c.stroke_mm, c.idle_rpm, 0.0);
    EXPECT_GE(fuel_gps, 0.08) << to_string(c.fuel) << " " << c.capacity_cc << " cm³";
    EXPECT_LE(fuel_gps, 0.3) << to_string(c.fuel) << " " << c.capacity_cc << " cm³";
  }
}

TEST(Fuel, IdleFuelGrowsWithCapacity) {
  const WillansParams w = default_willans(FuelType::gasoline, false);
  EXPECT_LT(hot_fuel_gps(w, FuelType::gasoline, 1200.0, 80.0, 750.0, 0.0),
            hot_fuel_gps(w, FuelType::gasoline, 2000.0, 80.0, 750.0, 0.0));
}

TEST(Fuel, BrakeEfficiencyStaysBelowTheBestEnginesBuilt) {
  // Best production engines: about 41 % (gasoline), 45 % (diesel) brake efficiency at their best point.
  // The defaults, fitted factors included, must not beat them anywhere on the map (BMEP up to 20 bar).
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    for (bool turbo : {false, true}) {
      const WillansParams w = default_willans(fuel, turbo);
      const double ceiling = fuel == FuelType::diesel ? 0.45 : 0.42;
      const double lhv = fuel_properties(fuel).lower_heating_value_kj_per_kg;
      for (double speed_rpm : {1000.0, 2000.0, 3000.0, 4500.0}) {
        for (double power_kw : {5.0, 20.0, 40.0, 60.0}) {
          if (bmep_bar(power_kw, speed_rpm, 1600.0) > 20.0) continue;  // beyond any full-load curve
          const double fuel_kw = hot_fuel_gps(w, fuel, 1600.0, 85.0, speed_rpm, power_kw) * lhv / 1000.0;
          EXPECT_LT(power_kw / fuel_kw, ceiling)
              << to_string(fuel) << (turbo ? " turbo " : " ") << speed_rpm << " rpm " << power_kw << " kW";
        }
      }
    }
  }
}

TEST(Fuel, DefaultParametersRespectTheCalibrationBounds) {
  // a ≥ 0; a2, l, l2 ≤ 0.
  for (FuelType fuel : {FuelType::gasoline, FuelType::diesel}) {
    for (bool turbo : {false, true}) {
      const WillansParams w = default_willans(fuel, turbo);
      EXPECT_GE(w.a, 0.0);
      EXPECT_LE(w.a2, 0.0);
      EXPECT_LE(w.l, 0.0);
      EXPECT_LE(w.l2, 0.0);
    }
  }
}

TEST(Fuel, FuelConstantsAreTheMethodologys) {
  const FuelProperties gasoline = fuel_properties(FuelType::gasoline);
  const FuelProperties diesel = fuel_properties(FuelType::diesel);
  EXPECT_DOUBLE_EQ(gasoline.lower_heating_value_kj_per_kg, 43200.0);
  EXPECT_DOUBLE_EQ(diesel.lower_heating_value_kj_per_kg, 43100.0);
  EXPECT_DOUBLE_EQ(gasoline.density_g_per_l, 745.0);
  EXPECT_DOUBLE_EQ(diesel.density_g_per_l, 832.0);
  EXPECT_DOUBLE_EQ(gasoline.co2_g_per_fuel_g, 3.17);
  EXPECT_DOUBLE_EQ(diesel.co2_g_per_fuel_g, 3.16);
  EXPECT_EQ(to_string(FuelType::gasoline), "gasoline");
  EXPECT_EQ(to_string(FuelType::diesel), "diesel");
}

TEST(Fuel, FuelRateCarriesTheFuelEnergy) {
  // x bar over V cm³ is 0.1·x·V J per cycle, n/120 cycles per second: P_fuel = fuel rate · LHV.
  const double x = 12.0, n = 2500.0, v = 1400.0;
  const double fuel_power_w = 0.1 * x * v * n / 120.0;
  EXPECT_NEAR(fuel_rate_gps(x, n, v, gasoline_lhv()) * gasoline_lhv(), fuel_power_w, 1e-9);
}

// Winter: a start below the lab's 23 °C raises the cold extra all through the warm-up; the warm
// engine and starts from 23 °C up are unchanged.
TEST(Fuel, WinterStartRaisesTheColdExtraMonotonically) {
  const WillansParams w = default_willans(FuelType::gasoline, false);
  EXPECT_EQ(winter_cold_scale(w, kLabTemp_c), 1.0);
  EXPECT_EQ(winter_cold_scale(w, 35.0), 1.0);
  double previous = 1.0;
  for (double start_c = 20.0; start_c >= -20.0; start_c -= 5.0) {
    EXPECT_GT(winter_cold_scale(w, start_c), previous) << start_c << " °C";
    previous = winter_cold_scale(w, start_c);
  }
  for (double coolant_c : {-7.0, 20.0, 50.0, 80.0}) {
    EXPECT_GT(cold_friction_multiplier(w, coolant_c, 0.0, -7.0), cold_friction_multiplier(w, coolant_c, 0.0, 23.0))
        << coolant_c << " °C";
    EXPECT_DOUBLE_EQ(cold_friction_multiplier(w, coolant_c, 0.0, 23.0), cold_friction_multiplier(w, coolant_c, 0.0));
  }
  // Warm is warm, whatever the start.
  EXPECT_EQ(cold_friction_multiplier(w, w.target_coolant_c, 0.0, -20.0), 1.0);
  // cold_start scales the winter extra too: it is a factor on all of the model's cold extra.
  const double extra = cold_friction_multiplier(w, 20.0, 0.0, -7.0) - 1.0;
  EXPECT_NEAR(cold_friction_multiplier(w, 20.0, 1.0, -7.0) - 1.0, 2.0 * extra, 1e-12);
}

}  // namespace
}  // namespace lab2road
