// Reads the trip CSV of docs/input_formats.md.
#pragma once

#include <filesystem>
#include <istream>
#include <string>

#include "trip.hpp"

namespace lab2road {

// Throws InputError naming the file, the line and column, and what was expected. The file is read a
// line at a time (LineReader: its size limit, lines of at most 1 MiB); only the columns are kept.
Trip read_trip_csv(const std::filesystem::path& path);
Trip parse_trip_csv(std::istream& in, const std::string& source_name);
Trip parse_trip_csv(const std::string& text, const std::string& source_name);

}  // namespace lab2road
