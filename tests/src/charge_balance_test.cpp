#include "charge_balance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "generic_calibration.hpp"
#include "io/vehicle_json.hpp"
#include "test_vehicles.hpp"

namespace lab2road {
namespace {

VehicleParams prius() {
  return generic_calibration(parse_vehicle_spec(
                                 R"({"id": "prius", "powertrain": "hybrid", "fuel": "gasoline",
                     "engine": {"capacity_cc": 1798, "rated_power_kw": 72, "rated_speed_rpm": 5200},
                     "transmission": {"type": "cvt", "final_drive": 3.22},
                     "vehicle": {"test_mass_kg": 1587.6, "f0_n": 113.83, "f1_n_per_kmh": 0.43859,
                                 "f2_n_per_kmh2": 0.025889},
                     "motor": {"rated_power_kw": 53}, "battery": {"capacity_kwh": 1.3}})",
                                 "prius.json")
                                 .spec)
      .params;
}

// The point of the correction: the same car started at two charges 10 points apart burns differently
// (one draws on its battery, the other fills it), and the corrected figures agree far better than the
// raw ones; a trip that drew on the battery is corrected upward.
TEST(ChargeBalance, CorrectedCo2DoesNotDependOnTheStartCharge) {
  const VehicleParams base = prius();
  const TestProcedure procedure = test::cycle("udds");
  double raw[2], corrected[2];
  for (int i = 0; i < 2; ++i) {
    VehicleParams p = base;
    p.hybrid.initial_soc = i == 0 ? 0.5 : 0.7;
    const ProcedureResult result = simulate_procedure(p, procedure, {});
    const ChargeBalance b = charge_balance(p, procedure, {}, result);
    raw[i] = b.raw_co2_gkm;
    corrected[i] = b.corrected_co2_gkm;
    EXPECT_LT(b.k_co2_g_per_wh, 0.0);
    if (b.cells_wh > 0.0) {
      EXPECT_GT(b.corrected_co2_gkm, b.raw_co2_gkm);
    } else {
      EXPECT_LT(b.corrected_co2_gkm, b.raw_co2_gkm);
    }
    EXPECT_EQ(b.correction_required, b.net_energy_change > kNetEnergyChangeThreshold);
  }
  EXPECT_GT(std::abs(raw[0] - raw[1]), 0.03 * raw[0]);
  EXPECT_LT(std::abs(corrected[0] - corrected[1]), 0.25 * std::abs(raw[0] - raw[1]));
}

}  // namespace
}  // namespace lab2road
