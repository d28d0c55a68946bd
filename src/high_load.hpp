// High load: what an engine does near full load that the Willans line, fitted at light and part load,
// does not extrapolate to. Three fuel extras on top of the Willans fuel, each a fraction of it:
//   knock:      spark retarded from its best timing at high load and low speed (gasoline only);
//   enrichment: a rich mixture near full power to protect the exhaust valves, catalyst and turbine;
//   transient:  a fast step up in load beyond what the lagging boost (or the wall film of a port
//               injector) follows: the extra fuel of the step until the engine's load catches up.
// fuel = willans fuel · (1 + own extra + strength·shape extra), each the sum knock + enrichment + transient
// (high_load_fuel_multiplier); each extra is zero below its onset and at most its maximum, so the whole is
// bounded (docs/model.md, "High load").
#pragma once

#include "fuel.hpp"

namespace lab2road {

struct HighLoadParams {
  // Knock: extra = knock_max·ramp(load; knock_onset_load)²·(1 − speed_share/knock_speed_share)⁺, load the
  // fraction of full-load power at that speed, speed_share (n − idle)/(rated − idle).
  double knock_max = 0.0;          // fraction of the fuel at full load and idle speed
  double knock_onset_load = 0.7;   // fraction of full load where spark retard begins
  double knock_speed_share = 0.6;  // above this share of the speed range knock no longer limits timing
  // Enrichment: extra = enrichment_max·ramp(power; enrichment_onset_power)², power a fraction of rated power.
  double enrichment_max = 0.0;           // fraction of the fuel at rated power (λ ≈ 1/(1 + max))
  double enrichment_onset_power = 0.75;  // fraction of rated power where the mixture is enriched
  // Transient: the load lags its demand with the time constant turbo_lag_s; extra =
  // transient_max·ramp(load − max(lagged load, transient_onset_load)).
  double transient_max = 0.0;         // fraction of the fuel for a step from the onset to full load
  double transient_onset_load = 0.5;  // fraction of full load below which a step costs nothing
  double turbo_lag_s = 1.0;           // time constant of the load's response to a step
};

// The extras' shape by engine type: what a calibration scales where its trips reach high load and the
// high_load effect scales on a model without an extra (docs/model.md, "High load").
HighLoadParams default_high_load(FuelType fuel, bool turbo);

// The extra the generic model carries (and a calibration keeps where its trips do not reach high load):
// the shape's knock and enrichment, sized on the even EPA US06 rows (docs/validation.md, "US06"); no
// transient, which fires on every drive-off of the light cycles. Diesel: none (no diesel US06 row).
HighLoadParams generic_high_load(FuelType fuel, bool turbo);

// The factor on the generic Willans line's a (default_willans) that goes with generic_high_load: the
// gasoline a refitted on FTP-75 and HWFET with the extra in place, which adds 0.12–0.14 % there
// (docs/validation.md, "US06"). A model without the extra (a hybrid: its step has none) keeps 1.
double generic_high_load_conversion_factor(FuelType fuel, bool turbo);

// The three extras and their sum, fractions of the Willans fuel.
struct HighLoadExtra {
  double knock = 0.0, enrichment = 0.0, transient = 0.0;
  double total() const { return knock + enrichment + transient; }
};

// load_fraction: engine power over full-load power at this speed (0..1); power_fraction: over rated power;
// speed_share: (n − idle)/(rated − idle); lagged_load_fraction: the load the engine has reached (state).
HighLoadExtra high_load_extra(const HighLoadParams& params, double load_fraction, double power_fraction,
                              double speed_share, double lagged_load_fraction);

// The lagged load after dt_s, following load_fraction with the time constant turbo_lag_s (implicit, so the
// result does not depend on the step length's size beyond the time constant).
double next_lagged_load_fraction(const HighLoadParams& params, double lagged_load_fraction, double load_fraction,
                                 double dt_s);

// Whether the params add any extra (a calibration fitted one above zero).
inline bool adds_high_load(const HighLoadParams& params) {
  return params.knock_max > 0.0 || params.enrichment_max > 0.0 || params.transient_max > 0.0;
}

// The multiplier on the Willans fuel: 1 + the model's own extra (`own`: the generic model's, or what a
// calibration fitted; none where all its maxima are 0) + strength·its engine type's shape (`shape`), the
// high_load effect's strength. Strength 0 is the model as it is; every model, with an extra of its own
// or without, takes the same shape on top, the transient of fast load steps included, which the generic
// extra leaves out (docs/diagnosis.md). Scaling the generic extra instead (factor 1 + strength, as
// first written) left the generator's gasoline manual 69 % of its hidden high-load gap closed, 79 % with
// the shape (docs/validation.md).
double high_load_fuel_multiplier(const HighLoadParams& own, const HighLoadParams& shape, double strength,
                                 double load_fraction, double power_fraction, double speed_share,
                                 double lagged_load_fraction);

// The params whose lag the engine's lagged load follows: the model's own extra's, else the shape's.
inline const HighLoadParams& high_load_lag_params(const HighLoadParams& own, const HighLoadParams& shape) {
  return adds_high_load(own) ? own : shape;
}

}  // namespace lab2road
