#include "fuel.hpp"

#include <algorithm>
#include <cmath>

#include "environment.hpp"
#include "units.hpp"

namespace lab2road {

namespace {
struct GasolineCorrection {
  double a_factor, l_factor;
};
// Fitted without a high-load extra; a conventional generic model, which carries one, refits a with it
// (generic_high_load_conversion_factor, high_load.hpp).
constexpr GasolineCorrection kGasolineNaturalCorrection{1.1568, 0.9578};
constexpr GasolineCorrection kGasolineTurboCorrection{1.1460, 1.2657};
constexpr double kGasolineColdExponent = 3.79;
}  // namespace

FuelProperties fuel_properties(FuelType fuel) {
  switch (fuel) {
    case FuelType::diesel:
      return {43100.0, 832.0, 3.16};
    case FuelType::gasoline:
      break;
  }
  return {43200.0, 745.0, 3.17};
}

std::string_view to_string(FuelType fuel) { return fuel == FuelType::diesel ? "diesel" : "gasoline"; }

WillansParams default_willans(FuelType fuel, bool turbo) {
  WillansParams willans;
  if (fuel == FuelType::diesel) {
    willans = {0.391197, 0.028604, -0.00196, -0.0012, -1.55291, -0.0076};
  } else if (turbo) {
    willans = {0.468678, 0.011859, -0.00069, -0.00266, -2.14063, -0.0025};
  } else {
    willans = {0.4851, 0.01193, -0.00065, -0.00385, -2.39882, -0.00286};
  }
  if (fuel == FuelType::gasoline) {
    // Gasoline factors on CO2MPAS's a and l, fitted on the EPA 2022 test cars (docs/validation.md):
    // today's engines convert better (a) than CO2MPAS's database, turbos with more friction (l).
    const GasolineCorrection& correction = turbo ? kGasolineTurboCorrection : kGasolineNaturalCorrection;
    willans.a *= correction.a_factor;
    willans.l *= correction.l_factor;
    willans.l2 *= correction.l_factor;
    willans.cold_exponent = kGasolineColdExponent;
  }
  return willans;
}

double normalised_coolant(double coolant_c, double target_coolant_c) {
  return std::min(1.0, celsius_to_kelvin(coolant_c) / celsius_to_kelvin(target_coolant_c));
}

double cold_friction_multiplier(const WillansParams& willans, double coolant_c, double cold_start_factor) {
  return cold_friction_multiplier(willans.cold_exponent, willans.cold_scale,
                                  normalised_coolant(coolant_c, willans.target_coolant_c), cold_start_factor);
}

double winter_cold_scale(const WillansParams& willans, double start_coolant_c) {
  return 1.0 + willans.winter_friction_per_k * std::max(0.0, kLabTemp_c - start_coolant_c);
}

double cold_friction_multiplier(const WillansParams& willans, double coolant_c, double cold_start_factor,
                                double start_coolant_c) {
  return cold_friction_multiplier(willans.cold_exponent,
                                  willans.cold_scale * winter_cold_scale(willans, start_coolant_c),
                                  normalised_coolant(coolant_c, willans.target_coolant_c), cold_start_factor);
}

}  // namespace lab2road
