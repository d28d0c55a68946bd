#include "install_paths.hpp"

#include <cstdlib>
#include <system_error>

// The install layout relative to the installed executable's directory, from the install() destinations
// in CMakeLists.txt (GNUInstallDirs); these defaults are CMake's on Debian for any prefix but /usr.
#ifndef LAB2ROAD_EXE_TO_SHARE
#define LAB2ROAD_EXE_TO_SHARE "../share/lab2road"
#endif
#ifndef LAB2ROAD_EXE_TO_MODULES
#define LAB2ROAD_EXE_TO_MODULES "../lib/lab2road"
#endif

namespace lab2road::cli {

namespace {

// A file that only the right directory holds, so that a stray `data/` elsewhere is not taken.
std::filesystem::path marker(InstallDir kind) {
  switch (kind) {
    case InstallDir::data:
      return "cycles";
    case InstallDir::scripts:
      return "plot_validation.py";
    case InstallDir::modules:
      return "liblab2road_sumo.so";
  }
  return {};
}

}  // namespace

const char* install_dir_variable(InstallDir kind) {
  switch (kind) {
    case InstallDir::data:
      return "LAB2ROAD_DATA_DIR";
    case InstallDir::scripts:
      return "LAB2ROAD_SCRIPTS_DIR";
    case InstallDir::modules:
      return "LAB2ROAD_MODULE_DIR";
  }
  return "";
}

std::vector<std::filesystem::path> install_dir_candidates(InstallDir kind, const std::filesystem::path& exe_dir) {
  const std::filesystem::path share = exe_dir / LAB2ROAD_EXE_TO_SHARE;
  // The build tree: build/lab2road beside the sources' data/ and scripts/ (build/ or build/sub/), the
  // modules beside the executable.
  switch (kind) {
    case InstallDir::data:
      return {exe_dir / ".." / "data", exe_dir / ".." / ".." / "data", share / "data"};
    case InstallDir::scripts:
      return {exe_dir / ".." / "scripts", exe_dir / ".." / ".." / "scripts", share / "scripts"};
    case InstallDir::modules:
      return {exe_dir, exe_dir / LAB2ROAD_EXE_TO_MODULES};
  }
  return {};
}

std::filesystem::path find_install_dir(InstallDir kind, const char* override_dir,
                                       const std::filesystem::path& exe_dir) {
  if (override_dir != nullptr && *override_dir != '\0') return override_dir;
  const std::vector<std::filesystem::path> candidates = install_dir_candidates(kind, exe_dir);
  for (const std::filesystem::path& candidate : candidates) {
    std::error_code error;
    if (std::filesystem::exists(candidate / marker(kind), error))
      return std::filesystem::weakly_canonical(candidate, error);
  }
  return std::filesystem::weakly_canonical(candidates.back());
}

std::filesystem::path executable_dir() {
  std::error_code error;
  return std::filesystem::read_symlink("/proc/self/exe", error).parent_path();
}

std::filesystem::path install_dir(InstallDir kind) {
  return find_install_dir(kind, std::getenv(install_dir_variable(kind)), executable_dir());
}

std::filesystem::path cycles_dir() {
  if (const char* dir = std::getenv("LAB2ROAD_CYCLES_DIR"); dir != nullptr && *dir != '\0') return dir;
  return install_dir(InstallDir::data) / "cycles";
}

}  // namespace lab2road::cli
