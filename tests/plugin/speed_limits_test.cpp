// --speed-limit resolved against a network's edges: every spec takes effect or is an error.
#include "speed_limits.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include <map>
#include "io/input_error.hpp"
#include "plugin_test_support.hpp"

namespace lab2road {
namespace {

const std::map<std::string, std::string> kEdges{{"a", "highway.primary"}, {"b", "highway.primary"}, {"c", ""}};

std::string error_of(const std::string& spec) {
  try {
    resolve_speed_limits(kEdges, "net.xml", {spec});
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

TEST(SpeedLimits, EachSpecSetsItsEdgesAndSaysHowMany) {
  std::vector<AppliedSpeedLimit> applied;
  const auto limits =
      resolve_speed_limits(kEdges, "net.xml", {"all=50", "type:highway.primary=30", "edge:c=20"}, &applied);
  ASSERT_EQ(limits.size(), 3u + 2u + 1u);
  ASSERT_EQ(applied.size(), 3u);
  EXPECT_EQ(applied[0].edges, 3u);
  EXPECT_EQ(applied[1].edges, 2u);
  EXPECT_EQ(applied[2].edges, 1u);
  EXPECT_DOUBLE_EQ(applied[1].speed_kmh, 30.0);
  EXPECT_NEAR(limits.back().speed_mps, 20.0 / 3.6, 1e-12);
}

TEST(SpeedLimits, AnUnknownEdgeOrTypeIsAnErrorNamingIt) {
  EXPECT_NE(error_of("edge:NO_SUCH_EDGE=30").find("edge 'NO_SUCH_EDGE': no such edge"), std::string::npos)
      << error_of("edge:NO_SUCH_EDGE=30");
  EXPECT_NE(error_of("type:highway.motorway=80").find("type 'highway.motorway'"), std::string::npos);
  EXPECT_NE(error_of("all=0").find("0 < KMH <= 300"), std::string::npos);
  EXPECT_NE(error_of("lane:a_0=30").find("expected edge:ID=KMH"), std::string::npos);
  EXPECT_THROW(resolve_speed_limits(std::map<std::string, std::string>{}, "empty", {"all=30"}), InputError)
      << "all= on a network without edges sets nothing";
}

// Rules and geometry against a small three-edge network (plugin_test_support.hpp).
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
