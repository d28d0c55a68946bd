#include "io/json_text.hpp"

#include <algorithm>

#include "io/input_error.hpp"

namespace lab2road {

namespace {

using nlohmann::json;

// "line L, column C" of a byte offset.
std::string line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(byte, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The byte where the nesting first exceeds max_depth, or npos. Brackets inside strings do not count.
std::size_t too_deep_at(const std::string& text, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

// The library's message without its "[json.exception.…] " prefix.
std::string library_message(const json::exception& error) {
  const std::string what = error.what();
  const std::size_t end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& source) {
  if (const std::size_t byte = too_deep_at(text, kMaxJsonDepth); byte != std::string::npos) {
    throw InputError(source, line_and_column(text, byte),
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& error) {
    // The byte of a parse error is one past the offending character.
    throw InputError(source, line_and_column(text, error.byte == 0 ? 0 : error.byte - 1),
                     "not valid JSON (" + library_message(error) + ")");
  } catch (const json::exception& error) {
    // A number beyond the double range (1e400): the library names the token, not its place.
    std::string message = library_message(error);
    std::string where;
    if (const auto open = message.find('\''), close = message.rfind('\'');
        open != std::string::npos && close > open + 1) {
      if (const auto at = text.find(message.substr(open + 1, close - open - 1)); at != std::string::npos) {
        where = line_and_column(text, at);
      }
    }
    throw InputError(source, where, "not valid JSON (" + message + "; expected a number within ±1.8e308)");
  }
}

std::string describe_json(const json& value) {
  if (value.is_array()) return "array of " + std::to_string(value.size()) + " values";
  if (value.is_object()) return "object of " + std::to_string(value.size()) + " keys";
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(value.type_name()) + " " + text;
}

}  // namespace lab2road
