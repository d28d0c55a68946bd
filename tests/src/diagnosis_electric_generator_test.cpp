// The electric generator (diagnosis_electric_generator.hpp) behaves as an electric car does, on its own
// physics: what each hidden effect does follows from its meaning, and the battery's flows close.
#include "diagnosis_electric_generator.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace lab2road {
namespace {

namespace truth = test::truth;

double energy_kwh(const truth::TrueElectricSignals& s) {
  return std::accumulate(s.terminal_w.begin(), s.terminal_w.end(), 0.0) / 3.6e6;  // 1-s samples
}

const Trip& winter_city_route() {
  static const Trip route = [] {
    std::mt19937 hills(truth::kRoadSeed);
    return truth::detail::build_route(truth::winter_plans()[0], hills);  // −10 °C
  }();
  return route;
}

TEST(TruthElectricCar, MeasuresPowerAsVoltageTimesCurrent) {
  const truth::TrueElectricCar car = truth::bolt_like();
  const truth::TrueElectricSignals s = truth::drive_electric(car, winter_city_route(), {});
  for (std::size_t k = 0; k < s.terminal_w.size(); k += 97) {
    EXPECT_NEAR(s.voltage_v[k] * s.current_a[k], s.terminal_w[k], 1e-6 * (1.0 + std::abs(s.terminal_w[k]))) << k;
    EXPECT_GT(s.voltage_v[k], car.ocv_empty_v - 100.0);
  }
  // A city trip at −10 °C with the heater on: 150–400 Wh/km is what such cars use in the cold.
  const double km = 12.0 + 3.1;  // the UDDS and the WLTC's low phase
  EXPECT_GT(1000.0 * energy_kwh(s) / km, 150.0);
  EXPECT_LT(1000.0 * energy_kwh(s) / km, 400.0);
}

TEST(TruthElectricCar, ColdCellsRecuperateLessAndTheHeaterDrawsOnlyInTheCold) {
  const truth::TrueElectricCar car = truth::bolt_like();
  const truth::TrueElectricSignals plain = truth::drive_electric(car, winter_city_route(), {});
  const truth::TrueElectricSignals cold = truth::drive_electric(car, winter_city_route(), {"battery_cold", 1.0});
  const truth::TrueElectricSignals heated = truth::drive_electric(car, winter_city_route(), {"cabin_heating", 0.5});
  double plain_regen = 0.0, cold_regen = 0.0;
  for (std::size_t k = 0; k < plain.terminal_w.size(); ++k) {
    plain_regen += std::min(0.0, plain.terminal_w[k]);
    cold_regen += std::min(0.0, cold.terminal_w[k]);
    EXPECT_NEAR(heated.heater_w[k], 1.5 * plain.heater_w[k], 1e-9 * plain.heater_w[k]);
  }
  EXPECT_LT(plain_regen, 0.0) << "braking recharges the battery";
  EXPECT_GT(cold_regen, 0.5 * plain_regen) << "less recuperated into cold cells";
  EXPECT_GT(energy_kwh(cold), energy_kwh(plain));
  EXPECT_GT(energy_kwh(heated), energy_kwh(plain));
  Trip mild = winter_city_route();
  for (double& c : mild.ambient_temp_c) c = 18.0;
  const truth::TrueElectricSignals warm = truth::drive_electric(car, mild, {"cabin_heating", 0.5});
  for (const double w : warm.heater_w) EXPECT_EQ(w, 0.0);
}

TEST(TruthElectricCar, AnExtraLoadAddsItsPowerAtEverySample) {
  const truth::TrueElectricCar car = truth::model3_like();
  const truth::TrueElectricSignals plain = truth::drive_electric(car, winter_city_route(), {});
  const truth::TrueElectricSignals loaded =
      truth::drive_electric(car, winter_city_route(), {"auxiliary_load_constant", 1.0});
  // 1 kW through the DC/DC (92 %), a little more where the cells' loss grows.
  const double extra_kwh = energy_kwh(loaded) - energy_kwh(plain);
  const double hours = static_cast<double>(plain.terminal_w.size()) / 3600.0;
  EXPECT_NEAR(extra_kwh / hours, 1.0 / car.dcdc_efficiency, 0.05);
}

// The drive's losses are a traction drive's at every size: its copper loss at peak torque grows with the
// rated power (a drive at its peak torque carries its rated current), so the corner point (peak torque at
// base speed) is about 90 % efficient and 40 % of the torque there near the map's 94–97 % peak, on the
// 149 kW car as on the 293 kW one. A fixed copper loss gave the larger drive a 98 % corner point.
TEST(TruthElectricCar, TheDrivesEfficiencyIsATractionDrivesAtEverySize) {
  for (const truth::TrueElectricCar& car : {truth::bolt_like(), truth::model3_like()}) {
    const double omega = car.base_speed_radps;
    const auto efficiency = [&](double torque_share) {
      const double shaft_w = torque_share * car.peak_torque_nm * omega;
      return shaft_w / truth::detail::true_motor_dc_w(car, shaft_w, omega);
    };
    EXPECT_GT(efficiency(1.0), 0.88) << car.name;
    EXPECT_LT(efficiency(1.0), 0.94) << car.name;
    EXPECT_GT(efficiency(0.4), 0.94) << car.name;
    EXPECT_LT(efficiency(0.4), 0.97) << car.name;
    EXPECT_GT(efficiency(0.4), efficiency(1.0)) << car.name;
  }
}

}  // namespace
}  // namespace lab2road
