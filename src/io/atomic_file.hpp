// Outputs are written atomically: to a temporary file beside the target, then renamed over it, so a
// reader never sees half a file and an interrupted run leaves the previous version intact.
#pragma once

#include <filesystem>
#include <string_view>

namespace lab2road {

// Throws std::runtime_error naming the file when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace lab2road
