// The files of a SUMO configuration, read in every form SUMO reads.
#include "sumo_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lab2road {
namespace {

std::filesystem::path write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "lab2road_sumo_config_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(SumoConfig, BothRootElementsAndAnyDepth) {
  for (const char* root : {"configuration", "sumoConfiguration"}) {
    const auto cfg = write_config(std::string(root) + ".sumocfg",
                                  std::string("<") + root +
                                      "><input><net-file value=\"a.net.xml.gz\"/><route-files value=\"r1.rou.xml, "
                                      "sub/r 2.rou.xml\"/></input><additional-files value=\"x.add.xml\"/></" +
                                      root + ">");
    const ScenarioFiles files = read_scenario_files(cfg);
    ASSERT_EQ(files.net_files.size(), 1u) << root;
    EXPECT_EQ(files.net_files[0], cfg.parent_path() / "a.net.xml.gz") << root;
    ASSERT_EQ(files.route_files.size(), 2u) << root;
    EXPECT_EQ(files.route_files[1], cfg.parent_path() / "sub/r 2.rou.xml") << "a space inside a name is kept";
    ASSERT_EQ(files.additional_files.size(), 1u) << "an option outside <input>, as SUMO takes it";
  }
}

TEST(SumoConfig, SynonymsTheShortValueAttributeAndText) {
  const auto cfg = write_config("synonyms.sumocfg",
                                "<configuration><input><net v=\"/abs/n.net.xml\"/><r>a.rou.xml,b.rou.xml</r>"
                                "<additional value=\"c.add.xml\"/></input></configuration>");
  const ScenarioFiles files = read_scenario_files(cfg);
  ASSERT_EQ(files.net_files.size(), 1u);
  EXPECT_EQ(files.net_files[0], "/abs/n.net.xml") << "absolute names stay";
  EXPECT_EQ(files.route_files.size(), 2u);
  EXPECT_EQ(files.additional_files.size(), 1u);
  const auto all = fleet_type_files(files);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].filename(), "c.add.xml") << "additional files first, as SUMO loads them";
  EXPECT_TRUE(all[0].is_absolute());
}

TEST(SumoConfig, AnUnreadableConfigurationNamesNoFiles) {
  EXPECT_TRUE(read_scenario_files(write_config("broken.sumocfg", "<configuration><input>")).net_files.empty());
  EXPECT_TRUE(read_scenario_files("/nonexistent/x.sumocfg").route_files.empty());
}

}  // namespace
}  // namespace lab2road
