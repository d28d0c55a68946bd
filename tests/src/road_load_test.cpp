#include "road_load.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "units.hpp"

namespace lab2road {
namespace {

// A mid-size car: road loads of the order of a 1500 kg sedan.
RoadLoadParams mid_size_car() {
  RoadLoadParams car;
  car.f0_n = 130.0;
  car.f1_n_per_kmh = 0.4;
  car.f2_n_per_kmh2 = 0.03;
  car.mass_kg = 1500.0;
  car.rotating_mass_factor = 0.03;
  return car;
}

constexpr double kFlat = 0.0;
constexpr double kReferenceAir = 1.0;

TEST(RoadLoad, NoForceAtRestOnAHillBecauseTheBrakesHold) {
  const RoadLoadParams car = mid_size_car();
  EXPECT_EQ(wheel_force_n(car, {}, 0.0, 0.0, 12.0, kReferenceAir), 0.0);
  EXPECT_EQ(wheel_force_n(car, {}, 0.0, 0.0, -12.0, kReferenceAir), 0.0);
  EXPECT_EQ(wheel_force_n(car, {}, 0.5 * kStandstillSpeed_mps, 0.0, 8.0, kReferenceAir), 0.0);
}

TEST(RoadLoad, DrivingOffFromRestNeedsTheInertiaForceOnly) {
  const RoadLoadParams car = mid_size_car();
  // m·a·(1 + f_rot): no rolling or grade term below the standstill speed.
  EXPECT_NEAR(wheel_force_n(car, {}, 0.0, 1.5, 0.0, kReferenceAir), 1500.0 * 1.5 * 1.03, 1e-9);
}

TEST(RoadLoad, SteadyFlatForceIsTheRoadLoadPolynomial) {
  const RoadLoadParams car = mid_size_car();
  const double v_kmh = 100.0;
  const double expected_n = 130.0 + 0.4 * v_kmh + 0.03 * v_kmh * v_kmh;
  EXPECT_NEAR(wheel_force_n(car, {}, kmh_to_mps(v_kmh), 0.0, kFlat, kReferenceAir), expected_n, 1e-9);
}

TEST(RoadLoad, ForceGrowsWithSpeed) {
  const RoadLoadParams car = mid_size_car();
  double previous_n = wheel_force_n(car, {}, 0.5, 0.0, kFlat, kReferenceAir);
  for (double v_mps = 1.0; v_mps <= 50.0; v_mps += 1.0) {
    const double force_n = wheel_force_n(car, {}, v_mps, 0.0, kFlat, kReferenceAir);
    EXPECT_GT(force_n, previous_n) << "at " << v_mps << " m/s";
    previous_n = force_n;
  }
}

TEST(RoadLoad, AccelerationAddsMassTimesAccelerationWithRotatingMasses) {
  const RoadLoadParams car = mid_size_car();
  const double steady_n = wheel_force_n(car, {}, 15.0, 0.0, kFlat, kReferenceAir);
  const double accelerating_n = wheel_force_n(car, {}, 15.0, 1.0, kFlat, kReferenceAir);
  const double braking_n = wheel_force_n(car, {}, 15.0, -1.0, kFlat, kReferenceAir);
  EXPECT_NEAR(accelerating_n - steady_n, 1500.0 * 1.03, 1e-9);
  EXPECT_NEAR(steady_n - braking_n, 1500.0 * 1.03, 1e-9);
}

TEST(RoadLoad, HeavierCarNeedsMoreForce) {
  RoadLoadParams light = mid_size_car();
  RoadLoadParams heavy = mid_size_car();
  heavy.mass_kg = 1800.0;
  EXPECT_GT(wheel_force_n(heavy, {}, 20.0, 1.0, kFlat, kReferenceAir),
            wheel_force_n(light, {}, 20.0, 1.0, kFlat, kReferenceAir));
  EXPECT_GT(wheel_force_n(heavy, {}, 20.0, 0.0, 5.0, kReferenceAir),
            wheel_force_n(light, {}, 20.0, 0.0, 5.0, kReferenceAir));
}

TEST(RoadLoad, PayloadAddsInertiaAndScalesRollingResistance) {
  const RoadLoadParams car = mid_size_car();
  Effects payload;
  payload.payload_mass_kg = 150.0;
  // Steady on the flat: only F0 grows, in proportion to the mass (rolling resistance ∝ load).
  const double v_mps = 20.0;
  const double steady_increase_n = wheel_force_n(car, payload, v_mps, 0.0, kFlat, kReferenceAir) -
                                   wheel_force_n(car, {}, v_mps, 0.0, kFlat, kReferenceAir);
  EXPECT_NEAR(steady_increase_n, 130.0 * 150.0 / 1500.0, 1e-9);
  // Accelerating: the extra mass also needs m·a·(1 + f_rot).
  const double accel_increase_n = wheel_force_n(car, payload, v_mps, 1.0, kFlat, kReferenceAir) -
                                  wheel_force_n(car, {}, v_mps, 1.0, kFlat, kReferenceAir);
  EXPECT_NEAR(accel_increase_n, steady_increase_n + 150.0 * 1.03, 1e-9);
}

TEST(RoadLoad, UphillAddsTheWeightComponentDownhillSubtractsIt) {
  const RoadLoadParams car = mid_size_car();
  const double v_mps = 15.0;
  const double flat_n = wheel_force_n(car, {}, v_mps, 0.0, kFlat, kReferenceAir);
  const double up_n = wheel_force_n(car, {}, v_mps, 0.0, 10.0, kReferenceAir);
  const double down_n = wheel_force_n(car, {}, v_mps, 0.0, -10.0, kReferenceAir);
  const double angle = std::atan(0.10);
  const double rolling_change_n = 130.0 * (std::cos(angle) - 1.0);
  EXPECT_NEAR(up_n - flat_n, 1500.0 * kGravity_mps2 * std::sin(angle) + rolling_change_n, 1e-6);
  EXPECT_NEAR(down_n - flat_n, -1500.0 * kGravity_mps2 * std::sin(angle) + rolling_change_n, 1e-6);
  EXPECT_LT(down_n, 0.0);  // a 10 % descent at 54 km/h needs braking
}

TEST(RoadLoad, ForceGrowsWithGrade) {
  const RoadLoadParams car = mid_size_car();
  double previous_n = wheel_force_n(car, {}, 20.0, 0.0, -30.0, kReferenceAir);
  for (double grade_pct = -29.0; grade_pct <= 30.0; grade_pct += 1.0) {
    const double force_n = wheel_force_n(car, {}, 20.0, 0.0, grade_pct, kReferenceAir);
    EXPECT_GT(force_n, previous_n) << "at " << grade_pct << " %";
    previous_n = force_n;
  }
}

TEST(RoadLoad, AeroDragEffectScalesTheF2TermOnly) {
  const RoadLoadParams car = mid_size_car();
  Effects drag;
  drag.aero_drag_factor = 0.2;
  const double v_kmh = 120.0;
  const double increase_n = wheel_force_n(car, drag, kmh_to_mps(v_kmh), 0.0, kFlat, kReferenceAir) -
                            wheel_force_n(car, {}, kmh_to_mps(v_kmh), 0.0, kFlat, kReferenceAir);
  EXPECT_NEAR(increase_n, 0.2 * 0.03 * v_kmh * v_kmh, 1e-9);
}

TEST(RoadLoad, RollingResistanceEffectScalesTheF0TermOnly) {
  const RoadLoadParams car = mid_size_car();
  Effects rolling;
  rolling.rolling_resistance_factor = 0.1;
  const double v_mps = 25.0;
  const double increase_n = wheel_force_n(car, rolling, v_mps, 0.0, kFlat, kReferenceAir) -
                            wheel_force_n(car, {}, v_mps, 0.0, kFlat, kReferenceAir);
  EXPECT_NEAR(increase_n, 0.1 * 130.0, 1e-9);
  // Independent of speed: the same at 5 m/s.
  EXPECT_NEAR(wheel_force_n(car, rolling, 5.0, 0.0, kFlat, kReferenceAir) -
                  wheel_force_n(car, {}, 5.0, 0.0, kFlat, kReferenceAir),
              increase_n, 1e-9);
}

TEST(RoadLoad, AeroTermScalesWithAirDensityRatio) {
  const RoadLoadParams car = mid_size_car();
  const double v_kmh = 100.0;
  const double f2_term_n = 0.03 * v_kmh * v_kmh;
  const double thin_n = wheel_force_n(car, {}, kmh_to_mps(v_kmh), 0.0, kFlat, 0.8);
  const double reference_n = wheel_force_n(car, {}, kmh_to_mps(v_kmh), 0.0, kFlat, 1.0);
  const double dense_n = wheel_force_n(car, {}, kmh_to_mps(v_kmh), 0.0, kFlat, 1.1);
  EXPECT_NEAR(reference_n - thin_n, 0.2 * f2_term_n, 1e-9);
  EXPECT_NEAR(dense_n - reference_n, 0.1 * f2_term_n, 1e-9);
}

TEST(RoadLoad, GenericFrontalAreaIsPlausibleForAFamilyCar) {
  EXPECT_GT(generic_frontal_area_m2(1500.0), 1.9);
  EXPECT_LT(generic_frontal_area_m2(1500.0), 2.6);
  EXPECT_GT(generic_frontal_area_m2(2200.0), generic_frontal_area_m2(1100.0));
}

TEST(RoadLoad, GenericRoadLoadIsPlausibleFor1500kgCar) {
  const RoadLoadCoefficients c =
      generic_road_load(1500.0, 8.4, generic_drag_coefficient("sedan"), generic_frontal_area_m2(1500.0));
  EXPECT_GT(c.f0_n, 100.0);
  EXPECT_LT(c.f0_n, 250.0);
  EXPECT_GT(c.f2_n_per_kmh2, 0.02);
  EXPECT_LT(c.f2_n_per_kmh2, 0.06);
}

TEST(RoadLoad, GenericRoadLoadFollowsItsDefinition) {
  // F0 = m·g·RRC; F2 = Cd·A·ρ0/2/3.6² with ρ0 ≈ 1.204 kg/m³; F1 = 1.38045 − 35.8675·F2.
  const RoadLoadCoefficients c = generic_road_load(1500.0, 8.0, 0.30, 2.2);
  EXPECT_NEAR(c.f0_n, 1500.0 * kGravity_mps2 * 0.008, 1e-9);
  EXPECT_NEAR(c.f2_n_per_kmh2, 0.30 * 2.2 * 1.204 / 2.0 / (3.6 * 3.6), 1e-4);
  EXPECT_NEAR(c.f1_n_per_kmh, 1.38045 - 35.8675 * c.f2_n_per_kmh2, 1e-12);
}

TEST(RoadLoad, GenericF0IsProportionalToMassAndRollingResistance) {
  const double base_n = generic_road_load(1200.0, 8.0, 0.3, 2.1).f0_n;
  EXPECT_NEAR(generic_road_load(2400.0, 8.0, 0.3, 2.1).f0_n, 2.0 * base_n, 1e-9);
  EXPECT_NEAR(generic_road_load(1200.0, 10.0, 0.3, 2.1).f0_n, 1.25 * base_n, 1e-9);
}

TEST(RoadLoad, RoadLoadFromMassIsPlausibleFor1500kgCar) {
  const RoadLoadCoefficients c = road_load_from_mass(1500.0);
  EXPECT_GT(c.f0_n, 100.0);
  EXPECT_LT(c.f0_n, 250.0);
  EXPECT_GT(c.f2_n_per_kmh2, 0.02);
  EXPECT_LT(c.f2_n_per_kmh2, 0.06);
  // Power at 100 km/h on the flat: 10–25 kW for a family car.
  const double force_n = c.f0_n + c.f1_n_per_kmh * 100.0 + c.f2_n_per_kmh2 * 100.0 * 100.0;
  EXPECT_GT(force_n * kmh_to_mps(100.0), 10000.0);
  EXPECT_LT(force_n * kmh_to_mps(100.0), 25000.0);
}

TEST(RoadLoad, RoadLoadFromMassGrowsWithMass) {
  const RoadLoadCoefficients light = road_load_from_mass(1100.0);
  const RoadLoadCoefficients heavy = road_load_from_mass(2000.0);
  EXPECT_GT(heavy.f0_n, light.f0_n);
  EXPECT_GT(heavy.f2_n_per_kmh2, light.f2_n_per_kmh2);
}

TEST(RoadLoad, DragCoefficientsArePlausibleAndSuvsAreDraggier) {
  for (const char* body : {"sedan", "hatchback", "station_wagon", "suv", "coupe", "mpv", "cabriolet", "pickup"}) {
    EXPECT_GE(generic_drag_coefficient(body), 0.22) << body;
    EXPECT_LE(generic_drag_coefficient(body), 0.45) << body;
  }
  EXPECT_GT(generic_drag_coefficient("suv"), generic_drag_coefficient("sedan"));
  EXPECT_DOUBLE_EQ(generic_drag_coefficient("unknown body"), 0.30);
  EXPECT_DOUBLE_EQ(generic_drag_coefficient(""), 0.30);
}

// Winter: cold tyres roll harder (ISO 28580's 0.8 %/K), nothing changes from the road load's 20 °C up.
TEST(RoadLoad, ColdTyresRaiseF0Only) {
  RoadLoadParams car;
  car.f0_n = 150.0, car.f1_n_per_kmh = 0.3, car.f2_n_per_kmh2 = 0.03, car.mass_kg = 1500.0;
  EXPECT_EQ(tyre_rolling_ratio(car, 20.0), 1.0);
  EXPECT_EQ(tyre_rolling_ratio(car, 30.0), 1.0);
  EXPECT_NEAR(tyre_rolling_ratio(car, -7.0), 1.0 + 0.008 * 27.0, 1e-12);
  double previous = 1.0;
  for (double ambient_c = 15.0; ambient_c >= -20.0; ambient_c -= 5.0) {
    EXPECT_GT(tyre_rolling_ratio(car, ambient_c), previous);
    previous = tyre_rolling_ratio(car, ambient_c);
  }
  const double v_mps = 15.0, ratio = tyre_rolling_ratio(car, -7.0);
  EXPECT_NEAR(wheel_force_n(car, {}, v_mps, 0.0, kFlat, 1.0, ratio) - wheel_force_n(car, {}, v_mps, 0.0, kFlat, 1.0),
              car.f0_n * (ratio - 1.0), 1e-9);
  EXPECT_EQ(wheel_force_n(car, {}, 0.0, 0.0, kFlat, 1.0, ratio), 0.0);  // at rest, nothing rolls
}

}  // namespace
}  // namespace lab2road
