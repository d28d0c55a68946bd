// The network's edge geometry: length in plan along the lane's shape, the start height and the mean
// grade, from a network written here (pure reading, no SUMO).
#include "network_geometry.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "plugin_test_support.hpp"

namespace lab2road {
namespace {

TEST(NetworkGeometry, LengthHeightAndGradeOfEachEdge) {
  const auto net = test::write_text(test::fresh_test_dir() / "three.net.xml", test::three_edge_network());
  const NetworkGeometry geometry(net);
  EXPECT_EQ(geometry.size(), 3u);  // the internal edge is not a road of its own
  const EdgeGeometry& up = geometry.edge("up");
  EXPECT_NEAR(up.length_m, 100.0, 1e-9);  // in plan, not along the slope (100.12 m)
  EXPECT_NEAR(up.start_z_m, 0.0, 1e-9);
  EXPECT_NEAR(up.grade_pct, 5.0, 1e-9);
  const EdgeGeometry& bend = geometry.edge("bend");
  EXPECT_NEAR(bend.length_m, 70.0, 1e-9);  // both pieces of the shape
  EXPECT_NEAR(bend.grade_pct, 0.0, 1e-12);
  EXPECT_NEAR(bend.start_z_m, 5.0, 1e-9);
  EXPECT_NEAR(geometry.edge("down").grade_pct, -20.0, 1e-9);
}

TEST(NetworkGeometry, AnEdgeTheNetworkDoesNotHaveIsFlatAtZero) {
  const auto net = test::write_text(test::fresh_test_dir() / "three.net.xml", test::three_edge_network());
  const NetworkGeometry geometry(net);
  for (const char* id : {":j_0", "nowhere"}) {
    EXPECT_EQ(geometry.edge(id).grade_pct, 0.0) << id;
    EXPECT_EQ(geometry.edge(id).start_z_m, 0.0) << id;
  }
}

TEST(NetworkGeometry, AnUnreadableNetworkNamesTheFile) {
  const auto missing = test::fresh_test_dir() / "missing.net.xml";
  try {
    NetworkGeometry geometry(missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.net.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lab2road
