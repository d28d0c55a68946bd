// The hybrid generator (diagnosis_hybrid_generator.hpp) behaves as a hybrid does, on its own physics:
// it sustains its charge, stops its engine in town, recuperates, and each hidden effect does what its
// meaning says.
#include "diagnosis_hybrid_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

namespace lab2road {
namespace {

namespace truth = test::truth;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }  // 1-s samples

double distance_km(const Trip& route) { return sum(route.speed_kmh) / 3600.0; }

const Trip& city_cold_route() {
  static const Trip route = [] {
    std::mt19937 hills(truth::kRoadSeed);
    return truth::detail::build_route(truth::road_plans()[0], hills);  // 8 °C, a cold start
  }();
  return route;
}

class TruthHybridCarTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TruthHybridCarTest, SustainsItsChargeAndMeasuresPowerAsVoltageTimesCurrent) {
  const truth::TrueHybridCar car = truth::hybrid_car_named(GetParam());
  const Trip route = truth::lab_route();
  const truth::TrueHybridSignals s = truth::drive_hybrid(car, route, {});
  for (std::size_t k = 0; k < s.terminal_w.size(); k += 97)
    EXPECT_NEAR(s.voltage_v[k] * s.current_a[k], s.terminal_w[k], 1e-6 * (1.0 + std::abs(s.terminal_w[k]))) << k;
  for (const double soc : s.soc) {
    EXPECT_GT(soc, car.low_soc - 0.1);
    EXPECT_LT(soc, car.high_soc + 0.05);
  }
  // Charge-sustaining as the procedures mean it: the battery's net energy within a few per cent of the
  // fuel's (J1711's threshold is 1 %; a rule-based controller overshoots its target a little).
  const double fuel_wh = sum(s.fuel_gps) * truth::kLhv_mj_per_kg / 3.6;
  EXPECT_LT(std::abs(sum(s.terminal_w) / 3600.0), 0.05 * fuel_wh);
  // Two WLTCs, one cold: what a full hybrid of this size emits, 80–130 g/km.
  const double gkm = sum(s.co2_gps) / distance_km(route);
  EXPECT_GT(gkm, 80.0);
  EXPECT_LT(gkm, 130.0);
  double regen_wh = 0.0, engine_on = 0.0;
  for (std::size_t k = 0; k < s.terminal_w.size(); ++k) {
    if (s.engine_kw[k] <= 0.0) regen_wh += std::min(0.0, s.terminal_w[k]) / 3600.0;
    engine_on += s.engine_kw[k] > 0.0;
  }
  EXPECT_LT(regen_wh, -100.0) << "braking recharges the battery";
  EXPECT_GT(engine_on / static_cast<double>(route.size()), 0.2);
  EXPECT_LT(engine_on / static_cast<double>(route.size()), 0.8) << "the engine stops in town and at rest";
}

TEST_P(TruthHybridCarTest, EachHiddenEffectCostsWhatItsMeaningSays) {
  const truth::TrueHybridCar car = truth::hybrid_car_named(GetParam());
  const Trip& route = city_cold_route();
  // The CO2 with the battery's energy at a fuel equivalent (40 % engine efficiency): what an effect adds.
  const auto cost_g = [&](const truth::HiddenEffect& effect) {
    const truth::TrueHybridSignals s = truth::drive_hybrid(car, route, effect);
    return sum(s.co2_gps) + sum(s.terminal_w) / 3600.0 / 0.4 / (truth::kLhv_mj_per_kg / 3.6) * 3.17;
  };
  const double plain = cost_g({});
  for (const auto& [effect, strength] : truth::hybrid_hidden_strengths())
    EXPECT_GT(cost_g({effect, strength}), 1.01 * plain) << effect;
  // The extra load: about its 1 kW through the DC/DC over the trip's hours, at a hybrid's fuel equivalent.
  const double hours = static_cast<double>(route.size()) / 3600.0;
  const double extra_g = cost_g({"auxiliary_load_constant", 1.0}) - plain;
  EXPECT_GT(extra_g, 0.6 * hours * 1000.0 / 0.4 / (truth::kLhv_mj_per_kg / 3.6) * 3.17);
  EXPECT_LT(extra_g, 1.6 * hours * 1000.0 / 0.4 / (truth::kLhv_mj_per_kg / 3.6) * 3.17);
  // A warm start: the cold engine's factor changes nothing while it is warm, little after it cooled.
  Trip warm = route;
  warm.start_coolant_c = 88.0;
  const truth::TrueHybridSignals w0 = truth::drive_hybrid(car, warm, {});
  const truth::TrueHybridSignals w1 = truth::drive_hybrid(car, warm, {"cold_start", 1.0});
  const truth::TrueHybridSignals c0 = truth::drive_hybrid(car, route, {});
  const truth::TrueHybridSignals c1 = truth::drive_hybrid(car, route, {"cold_start", 1.0});
  EXPECT_LT(sum(w1.co2_gps) - sum(w0.co2_gps), 0.5 * (sum(c1.co2_gps) - sum(c0.co2_gps)));
}

