#include "gearbox.hpp"

#include <algorithm>
#include <cmath>

#include "road_load.hpp"

namespace lab2road {

std::string_view to_string(TransmissionType type) {
  switch (type) {
    case TransmissionType::automatic:
      return "automatic";
    case TransmissionType::dct:
      return "dct";
    case TransmissionType::cvt:
      return "cvt";
    case TransmissionType::manual:
      break;
  }
  return "manual";
}

namespace {

// The WLTP minimum engine speeds: idle in 1st, 0.9·idle in 2nd, idle + a share of the range above.
double manual_min_speed_rpm(const GearboxParams& gearbox, const EngineParams& engine, int gear) {
  if (gear == 1) return engine.idle_speed_rpm;
  if (gear == 2) return 0.9 * engine.idle_speed_rpm;
  return engine.idle_speed_rpm + gearbox.manual_min_drive_share * (engine.rated_speed_rpm - engine.idle_speed_rpm);
}

bool covers_demand(const GearboxParams& gearbox, const EngineParams& engine, double speed_rpm, double demand_kw) {
  return demand_kw <= gearbox.power_reserve * full_load_power_kw(engine, std::max(speed_rpm, engine.idle_speed_rpm));
}

int choose_manual(const GearboxParams& gearbox, const EngineParams& engine, double rpm_per_mps, const GearState& state,
                  double speed_mps, double accel_mps2, double demand_kw) {
  const auto allowed = [&](int gear) {
    const double speed_rpm = speed_mps * rpm_per_mps * gearbox.ratios[gear - 1];
    return speed_rpm >= manual_min_speed_rpm(gearbox, engine, gear) && speed_rpm <= engine.max_gear_speed_rpm &&
           covers_demand(gearbox, engine, speed_rpm, demand_kw);
  };
  int best = 0;
  for (int gear = gearbox.gear_count; gear >= 1; --gear) {
    if (allowed(gear)) {
      best = gear;
      break;
    }
  }
  if (best == 0) {
    // Below 1st gear's idle speed: the clutch slips to drive off, and is open when slowing to a stop.
    if (accel_mps2 < 0.0 && speed_mps * rpm_per_mps * gearbox.ratios[0] < engine.idle_speed_rpm) return 0;
    // Above every gear's power at high speed: the lowest gear that does not over-rev; when every gear
    // does (a trace beyond the car's top speed), the top gear, the least.
    best = gearbox.gear_count;
    for (int gear = 1; gear <= gearbox.gear_count; ++gear) {
      if (speed_mps * rpm_per_mps * gearbox.ratios[gear - 1] <= engine.max_gear_speed_rpm) {
        best = gear;
        break;
      }
    }
  }
  if (state.gear >= 1 && best != state.gear && state.time_in_gear_s < gearbox.min_gear_hold_s && allowed(state.gear)) {
    return state.gear;  // hold the gear: no shift within the minimum time while the gear still works
  }
  return best;
}

int choose_automatic(const GearboxParams& gearbox, const EngineParams& engine, double rpm_per_mps,
                     const GearState& state, double speed_mps, double accel_mps2, double demand_kw) {
  const int top = gearbox.gear_count;
  int gear = std::clamp(state.gear, 1, top);
  const double load = std::clamp(demand_kw / engine.rated_power_kw, 0.0, 1.0);
  const double threshold_scale = 1.0 + gearbox.shift_load_gain * load;
  const auto gear_rpm = [&](int g) { return speed_mps * rpm_per_mps * gearbox.ratios[g - 1]; };
  // The shift map's load axis (generic gearboxes only: a calibrated table has its own load gain).
  const double kickdown_share =
      gearbox.shift_by_speed_table || accel_mps2 * speed_mps < gearbox.kickdown_accel_power_m2ps3
          ? 1.0
          : gearbox.kickdown_load_share;
  const auto too_loaded = [&](int g) {
    return kickdown_share < 1.0 &&
           demand_kw > kickdown_share * full_load_power_kw(engine, std::max(gear_rpm(g), engine.idle_speed_rpm));
  };
  while (gear < top && speed_mps > gearbox.upshift_speed_mps[gear - 1] * threshold_scale &&
         covers_demand(gearbox, engine, gear_rpm(gear + 1), demand_kw) && !too_loaded(gear + 1)) {
    ++gear;
  }
  while (gear > 1 && speed_mps < gearbox.downshift_speed_mps[gear - 1] * threshold_scale) --gear;
  // Kick-down: the highest lower gear that delivers the power without over-revving.
  while (gear > 1 && !covers_demand(gearbox, engine, gear_rpm(gear), demand_kw) &&
         gear_rpm(gear - 1) <= engine.max_gear_speed_rpm) {
    --gear;
  }
  // Load-axis kick-down: a lower gear while the engine turns below rated speed there, where it has
  // more power and the same power comes at a lower BMEP.
  while (gear > 1 && too_loaded(gear) && gear_rpm(gear - 1) <= engine.rated_speed_rpm) --gear;
  while (gear < top && gear_rpm(gear) > engine.max_gear_speed_rpm) ++gear;
  return gear;
}

}  // namespace

GearChoice choose_gear(const GearboxParams& gearbox, const EngineParams& engine, double rpm_per_mps_per_ratio,
                       GearState& state, double speed_mps, double accel_mps2, double demand_kw, double dt_s) {
  int gear = 0;
  double gearbox_speed_rpm = 0.0;
  if (speed_mps >= kStandstillSpeed_mps) {
    if (gearbox.type == TransmissionType::cvt) {
      const double low_rpm = speed_mps * rpm_per_mps_per_ratio * gearbox.ratios[1];
      const double high_rpm = speed_mps * rpm_per_mps_per_ratio * gearbox.ratios[0];
      const double line_rpm = gearbox.cvt_base_speed_rpm + gearbox.cvt_speed_per_kw_rpm * std::max(0.0, demand_kw);
      gear = 1;
      gearbox_speed_rpm = std::clamp(line_rpm, low_rpm, std::max(low_rpm, high_rpm));
    } else {
      gear = gearbox.type == TransmissionType::manual && !gearbox.shift_by_speed_table
                 ? choose_manual(gearbox, engine, rpm_per_mps_per_ratio, state, speed_mps, accel_mps2, demand_kw)
                 : choose_automatic(gearbox, engine, rpm_per_mps_per_ratio, state, speed_mps, accel_mps2, demand_kw);
      if (gear > 0) gearbox_speed_rpm = speed_mps * rpm_per_mps_per_ratio * gearbox.ratios[gear - 1];
    }
  }
  state.time_in_gear_s = gear == state.gear ? state.time_in_gear_s + dt_s : dt_s;
  state.gear = gear;
  return {gear, gearbox_speed_rpm};
}

double typical_ratio_spread(int gear_count) {
  // First / top gear ratio of production gearboxes by gear count; 12: a heavy truck's automated
  // gearbox (ZF TraXon 12, direct drive, 16.69 to 1.00), 11 between.
  static constexpr std::array<double, kMaxGears + 1> spread{1.0, 1.0, 1.8, 2.6, 3.4,  4.3, 5.3,
                                                            6.3, 7.0, 8.5, 9.5, 13.0, 16.7};
  return spread[static_cast<std::size_t>(std::clamp(gear_count, 1, kMaxGears))];
}

std::vector<double> generic_gear_ratios(int gear_count, double top_gear_ratio) {
  std::vector<double> ratios(static_cast<std::size_t>(gear_count));
  const double spread = typical_ratio_spread(gear_count);
  for (int gear = 1; gear <= gear_count; ++gear) {
    const double exponent = gear_count > 1 ? double(gear_count - gear) / (gear_count - 1) : 0.0;
    ratios[static_cast<std::size_t>(gear - 1)] = top_gear_ratio * std::pow(spread, exponent);
  }
  return ratios;
}

void set_generic_shift_speeds(GearboxParams& gearbox, double rpm_per_mps_per_ratio, double upshift_engine_rpm,
                              double downshift_engine_rpm) {
  for (int gear = 1; gear <= gearbox.gear_count; ++gear) {
    const double rpm_per_mps = rpm_per_mps_per_ratio * gearbox.ratios[gear - 1];
    const double next_rpm_per_mps = gear < gearbox.gear_count ? rpm_per_mps_per_ratio * gearbox.ratios[gear] : 0.0;
    gearbox.upshift_speed_mps[gear - 1] = next_rpm_per_mps > 0.0 ? upshift_engine_rpm / next_rpm_per_mps : 1e9;
    gearbox.downshift_speed_mps[gear - 1] = gear > 1 ? downshift_engine_rpm / rpm_per_mps : 0.0;
  }
}

}  // namespace lab2road
