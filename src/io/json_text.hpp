// JSON input files parsed in one place: a nesting limit checked before the parser runs (a document
// nested 100 000 levels deep overflowed the stack in the JSON library's recursive dump), and every
// syntax or number error named with the file, line and column.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace lab2road {

// Deeper than this no input of ours goes (a model file is 4 levels); a deeper one is not our format.
inline constexpr int kMaxJsonDepth = 64;

// Throws InputError "SOURCE: line L, column C: ..." for invalid JSON, a number out of the double range
// (1e400), or nesting deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

// A value for a message, bounded: a scalar as written (long strings cut), an array or object by its size.
std::string describe_json(const nlohmann::json& value);

}  // namespace lab2road
