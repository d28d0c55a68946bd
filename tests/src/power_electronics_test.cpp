#include "power_electronics.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

TEST(PowerElectronics, TheInverterLosesBothWaysAndItsInverseUndoesIt) {
  const PowerElectronicsParams electronics;
  for (const double ac_w : {-60000.0, -100.0, 0.0, 100.0, 60000.0}) {
    const double dc_w = inverter_dc_w(electronics, ac_w);
    EXPECT_GE(dc_w, ac_w);  // motoring it takes more, generating it gives less
    EXPECT_NEAR(inverter_ac_w(electronics, dc_w), ac_w, 1e-9 * (1.0 + std::abs(ac_w)));
  }
  EXPECT_NEAR(inverter_dc_w(electronics, 10000.0) - 10000.0, 10000.0 * (1.0 / electronics.inverter_efficiency - 1.0),
              1e-9);
}

TEST(PowerElectronics, TheDcDcTakesMoreThanTheLoad) {
  const PowerElectronicsParams electronics;
  EXPECT_GT(dcdc_input_w(electronics, 300.0), 300.0);
  EXPECT_NEAR(dcdc_input_w(electronics, 300.0) * electronics.dcdc_efficiency, 300.0, 1e-9);
  EXPECT_EQ(dcdc_input_w(electronics, 0.0), 0.0);
}

}  // namespace
}  // namespace lab2road
