// The calibration's entry: the fits in the methodology's order (src/calibration/fits.hpp), each in its
// own file under src/calibration/, sharing one Context.
#include "calibration.hpp"

#include <algorithm>

#include "calibration/context.hpp"
#include "calibration/fits.hpp"
#include "generic_calibration.hpp"

namespace lab2road {

using namespace calibration;

namespace {

bool only_time_shifts(const CalibrationResult& result) {
  return std::all_of(result.fitted.begin(), result.fitted.end(),
                     [](const FitRecord& r) { return r.component == "time_shift"; });
}

// Coolant and fuel depend on each other: the warm-up follows the fuel burnt, the cold-start fuel
// the coolant. Fitted twice, in turn; the second round's records replace the first's.
void fit_thermal_and_willans(Context& ctx) {
  for (int round = 0; round < 2; ++round) {
    const std::size_t fitted = ctx.result.fitted.size(), not_fitted = ctx.result.not_fitted.size();
    ctx.stage(round == 0 ? "thermal model and Willans line, round 1 of 2"
                         : "thermal model and Willans line, round 2 of 2");
    fit_thermal(ctx);
    fit_willans(ctx);
    fit_high_load(ctx);  // on the Willans line of this round; the next round's line includes it
    if (round == 0) {
      ctx.result.fitted.resize(fitted);
      ctx.result.not_fitted.resize(not_fitted);
    }
  }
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
  if (values.hybrid) {
    params.hybrid.ecms.equivalence_factor = values.hybrid->equivalence_factor;
    params.hybrid.battery.resistance_ohm = values.hybrid->battery_resistance_ohm;
    params.hybrid.motor.loss_scale = values.hybrid->motor_loss_scale;
  }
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
  if (is_hybrid(generic.powertrain)) {
    throw CalibrationRefused(
        "a hybrid's calibration (ECMS, battery resistance, motor efficiency) is not implemented yet; its fuel "
        "is not the conventional model's to fit");
  }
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
