// A torque converter's stall speed, from the engine speed at launch.
#include "calibration/fits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "calibration/context.hpp"
#include "io/text_format.hpp"
#include "signal_quality.hpp"
#include "units.hpp"

namespace lab2road::calibration {

namespace {

// The converter's stall speed tried, as factors on the generic; a factor must lower the engine-speed
// error at launch by this share to replace the generic.
constexpr double kConverterStallFactors[] = {0.5, 0.6, 0.7, 0.85, 1.15, 1.3};

}  // namespace

// A torque converter's slip below lock-up, from the engine speed while the car accelerates there: the
// stall speed (docs/model.md) of the generic converter scaled, whichever factor reproduces the measured
// engine speed best, kept at the generic unless 1 % better. CO2MPAS, too, identifies its converter on
// the engine speed.
void fit_converter_stall(Context& ctx) {
  if (!ctx.params.drivetrain.torque_converter) return;  // a clutch: nothing to fit
  if (!ctx.any_engine_speed()) {
    ctx.refuse("converter", "no usable engine_speed_rpm signal: the converter's slip needs the engine speed");
    return;
  }
  const double generic_rpm = ctx.params.drivetrain.converter_stall_speed_rpm;
  std::size_t samples = 0;
  const auto launch_rpm_mae = [&] {
    double sum = 0.0;
    samples = 0;
    for (const PreparedTrip& p : ctx.prepared) {
      if (!p.engine_speed_usable) continue;
      const Trip& t = p.trip;
      const SimulatedSignals s = simulated_per_sample(t, simulate(ctx.params, t, ctx.options.simulation, true));
      for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const bool open_and_pulling = t.speed_kmh[i] > 0.0 &&
                                      kmh_to_mps(t.speed_kmh[i]) < ctx.params.drivetrain.converter_lockup_speed_mps &&
                                      t.speed_kmh[i + 1] > t.speed_kmh[i];
        if (!open_and_pulling || !std::isfinite(t.engine_speed_rpm[i]) || !std::isfinite(s.engine_speed_rpm[i]))
          continue;
        sum += std::abs(s.engine_speed_rpm[i] - t.engine_speed_rpm[i]);
        ++samples;
      }
    }
    return samples > 0 ? sum / static_cast<double>(samples) : 0.0;
  };
  const double generic_mae = launch_rpm_mae();
  if (samples < kMinFuelSamples) {
    ctx.refuse("converter", format("%zu samples accelerating below the converter's lock-up with the engine speed "
                                   "measured; expected at least %zu",
                                   samples, kMinFuelSamples));
    return;
  }
  double best_rpm = generic_rpm, best_mae = generic_mae;
  for (const double factor : kConverterStallFactors) {
    ctx.params.drivetrain.converter_stall_speed_rpm = factor * generic_rpm;
    const double mae = launch_rpm_mae();
    if (mae < best_mae) {
      best_mae = mae;
      best_rpm = factor * generic_rpm;
    }
  }
  if (best_mae > (1.0 - kConverterMinGain) * generic_mae) best_rpm = generic_rpm, best_mae = generic_mae;
  ctx.params.drivetrain.converter_stall_speed_rpm = best_rpm;
  ctx.result.values.converter_stall_speed_rpm = best_rpm;
  ctx.result.fitted.push_back({"converter", "drivetrain.converter_stall_speed_rpm",
                               format("engine_speed_rpm accelerating below lock-up (%zu samples)", samples),
                               format("%.0f rpm (generic %.0f); engine speed MAE there %.0f rpm, %.0f at the generic",
                                      best_rpm, generic_rpm, best_mae, generic_mae)});
}

}  // namespace lab2road::calibration
