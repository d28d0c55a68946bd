// The calibration's entry: the fits in the methodology's order (src/calibration/fits.hpp), each in its
// own file under src/calibration/, sharing one Context.
#include "calibration.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "calibration/context.hpp"
#include "calibration/fits.hpp"
#include "calibration/hybrid_ecms.hpp"
#include "calibration/hybrid_guard.hpp"
#include "calibration/hybrid_trace.hpp"
#include "generic_calibration.hpp"
#include "io/text_format.hpp"

namespace lab2road {

using namespace calibration;

namespace {

// A plug-in's test starts charge-sustaining within this of its target (UN GTR 15's charge-sustaining
// test starts at the state of charge the car sustains).
constexpr double kChargeSustainingStartMargin = 0.05;

bool only_time_shifts(const CalibrationResult& result) {
  return std::all_of(result.fitted.begin(), result.fitted.end(),
                     [](const FitRecord& r) { return r.component == "time_shift"; });
}

// Fits that depend on each other, run twice in turn; the second round's records replace the first's.
template <class Round>
void fit_twice_in_turn(Context& ctx, const std::string& what, Round fit_round) {
  for (int round = 0; round < 2; ++round) {
    const std::size_t fitted = ctx.result.fitted.size(), not_fitted = ctx.result.not_fitted.size();
    ctx.stage(what + ", round " + std::to_string(round + 1) + " of 2");
    fit_round(ctx);
    if (round == 0) {
      ctx.result.fitted.resize(fitted);
      ctx.result.not_fitted.resize(not_fitted);
    }
  }
}

// Coolant and fuel depend on each other: the warm-up follows the fuel burnt, the cold-start fuel
// the coolant.
void fit_thermal_and_willans(Context& ctx) {
  fit_twice_in_turn(ctx, "thermal model and Willans line", [](Context& c) {
    fit_thermal(c);
    fit_willans(c);
    fit_high_load(c);  // on the Willans line of this round; the next round's line includes it
  });
}

void apply_hybrid_fit(const HybridFit& fit, HybridParams& hybrid) {
  if (fit.equivalence_factor) hybrid.ecms.equivalence_factor = *fit.equivalence_factor;
  if (fit.target_soc) {
    hybrid.ecms.target_soc = *fit.target_soc;
    hybrid.ecms.half_window = ecms_half_window(hybrid, *fit.target_soc);
  }
  if (fit.penalty_gain) hybrid.ecms.penalty_gain = *fit.penalty_gain;
  if (fit.battery_resistance_ohm) hybrid.battery.resistance_ohm = *fit.battery_resistance_ohm;
  if (fit.battery_nominal_voltage_v) {
    hybrid.battery.capacity_kwh *= *fit.battery_nominal_voltage_v / hybrid.battery.nominal_voltage_v;
    hybrid.battery.nominal_voltage_v = *fit.battery_nominal_voltage_v;
  }
  if (fit.motor_loss_scale) hybrid.motor.loss_scale = *fit.motor_loss_scale;
  if (fit.engine_load_bmep_bar) hybrid.engine_load_bmep_bar = *fit.engine_load_bmep_bar;
  if (fit.warmup_engine_on_until_s) hybrid.warmup_engine_on_until_s = *fit.warmup_engine_on_until_s;
  if (fit.warmup_load_until_s) hybrid.warmup_load_until_s = *fit.warmup_load_until_s;
  if (fit.warmup_load_bmep_bar) hybrid.warmup_load_bmep_bar = *fit.warmup_load_bmep_bar;
}

// What a hybrid's fits leave to the generic model, with the reason: the conventional fits read an
// engine that runs whenever the car moves.
void refuse_conventional_fits(Context& ctx) {
  const std::string why = "not fitted for a hybrid yet: its engine stops while the car drives";
  ctx.refuse("thermal", why + " (the coolant's warm-up follows the engine's share of the demand)");
}

// The model file's fitted.hybrid: the values of the components fitted.
HybridFit hybrid_fit_of(const Context& ctx) {
  const HybridParams& h = ctx.params.hybrid;
  HybridFit fit;
  for (const FitRecord& r : ctx.result.fitted) {
    if (r.component == "battery") {
      fit.battery_resistance_ohm = h.battery.resistance_ohm;
      fit.battery_nominal_voltage_v = h.battery.nominal_voltage_v;
    }
    if (r.component == "motor") fit.motor_loss_scale = h.motor.loss_scale;
    if (r.component == "engine_load") fit.engine_load_bmep_bar = h.engine_load_bmep_bar;
    if (r.component == "engine_warmup") fit.warmup_engine_on_until_s = h.warmup_engine_on_until_s;
    if (r.component == "engine_warmup_load") {
      fit.warmup_load_until_s = h.warmup_load_until_s;
      fit.warmup_load_bmep_bar = h.warmup_load_bmep_bar;
    }
    if (r.component == "ecms") {
      fit.equivalence_factor = h.ecms.equivalence_factor;
      fit.target_soc = h.ecms.target_soc;
      fit.penalty_gain = h.ecms.penalty_gain;
    }
  }
  return fit;
}

// A plug-in is calibrated as a hybrid on a charge-sustaining test only: from a charge-depleting start
// its engine runs only where the motor or the battery fall short, so the ECMS's price and target are
// not read from its starts, and the depleting part is not separated from the sustaining one.
void check_charge_sustaining_start(const HybridParams& h) {
  const double ceiling = h.ecms.target_soc + kChargeSustainingStartMargin;
  if (h.initial_soc > ceiling) {
    throw CalibrationRefused(
        format("a plug-in hybrid is calibrated on a charge-sustaining test only: hybrid.initial_soc %.2f is above its "
               "charge-sustaining target %.2f + %.2f, a charge-depleting start whose depleting part cannot be fitted "
               "(issue 16 item 3); give a test started at the target",
               h.initial_soc, h.ecms.target_soc, kChargeSustainingStartMargin));
  }
}

// The energy management and the Willans line in turn, twice (each moves the other: the ECMS prices the
// fuel the line gives), each kept only where it lowers its error. The second round's records replace
// the first's; where the second refuses a refit, the first round's value stays, and its record with it.
void fit_hybrid_rounds(Context& ctx) {
  const std::size_t fitted = ctx.result.fitted.size(), not_fitted = ctx.result.not_fitted.size();
  std::vector<FitRecord> first_round;
  for (int round = 0; round < 2; ++round) {
    ctx.stage("energy management and Willans line, round " + std::to_string(round + 1) + " of 2");
    keep_if_lowered(ctx, "ecms", HybridFitMeasure::soc, fit_hybrid_ecms);
    keep_if_lowered(ctx, "willans", HybridFitMeasure::bags, fit_hybrid_fuel);
    if (round > 0) break;
    first_round.assign(ctx.result.fitted.begin() + static_cast<std::ptrdiff_t>(fitted), ctx.result.fitted.end());
    ctx.result.fitted.resize(fitted);
    ctx.result.not_fitted.resize(not_fitted);
  }
  for (const FitRecord& r : first_round) {
    const auto same = [&r](const FitRecord& s) { return s.component == r.component; };
    if (std::none_of(ctx.result.fitted.begin() + static_cast<std::ptrdiff_t>(fitted), ctx.result.fitted.end(), same))
      ctx.result.fitted.push_back(r);
  }
}

// What a charge-sustaining test cannot show of a plug-in.
void refuse_plug_in_fits(Context& ctx) {
  if (!ctx.params.hybrid.plug_in) return;
  ctx.refuse("charge_depleting",
             "a charge-sustaining test (started at the target) does not show the plug-in's charge-depleting "
             "operation, from a full battery down to the target: the window above the target is the generic one");
  ctx.refuse("charger", "a test on the road or the dyno does not show the charger's losses at the wall");
}

// A hybrid (src/calibration/fits.hpp): battery, motor, then the energy management and the engine's
// Willans line in turn, twice (each moves the other: the ECMS prices the fuel the line gives).
CalibrationResult calibrate_hybrid(const VehicleParams& generic, std::span<const MeasuredTrip> trips,
                                   const CalibrationOptions& options) {
  // No time shifts: the engine's speed of a hybrid correlates with the car's only while it runs, and a
  // shift found on it would move the engine's starts against the drive battery's current, which the
  // ECMS's fit compares them with. On the demo a shift of +3 s (correlation 0.68) was found, and with
  // it the bags' error was 7.3 g/km against 3.5 without (docs/calibration.md).
  CalibrationOptions unshifted = options;
  unshifted.max_time_shift_s = 0.0;
  Context ctx(generic, unshifted);
  ctx.stage("signals");
  for (const MeasuredTrip& m : trips) ctx.prepared.push_back(prepare(ctx, m));
  // The gears from the engine's speed where it runs: stopped, it says nothing of the gear.
  for (PreparedTrip& p : ctx.prepared) {
    for (double& rpm : p.trip.engine_speed_rpm) {
      if (rpm < kHybridEngineOn_rpm) rpm = kNaN;
    }
  }
  ctx.stage("gears");
  fit_gears(ctx);
  // Each fit kept only where it lowers its own test's error (calibration/hybrid_guard.hpp): the ones
  // before the energy management by the error they leave after it and the Willans line, in groups (the
  // light load lightens the held load; one rest of the calibration per group and one with all).
  ctx.stage("drive battery, 12 V consumers, motor efficiency, engine load; energy management and Willans line");
  const auto on_bags = HybridFitMeasure::bags;
  keep_groups_that_lower_error(
      ctx,
      {{{{"battery", fit_hybrid_battery}}, on_bags},
       // The 12 V consumers before the motor's fit: the cells' power it compares carries their load.
       {{{"electrics", fit_hybrid_electrics}}, on_bags},
       {{{"motor", fit_hybrid_motor}}, on_bags},
       {{{"engine_warmup", fit_hybrid_warmup}}, on_bags},
       {{{"engine_load", fit_hybrid_load}, {"engine_warmup_load", fit_hybrid_warmup_load}}, on_bags}},
      fit_hybrid_rounds);
  refuse_conventional_fits(ctx);
  refuse_plug_in_fits(ctx);
  ctx.result.values.hybrid = hybrid_fit_of(ctx);
  ctx.stage("fit quality");
  compute_quality(ctx);
  ctx.result.params = ctx.params;
  return std::move(ctx.result);
}

}  // namespace

void apply_calibration(const CalibratedValues& values, VehicleParams& params) {
  if (values.willans) params.willans = *values.willans;
  if (values.idle_speed_rpm) params.engine.idle_speed_rpm = *values.idle_speed_rpm;
  if (values.gears && !values.gears->ratios.empty()) {
    GearboxParams& gearbox = params.gearbox;
    const GearStrategy& gears = *values.gears;
    gearbox.gear_count = static_cast<int>(std::min<std::size_t>(gears.ratios.size(), kMaxCalibratedGears));
    for (int g = 0; g < gearbox.gear_count; ++g) {
      const auto i = static_cast<std::size_t>(g);
      gearbox.ratios[i] = gears.ratios[i];
      gearbox.upshift_speed_mps[i] = i < gears.upshift_speed_mps.size() ? gears.upshift_speed_mps[i] : 1e9;
      gearbox.downshift_speed_mps[i] = i < gears.downshift_speed_mps.size() ? gears.downshift_speed_mps[i] : 0.0;
    }
    if (gears.manual_min_drive_share) {
      gearbox.shift_by_speed_table = false;
      gearbox.manual_min_drive_share = *gears.manual_min_drive_share;
    } else {
      gearbox.shift_by_speed_table = true;
      gearbox.shift_load_gain = gears.shift_load_gain;
    }
  }
  if (values.thermal) params.thermal = *values.thermal;
  if (values.electric_load_w) params.electrics.electric_load_w = *values.electric_load_w;
  if (values.fuel_cut_delay_s) params.engine.fuel_cut_delay_s = *values.fuel_cut_delay_s;
  if (values.trace_acceleration_smoothing) params.trace_acceleration_smoothing = *values.trace_acceleration_smoothing;
  if (values.converter_stall_speed_rpm) params.drivetrain.converter_stall_speed_rpm = *values.converter_stall_speed_rpm;
  if (values.converter_standstill_torque_nm)
    params.drivetrain.converter_standstill_torque_nm = *values.converter_standstill_torque_nm;
  if (values.hybrid) apply_hybrid_fit(*values.hybrid, params.hybrid);
  if (values.high_load) params.high_load = *values.high_load;
  if (values.start_stop) {
    params.electrics.start_stop = values.start_stop->enabled;
    if (values.start_stop->enabled) {
      params.electrics.start_stop_activation_s = values.start_stop->activation_s;
      params.electrics.start_stop_min_coolant_c = values.start_stop->min_coolant_c;
    }
  }
}

CalibrationResult calibrate(const VehicleParams& generic, std::span<const MeasuredTrip> trips,
                            const CalibrationOptions& options) {
  if (trips.empty()) throw CalibrationRefused("no trips to calibrate on");
  if (generic.powertrain == Powertrain::electric) {
    throw CalibrationRefused("an electric powertrain burns no fuel: there is no CO2 or fuel model to fit");
  }
  if (generic.powertrain == Powertrain::plugin_hybrid) check_charge_sustaining_start(generic.hybrid);
  if (is_hybrid(generic.powertrain)) return calibrate_hybrid(generic, trips, options);
  Context ctx(generic, options);
  ctx.stage("signals and time shifts");
  for (const MeasuredTrip& m : trips) ctx.prepared.push_back(prepare(ctx, m));
  ctx.stage("idle speed and gears");
  fit_idle_speed(ctx);
  fit_gears(ctx);
  fit_converter_stall(ctx);
  ctx.stage("electrics and start-stop");
  fit_electrics(ctx);
  fit_start_stop(ctx);
  fit_thermal_and_willans(ctx);
  ctx.stage("trace smoothing, converter drag and fuel cut-off delay");
  fit_trace_smoothing(ctx);
  fit_converter_drag(ctx);
  fit_fuel_cut_delay(ctx);
  if (ctx.result.fitted.empty() || only_time_shifts(ctx.result)) {
    std::string reasons;
    for (const NotFitted& nf : ctx.result.not_fitted) reasons += "\n  " + nf.component + ": " + nf.reason;
    throw CalibrationRefused("nothing could be fitted from the data:" + reasons);
  }
  ctx.stage("fit quality");
  compute_quality(ctx);
  ctx.result.params = ctx.params;
  return std::move(ctx.result);
}

CalibrationResult calibrate_spec(const VehicleSpec& spec, std::span<const MeasuredTrip> trips,
                                 CalibrationOptions options) {
  options.trust_spec_ratios = !spec.transmission.ratios.empty();
  options.spec_gear_count = spec.transmission.gears.value_or(0);
  return calibrate(generic_calibration(spec).params, trips, options);
}

}  // namespace lab2road
