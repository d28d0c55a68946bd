// A hybrid's 12 V consumers from its DC/DC converter (src/calibration/hybrid_electrics.cpp): a true
// car whose converter charges the service battery in bursts, as the CO2MPAS demo's does, recovered; the
// refusals, with the generic load kept.
#include "calibration/hybrid_electrics.hpp"

#include <gtest/gtest.h>

#include <string>

#include "calibration/hybrid_support.hpp"

namespace lab2road {
namespace {

using namespace test;

constexpr double kVoltage_v = 14.0;

// The 12 V side of a true car: consumers of `load_w`, a service battery of 60 Ah that the converter
// charges at 100 A from 70 % to 80 % of its charge and leaves to discharge otherwise (the demo's bursts:
// 0 or about −100 A), starting at 75 %. The trip format's signs: the converter delivering negative, the
// battery discharging positive.
void add_low_voltage_side(Trip& trip, double load_w) {
  const double load_a = load_w / kVoltage_v, capacity_as = 60.0 * 3600.0;
  double charge = 0.75;
  bool charging = false;
  trip.dcdc_current_a.assign(trip.size(), 0.0);
  trip.battery_current_a.assign(trip.size(), 0.0);
  for (std::size_t i = 0; i < trip.size(); ++i) {
    if (charge < 0.70) charging = true;
    if (charge > 0.80) charging = false;
    trip.dcdc_current_a[i] = charging ? -100.0 : 0.0;
    trip.battery_current_a[i] = load_a + trip.dcdc_current_a[i];
    charge -= trip.battery_current_a[i] * 1.0 / capacity_as;  // the WLTC at 1 Hz
  }
}

TEST(LowVoltageCurrents, AreTheConsumersLessTheServiceBatterysStoredCharge) {
  Trip trip = wltc_without_phases();
  add_low_voltage_side(trip, 380.0);
  const calibration::LowVoltageCurrents c = calibration::low_voltage_currents({&trip});
  EXPECT_EQ(c.samples, trip.size());
  EXPECT_NEAR(c.load_mean_a() * kVoltage_v, 380.0, 1e-9);
  // The converter's current alone is not the load: the battery ends with more charge than it started.
  EXPECT_GT(-c.dcdc_mean_a * kVoltage_v, 380.0 * 1.02);
}

TEST(HybridElectricsFit, RecoversTheConsumersFromTheConverterAndTheServiceBattery) {
  const VehicleParams generic = demo_hybrid();
  Trip trip = measured_hybrid_wltc(generic);
  add_low_voltage_side(trip, 380.0);
  HybridFitContext fit(generic, {trip, {}});
  calibration::fit_hybrid_electrics(fit.ctx);
  ASSERT_NE(find_fit(fit.ctx.result, "electrics"), nullptr);
  ASSERT_TRUE(fit.ctx.result.values.electric_load_w);
  EXPECT_NEAR(*fit.ctx.result.values.electric_load_w, 380.0, 0.5);
  EXPECT_NEAR(fit.ctx.params.electrics.electric_load_w, 380.0, 0.5);
}

TEST(HybridElectricsFit, WithoutTheConverterCurrentTheGenericLoadIsKept) {
  const VehicleParams generic = demo_hybrid();
  HybridFitContext fit(generic, {measured_hybrid_wltc(generic), {}});
  calibration::fit_hybrid_electrics(fit.ctx);
  EXPECT_EQ(find_fit(fit.ctx.result, "electrics"), nullptr);
  const NotFitted* refusal = find_refusal(fit.ctx.result, "electrics");
  ASSERT_NE(refusal, nullptr);
  EXPECT_NE(refusal->reason.find("dcdc_current_a"), std::string::npos) << refusal->reason;
  EXPECT_FALSE(fit.ctx.result.values.electric_load_w);
  EXPECT_DOUBLE_EQ(fit.ctx.params.electrics.electric_load_w, generic.electrics.electric_load_w);
}

TEST(HybridElectricsFit, AConverterCountedTheOtherWayIsRefused) {
  const VehicleParams generic = demo_hybrid();
  Trip trip = measured_hybrid_wltc(generic);
  add_low_voltage_side(trip, 380.0);
  for (double& a : trip.dcdc_current_a) a = -a;  // delivering positive: the CO2MPAS sign misread
  for (double& a : trip.battery_current_a) a = -a;
  HybridFitContext fit(generic, {trip, {}});
  calibration::fit_hybrid_electrics(fit.ctx);
  const NotFitted* refusal = find_refusal(fit.ctx.result, "electrics");
  ASSERT_NE(refusal, nullptr);
  EXPECT_NE(refusal->reason.find("sign"), std::string::npos) << refusal->reason;
  EXPECT_DOUBLE_EQ(fit.ctx.params.electrics.electric_load_w, generic.electrics.electric_load_w);
}

}  // namespace
}  // namespace lab2road
