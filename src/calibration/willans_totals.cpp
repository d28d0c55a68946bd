// The trips' totals exactly: the least-squares fit can stall short of them (the robust per-second
// residuals, a parameter at its bound), and the g/km is what a calibration is for. The efficiency a
// scales the fuel of every step alike, the cold exponent only the warm-up's. With a warm-up and a warm
// engine both measured, each part's CO2 is met on its own: a warm part matched by a, the warm-up by the
// exponent. One total met by a alone moved the warm engine's light-load error into the cold penalty
// (the generator's lab test: hot WLTC +0.5 / +0.9 %, the cold extra 25–35 % short). Both solved by the
// secant method, in turn. Then the cold penalty's shape, told on the warm-up's course.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "calibration/willans.hpp"
#include "io/text_format.hpp"

namespace lab2road::calibration {

namespace {

constexpr double kColdShapeExponents[] = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
constexpr double kColdShapeStretch_s = 30.0;  // the warm-up's course is compared over stretches this long
constexpr double kColdShapeMinGain = 0.01;
constexpr int kSplitTotalRounds = 4;  // turns of meeting the warm part and the warm-up in CO2

// The root of `error` from x by the secant method within [lo, hi]; x where it does not get closer.
template <class Error>
double secant(Error error, double x, double lo, double hi) {
  double x0 = x, x1 = x * 1.01, e0 = error(x0), e1 = error(x1);
  for (int k = 0; k < 20 && std::abs(e1) > 1e-6 && e1 != e0; ++k) {
    const double next = std::clamp(x1 - e1 * (x1 - x0) / (e1 - e0), lo, hi);
    x0 = x1, e0 = e1, x1 = next, e1 = error(x1);
  }
  return std::abs(e1) < std::abs(error(x)) ? x1 : x;
}

// The blocks being met on the data's totals.
struct Totals {
  WillansBlocks& b;
  const WillansData& data;
  double capacity_cc, lhv_kj_per_kg, co2_per_fuel;

