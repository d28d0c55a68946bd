// Where the program finds what it ships beside itself: the data (cycles, measured trips), the plotting
// scripts and the SUMO controller modules. Never a build-time absolute path, so that a build tree, an
// installed prefix and a relocated copy all work: an environment override, else beside the executable
// in the build tree, else the install layout (<prefix>/bin/lab2road -> <prefix>/share/lab2road/...,
// <prefix>/lib/lab2road/).
#pragma once

#include <filesystem>
#include <vector>

namespace lab2road::cli {

enum class InstallDir {
  data,     // $LAB2ROAD_DATA_DIR; holds cycles/
  scripts,  // $LAB2ROAD_SCRIPTS_DIR; holds plot_validation.py
  modules,  // $LAB2ROAD_MODULE_DIR; holds liblab2road_sumo.so
};

// The environment variable that overrides `kind`.
const char* install_dir_variable(InstallDir kind);

// The places looked at after the override, in order: the build tree's, then the install layout's.
std::vector<std::filesystem::path> install_dir_candidates(InstallDir kind, const std::filesystem::path& exe_dir);

// The lookup itself, pure for the tests: a non-empty `override_dir` as given; else the first candidate
// holding the kind's marker file; else the install layout's place (so that a message names where the
// files were expected).
std::filesystem::path find_install_dir(InstallDir kind, const char* override_dir, const std::filesystem::path& exe_dir);

// The running executable's directory (/proc/self/exe).
std::filesystem::path executable_dir();

// find_install_dir with the environment and the running executable.
std::filesystem::path install_dir(InstallDir kind);

// The cycle CSVs: $LAB2ROAD_CYCLES_DIR, else install_dir(data) / "cycles".
std::filesystem::path cycles_dir();

}  // namespace lab2road::cli
