// The lookup of the data, scripts and module directories (plugin/cli/install_paths.cpp): override, then
// the build tree, then the install layout, each taken only when it holds its marker file.
#include "cli/install_paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace lab2road::cli {
namespace {

namespace fs = std::filesystem;

class InstallPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() / ("lab2road_install_paths_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(root_);
    fs::create_directories(root_);
    root_ = fs::canonical(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // An empty file (its directories created).
  fs::path touch(const fs::path& relative) const {
    const fs::path path = root_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path).put('\n');
    return path;
  }
  // A source tree built in src/build (the executable there, the modules beside it) ...
  fs::path make_build_tree() const {
    touch("src/data/cycles/wltc_class3b.csv");
    touch("src/scripts/plot_validation.py");
    touch("src/build/liblab2road_sumo.so");
    return root_ / "src" / "build";
  }
  // ... and an installed prefix, <prefix>/bin/lab2road.
  fs::path make_install_tree() const {
    touch("prefix/share/lab2road/data/cycles/wltc_class3b.csv");
    touch("prefix/share/lab2road/scripts/plot_validation.py");
    touch("prefix/lib/lab2road/liblab2road_sumo.so");
    fs::create_directories(root_ / "prefix" / "bin");
    return root_ / "prefix" / "bin";
  }

  fs::path root_;
};

TEST_F(InstallPaths, TheOverrideWinsOverEverythingElse) {
  const fs::path exe_dir = make_build_tree();
  for (const InstallDir kind : {InstallDir::data, InstallDir::scripts, InstallDir::modules}) {
    EXPECT_EQ(find_install_dir(kind, "/elsewhere/dir", exe_dir), fs::path("/elsewhere/dir"))
        << install_dir_variable(kind);
  }
}

TEST_F(InstallPaths, AnEmptyOverrideIsNone) {
  const fs::path exe_dir = make_build_tree();
  EXPECT_EQ(find_install_dir(InstallDir::data, "", exe_dir), root_ / "src" / "data");
}

TEST_F(InstallPaths, TheBuildTreeIsFoundBesideTheExecutable) {
  const fs::path exe_dir = make_build_tree();
  EXPECT_EQ(find_install_dir(InstallDir::data, nullptr, exe_dir), root_ / "src" / "data");
  EXPECT_EQ(find_install_dir(InstallDir::scripts, nullptr, exe_dir), root_ / "src" / "scripts");
  EXPECT_EQ(find_install_dir(InstallDir::modules, nullptr, exe_dir), exe_dir);
  // A build directory one level deeper (build/release/lab2road).
  fs::create_directories(exe_dir / "release");
  EXPECT_EQ(find_install_dir(InstallDir::data, nullptr, exe_dir / "release"), root_ / "src" / "data");
}

TEST_F(InstallPaths, TheInstallLayoutIsFoundFromBin) {
  const fs::path exe_dir = make_install_tree();
  EXPECT_EQ(find_install_dir(InstallDir::data, nullptr, exe_dir), root_ / "prefix" / "share" / "lab2road" / "data");
  EXPECT_EQ(find_install_dir(InstallDir::scripts, nullptr, exe_dir),
            root_ / "prefix" / "share" / "lab2road" / "scripts");
  EXPECT_EQ(find_install_dir(InstallDir::modules, nullptr, exe_dir), root_ / "prefix" / "lib" / "lab2road");
}

TEST_F(InstallPaths, TheBuildTreeComesBeforeTheInstallLayout) {
  // An install into the build tree's own prefix: bin/ beside data/ of the sources.
  touch("src/data/cycles/wltc_class3b.csv");
  touch("src/share/lab2road/data/cycles/wltc_class3b.csv");
  fs::create_directories(root_ / "src" / "bin");
  EXPECT_EQ(find_install_dir(InstallDir::data, nullptr, root_ / "src" / "bin"), root_ / "src" / "data");
}

TEST_F(InstallPaths, ADirectoryWithoutItsMarkerIsNotTaken) {
  // data/ without cycles/, scripts/ without the plotting script: the install layout's are taken.
  fs::create_directories(root_ / "prefix" / "data");
  fs::create_directories(root_ / "prefix" / "scripts");
  const fs::path exe_dir = make_install_tree();
  EXPECT_EQ(find_install_dir(InstallDir::data, nullptr, exe_dir), root_ / "prefix" / "share" / "lab2road" / "data");
  EXPECT_EQ(find_install_dir(InstallDir::scripts, nullptr, exe_dir),
            root_ / "prefix" / "share" / "lab2road" / "scripts");
}

TEST_F(InstallPaths, NothingFoundNamesTheInstallLayout) {
  // So that the message of a missing cycle or script says where it was expected.
  fs::create_directories(root_ / "bin");
  EXPECT_EQ(find_install_dir(InstallDir::data, nullptr, root_ / "bin"), root_ / "share" / "lab2road" / "data");
  EXPECT_EQ(find_install_dir(InstallDir::modules, nullptr, root_ / "bin"), root_ / "lib" / "lab2road");
}

TEST_F(InstallPaths, TheRealBuildTreeHoldsTheCycles) {
  // This test's executable is build/tests/...: the sources' data/ is two levels up.
  ::unsetenv("LAB2ROAD_DATA_DIR");
  ::unsetenv("LAB2ROAD_CYCLES_DIR");
  EXPECT_TRUE(fs::exists(install_dir(InstallDir::data) / "cycles" / "wltc_class3b.csv"))
      << install_dir(InstallDir::data);
  EXPECT_EQ(cycles_dir(), install_dir(InstallDir::data) / "cycles");
}

TEST_F(InstallPaths, TheEnvironmentOverridesTheCyclesAndTheData) {
  ::setenv("LAB2ROAD_DATA_DIR", (root_ / "mydata").c_str(), 1);
  EXPECT_EQ(install_dir(InstallDir::data), root_ / "mydata");
  EXPECT_EQ(cycles_dir(), root_ / "mydata" / "cycles");
  ::setenv("LAB2ROAD_CYCLES_DIR", (root_ / "mycycles").c_str(), 1);
  EXPECT_EQ(cycles_dir(), root_ / "mycycles");
  ::unsetenv("LAB2ROAD_CYCLES_DIR");
  ::unsetenv("LAB2ROAD_DATA_DIR");
}

}  // namespace
}  // namespace lab2road::cli
