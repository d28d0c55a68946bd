#include "io/range.hpp"

#include <sstream>

namespace lab2road {

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(10);  // a seed's 2147483647 in full; 1e+300 and 0.3 as ever
  out << value;
  return out.str();
}

std::string range_text(const Range& range) {
  const std::string unit(range.unit);
  return number_text(range.min) + ".." + number_text(range.max) + (unit.empty() || unit == "-" ? "" : " " + unit);
}

std::string outside_range(std::string_view name, double value, const Range& range) {
  if (range.contains(value)) return "";
  const std::string prefix = name.empty() ? std::string() : std::string(name) + " ";
  return prefix + number_text(value) + " is outside " + range_text(range);
}

}  // namespace lab2road
