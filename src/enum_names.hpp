// The one lookup between an enum and its names, for every enum a spec names in words (powertrain,
// category, chemistry, motor position, hybrid architecture, cabin heating). Each enum keeps its names
// in an array in the enum's order, beside the enum; these two templates read it both ways.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace lab2road {

template <class E, std::size_t N>
std::string_view enum_name(const std::array<const char*, N>& names, E value) {
  return names[static_cast<std::size_t>(value)];
}

// The enum value named `name`, or nothing when no name matches (the reader says what it expected).
template <class E, std::size_t N>
std::optional<E> enum_from_name(const std::array<const char*, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return static_cast<E>(i);
  }
  return std::nullopt;
}

// "a, b, c": the names as an error message lists what it expected, so that no message spells them again.
template <std::size_t N>
std::string names_list(const std::array<const char*, N>& names) {
  std::string list;
  for (const char* name : names) list += std::string(list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace lab2road
