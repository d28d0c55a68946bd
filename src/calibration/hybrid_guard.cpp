// A hybrid fit kept only where it lowers its own test's error (hybrid_guard.hpp).
#include "calibration/hybrid_guard.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/hybrid_fuel.hpp"
#include "calibration/hybrid_trace.hpp"
#include "io/text_format.hpp"
#include "validation.hpp"

namespace lab2road::calibration {

namespace {

constexpr double kSameError = 1e-9;  // relative: the same point

// The model's state of charge after each step against the measured one at the next sample (as the
// ECMS's fit compares them): the sum of the squared gaps and their count.
void add_soc_gaps(const Trip& trip, const TripResult& sim, const HybridParams& hybrid, double& sum_sq,
                  std::size_t& steps) {
  const HybridTrace trace = hybrid_trace(trip, hybrid);
  if (trace.soc.empty()) return;
  const std::vector<std::size_t> at = step_samples(trip, sim);
  for (std::size_t j = 0; j < sim.history.size(); ++j) {
    const double gap = sim.history[j].output.soc - trace.soc[std::min(at[j] + 1, trace.soc.size() - 1)];
    sum_sq += gap * gap;
    ++steps;
  }
}

std::string error_text(HybridFitMeasure measure, double before, double after) {
  if (measure == HybridFitMeasure::bags)
    return format("the bags' CO2, rms of the relative errors, %.2f %% before it, %.2f %% with it", before, after);
  return format("the state of charge against the measured, rms, %.2f points before it, %.2f with it", before, after);
}

}  // namespace

HybridFitErrors hybrid_fit_errors(const VehicleParams& params, const Context& ctx) {
  double bag_sq = 0.0, soc_sq = 0.0;
  std::size_t bags = 0, steps = 0;
  for (const PreparedTrip& p : ctx.prepared) {
    const std::vector<Bag>& measured = p.source->bags;
    const Trip trip = measured.empty() ? p.trip : trip_with_bag_phases(p.trip, measured);
    const TripResult sim = simulate(params, trip, ctx.options.simulation, true);
    for (std::size_t b = 0; b < measured.size() && b < sim.phases.size(); ++b) {
      const double relative = sim.phases[b].co2_gkm() / measured[b].co2_gkm - 1.0;
      bag_sq += relative * relative;
      ++bags;
    }
    add_soc_gaps(p.trip, sim, params.hybrid, soc_sq, steps);
  }
  HybridFitErrors errors;
  if (bags > 0) errors.bags_pct = 100.0 * std::sqrt(bag_sq / static_cast<double>(bags));
  if (steps > 0) errors.soc_points = 100.0 * std::sqrt(soc_sq / static_cast<double>(steps));
  return errors;
}

bool fit_lowers_error(double before, double after) {
  if (std::isnan(before)) return true;
  return after < before || std::abs(after - before) <= kSameError * std::abs(before);
}

void keep_if_lowered(Context& ctx, const std::string& component, HybridFitMeasure measure, const HybridFitStep& fit) {
  const VehicleParams params_before = ctx.params;
  const CalibrationResult result_before = ctx.result;
  const double before = hybrid_fit_errors(ctx.params, ctx).of(measure);
  fit(ctx);
  if (ctx.result.fitted.size() == result_before.fitted.size()) return;  // refused by the fit itself
  const double after = hybrid_fit_errors(ctx.params, ctx).of(measure);
  if (fit_lowers_error(before, after)) return;
  const std::string fitted = ctx.result.fitted.back().detail;
  ctx.params = params_before;
  ctx.result = result_before;
  ctx.refuse(component, "refused: it does not lower the error on the test it was fitted on (" +
                            error_text(measure, before, after) + "; it fitted " + fitted +
                            "); the value before it is kept");
}

namespace {

// The calibration from `staged` with the groups `in` marks, then the rest.
Context with_groups(const Context& staged, const std::vector<HybridFitGroup>& groups, const std::vector<bool>& in,
                    const HybridFitStep& rest) {
  Context c = staged;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (!in[g]) continue;
    for (const auto& [component, fit] : groups[g].fits) fit(c);
  }
  rest(c);
  return c;
}

bool fitted_any(const CalibrationResult& result, const HybridFitGroup& group) {
  return std::any_of(group.fits.begin(), group.fits.end(), [&result](const auto& f) {
    return std::any_of(result.fitted.begin(), result.fitted.end(),
                       [&f](const FitRecord& r) { return r.component == f.first; });
  });
}

}  // namespace

void keep_groups_that_lower_error(Context& ctx, const std::vector<HybridFitGroup>& groups, const HybridFitStep& rest) {
  const Context staged = ctx;
  std::vector<bool> in(groups.size(), true);
  Context kept = with_groups(staged, groups, in, rest);
  std::vector<NotFitted> refusals;
  // From the last group to the first: the engine's operation, last, moves the bags most (the P2
  // generator car's held load: its bags 12.4 → 29.6 % rms), and the electric side's fits are judged
  // with it decided.
  for (std::size_t g = groups.size(); g-- > 0;) {
    if (!fitted_any(kept.result, groups[g])) continue;  // its fits refused themselves
    std::vector<bool> without = in;
    without[g] = false;
    Context other = with_groups(staged, groups, without, rest);
    const HybridFitMeasure measure = groups[g].measure;
    const double with_error = hybrid_fit_errors(kept.params, kept).of(measure);
    const double without_error = hybrid_fit_errors(other.params, other).of(measure);
    if (fit_lowers_error(without_error, with_error)) continue;
    for (const FitRecord& r : kept.result.fitted) {
      const bool in_group = std::any_of(groups[g].fits.begin(), groups[g].fits.end(),
                                        [&r](const auto& f) { return f.first == r.component; });
      if (!in_group) continue;
      refusals.push_back({r.component,
                          "refused: with the energy management and the Willans line fitted after it, it "
                          "does not lower the error on the test it was fitted on (" +
                              error_text(measure, without_error, with_error) + "; it fitted " + r.detail +
                              "); the value before it is kept"});
    }
    in = without;
    kept.params = std::move(other.params);  // a context holds a reference: its values are moved
    kept.result = std::move(other.result);
  }
  ctx.params = kept.params;
  ctx.result = kept.result;
  for (const NotFitted& n : refusals) ctx.refuse(n.component, n.reason);
}

}  // namespace lab2road::calibration
