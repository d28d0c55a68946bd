#include "high_load.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "generic_calibration.hpp"
#include "io/trip_csv.hpp"
#include "io/vehicle_json.hpp"
#include "simulation.hpp"
#include "test_vehicles.hpp"
#include "validation.hpp"
#include "vehicle_model.hpp"

namespace lab2road {
namespace {

struct EngineType {
  const char* name;
  FuelType fuel;
  bool turbo;
};
constexpr std::array<EngineType, 3> kTypes{{
    {"natural", FuelType::gasoline, false},
    {"turbo", FuelType::gasoline, true},
    {"diesel", FuelType::diesel, true},
}};

// Full load and power ramp together along the full-load curve: power = load at rated speed.
HighLoadExtra steady_extra(const HighLoadParams& params, double load, double speed_share) {
  return high_load_extra(params, load, load * (0.5 + 0.5 * speed_share), speed_share, load);
}

TEST(HighLoad, NoExtraAtLightAndPartLoad) {
  for (const EngineType& type : kTypes) {
    const HighLoadParams params = default_high_load(type.fuel, type.turbo);
    for (double speed_share = 0.0; speed_share <= 1.2; speed_share += 0.1) {
      for (double load = 0.0; load <= 0.5001; load += 0.05) {
        EXPECT_EQ(steady_extra(params, load, speed_share).total(), 0.0) << type.name << " load " << load;
        // A step from idle to below the transient's onset costs no fuel of its own.
        const double light = std::min(load, params.transient_onset_load);
        EXPECT_EQ(high_load_extra(params, light, light, speed_share, 0.0).transient, 0.0) << type.name;
      }
    }
  }
}

TEST(HighLoad, ExtraGrowsWithLoadAndIsBounded) {
  for (const EngineType& type : kTypes) {
    const HighLoadParams params = default_high_load(type.fuel, type.turbo);
    const double bound = params.knock_max + params.enrichment_max + params.transient_max;
    // The maxima never coincide (knock at low speed, enrichment at rated power): their sum is a loose bound.
    EXPECT_LE(bound, 0.75) << type.name;
    for (double speed_share = 0.0; speed_share <= 1.2; speed_share += 0.1) {
      double previous = 0.0;
      for (double load = 0.0; load <= 1.0001; load += 0.02) {
        const double steady = steady_extra(params, load, speed_share).total();
        EXPECT_GE(steady, previous - 1e-12) << type.name << " load " << load << " speed share " << speed_share;
        EXPECT_LE(high_load_extra(params, load, load, speed_share, 0.0).total(), bound + 1e-12) << type.name;
        previous = steady;
      }
    }
    // Beyond full load (a capped demand) and beyond rated power the extra stays at its bound.
    EXPECT_LE(high_load_extra(params, 3.0, 3.0, 0.0, 0.0).total(), bound + 1e-12) << type.name;
  }
}

TEST(HighLoad, GasolineFullLoadCostsFuelDieselNoKnock) {
  const HighLoadParams natural = default_high_load(FuelType::gasoline, false);
  const HighLoadParams turbo = default_high_load(FuelType::gasoline, true);
  const HighLoadParams diesel = default_high_load(FuelType::diesel, true);
  EXPECT_GT(steady_extra(natural, 1.0, 1.0).enrichment, 0.0);  // rated power: enriched
  EXPECT_GT(steady_extra(natural, 1.0, 0.1).knock, 0.0);       // lugging: spark retarded
  EXPECT_GE(turbo.knock_max, natural.knock_max);               // higher BMEP, closer to knock
  EXPECT_EQ(steady_extra(diesel, 1.0, 0.1).knock, 0.0);        // compression ignition does not knock
  EXPECT_EQ(steady_extra(diesel, 1.0, 1.0).enrichment, 0.0);   // a diesel runs lean at full load
  // Knock is a low-speed limit: at the top of the speed range it is gone.
  EXPECT_LT(steady_extra(natural, 1.0, 0.9).knock, steady_extra(natural, 1.0, 0.1).knock);
}

// A modern gasoline engine is knock-limited from about half of its full-load BMEP at low speed, and the
// limit recedes as the speed rises (docs/model.md, "High load"): spark retard at 60 % load while lugging,
// none at the same load in the upper part of the speed range; a turbo's step beyond what it delivers
// without boost costs fuel while the boost builds.
TEST(HighLoad, KnockFromHalfLoadAtLowSpeedAndBoostBeyondIt) {
  for (const EngineType& type : kTypes) {
    if (type.fuel == FuelType::diesel) continue;
    const HighLoadParams params = default_high_load(type.fuel, type.turbo);
    EXPECT_GT(steady_extra(params, 0.6, 0.1).knock, 0.0) << type.name;
    EXPECT_EQ(steady_extra(params, 0.6, 0.8).knock, 0.0) << type.name;
    EXPECT_EQ(steady_extra(params, 1.0, 0.8).knock, 0.0) << type.name << ": above 70 % of the speed range";
  }
  const HighLoadParams turbo = default_high_load(FuelType::gasoline, true);
  EXPECT_GT(high_load_extra(turbo, 0.7, 0.3, 0.2, 0.1).transient, 0.0) << "a step from light load to 70 %";
  EXPECT_EQ(high_load_extra(turbo, 0.7, 0.3, 0.2, 0.7).transient, 0.0) << "the boost has caught up";
}

TEST(HighLoad, TransientFadesAsTheLoadCatchesUp) {
  const HighLoadParams turbo = default_high_load(FuelType::gasoline, true);
  double lagged = 0.0, previous = 1.0;
  for (int k = 0; k < 40; ++k) {
    const double transient = high_load_extra(turbo, 1.0, 0.8, 0.3, lagged).transient;
    EXPECT_LE(transient, previous + 1e-12);
    previous = transient;
    lagged = next_lagged_load_fraction(turbo, lagged, 1.0, 0.5);
  }
  EXPECT_LT(previous, 0.01 * turbo.transient_max) << "twenty seconds after the step, the boost has caught up";
}

TEST(HighLoad, LagDoesNotDependOnTheStepLength) {
  // The implicit step follows the exponential; after 3 s at 0.1 s and at 1 s steps they agree closely.
  const HighLoadParams turbo = default_high_load(FuelType::gasoline, true);
  double fine = 0.0, coarse = 0.0;
  for (int k = 0; k < 30; ++k) fine = next_lagged_load_fraction(turbo, fine, 1.0, 0.1);
  for (int k = 0; k < 3; ++k) coarse = next_lagged_load_fraction(turbo, coarse, 1.0, 1.0);
  const double exact = 1.0 - std::exp(-3.0 / turbo.turbo_lag_s);
  EXPECT_NEAR(fine, exact, 0.03);
  EXPECT_NEAR(coarse, exact, 0.1);
}

// The effect adds its strength times the engine type's shape on top of the model's own extra: strength 0 is
// the model as it is, and the multiplier is linear in the strength.
TEST(HighLoad, TheEffectAddsTheShapeOnTopOfTheModelsExtra) {
  for (const EngineType& type : kTypes) {
    const HighLoadParams own = generic_high_load(type.fuel, type.turbo);
    const HighLoadParams shape = default_high_load(type.fuel, type.turbo);
    for (const double load : {0.3, 0.8, 1.0}) {
      const double own_extra = high_load_extra(own, load, load, 0.2, 0.1).total();
      const double shape_extra = high_load_extra(shape, load, load, 0.2, 0.1).total();
      for (const double strength : {-0.9, 0.0, 1.0, 2.5}) {
        EXPECT_DOUBLE_EQ(high_load_fuel_multiplier(own, shape, strength, load, load, 0.2, 0.1),
                         1.0 + own_extra + strength * shape_extra)
            << type.name << " load " << load << " strength " << strength;
      }
    }
  }
}

// A model without an extra of its own takes the same shape: strength 0 is the model as it is, strength s adds
// s times the shape; the lagged load follows the model's own extra where it has one, else the shape.
TEST(HighLoad, TheEffectTakesTheShapeWhereTheModelHasNoExtra) {
  const HighLoadParams shape = default_high_load(FuelType::gasoline, true);
  const HighLoadParams none;
  EXPECT_FALSE(adds_high_load(none));
  const double shape_extra = high_load_extra(shape, 0.9, 0.9, 0.1, 0.2).total();
  ASSERT_GT(shape_extra, 0.0);
  EXPECT_EQ(high_load_fuel_multiplier(none, shape, 0.0, 0.9, 0.9, 0.1, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(high_load_fuel_multiplier(none, shape, 2.0, 0.9, 0.9, 0.1, 0.2), 1.0 + 2.0 * shape_extra);
  EXPECT_EQ(&high_load_lag_params(none, shape), &shape);
  EXPECT_EQ(&high_load_lag_params(shape, none), &shape);
}

// The effect on the generic model: a gasoline car carries the generic extra, a diesel none; high_load=s adds s
// times the engine type's shape to either. At 0 the model is as it is.
TEST(HighLoad, TheEffectActsOnTheGenericModel) {
  for (const EngineType& type : kTypes) {
    VehicleSpec spec = test::small_gasoline_spec();
    spec.fuel = type.fuel;
    spec.engine.turbo = type.turbo;
    const VehicleParams generic = generic_calibration(spec).params;
    EXPECT_EQ(adds_high_load(generic.high_load), type.fuel == FuelType::gasoline) << type.name;
    VehicleParams bare = generic;
    bare.high_load = {};  // no extra of its own, the effect at 0: the Willans line alone
    VehicleParams with_shape = bare;
    with_shape.high_load = with_shape.high_load_shape;  // the shape at factor 1
    const auto co2_g = [](const VehicleParams& p) { return simulate_procedure(p, test::cycle("us06"), {}).co2_g; };
    const double generic_g = co2_g(generic);
    const double unit_shape_g = co2_g(with_shape) - co2_g(bare);
    ASSERT_GT(unit_shape_g, 0.0) << type.name;
    for (const double strength : {0.0, 1.0, 2.0}) {
      VehicleParams with_effect = generic;
      with_effect.effects.high_load_factor = strength;
      // Linear in the strength but for the warm-up, which follows the fuel burnt.
      EXPECT_NEAR(co2_g(with_effect) - generic_g, strength * unit_shape_g, 0.02 * unit_shape_g + 1e-9)
          << type.name << " " << strength;
    }
  }
}

// The generic extra (issue 15: the Camry's measured US06 lacked its fuel at 50–90 % load, docs/validation.md):
// zero at and below half load at any speed and on any load step, where the light cycles spend nearly all of
// their time; growing with the load, falling with the speed; bounded by its maxima (their sum at most half of the
// fuel: 20° of spark retard at full load and low speed, λ ≈ 0.85 at rated power, never at once).
TEST(HighLoad, GenericExtraOnlyAboveHalfLoad) {
  for (const EngineType& type : kTypes) {
    const HighLoadParams params = generic_high_load(type.fuel, type.turbo);
    EXPECT_EQ(params.transient_max, 0.0) << type.name << ": no transient on the light cycles' drive-offs";
    const double bound = params.knock_max + params.enrichment_max;
    EXPECT_LE(bound, 0.5) << type.name;
    for (double speed_share = 0.0; speed_share <= 1.2; speed_share += 0.1) {
      double previous = 0.0;
      for (double load = 0.0; load <= 1.2001; load += 0.02) {
        const HighLoadExtra steady = steady_extra(params, load, speed_share);
        if (load <= 0.5) {
          EXPECT_EQ(steady.total(), 0.0) << type.name << " load " << load;
        }
        EXPECT_EQ(high_load_extra(params, load, 0.4, speed_share, 0.0).transient, 0.0) << type.name;
        EXPECT_GE(steady.total(), previous - 1e-12) << type.name << " load " << load << " share " << speed_share;
        EXPECT_LE(steady.total(), bound + 1e-12) << type.name;
        EXPECT_LE(steady_extra(params, load, speed_share + 0.1).knock, steady.knock + 1e-12) << type.name;
        previous = steady.total();
      }
    }
    if (type.fuel == FuelType::gasoline)
      EXPECT_GT(steady_extra(params, 0.8, 0.2).knock, 0.05) << type.name;
    else
      EXPECT_FALSE(adds_high_load(params)) << "a diesel runs lean and does not knock";
  }
}

// In the model: US06's hard driving costs fuel beyond the Willans line, and the lab's light cycles, which
// reach half of a small engine's full load only on drive-offs and at motorway speed in top gear, a small
// part of it: their share of seconds above the onsets is a fraction of US06's, so their extra is at most
// a third of US06's for every engine type (the shape at factor 1, as a calibration that fitted it).
TEST(HighLoad, TheModelBurnsMoreOnHardDrivingOnly) {
  for (const EngineType& type : kTypes) {
    VehicleSpec spec = test::small_gasoline_spec();
    spec.fuel = type.fuel;
    spec.engine.turbo = type.turbo;
    VehicleParams without = generic_calibration(spec).params;
    without.high_load = {};  // the Willans line alone
    VehicleParams with = without;
    with.high_load = with.high_load_shape;  // as a calibration with factor 1 would
    const auto extra = [&](const std::string& cycle) {
      return simulate_procedure(with, test::cycle(cycle), {}).co2_g /
                 simulate_procedure(without, test::cycle(cycle), {}).co2_g -
             1.0;
    };
    const double hard = extra("us06");
    for (const char* light : {"udds", "hwfet"}) {
      EXPECT_GE(extra(light), 0.0) << type.name << " " << light;
      EXPECT_LE(extra(light), hard / 3.0) << type.name << " " << light;
    }
    EXPECT_LT(hard, 0.3) << type.name;
  }
}

// The generic model's own extra on the generic small car: US06 burns more, the light cycles at most a
// third as much (measured: UDDS 0.9 %, US06 3.1 %) (their few seconds above half load: drive-offs, top gear at motorway
// speed).
TEST(HighLoad, TheGenericExtraActsOnHardDriving) {
  for (const EngineType& type : kTypes) {
    if (type.fuel == FuelType::diesel) continue;
    VehicleSpec spec = test::small_gasoline_spec();
    spec.engine.turbo = type.turbo;
    const VehicleParams with = generic_calibration(spec).params;
    VehicleParams without = with;
    without.high_load = {};
    const auto extra = [&](const std::string& cycle) {
      return simulate_procedure(with, test::cycle(cycle), {}).co2_g /
                 simulate_procedure(without, test::cycle(cycle), {}).co2_g -
             1.0;
    };
    const double hard = extra("us06");
    EXPECT_GT(hard, 0.005) << type.name;
    EXPECT_LT(hard, 0.1) << type.name;
    for (const char* light : {"udds", "hwfet"}) {
      EXPECT_GE(extra(light), 0.0) << type.name << " " << light;
      EXPECT_LE(extra(light), hard / 3.0) << type.name << " " << light;
    }
  }
}

// The Camry calibrated on its warm UDDS (or HWFET), which reach high load too rarely to fit the extra,
// keeps the generic one; on its measured warm US06 ×2 it is closer than without it, and within what the
// generic extra reaches (docs/validation.md, "US06": −8.6 %; −10.5 % without; the goal ±5 % is not met).
TEST(HighLoad, TheCalibratedCamryKeepsTheGenericExtraOnItsUs06) {
  const MeasuredTrip us06{read_trip_csv(test::shared_data("real/anl_d3_2018_toyota_camry/61811014_us06_x2.trip.csv")),
                          {}};
  for (const char* model :
       {"calibrations/camry_2018_xle_udds.model.json", "calibrations/camry_2018_xle_hwfet.model.json"}) {
    const VehicleParams with = load_vehicle(test::source_file(model)).params;
    ASSERT_TRUE(adds_high_load(with.high_load)) << model;
    VehicleParams without = with;
    without.high_load = {};
    const double with_pct = *validate_trip(with, us06, {}).error_pct;
    const double without_pct = *validate_trip(without, us06, {}).error_pct;
    EXPECT_GT(with_pct, without_pct + 1.0) << model << ": the extra closes at least a point";
    EXPECT_LT(with_pct, 0.0) << model << ": the measured car burns more still";
    EXPECT_GT(with_pct, -9.5) << model;
  }
}

}  // namespace
}  // namespace lab2road
