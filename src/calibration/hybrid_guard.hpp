// The rule every hybrid fit passes: it is kept only where it lowers the error on the test it was
// fitted on (the bags' CO2; the energy management's, the state of charge), else the value before it
// stays and not_fitted gives both errors. The fits before the energy management read signals (the
// battery's voltage and current, the engine's load) that turn into CO2 only through the energy
// management and the Willans line fitted after them: they are judged by the error they leave at the
// end of the calibration (a held load read right from its samples put the P2 generator car's model
// 16 % off its own lab test, docs/validation.md). Internal to the calibration.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "calibration/context.hpp"

namespace lab2road::calibration {

// What a fit is judged by.
enum class HybridFitMeasure {
  bags,  // the bags' CO2: rms of the relative errors, % (the Willans fit's own objective)
  soc,   // the drive battery's state of charge: rms against the measured, points
};

// The model's errors on the calibration's trips; NaN where the trips give none (no bags).
struct HybridFitErrors {
  double bags_pct = kNaN, soc_points = kNaN;
  double of(HybridFitMeasure measure) const { return measure == HybridFitMeasure::bags ? bags_pct : soc_points; }
};

HybridFitErrors hybrid_fit_errors(const VehicleParams& params, const Context& ctx);

// The rule: the error after the fit is below the one before, or the same to 1e-9 (the fit changed
// nothing the test sees: a second round landing on the first's values). Nothing to compare before
// (NaN): kept; nothing after: refused.
bool fit_lowers_error(double before, double after);

using HybridFitStep = std::function<void(Context&)>;

// Runs `fit`; where it fitted (added a record) but did not lower its measure, the context's model and
// records are put back as before it and `component` is refused with the two errors.
void keep_if_lowered(Context& ctx, const std::string& component, HybridFitMeasure measure, const HybridFitStep& fit);

// Fits judged together by the error they leave after the rest of the calibration, and the measure.
struct HybridFitGroup {
  std::vector<std::pair<std::string, HybridFitStep>> fits;  // component, fit; run in this order
  HybridFitMeasure measure;
};

// The groups' fits, then `rest` (the energy management and the Willans line). Each group in turn,
// from the last to the first, is left out, the others kept so far in: where the calibration without it has an error at
// most the one with it (fit_lowers_error fails), it stays out and its fits are refused with both errors. The context
// ends as the last calibration kept; one `rest` per group and one with all of them.
void keep_groups_that_lower_error(Context& ctx, const std::vector<HybridFitGroup>& groups, const HybridFitStep& rest);

}  // namespace lab2road::calibration
