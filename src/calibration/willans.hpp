// The Willans fit's parts (src/calibration/willans*.cpp), shared between them: the parameter blocks,
// the samples one simulation pass gives, and the steps that fit the blocks to them. Internal.
#pragma once

#include <string>
#include <vector>

#include "calibration/context.hpp"
#include "calibration/residuals.hpp"

namespace lab2road::calibration {

// Physical bounds of the Willans line's efficiency a and friction l (bar), and the cold exponent.
inline constexpr double kWillansLower[2] = {0.25, -6.0}, kWillansUpper[2] = {0.7, -0.8};
inline constexpr double kColdExponentBounds[2] = {0.5, 12.0};
inline constexpr double kColdScaleBounds[2] = {0.05, 20.0};

// The blocks Ceres fits: line {a, l}, shape {b, c, a2, l2}, cold {exponent t, scale k}.
struct WillansBlocks {
  double line[kLineSize];
  double shape[kShapeSize];
  double cold[kColdSize];
};
WillansBlocks blocks_of(const WillansParams& w);
void write_blocks(const WillansBlocks& blocks, WillansParams& w);

// The measured CO2 (g) of the trips' steps, split by the coolant the simulation has at each step's
// start: the warm engine's, within kWarmWithin_c of the Willans line's target, and the warm-up's.
struct WarmthSplit {
  double warm_g = 0.0, warm_up_g = 0.0;
};

// What one simulation of every trip with the current model gives the fit (willans_samples.cpp).
struct WillansData {
  std::vector<FuelSample> hot, cold_part;                 // measured per second, below / above kColdEngineCoolant_c
  std::vector<FuelSample> warm_samples, warm_up_samples;  // the same split by warm()
  std::vector<BagResidual> bag_residuals, trip_totals;    // per bag (no rate); per trip with a rate
  WarmthSplit measured_split;
};
WillansData collect_willans_data(const Context& ctx);

// Least squares on the blocks (willans_solves.cpp). `record`: the pass whose stage text and refusals
// count. Bags alone fit a, l and the exponent as far as their count allows; per-second rates fit the
// hot part, the cold part and all together, pulled towards the generic shape from `start`.
std::string solve_bags(Context& ctx, WillansBlocks& blocks, const WillansData& data, bool extended, bool record);
std::string solve_per_second(Context& ctx, WillansBlocks& blocks, const WillansData& data, const WillansParams& start,
                             bool extended, bool record);

// The trips' totals met exactly, and the cold penalty's shape told on the warm-up (willans_totals.cpp).
std::string meet_totals(const Context& ctx, WillansBlocks& blocks, const WillansData& data, bool record);

}  // namespace lab2road::calibration
