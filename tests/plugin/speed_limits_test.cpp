// --speed-limit rules resolved against a network written here: by edge, by type, on all edges; a
// malformed rule and one the network cannot take are refused, naming what is wrong.
#include "speed_limits.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "io/input_error.hpp"
#include "plugin_test_support.hpp"

namespace lab2road {
namespace {

std::map<std::string, double> by_edge(const std::vector<EdgeSpeedLimit>& limits) {
  std::map<std::string, double> out;
  for (const EdgeSpeedLimit& l : limits) out[l.edge] = l.speed_mps;
  return out;
}

TEST(SpeedLimits, EdgeTypeAndAllRulesResolveToEdgesInMetresPerSecond) {
  const auto net = test::write_text(test::fresh_test_dir() / "three.net.xml", test::three_edge_network());
  const auto edge = by_edge(resolve_speed_limits(net, {"edge:up=36"}));
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_NEAR(edge.at("up"), 10.0, 1e-12);  // 36 km/h
  const auto type = by_edge(resolve_speed_limits(net, {"type:street=54"}));
  EXPECT_EQ(type.size(), 2u);  // up and bend, not the ramp
  EXPECT_NEAR(type.at("bend"), 15.0, 1e-12);
  const auto all = by_edge(resolve_speed_limits(net, {"all=18"}));
  EXPECT_EQ(all.size(), 3u);  // not the junction-internal edge
  EXPECT_EQ(all.count(":j_0"), 0u);
  for (const auto& [id, speed_mps] : all) EXPECT_NEAR(speed_mps, 5.0, 1e-12) << id;
}

TEST(SpeedLimits, AMalformedRuleOrSpeedIsAnInvalidArgument) {
  const auto net = test::write_text(test::fresh_test_dir() / "three.net.xml", test::three_edge_network());
  for (const char* spec : {"up=36", "edge:up", "edge:up=fast", "all=0", "all=301", "lane:up_0=30"}) {
    EXPECT_THROW(resolve_speed_limits(net, {spec}), std::invalid_argument) << spec;
  }
}

TEST(SpeedLimits, AnEdgeOrTypeTheNetworkDoesNotHaveNamesTheNetworkAndTheRule) {
  const auto net = test::write_text(test::fresh_test_dir() / "three.net.xml", test::three_edge_network());
  for (const char* spec : {"edge:nowhere=30", "type:motorway=30"}) {
    try {
      resolve_speed_limits(net, {spec});
      FAIL() << spec << ": expected an InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("three.net.xml"), std::string::npos) << what;
      EXPECT_NE(what.find(spec), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace lab2road
