#include "accounting.hpp"

#include <gtest/gtest.h>

namespace lab2road {
namespace {

TEST(Accounting, EveryIncrementReachesEdgeTripAndNetwork) {
  Accounting accounting(60.0);
  TripRecord a, b;
  const std::size_t e1 = accounting.edge_index("e1"), e2 = accounting.edge_index("e2");
  accounting.add(e1, 10.0, {2.0, 0.6, 0.01, 1.0}, true, a);
  accounting.add(e2, 70.0, {3.0, 0.9, 0.02, 1.0}, false, a);
  accounting.add(e2, 75.0, {5.0, 1.6, 0.03, 1.0}, false, b);
  ASSERT_EQ(accounting.interval_count(), 2u);
  EXPECT_DOUBLE_EQ(accounting.edge(0, e1).co2_g, 2.0);
  EXPECT_DOUBLE_EQ(accounting.edge(0, e2).co2_g, 0.0);
  EXPECT_DOUBLE_EQ(accounting.edge(1, e2).co2_g, 8.0);
  EXPECT_DOUBLE_EQ(accounting.network(0).co2_g + accounting.network(1).co2_g, a.totals.co2_g + b.totals.co2_g);
  EXPECT_DOUBLE_EQ(a.cold_co2_g, 2.0);
  EXPECT_DOUBLE_EQ(b.totals.vehicle_s, 1.0);
}

// Electricity, signed: a recuperating step (negative) takes away from its edge, trip and interval
// alike, so the three still add up exactly.
TEST(Accounting, SignedElectricityReachesEdgeTripAndNetworkAlike) {
  Accounting accounting(60.0);
  TripRecord ev;
  const std::size_t up = accounting.edge_index("up"), down = accounting.edge_index("down");
  accounting.add(up, 10.0, {0.0, 0.0, 0.01, 1.0, 0.0, 12.5}, false, ev);
  accounting.add(down, 20.0, {0.0, 0.0, 0.01, 1.0, 0.0, -4.25}, false, ev);
  accounting.add(down, 70.0, {0.0, 0.0, 0.01, 1.0, 0.0, -1.0}, false, ev);
  EXPECT_DOUBLE_EQ(accounting.edge(0, up).electricity_wh, 12.5);
  EXPECT_DOUBLE_EQ(accounting.edge(0, down).electricity_wh + accounting.edge(1, down).electricity_wh, -5.25);
  const double network_wh = accounting.network(0).electricity_wh + accounting.network(1).electricity_wh;
  EXPECT_DOUBLE_EQ(network_wh, 7.25);
  EXPECT_DOUBLE_EQ(ev.totals.electricity_wh, network_wh);
  EXPECT_EQ(ev.totals.co2_g, 0.0);
}

TEST(Accounting, EdgeIdsAreInternedOnce) {
  Accounting accounting(300.0);
  EXPECT_EQ(accounting.edge_index("x"), accounting.edge_index("x"));
  EXPECT_NE(accounting.edge_index("x"), accounting.edge_index("y"));
  EXPECT_EQ(accounting.edge_ids().size(), 2u);
}

}  // namespace
}  // namespace lab2road
