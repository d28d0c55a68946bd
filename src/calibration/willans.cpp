// The Willans line and the cold-start penalty, from per-second fuel or CO2, the trips' totals or bags:
// two passes of samples (willans_samples.cpp), least squares (willans_solves.cpp) and the totals met
// exactly with the cold penalty's shape (willans_totals.cpp).
#include <cmath>
#include <string>

#include "calibration/fits.hpp"
#include "calibration/willans.hpp"
#include "io/text_format.hpp"
#include "signal_quality.hpp"

namespace lab2road::calibration {

namespace {

// Where the fit's CO2 came from: each trip's measured column or its bags.
std::string willans_sources(const Context& ctx) {
  std::string sources;
  for (const PreparedTrip& p : ctx.prepared) {
    const std::string column = p.co2_usable ? measured_co2_source(p.trip) : (!p.source->bags.empty() ? "bags" : "");
    if (!column.empty()) sources += (sources.empty() ? "" : ", ") + column + " of " + trip_name(p.trip);
  }
  return sources;
}

// "; at its bound: a, cold scale" for the values that ended at one (empty for none).
std::string at_bounds(const WillansParams& w) {
  std::string text;
  const auto check = [&](const char* name, double value, double lo, double hi) {
    if (std::abs(value - lo) < 1e-6 * (1.0 + std::abs(lo)) || std::abs(value - hi) < 1e-6 * (1.0 + std::abs(hi))) {
      text += format("%s%s", text.empty() ? "; at its bound: " : ", ", name);
    }
  };
  check("a", w.a, kWillansLower[0], kWillansUpper[0]);
  check("l", w.l, kWillansLower[1], kWillansUpper[1]);
  check("cold exponent", w.cold_exponent, kColdExponentBounds[0], kColdExponentBounds[1]);
  check("cold scale", w.cold_scale, kColdScaleBounds[0], kColdScaleBounds[1]);
  return text;
}

// False, with the reason refused, when nothing measured tells the line.
bool willans_measured(Context& ctx) {
  bool per_second = false, bags = false;
  for (const PreparedTrip& p : ctx.prepared) {
    per_second |= p.co2_usable;
    bags |= !p.source->bags.empty();
  }
  if (per_second || bags) return true;
  bool any_signal = false;
  for (const PreparedTrip& p : ctx.prepared) any_signal |= !measured_co2_source(p.trip).empty();
  if (!any_signal) ctx.refuse("willans", "no co2_gps, fuel_gps, fuel_ccps or bag values measured");
  return false;
}

}  // namespace

void fit_willans(Context& ctx) {
  if (!willans_measured(ctx)) return;
  WillansParams w = ctx.params.willans;
  const bool extended = ctx.options.extended_willans_shape;
  if (!extended) w.b = w.c = w.a2 = 0.0;
  WillansBlocks blocks = blocks_of(w);
  std::string stages;
  // Two passes: the coolant the model simulates depends on the fuel it burns.
  for (int pass = 0; pass < 2; ++pass) {
    const bool record = pass == 1;
    const WillansData data = collect_willans_data(ctx);
    if (pass == 0 && data.bag_residuals.empty() && data.hot.size() < kMinFuelSamples) {
      ctx.refuse("willans",
                 format("%zu fuelled samples with a warm engine; expected at least %zu to fit the Willans line",
                        data.hot.size(), kMinFuelSamples));
      return;
    }
    const bool bags_only = !data.bag_residuals.empty() && data.hot.empty() && data.cold_part.empty();
    std::string solved = bags_only ? solve_bags(ctx, blocks, data, extended, record)
                                   : solve_per_second(ctx, blocks, data, w, extended, record);
    solved += meet_totals(ctx, blocks, data, record);
    if (record) stages = solved;
    write_blocks(blocks, w);
    ctx.params.willans = w;
  }
  ctx.result.values.willans = w;
  ctx.result.fitted.push_back({"willans", "willans.a, b, c, a2, l, l2, cold_exponent, cold_scale",
                               willans_sources(ctx) + "; " + stages,
                               format("a %.4f, b %.5f, c %.6f, a2 %.5f, l %.3f, l2 %.5f, t %.2f, k %.2f%s", w.a, w.b,
                                      w.c, w.a2, w.l, w.l2, w.cold_exponent, w.cold_scale, at_bounds(w).c_str())});
}

}  // namespace lab2road::calibration
