// One string formatter for the messages and records: printf's patterns, any length. The fmt library
// (Debian's libfmt-dev) is what std::format standardised; g++ 12 has no <format> yet.
#pragma once

#include <fmt/printf.h>

#include <string>

namespace lab2road {

template <typename... Values>
std::string format(const char* pattern, const Values&... values) {
  return fmt::sprintf(pattern, values...);
}

}  // namespace lab2road
