// A number's physical range with its unit, the one check every reader applies to what it reads. Each
// reader keeps its ranges in one table (a key or column, its Range), documented in docs/formats.md.
#pragma once

#include <string>
#include <string_view>

namespace lab2road {

struct Range {
  double min, max;
  const char* unit;  // "-" for a plain number or factor

  // False for NaN and ±inf: a non-finite number is never in range.
  bool contains(double value) const { return value >= min && value <= max; }
};

// "0..500 km/h" ("0.2..25" when the unit is "-").
std::string range_text(const Range& range);

// A number as messages print it, to 10 digits: "1e+300", "nan", "-inf", "12.5", "2147483647".
std::string number_text(double value);

// "" when value is in range, else "NAME VALUE is outside MIN..MAX UNIT" (NAME may be empty: "VALUE is …").
std::string outside_range(std::string_view name, double value, const Range& range);

}  // namespace lab2road
