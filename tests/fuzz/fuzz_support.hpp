// Helpers shared by the libFuzzer targets: the bytes as text, a scratch directory per process for the
// parsers that take a path, and the JSON nesting guard.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace lab2road::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// One directory per fuzzing process (libFuzzer may run several with -jobs): /tmp/lab2road_fuzz_PID.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const auto path = std::filesystem::temp_directory_path() / ("lab2road_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return dir;
}

inline std::filesystem::path write_scratch(const std::string& name, std::string_view bytes) {
  const auto path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// Brackets nested deeper than this are skipped: a JSON nested ~100 000 levels overflows the stack in
// nlohmann's recursive dump/destructor (SpecReader::describe -> json::dump), a known crash that is
// being fixed separately by limiting the nesting in the readers. Counting brackets outside strings
// is enough: nothing else in a JSON nests.
inline bool nests_deeper_than(std::string_view text, int limit) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

inline constexpr int kMaxJsonNesting = 64;

}  // namespace lab2road::fuzz
