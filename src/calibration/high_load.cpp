// The high-load extra (knock, enrichment, transient; src/high_load.hpp) scaled to the measured fuel
// where the trips reach high load: the WLTC's extra-high phase, a US06.
#include <cmath>
#include <string>
#include <vector>

#include "calibration/fits.hpp"
#include "calibration/residuals.hpp"
#include "io/text_format.hpp"
#include "validation.hpp"

namespace lab2road::calibration {

namespace {

// A step counts as high load where the generic extra adds at least this share of the fuel: a city
// drive-off's small transient does not tell the extra at full load.
constexpr double kMinHighLoadExtra = 0.05;
// The factor's bounds: none at all (a lab test that shows no extra; a floor above 0 kept an extra the
// generator's cars do not have and cost the cold-start diagnosis its goal, docs/validation.md) to four
// times the generic.
constexpr double kMinScale = 0.0, kMaxScale = 4.0;
// The per-second noise: 5 % of the rate (analyser, alignment), at least 0.1 g/s of fuel.
constexpr double kRelativeNoise = 0.05, kMinNoise_gps = 0.1;

// What the fit scales: the generic model's own extra where it has one (so that a fit of a car with just
// that extra recovers it), else the engine type's shape.
const HighLoadParams& fit_base(const VehicleParams& generic) {
  return adds_high_load(generic.high_load) ? generic.high_load : generic.high_load_shape;
}

struct HighLoadSample {
  double willans_fuel_gps, extra, measured_fuel_gps;
};

// The steps of every trip with a per-second CO2 where the generic high-load extra is on, simulated with the
// model fitted so far (its Willans line) and the generic extra.
std::vector<HighLoadSample> high_load_samples(const Context& ctx) {
  std::vector<HighLoadSample> samples;
  VehicleParams model = ctx.params;
  model.high_load = fit_base(ctx.generic);
  model.effects.high_load_factor = 0.0;  // the extra alone, at the generic size
  const double co2_per_fuel = ctx.params.fuel_constants.co2_g_per_fuel_g;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.co2_usable) continue;
    const TripResult sim = simulate(model, p.trip, ctx.options.simulation, true);
    const std::vector<std::size_t> at = step_samples(p.trip, sim);
    for (std::size_t s = 0; s < at.size(); ++s) {
      const StepRecord& r = sim.history[s];
      const std::size_t k = at[s];
      const double extra = r.output.high_load_multiplier - 1.0;
      if (!r.output.engine_on || r.output.fuel_cut || extra < kMinHighLoadExtra || !std::isfinite(p.co2_gps[k]))
        continue;
      samples.push_back({r.output.fuel_gps / r.output.high_load_multiplier, extra, p.co2_gps[k] / co2_per_fuel});
    }
  }
  return samples;
}

}  // namespace

// One factor on the generic extras' maxima (the extra is linear in them), by least squares on the
// per-second fuel at high load with the Willans line held; refused where the data do not reach high load
// or measure no per-second rate: the model keeps the generic extra (generic_high_load), which the Willans
// fit of the same calibration already ran with.
void fit_high_load(Context& ctx) {
  const HighLoadParams& generic = fit_base(ctx.generic);
  if (generic.knock_max + generic.enrichment_max + generic.transient_max <= 0.0) {
    ctx.refuse("high_load", "the engine type has no high-load extra to scale (all maxima are 0)");
    return;
  }
  if (!ctx.any_co2_rate()) {
    ctx.refuse("high_load", "no per-second co2_gps or fuel rate: the high-load extra needs the fuel at high load");
    return;
  }
  const std::vector<HighLoadSample> samples = high_load_samples(ctx);
  if (samples.size() < kMinFuelSamples) {
    ctx.refuse("high_load", format("the trips reach high load (a generic extra of at least 5 %% of the fuel) in %zu "
                                   "samples; at least %zu are needed, so the model keeps the generic high-load extra "
                                   "(knock %.2f, enrichment %.2f at full load: docs/model.md)",
                                   samples.size(), kMinFuelSamples, ctx.generic.high_load.knock_max,
                                   ctx.generic.high_load.enrichment_max));
    return;
  }
  double scale[1] = {1.0};
  ceres::Problem problem;
  for (const HighLoadSample& s : samples) {
    const double noise_gps = std::max(kMinNoise_gps, kRelativeNoise * s.willans_fuel_gps);
    problem.AddResidualBlock(HighLoadResidual::Create(s.willans_fuel_gps, s.extra, s.measured_fuel_gps, noise_gps),
                             new ceres::HuberLoss(1.0), scale);
  }
  problem.SetParameterLowerBound(scale, 0, kMinScale);
  problem.SetParameterUpperBound(scale, 0, kMaxScale);
  solve(problem, 50);
  HighLoadParams& fitted = ctx.params.high_load;
  fitted = generic;  // the shape (onsets, lags) by engine type; the maxima scaled below
  fitted.knock_max = scale[0] * generic.knock_max;
  fitted.enrichment_max = scale[0] * generic.enrichment_max;
  fitted.transient_max = scale[0] * generic.transient_max;
  ctx.result.values.high_load = fitted;
  const bool at_bound = scale[0] <= kMinScale + 1e-6 || scale[0] >= kMaxScale - 1e-6;
  ctx.result.fitted.push_back(
      {"high_load", "high_load.knock_max, enrichment_max, transient_max (one factor)",
       format("co2_gps at high load (%zu samples)", samples.size()),
       format("factor %.2f on the generic extras%s", scale[0], at_bound ? " (at its bound)" : "")});
}

}  // namespace lab2road::calibration
