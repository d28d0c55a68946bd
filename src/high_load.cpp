#include "high_load.hpp"

#include <algorithm>

namespace lab2road {

namespace {
// (x − onset)/(1 − onset), clamped to 0..1.
inline double ramp(double x, double onset) { return std::clamp((x - onset) / (1.0 - onset), 0.0, 1.0); }
// The generic model's knock-and-enrichment at full load and idle speed (chosen on the even EPA US06 rows:
// docs/validation.md, "US06"), and the speed share where it fades to none: the Camry's measured fuel
// lacked 15–25 % at 70–90 % load up to 3000 rpm and 5–9 % above (docs/validation.md), a fade slower
// than the shape's.
constexpr double kGenericKnock = 0.3, kGenericKnockSpeedShare = 1.0;
}  // namespace

// The generic values. The shapes (onsets, knock's speed range, lags) from the physics and the literature
// (docs/model.md, "High load"): a modern gasoline engine is knock-limited from about half of its full-load
// BMEP at low speed (Heywood 2018, ch. 9.6; Kalghatgi 2014), less so as the speed rises and the end gas has
// less time to autoignite (none from 70 % of the speed range); a turbo's load beyond what the engine draws
// without boost (about half of its full load) waits for the turbine, and so does a diesel's smoke-limited
// fuelling. The sizes within physical bounds: knock costs at most 8–12 % of the fuel at full load and idle
// speed (10–20° of spark retard), enrichment at most 15–18 % at rated power (λ ≈ 0.85), a load step to full
// load at most 20–30 % while the boost or the wall film catches up. The generic model adds none of it
// (docs/model.md): the shape is what a calibration and the high_load effect scale.
HighLoadParams default_high_load(FuelType fuel, bool turbo) {
  HighLoadParams params;
  params.knock_onset_load = 0.5;      // knock-limited spark from half of the full-load BMEP at low speed
  params.knock_speed_share = 0.7;     // fading to none at 70 % of the speed range
  params.transient_onset_load = 0.5;  // what the engine delivers without boost (or wall film) to catch up
  if (fuel == FuelType::diesel) {
    // Lean at any load: no knock, no enrichment; the smoke limit and the turbo's lag cost fuel on steps.
    // No diesel row has a US06: the turbo gasoline's transient, not chosen on data.
    params.transient_max = 0.3;
    params.turbo_lag_s = 2.5;
    return params;
  }
  if (turbo) {
    // Downsized turbo engines run at high BMEP, closer to the knock limit, and protect the turbine with
    // fuel (Heywood 2018, ch. 9.6; Kalghatgi 2014); the boost builds over seconds.
    params.knock_max = 0.12;
    params.enrichment_max = 0.18;
    params.enrichment_onset_power = 0.6;
    params.transient_max = 0.3;
    params.turbo_lag_s = 2.5;
    return params;
  }
  params.knock_max = 0.08;
  params.enrichment_max = 0.15;
  params.enrichment_onset_power = 0.65;
  params.transient_max = 0.2;
  params.turbo_lag_s = 1.0;  // the wall film of port injection, not a turbo
  return params;
}

// The sizes: chosen on the even EPA US06 rows within the physical bounds above (docs/validation.md,
// "US06"); onsets and the knock's speed range as the shape's, so nothing below half load changes.
HighLoadParams generic_high_load(FuelType fuel, bool turbo) {
  HighLoadParams params = default_high_load(fuel, turbo);
  params.transient_max = 0.0;
  if (fuel == FuelType::diesel) return params;  // lean: no knock, no enrichment
  params.knock_max = kGenericKnock;
  params.knock_speed_share = kGenericKnockSpeedShare;
  return params;
}

double generic_high_load_conversion_factor(FuelType fuel, bool turbo) {
  if (fuel == FuelType::diesel) return 1.0;
  return turbo ? 1.1475 / 1.1460 : 1.1583 / 1.1568;  // fuel.cpp's a factors, refitted and before
}

HighLoadExtra high_load_extra(const HighLoadParams& params, double load_fraction, double power_fraction,
                              double speed_share, double lagged_load_fraction) {
  HighLoadExtra extra;
  const double knock_load = ramp(load_fraction, params.knock_onset_load);
  const double low_speed = std::clamp(1.0 - speed_share / params.knock_speed_share, 0.0, 1.0);
  extra.knock = params.knock_max * knock_load * knock_load * low_speed;
  const double power = ramp(power_fraction, params.enrichment_onset_power);
  extra.enrichment = params.enrichment_max * power * power;
  const double reached = std::max(lagged_load_fraction, params.transient_onset_load);
  extra.transient =
      params.transient_max * std::clamp((load_fraction - reached) / (1.0 - params.transient_onset_load), 0.0, 1.0);
  return extra;
}

double high_load_fuel_multiplier(const HighLoadParams& own, const HighLoadParams& shape, double strength,
                                 double load_fraction, double power_fraction, double speed_share,
                                 double lagged_load_fraction) {
  double multiplier = 1.0;
  if (adds_high_load(own)) {
    multiplier += high_load_extra(own, load_fraction, power_fraction, speed_share, lagged_load_fraction).total();
  }
  if (strength != 0.0) {
    multiplier +=
        strength * high_load_extra(shape, load_fraction, power_fraction, speed_share, lagged_load_fraction).total();
  }
  return multiplier;
}

double next_lagged_load_fraction(const HighLoadParams& params, double lagged_load_fraction, double load_fraction,
                                 double dt_s) {
  const double weight = dt_s / (params.turbo_lag_s + dt_s);
  return lagged_load_fraction + weight * (load_fraction - lagged_load_fraction);
}

}  // namespace lab2road
