#include "engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "units.hpp"

namespace lab2road {
namespace {

EngineParams gasoline_turbo_1600() {
  EngineParams engine;
  engine.capacity_cc = 1598.0;
  engine.stroke_mm = 85.0;
  engine.rated_power_kw = 110.0;
  engine.rated_speed_rpm = 5500.0;
  engine.idle_speed_rpm = 750.0;
  engine.max_torque_nm = 250.0;
  engine.full_load_power_fraction = default_full_load_curve(false);
  return engine;
}

EngineParams diesel_2000() {
  EngineParams engine;
  engine.capacity_cc = 1968.0;
  engine.stroke_mm = 95.5;
  engine.rated_power_kw = 110.0;
  engine.rated_speed_rpm = 3500.0;
  engine.idle_speed_rpm = 800.0;
  engine.max_torque_nm = 340.0;
  engine.full_load_power_fraction = default_full_load_curve(true);
  return engine;
}

double speed_at_normalised(const EngineParams& engine, double normalised) {
  return engine.idle_speed_rpm + normalised * (engine.rated_speed_rpm - engine.idle_speed_rpm);
}

TEST(Engine, TorquePlateauRaisesTheCurveFromItsStartOnly) {
  const EngineParams na_shape = gasoline_turbo_1600();
  EngineParams turbo = na_shape;
  turbo.full_load_power_fraction =
      with_torque_plateau(na_shape.full_load_power_fraction, na_shape.idle_speed_rpm, na_shape.rated_speed_rpm,
                          na_shape.rated_power_kw, na_shape.max_torque_nm, 1500.0);
  for (int i = 0; i < kFullLoadPoints; ++i) {
    EXPECT_GE(turbo.full_load_power_fraction[i], na_shape.full_load_power_fraction[i]) << i;  // never lowered
    EXPECT_LE(turbo.full_load_power_fraction[i], std::max(1.0, na_shape.full_load_power_fraction[i])) << i;
  }
  // From 1500 rpm the peak torque: 250 N·m at 2000 rpm is 52.4 kW, the NA shape gives less.
  EXPECT_NEAR(full_load_power_kw(turbo, 2000.0), 250.0 * rpm_to_radps(2000.0) / 1000.0, 0.5);
  EXPECT_LT(full_load_power_kw(na_shape, 2000.0), full_load_power_kw(turbo, 2000.0) - 3.0);
  EXPECT_EQ(full_load_power_kw(turbo, 750.0), full_load_power_kw(na_shape, 750.0));  // below the plateau
  EXPECT_LE(full_load_power_kw(turbo, 5500.0), turbo.rated_power_kw + 1e-9);
}

TEST(Engine, FullLoadPowerNeverExceedsRatedPower) {
  for (const EngineParams& engine : {gasoline_turbo_1600(), diesel_2000()}) {
    for (double n = 0.5 * engine.idle_speed_rpm; n <= 1.3 * engine.rated_speed_rpm; n += 25.0) {
      EXPECT_LE(full_load_power_kw(engine, n), engine.rated_power_kw * (1.0 + 1e-12)) << "at " << n << " rpm";
      EXPECT_GE(full_load_power_kw(engine, n), 0.0) << "at " << n << " rpm";
    }
  }
}

TEST(Engine, FullLoadPowerNeverExceedsMaximumTorqueTimesSpeed) {
  for (const EngineParams& engine : {gasoline_turbo_1600(), diesel_2000()}) {
    for (double n = engine.idle_speed_rpm; n <= 1.2 * engine.rated_speed_rpm; n += 25.0) {
      EXPECT_LE(full_load_power_kw(engine, n), engine.max_torque_nm * rpm_to_radps(n) / 1000.0 + 1e-9);
    }
  }
}

TEST(Engine, FullLoadIsTorqueLimitedWhereTheCurveExceedsMaximumTorque) {
  EngineParams engine = gasoline_turbo_1600();
  engine.max_torque_nm = 120.0;  // well below the curve's implied torque (~190 N·m)
  // On the curve's grid points the curve value is exact: min(curve, T_max·ω).
  for (int i = 0; i < kFullLoadPoints; ++i) {
    const double n = speed_at_normalised(engine, i * kFullLoadSpeedStep);
    const double curve_kw = engine.rated_power_kw * engine.full_load_power_fraction[static_cast<std::size_t>(i)];
    const double torque_kw = engine.max_torque_nm * rpm_to_radps(n) / 1000.0;
    EXPECT_NEAR(full_load_power_kw(engine, n), std::min(curve_kw, torque_kw), 1e-6) << "point " << i;
  }
  // In the mid range, this engine is torque-limited: P = T_max·ω.
  const double n_mid = 4000.0;
  EXPECT_NEAR(full_load_power_kw(engine, n_mid), 120.0 * rpm_to_radps(n_mid) / 1000.0, 1e-9);
}

TEST(Engine, FullLoadIsAboutRatedAtRatedSpeed) {
  for (const EngineParams& engine : {gasoline_turbo_1600(), diesel_2000()}) {
    EXPECT_NEAR(full_load_power_kw(engine, engine.rated_speed_rpm) / engine.rated_power_kw, 1.0, 0.01);
  }
}

TEST(Engine, FullLoadPowerRisesUpToRatedSpeed) {
  for (const EngineParams& engine : {gasoline_turbo_1600(), diesel_2000()}) {
    double previous_kw = full_load_power_kw(engine, engine.idle_speed_rpm);
    for (double n = engine.idle_speed_rpm + 50.0; n <= engine.rated_speed_rpm; n += 50.0) {
      const double power_kw = full_load_power_kw(engine, n);
      EXPECT_GE(power_kw, previous_kw) << "at " << n << " rpm";
      previous_kw = power_kw;
    }
  }
}

TEST(Engine, DefaultCurvesPeakNearRatedSpeedAndFallBeyond) {
  for (bool diesel : {false, true}) {
    const FullLoadCurve curve = default_full_load_curve(diesel);
    for (double fraction : curve) {
      EXPECT_GT(fraction, 0.0);
      EXPECT_LE(fraction, 1.0);
    }
    EXPECT_NEAR(curve[10], 1.0, 0.01) << "normalised speed 1 is rated speed";
    EXPECT_LT(curve[12], curve[10]);
  }
}

TEST(Engine, SpeedOf95PercentPowerIsAboveRatedSpeed) {
  for (const EngineParams& engine : {gasoline_turbo_1600(), diesel_2000()}) {
    const double n95 = speed_at_power_fraction_above_rated_rpm(engine, 0.95);
    EXPECT_GT(n95, engine.rated_speed_rpm);
    EXPECT_LE(n95, speed_at_normalised(engine, 1.2));
    // Consistent with the full-load curve it came from.
    EXPECT_NEAR(full_load_power_kw(engine, n95) / engine.rated_power_kw, 0.95, 1e-6);
  }
}

TEST(Engine, LowerPowerFractionIsReachedAtHigherSpeed) {
  const EngineParams engine = diesel_2000();
  EXPECT_GT(speed_at_power_fraction_above_rated_rpm(engine, 0.90),
            speed_at_power_fraction_above_rated_rpm(engine, 0.95));
}

TEST(Engine, MeanPistonSpeedAndBmepFollowTheirDefinitions) {
  EXPECT_NEAR(mean_piston_speed_mps(85.0, 2000.0), 2.0 * 0.085 * 2000.0 / 60.0, 1e-12);
  // A four-stroke engine: one power stroke per two revolutions. 20 kW at 2000 rpm from 1.6 L: 7.5 bar.
  EXPECT_NEAR(bmep_bar(20.0, 2000.0, 1600.0), 7.5, 1e-12);
  // Torque form: BMEP = 4π·T/V, T = P/ω.
  const double torque_nm = 20000.0 / rpm_to_radps(2000.0);
  EXPECT_NEAR(bmep_bar(20.0, 2000.0, 1600.0), 4.0 * std::numbers::pi * torque_nm / 1600e-6 / 1e5, 1e-9);
}

TEST(Engine, GenericAuxiliaryTorqueFollowsCo2mpas) {
  // ≈ 0.175·V[L] + 0.2 N·m.
  EXPECT_NEAR(generic_auxiliary_torque_nm(1600.0), 0.175 * 1.6 + 0.2, 0.01);
  EXPECT_GT(generic_auxiliary_torque_nm(3000.0), generic_auxiliary_torque_nm(1000.0));
}

TEST(Engine, GenericInertiaGrowsWithCapacityAndIsDoubleForDiesel) {
  EXPECT_GT(generic_engine_inertia_kgm2(2000.0, false), generic_engine_inertia_kgm2(1000.0, false));
  EXPECT_NEAR(generic_engine_inertia_kgm2(1600.0, true), 2.0 * generic_engine_inertia_kgm2(1600.0, false), 1e-12);
  // A flywheel and crank train of a 1.6 L engine: of the order of 0.1–0.3 kg·m².
  EXPECT_GT(generic_engine_inertia_kgm2(1600.0, false), 0.1);
  EXPECT_LT(generic_engine_inertia_kgm2(1600.0, false), 0.3);
}

}  // namespace
}  // namespace lab2road
