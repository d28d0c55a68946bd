// Wheels: the dynamic rolling radius from the tyre code.
#pragma once

#include <optional>
#include <string_view>

namespace lab2road {

// Dynamic / static radius (CO2MPAS: 3.05/3.14).
inline constexpr double kDynamicRadiusFactor = 3.05 / 3.14;
// A mid-size passenger car tyre (205/55 R16), used when no tyre is given.
inline constexpr double kGenericDynamicRadius_m = 0.307;

struct TyreSize {
  double width_mm;
  double aspect_ratio_pct;
  double rim_diameter_in;
};

// Parses "225/40 R18", "P215/60R17 96T", "205/55ZR16"; nullopt when the code is not of that shape.
std::optional<TyreSize> parse_tyre_code(std::string_view code);

double static_radius_m(const TyreSize& tyre);
double dynamic_radius_m(const TyreSize& tyre);

}  // namespace lab2road