  // CO2 (g) of samples with the line's a and the cold block replaced.
  double predicted_g(const std::vector<FuelSample>& part, double a, double exponent, double scale) const {
    const double trial_line[2] = {a, b.line[1]};
    const double trial_cold[2] = {exponent, scale};
    double grams = 0.0;
    for (const FuelSample& f : part) {
      grams += willans_fuel_gps(trial_line, b.shape, trial_cold, f, capacity_cc, lhv_kj_per_kg) * f.duration_s *
               co2_per_fuel;
    }
    return grams;
  }
  double warm_error(double a) const {
    return predicted_g(data.warm_samples, a, b.cold[0], b.cold[1]) / data.measured_split.warm_g - 1.0;
  }
  double warm_up_error(double exponent, double scale) const {
    return predicted_g(data.warm_up_samples, b.line[0], exponent, scale) / data.measured_split.warm_up_g - 1.0;
  }
  // The warm part met by a, the warm-up by the exponent (CO2MPAS's form, k = 1) or, with the exponent
  // held, by the scale.
  void meet_split_totals(bool by_scale) {
    for (int round = 0; round < kSplitTotalRounds; ++round) {
      b.line[0] = secant([&](double a) { return warm_error(a); }, b.line[0], kWillansLower[0], kWillansUpper[0]);
      if (by_scale) {
        b.cold[1] = secant([&](double k) { return warm_up_error(b.cold[0], k); }, b.cold[1], kColdScaleBounds[0],
                           kColdScaleBounds[1]);
      } else {
        b.cold[0] = secant([&](double t) { return warm_up_error(t, b.cold[1]); }, b.cold[0], kColdExponentBounds[0],
                           kColdExponentBounds[1]);
      }
    }
  }
  // How the warm-up's CO2 runs over its 30-s stretches of fuelled driving, for a cold penalty
  // (exponent, scale): the sum of squared errors in grams.
  double warm_up_course_sse(double exponent, double scale) const {
    const double trial_cold[2] = {exponent, scale};
    double sse = 0.0, model_g = 0.0, measured_g = 0.0, stretch_s = 0.0;
    for (const FuelSample& f : data.warm_up_samples) {
      model_g += willans_fuel_gps(b.line, b.shape, trial_cold, f, capacity_cc, lhv_kj_per_kg) * f.duration_s;
      measured_g += f.measured_fuel_gps * f.duration_s;
      stretch_s += f.duration_s;
      if (stretch_s >= kColdShapeStretch_s) {
        sse += (model_g - measured_g) * (model_g - measured_g);
        model_g = measured_g = stretch_s = 0.0;
      }
    }
    return sse;
  }
  std::string meet_split_and_shape(bool record);
  void meet_trip_totals();
};

// The cold penalty's shape. With k = 1 the exponent that meets the warm-up's CO2 also fixes how the
// penalty fades; a trip that starts colder or warms slower than the lab's meets that shape (the
// generator's diesel: 1.3 times its penalty in a road trip's first two minutes at 8 °C, 0.5–0.7 times
// it above 50 °C). Each exponent of kColdShapeExponents with the scale that meets the warm-up's CO2 is
// scored on the warm-up's course; CO2MPAS's form is kept unless one is 1 % better.
std::string Totals::meet_split_and_shape(bool record) {
  b.cold[1] = 1.0;
  meet_split_totals(false);
  double best_exponent = b.cold[0], best_scale = 1.0;
  const double co2mpas_sse = warm_up_course_sse(b.cold[0], 1.0);
  double best_sse = co2mpas_sse;
  for (const double exponent : kColdShapeExponents) {
    const double scale =
        secant([&](double k) { return warm_up_error(exponent, k); }, 1.0, kColdScaleBounds[0], kColdScaleBounds[1]);
    if (std::abs(warm_up_error(exponent, scale)) > 1e-3) continue;  // the scale's bounds cannot meet it
    const double sse = warm_up_course_sse(exponent, scale);
    if (sse < best_sse) best_sse = sse, best_exponent = exponent, best_scale = scale;
  }
  const bool shaped = best_sse <= (1.0 - kColdShapeMinGain) * co2mpas_sse;
  if (shaped) {
    b.cold[0] = best_exponent, b.cold[1] = best_scale;
    meet_split_totals(true);
  }
  if (!record) return "";
  return format(
      "; warm part and warm-up met apart; the cold penalty's shape on the warm-up's 30-s "
      "stretches: %s (squared error %.3g g², %.3g with k = 1)",
      shaped ? "exponent and scale" : "CO2MPAS's k = 1", shaped ? best_sse : co2mpas_sse, co2mpas_sse);
}

// One total over all trips, met by a alone.
void Totals::meet_trip_totals() {
  double measured = 0.0;
  std::vector<FuelSample> all;
  for (const BagResidual& t : data.trip_totals) {
    all.insert(all.end(), t.samples.begin(), t.samples.end());
    measured += t.measured_gkm * t.distance_km;
  }
  b.line[0] = secant([&](double a) { return predicted_g(all, a, b.cold[0], b.cold[1]) / measured - 1.0; }, b.line[0],
                     kWillansLower[0], kWillansUpper[0]);
}

}  // namespace

std::string meet_totals(const Context& ctx, WillansBlocks& blocks, const WillansData& data, bool record) {
  Totals totals{blocks, data, ctx.params.engine.capacity_cc, ctx.params.fuel_constants.lower_heating_value_kj_per_kg,
                ctx.params.fuel_constants.co2_g_per_fuel_g};
  const bool split_totals = data.cold_part.size() >= kMinFuelSamples && data.warm_samples.size() >= kMinFuelSamples &&
                            data.warm_up_samples.size() >= kMinFuelSamples && data.measured_split.warm_g > 0.0 &&
                            data.measured_split.warm_up_g > 0.0;
  if (split_totals) return totals.meet_split_and_shape(record);
  if (!data.trip_totals.empty()) totals.meet_trip_totals();
  return "";
}

}  // namespace lab2road::calibration
