// Small files the plugin's unit tests write: a SUMO network with known edges, in a fresh directory.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace lab2road::test {

// A fresh directory under the system's temporary one, named after the running test.
inline std::filesystem::path fresh_test_dir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lab2road_plugin_tests" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// Three edges: "up" climbs 5 m over 100 m in plan (5 %), "bend" is flat at 5 m over two straight
// pieces of 30 and 40 m, "down" falls 10 m over 50 m (−20 %) and has type "ramp"; one junction-internal
// edge (":j_0") that the geometry skips.
inline std::string three_edge_network() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
  <edge id=":j_0" function="internal"><lane id=":j_0_0" index="0" speed="13.9" length="5" shape="100,0,5 105,0,5"/></edge>
  <edge id="up" from="a" to="b" type="street"><lane id="up_0" index="0" speed="13.9" length="100.1" shape="0,0,0 100,0,5"/></edge>
  <edge id="bend" from="b" to="c" type="street"><lane id="bend_0" index="0" speed="13.9" length="70" shape="100,0,5 130,0,5 130,40,5"/></edge>
  <edge id="down" from="c" to="d" type="ramp"><lane id="down_0" index="0" speed="13.9" length="51" shape="130,40,5 130,90,-5"/></edge>
</net>
)";
}

}  // namespace lab2road::test
