// Grade and height along an edge from its lane shape with heights (SUMO's 3D shapes).
#include "network_geometry.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/input_error.hpp"
#include "plugin_test_support.hpp"

namespace lab2road {
namespace {

// 100 m up 4 m, then 100 m down 6 m: a crest, whose end-to-end mean grade (-1 %) is neither slope.
const std::vector<ShapePoint> kCrest{{0, 0, 10}, {60, 80, 14}, {60, 180, 8}};

TEST(NetworkGeometry, HeightAndGradeFollowTheShapeOverACrest) {
  const EdgeGeometry edge = edge_geometry(kCrest, 200.0);
  EXPECT_NEAR(edge.length_m, 200.0, 1e-9);
  EXPECT_NEAR(edge.grade_pct, -1.0, 1e-9);
  EXPECT_NEAR(edge.height_m(0.0), 10.0, 1e-9);
  EXPECT_NEAR(edge.height_m(50.0), 12.0, 1e-9);
  EXPECT_NEAR(edge.height_m(100.0), 14.0, 1e-9) << "the crest";
  EXPECT_NEAR(edge.height_m(150.0), 11.0, 1e-9);
  EXPECT_NEAR(edge.height_m(250.0), 8.0, 1e-9) << "past the end: the end's height";
  EXPECT_NEAR(edge.local_grade_pct(30.0), 4.0, 1e-9);
  EXPECT_NEAR(edge.local_grade_pct(170.0), -6.0, 1e-9);
  EXPECT_NEAR(edge.mean_grade_pct(40.0, 60.0), 4.0, 1e-9);
  EXPECT_NEAR(edge.mean_grade_pct(90.0, 110.0), (13.4 - 13.6) / 20.0 * 100.0, 1e-9) << "across the crest";
}

TEST(NetworkGeometry, TheClimbOverAnEdgeIsItsHeightDifferenceWhateverTheSteps) {
  // Potential energy: the sum of grade × distance over the steps is z_end − z_start, as with the
  // end-to-end mean, for any step length and a start anywhere on the edge.
  const EdgeGeometry edge = edge_geometry(kCrest, 200.0);
  for (const double step_m : {0.7, 3.0, 13.9, 33.3}) {
    double climb_m = 0.0, up_m = 0.0, position_m = 0.0;
    while (position_m < edge.lane_length_m) {
      const double next_m = position_m + step_m;
      const double grade = edge.mean_grade_pct(position_m, next_m) / 100.0;
      const double ds_m = std::min(next_m, 200.0) - position_m;
      climb_m += grade * ds_m;
      up_m += std::max(0.0, grade * ds_m);
      position_m = next_m;
    }
    EXPECT_NEAR(climb_m, 8.0 - 10.0, 1e-9) << "step " << step_m << " m";
    // The crest is seen: 4 m up (the mean grade would give none), less what a step spanning it hides.
    EXPECT_GT(up_m, 4.0 - 0.06 * step_m) << "step " << step_m << " m";
    EXPECT_LE(up_m, 4.0 + 1e-9) << "step " << step_m << " m";
  }
}

TEST(NetworkGeometry, PositionsScaleFromSumosLaneLengthOntoTheShape) {
  // A lane whose length SUMO holds as 400 m (a length given in the network) on a 200 m shape.
  const EdgeGeometry edge = edge_geometry(kCrest, 400.0);
  EXPECT_NEAR(edge.height_m(200.0), 14.0, 1e-9);
  EXPECT_NEAR(edge.height_m(400.0), 8.0, 1e-9);
}

TEST(NetworkGeometry, PastTheLanesEndTheGradeIsNoneSoTheClimbIsNotCountedTwice) {
  const EdgeGeometry edge = edge_geometry(kCrest, 200.0);
  EXPECT_EQ(edge.mean_grade_pct(210.0, 220.0), 0.0);
  EXPECT_NEAR(edge.mean_grade_pct(150.0, 150.0), -6.0, 1e-9) << "standing: the grade where it stands";
}

TEST(NetworkGeometry, AFlatShapeHasNoProfileAndGradeZero) {
  const EdgeGeometry edge = edge_geometry({{0, 0, 5}, {100, 0, 5}, {200, 0, 5}}, 200.0);
  EXPECT_TRUE(edge.profile_s_m.empty());
  EXPECT_EQ(edge.mean_grade_pct(10.0, 20.0), 0.0);
  EXPECT_NEAR(edge.height_m(120.0), 5.0, 1e-12);
}

TEST(NetworkGeometry, ReadsTheNetworkFileGzippedOrNot) {
  const auto dir = std::filesystem::temp_directory_path() / "lab2road_network_geometry_test";
  std::filesystem::create_directories(dir);
  const std::string net = R"(<net version="1.9"><edge id=":j_0" function="internal"><lane id=":j_0_0" length="5"
      shape="0,0,0 5,0,0"/></edge><edge id="e" from="a" to="b"><lane id="e_0" index="0" length="200"
      shape="0.00,0.00,10.00 60.00,80.00,14.00 60.00,180.00,8.00"/></edge></net>)";
  std::ofstream(dir / "crest.net.xml") << net;
  const NetworkGeometry plain(dir / "crest.net.xml");
  EXPECT_EQ(plain.size(), 1u) << "junction-internal edges left out";
  EXPECT_NEAR(plain.edge("e").height_m(100.0), 14.0, 1e-9);
  EXPECT_EQ(plain.edges_with_heights(), 1u);
  EXPECT_EQ(plain.edge("nope").grade_pct, 0.0);
  EXPECT_THROW(NetworkGeometry(dir / "missing.net.xml"), InputError);

  gzFile out = gzopen((dir / "crest.net.xml.gz").c_str(), "wb");
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(gzwrite(out, net.data(), static_cast<unsigned>(net.size())), static_cast<int>(net.size()));
  gzclose(out);
  const NetworkGeometry gzipped(dir / "crest.net.xml.gz");
  EXPECT_EQ(gzipped.size(), 1u);
  EXPECT_NEAR(gzipped.edge("e").height_m(150.0), 11.0, 1e-9);
}

// Rules and geometry against a small three-edge network (plugin_test_support.hpp).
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
