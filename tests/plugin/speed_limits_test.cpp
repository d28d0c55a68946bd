// --speed-limit resolved against a network's edges: every spec takes effect or is an error.
#include "speed_limits.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "io/input_error.hpp"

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

}  // namespace
}  // namespace lab2road
