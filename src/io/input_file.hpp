// Input files are read whole, then parsed from the text: one place for the error when a file cannot
// be opened or is absurdly large for its kind, which names the file as every input error does.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace lab2road {

// The largest file of each kind read whole (docs/reliability.md, "Resource limits"): far above any
// real file, low enough that a wrong file (a video, /dev/zero) fails at once instead of filling memory.
inline constexpr std::uintmax_t kMaxTripFileBytes = std::uintmax_t{2} << 30;   // 2 GiB: ~60 M rows at 1 Hz
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{64} << 20;  // vehicle, model, study: kB each
inline constexpr std::uintmax_t kMaxBagsFileBytes = std::uintmax_t{1} << 20;   // a few phases

// The limit for a KIND of file: "trip file" kMaxTripFileBytes, "bags file" kMaxBagsFileBytes, any
// other (the JSON files) kMaxJsonFileBytes.
std::uintmax_t max_input_file_bytes(std::string_view kind);

// The file's bytes. Throws InputError "PATH: cannot open the KIND" (KIND e.g. "trip file"), or
// "PATH: over N MiB, the limit of a KIND" when it is larger than max_input_file_bytes(KIND).
std::string read_input_file(const std::filesystem::path& path, std::string_view kind);

}  // namespace lab2road
