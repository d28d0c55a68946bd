// Input files are read whole, then parsed from the text: one place for the error when a file cannot
// be opened, which names the file as every input error does.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace lab2road {

// The file's bytes. Throws InputError "PATH: cannot open the KIND" (KIND e.g. "trip file").
std::string read_input_file(const std::filesystem::path& path, std::string_view kind);

}  // namespace lab2road