INSTANTIATE_TEST_SUITE_P(TruthHybridCar, TruthHybridCarTest, ::testing::Values("prius_like", "p2_like"));

// The motor's loss at its corner point (peak torque at base speed) against its rating: a drive carries
// its rated current at peak torque, so its copper loss there grows with the machine. The old fixed
// 3500 W on both cars (6.6 % of the Prius-like's 53 kW, 10.9 % of the P2's 32 kW) fails the first pair.
TEST(TruthHybridCar, TheMotorsCopperLossGrowsWithItsRating) {
  for (const truth::TrueHybridCar& car : {truth::prius_like(), truth::p2_like()}) {
    const double rated_w = 1000.0 * car.motor_kw;
    EXPECT_GT(car.motor_copper_loss_w, 0.07 * rated_w) << car.car.name;
    EXPECT_LT(car.motor_copper_loss_w, 0.09 * rated_w) << car.car.name;
    const double omega = 2.0 * std::numbers::pi * car.motor_base_rpm / 60.0;
    const auto efficiency = [&](double torque_share) {
      const double shaft_w = torque_share * car.motor_peak_nm * omega;
      return shaft_w / truth::detail::true_hybrid_motor_dc_w(car, shaft_w, omega);
    };
    EXPECT_GT(efficiency(1.0), 0.88) << car.car.name;  // motor and inverter together, as traction drives are
    EXPECT_LT(efficiency(1.0), 0.94) << car.car.name;
    EXPECT_GT(efficiency(0.5), efficiency(1.0)) << car.car.name;
  }
}

// The lab test's CO2 corrected to no charge change (the generator's own slope, from a second start
// charge) is what sizing the motor's losses kept: the old motor's (120 W idle, 3500 W copper, 500 W
// iron) within 0.1 % (build/hybrid_base_terms --lab 0.08).
TEST(TruthHybridCar, SizingItsMotorKeptItsLabTestsCorrectedCo2) {
  const auto corrected_g = [](const truth::TrueHybridCar& car) {
    const Trip route = truth::lab_route();
    truth::TrueHybridCar other = car;
    other.start_soc += 0.05;
    const truth::TrueHybridSignals a = truth::drive_hybrid(car, route, {});
    const truth::TrueHybridSignals b = truth::drive_hybrid(other, route, {});
    const double slope_g_per_j = (sum(b.co2_gps) - sum(a.co2_gps)) / (sum(b.terminal_w) - sum(a.terminal_w));
    return sum(a.co2_gps) - slope_g_per_j * sum(a.terminal_w);
  };
  for (const truth::TrueHybridCar& car : {truth::prius_like(), truth::p2_like()}) {
    truth::TrueHybridCar old = car;
    old.motor_idle_loss_w = 120, old.motor_copper_loss_w = 3500, old.motor_iron_loss_w = 500;
    EXPECT_NEAR(corrected_g(car), corrected_g(old), 1e-3 * corrected_g(old)) << car.car.name;
  }
}

TEST(TruthHybridCar, TheLabsBagsAreItsMeasuredCo2PerPhase) {
  const Trip lab = truth::hybrid_lab_test(truth::prius_like(), truth::kLabSeed);
  const std::vector<Bag> bags = truth::hybrid_lab_bags(lab);
  ASSERT_EQ(bags.size(), 8u);
  double g = 0.0, km = 0.0;
  for (const Bag& bag : bags) {
    EXPECT_LT(bag.start_s, bag.end_s);
    EXPECT_GT(bag.co2_gkm, 0.0) << bag.phase;
    const double bag_km = [&] {
      double d = 0.0;
      for (std::size_t k = 0; k < lab.size(); ++k)
        if (lab.time_s[k] >= bag.start_s && lab.time_s[k] < bag.end_s) d += lab.speed_kmh[k] / 3600.0;
      return d;
    }();
    g += bag.co2_gkm * bag_km, km += bag_km;
  }
  EXPECT_NEAR(g, sum(lab.co2_gps), 1e-6 * g) << "the bags cover the test";
  EXPECT_NEAR(km, distance_km(lab), 1e-9 * km);
}

}  // namespace
}  // namespace lab2road
