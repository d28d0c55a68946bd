// The Willans fit's least squares: the residual blocks, priors and bounds, for bags alone or for
// per-second rates (hot part, cold part, all together).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "calibration/willans.hpp"
#include "io/text_format.hpp"

namespace lab2road::calibration {

namespace {

// The fuel constants every Willans residual carries.
struct Engine {
  double capacity_cc, lhv_kj_per_kg;
};
Engine engine_of(const Context& ctx) {
  return {ctx.params.engine.capacity_cc, ctx.params.fuel_constants.lower_heating_value_kj_per_kg};
}

// Friction (l) is seen at idle and light load; a trip with little of either (a motorway run)
// trades it against the efficiency a, so it is held near the generic value unless the data insist.
void add_friction_prior(const Context& ctx, ceres::Problem& problem, WillansBlocks& b) {
  problem.AddResidualBlock(
      PriorResidual::Create<kLineSize>(1, ctx.generic.willans.l, 0.4 * std::abs(ctx.generic.willans.l)), nullptr,
      b.line);
}

// The priors of a per-second fit, their widths from the pass's starting line `w`.
void add_priors(const Context& ctx, ceres::Problem& problem, WillansBlocks& b, const WillansParams& w, bool extended) {
  add_friction_prior(ctx, problem, b);
  // Within physics: b, c, a2, l2 shape the line and stay near CO2MPAS's values unless the data insist.
  const double sigmas[4] = {std::max(0.005, 0.5 * std::abs(w.b)), std::max(0.0005, 0.5 * std::abs(w.c)),
                            std::max(0.001, 0.5 * std::abs(w.a2)), std::max(0.001, 0.5 * std::abs(w.l2))};
  const WillansParams& g = ctx.generic.willans;
  const double targets[4] = {g.b, g.c, g.a2, g.l2};
  for (int i = extended ? 0 : kWillansL2; i < 4; ++i) {
    problem.AddResidualBlock(PriorResidual::Create<kShapeSize>(i, targets[i], sigmas[i]), nullptr, b.shape);
  }
  // Classic line: of the shape, only the friction's rise with piston speed is fitted.
  if (!extended) problem.SetManifold(b.shape, new ceres::SubsetManifold(4, {0, 1, 2}));
}

void set_bounds(ceres::Problem& problem, WillansBlocks& b) {
  const double* line_lo = kWillansLower;
  const double* line_hi = kWillansUpper;
  const double shape_lo[4] = {-0.05, -0.01, -0.03, -0.05}, shape_hi[4] = {0.1, 0.005, 0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    problem.SetParameterLowerBound(b.line, i, line_lo[i]);
    problem.SetParameterUpperBound(b.line, i, line_hi[i]);
  }
  for (int i = 0; i < 4; ++i) {
    if (!problem.HasParameterBlock(b.shape)) break;
    problem.SetParameterLowerBound(b.shape, i, shape_lo[i]);
    problem.SetParameterUpperBound(b.shape, i, shape_hi[i]);
  }
  if (problem.HasParameterBlock(b.cold)) {
    problem.SetParameterLowerBound(b.cold, 0, kColdExponentBounds[0]);
    problem.SetParameterUpperBound(b.cold, 0, kColdExponentBounds[1]);
    // Rates and bags fit the exponent; the scale is told on the warm-up's course (willans_totals.cpp).
    if (!problem.IsParameterBlockConstant(b.cold)) problem.SetManifold(b.cold, new ceres::SubsetManifold(2, {1}));
  }
}

void add_totals(ceres::Problem& problem, WillansBlocks& b, const WillansData& data) {
  for (const BagResidual& t : data.trip_totals) {
    problem.AddResidualBlock(BagResidual::Create(t), nullptr, b.line, b.shape, b.cold);
  }
}

void add_rates(const Engine& engine, ceres::Problem& problem, WillansBlocks& b,
               const std::vector<FuelSample>& samples) {
  for (const FuelSample& f : samples) {
    // Noise of a per-second fuel measurement: a floor plus a share of the rate.
    const double noise = 0.02 + 0.05 * std::abs(f.measured_fuel_gps);
    problem.AddResidualBlock(FuelRateResidual::Create(f, engine.capacity_cc, engine.lhv_kj_per_kg, noise),
                             new ceres::HuberLoss(2.0), b.line, b.shape, b.cold);
  }
}

}  // namespace

std::string solve_bags(Context& ctx, WillansBlocks& blocks, const WillansData& data, bool extended, bool record) {
  // Bags: a handful of values. a and l with 2+ bags, the cold exponent with 3+ and a cold part.
  ceres::Problem problem;
  for (const BagResidual& b : data.bag_residuals) {
    problem.AddResidualBlock(BagResidual::Create(b), nullptr, blocks.line, blocks.shape, blocks.cold);
  }
  problem.SetParameterBlockConstant(blocks.shape);
  bool cold_in_bags = false;
  for (const BagResidual& b : data.bag_residuals) {
    for (const FuelSample& f : b.samples) cold_in_bags |= f.tn < 0.97;
  }
  const std::size_t bag_count = data.bag_residuals.size();
  if (bag_count < 3 || !cold_in_bags) problem.SetParameterBlockConstant(blocks.cold);
  if (bag_count < 2) problem.SetManifold(blocks.line, new ceres::SubsetManifold(2, {1}));
  set_bounds(problem, blocks);
  solve(problem, 100);
  if (!record) return "";
  if (bag_count < 2) ctx.refuse("willans.l", "one bag value fits only the efficiency a");
  if (bag_count < 3 || !cold_in_bags) ctx.refuse("willans.cold_exponent", "the bags show no cold part to fit it on");
  return format("bags (%zu phases): a%s%s; %s (%zu values cannot tell them)", bag_count, bag_count >= 2 ? ", l" : "",
                bag_count >= 3 && cold_in_bags ? ", cold exponent" : "",
                extended ? "b, c, a2, l2 held" : "b, c, a2 held at 0 (classic Willans line), l2 held", bag_count);
}

std::string solve_per_second(Context& ctx, WillansBlocks& blocks, const WillansData& data, const WillansParams& start,
                             bool extended, bool record) {
  // Per-second: hot part (a, b, c, a2, l, l2), then the cold part (the exponent), then all.
  const Engine engine = engine_of(ctx);
  {
    ceres::Problem problem;
    add_rates(engine, problem, blocks, data.hot);
    if (data.cold_part.size() < kMinFuelSamples) add_totals(problem, blocks, data);
    problem.SetParameterBlockConstant(blocks.cold);
    add_priors(ctx, problem, blocks, start, extended);
    set_bounds(problem, blocks);
    solve(problem, 100);
  }
  const bool cold_fit = data.cold_part.size() >= kMinFuelSamples;
  if (cold_fit) {
    {
      ceres::Problem problem;
      add_rates(engine, problem, blocks, data.cold_part);
      problem.SetParameterBlockConstant(blocks.line);
      problem.SetParameterBlockConstant(blocks.shape);
      set_bounds(problem, blocks);
      solve(problem, 100);
    }
    ceres::Problem problem;
    add_rates(engine, problem, blocks, data.hot);
    add_rates(engine, problem, blocks, data.cold_part);
    add_totals(problem, blocks, data);
    add_priors(ctx, problem, blocks, start, extended);
    set_bounds(problem, blocks);
    solve(problem, 100);
  }
  if (!record) return "";
  std::string stages = format(extended ? "hot part (%zu samples): a, b, c, a2, l, l2"
                                       : "hot part (%zu samples): a, l, l2 (classic Willans line: b, c, a2 held at 0)",
                              data.hot.size());
  if (cold_fit) {
    stages += format("; cold part (%zu samples): cold exponent; then all together", data.cold_part.size());
  } else {
    ctx.refuse("willans.cold_exponent", format("%zu fuelled samples with a cold engine (coolant below %.0f °C); "
                                               "expected at least %zu",
                                               data.cold_part.size(), kColdEngineCoolant_c, kMinFuelSamples));
  }
  return stages;
}

}  // namespace lab2road::calibration
