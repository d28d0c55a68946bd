#include "wheels.hpp"

#include <cctype>
#include <charconv>

namespace lab2road {

namespace {
// Reads an unsigned integer at pos; advances pos. nullopt when no digit is there.
std::optional<int> read_int(std::string_view text, std::size_t& pos) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data() + pos, text.data() + text.size(), value);
  if (error != std::errc{}) return std::nullopt;
  pos = static_cast<std::size_t>(end - text.data());
  return value;
}
}  // namespace

std::optional<TyreSize> parse_tyre_code(std::string_view code) {
  std::size_t pos = 0;
  while (pos < code.size() && std::isalpha(static_cast<unsigned char>(code[pos]))) ++pos;  // "P", "LT"
  const auto width = read_int(code, pos);
  if (!width || pos >= code.size() || code[pos] != '/') return std::nullopt;
  ++pos;
  const auto aspect = read_int(code, pos);
  if (!aspect) return std::nullopt;
  // Construction letters and spaces between aspect ratio and rim: " R", "ZR", "R F".
  while (pos < code.size() && !std::isdigit(static_cast<unsigned char>(code[pos]))) ++pos;
  const auto rim = read_int(code, pos);
  if (!rim) return std::nullopt;
  if (*width < 100 || *width > 400 || *aspect < 20 || *aspect > 100 || *rim < 10 || *rim > 26) return std::nullopt;
  return TyreSize{static_cast<double>(*width), static_cast<double>(*aspect), static_cast<double>(*rim)};
}

double static_radius_m(const TyreSize& tyre) {
  const double rim_radius_mm = tyre.rim_diameter_in * 25.4 / 2.0;
  const double sidewall_mm = tyre.width_mm * tyre.aspect_ratio_pct / 100.0;
  return (rim_radius_mm + sidewall_mm) / 1000.0;
}

double dynamic_radius_m(const TyreSize& tyre) { return kDynamicRadiusFactor * static_radius_m(tyre); }

}  // namespace lab2road
