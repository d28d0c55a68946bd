// Reads the trip CSV of docs/input_formats.md.
#pragma once

#include <filesystem>
#include <string>

#include "trip.hpp"

namespace lab2road {

// Throws InputError naming the file, the line and column, and what was expected.
Trip read_trip_csv(const std::filesystem::path& path);
Trip parse_trip_csv(const std::string& text, const std::string& source_name);

}  // namespace lab2road
