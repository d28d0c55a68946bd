// The Willans fit's samples: one simulation of each trip with the current model, its fuelled steps
// split by the coolant, the trips' totals and the bags as residuals.
#include "calibration/willans.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/text_format.hpp"
#include "signal_quality.hpp"
#include "units.hpp"
#include "validation.hpp"

namespace lab2road::calibration {

namespace {

// The warm engine: coolant within this of the Willans line's target (the warm-up's long tail above
// 70 °C belongs to the cold penalty).
constexpr double kWarmWithin_c = 5.0;

// Per trip, from one simulation with the current model: its fuelled steps, for the Willans fit, and
// the measured CO2 of all its steps split by warmth (empty without a per-second rate).
struct FuelSteps {
  std::vector<FuelSample> fuelled;
  WarmthSplit measured;
};

bool warm(const Context& ctx, double coolant_c) {
  return coolant_c >= ctx.params.willans.target_coolant_c - kWarmWithin_c;
}

FuelSteps fuel_steps(const Context& ctx, const PreparedTrip& p, const TripResult& sim) {
  const Trip& t = p.trip;
  FuelSteps steps;
  const double co2_per_fuel = ctx.params.fuel_constants.co2_g_per_fuel_g;
  const std::vector<std::size_t> at = step_samples(t, sim);
  for (std::size_t s = 0; s < sim.history.size(); ++s) {
    const StepRecord& r = sim.history[s];
    const std::size_t k = at[s];
    const double next_s = s + 1 < sim.history.size() ? sim.history[s + 1].time_s : t.time_s.back();
    // The coolant at the step's start, as the step uses it.
    const double coolant_c = s == 0 ? sim.start_coolant_c : sim.history[s - 1].output.coolant_c;
    if (p.co2_usable && std::isfinite(p.co2_gps[k])) {
      (warm(ctx, coolant_c) ? steps.measured.warm_g : steps.measured.warm_up_g) += p.co2_gps[k] * (next_s - r.time_s);
    }
    if (!r.output.engine_on || r.output.fuel_cut) continue;
    FuelSample f;
    f.speed_rpm = r.output.engine_speed_rpm;
    f.bmep_bar = bmep_bar(std::max(0.0, r.output.engine_power_kw), f.speed_rpm, ctx.params.engine.capacity_cc);
    f.cm_mps = mean_piston_speed_mps(ctx.params.engine.stroke_mm, f.speed_rpm);
    f.coolant_c = coolant_c;
    f.tn = normalised_coolant(coolant_c, ctx.params.willans.target_coolant_c);
    // The step's winter scale, as the model applies it: a trip started below 23 °C fits the same k.
    f.winter_scale = winter_cold_scale(ctx.params.willans, sim.start_coolant_c);
    f.duration_s = next_s - r.time_s;
    f.measured_fuel_gps = p.co2_usable ? p.co2_gps[k] / co2_per_fuel : kNaN;
    f.high_load_multiplier = r.output.high_load_multiplier;
    for (std::size_t b = 0; b < p.source->bags.size(); ++b) {
      if (r.time_s >= p.source->bags[b].start_s && r.time_s < p.source->bags[b].end_s) f.bag = static_cast<int>(b);
    }
    steps.fuelled.push_back(f);
  }
  return steps;
}

}  // namespace

WillansData collect_willans_data(const Context& ctx) {
  const double capacity = ctx.params.engine.capacity_cc, lhv = ctx.params.fuel_constants.lower_heating_value_kj_per_kg;
  const double co2_per_fuel = ctx.params.fuel_constants.co2_g_per_fuel_g;
  WillansData data;
  for (const PreparedTrip& p : ctx.prepared) {
    const FuelSteps steps = fuel_steps(ctx, p, simulate(ctx.params, p.trip, ctx.options.simulation, true));
    const std::vector<FuelSample>& samples = steps.fuelled;
    if (p.co2_usable) {
      data.measured_split.warm_g += steps.measured.warm_g;
      data.measured_split.warm_up_g += steps.measured.warm_up_g;
      for (const FuelSample& f : samples) {
        if (!std::isfinite(f.measured_fuel_gps)) continue;
        (f.coolant_c < kColdEngineCoolant_c ? data.cold_part : data.hot).push_back(f);
        (warm(ctx, f.coolant_c) ? data.warm_samples : data.warm_up_samples).push_back(f);
      }
      // The trip's total as one more residual: per-second noise and delays must not bias the g/km.
      BagResidual total{{}, 0.0, 0.0, co2_per_fuel, capacity, lhv};
      for (const FuelSample& f : samples) {
        if (!std::isfinite(f.measured_fuel_gps)) continue;
        total.samples.push_back(f);
      }
      const TripIntegral whole = integrate_trip(p.trip, p.co2_gps, p.trip.time_s.front(), p.trip.time_s.back());
      const double measured_g = whole.co2_g;
      total.distance_km = whole.distance_km;
      if (total.distance_km > 0.0 && measured_g > 0.0) {
        total.measured_gkm = measured_g / total.distance_km;
        total.weight = std::sqrt(static_cast<double>(total.samples.size()));
        data.trip_totals.push_back(std::move(total));
      }
    } else {
      for (std::size_t b = 0; b < p.source->bags.size(); ++b) {
        const Bag& bag = p.source->bags[b];
        BagResidual residual{{}, 0.0, bag.co2_gkm, co2_per_fuel, capacity, lhv};
        for (const FuelSample& f : samples) {
          if (f.bag == static_cast<int>(b)) residual.samples.push_back(f);
        }
        residual.distance_km = integrate_trip(p.trip, {}, bag.start_s, bag.end_s).distance_km;
        if (residual.distance_km > 0.0) data.bag_residuals.push_back(std::move(residual));
      }
    }
  }
  return data;
}

WillansBlocks blocks_of(const WillansParams& w) {
  return {{w.a, w.l}, {w.b, w.c, w.a2, w.l2}, {w.cold_exponent, w.cold_scale}};
}

void write_blocks(const WillansBlocks& blocks, WillansParams& w) {
  w.a = blocks.line[0];
  w.l = blocks.line[1];
  w.b = blocks.shape[0];
  w.c = blocks.shape[1];
  w.a2 = blocks.shape[2];
  w.l2 = blocks.shape[3];
  w.cold_exponent = blocks.cold[0];
  w.cold_scale = blocks.cold[1];
}

}  // namespace lab2road::calibration
