#include "ecms.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

// At the target the price is s; below it electricity is dearer, above cheaper, and never negative.
TEST(Ecms, PenaltyPricesElectricityByTheCharge) {
  const EcmsParams ecms;
  EXPECT_DOUBLE_EQ(equivalence_at_soc(ecms, ecms.target_soc), ecms.equivalence_factor);
  double previous = 1e9;
  for (double soc = 0.3; soc <= 0.9; soc += 0.05) {
    const double s = equivalence_at_soc(ecms, soc);
    EXPECT_LE(s, previous + 1e-12) << soc;
    EXPECT_GE(s, 0.0) << soc;
    previous = s;
  }
  EXPECT_GT(equivalence_at_soc(ecms, ecms.target_soc - ecms.half_window), 1.9 * ecms.equivalence_factor);
  EXPECT_LT(equivalence_at_soc(ecms, ecms.target_soc + ecms.half_window), 0.1 * ecms.equivalence_factor);
}

TEST(Ecms, ChargingLowersTheEquivalentFuel) {
  EXPECT_LT(equivalent_fuel_w(20000.0, -5000.0, 2.6), 20000.0);
  EXPECT_GT(equivalent_fuel_w(0.0, 5000.0, 2.6), 5000.0);
}

}  // namespace
}  // namespace lab2road
