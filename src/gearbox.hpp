// Gear choice: manual (WLTP-style rules), automatic and DCT (shift speeds per gear), CVT (an engine
// speed operating line); and generic gear ratios for a spec without them.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "engine.hpp"

namespace lab2road {

enum class TransmissionType { manual, automatic, dct, cvt };
std::string_view to_string(TransmissionType type);

// A heavy truck's automated gearbox has 12 gears (docs/model.md, "Heavy-duty vehicles").
inline constexpr int kMaxGears = 12;
// The most gears a calibration identifies from measured engine speed (cars' gearboxes).
inline constexpr int kMaxCalibratedGears = 10;

struct GearboxParams {
  TransmissionType type = TransmissionType::manual;
  int gear_count = 6;
  std::array<double, kMaxGears> ratios{};  // gearbox ratios, 1st to top (CVT: lowest, highest)
  // Automatic and DCT: vehicle speed for the shift from gear g to g+1 (up) and from g to g−1 (down),
  // at light load; `shift_load_gain` raises both by that fraction at full load.
  std::array<double, kMaxGears> upshift_speed_mps{};
  std::array<double, kMaxGears> downshift_speed_mps{};
  double shift_load_gain = 0.6;
  // A calibrated gear strategy: every gearbox type (manual too) shifts by the speed table above.
  bool shift_by_speed_table = false;
  double min_gear_hold_s = 2.0;           // manual: a gear is held at least this long
  double manual_min_drive_share = 0.125;  // manual, 3rd gear up: n ≥ idle + share·(rated − idle) (WLTP: 0.125)
  double power_reserve = 0.9;             // a gear is allowed when this share of its full load covers the demand
  // Automatic and DCT without a calibrated speed table: the load axis of a shift map. A gear is held
  // (no upshift into it) and kicked down from when the demand exceeds this share of its full load at
  // its engine speed, under a hard acceleration (the pedal); 1 leaves only power_reserve's kick-down
  // (docs/model.md, "Kick-down").
  double kickdown_load_share = 1.0;
  double kickdown_accel_power_m2ps3 = 0.0;  // ... while the driver asks at least this acceleration × speed
  // CVT operating line: n = cvt_base_speed_rpm + cvt_speed_per_kw·P, within the ratio range.
  double cvt_base_speed_rpm = 1200.0;
  double cvt_speed_per_kw_rpm = 40.0;
};

struct GearState {
  int gear = 0;
  double time_in_gear_s = 0.0;
};

struct GearChoice {
  int gear;                  // 0 = neutral
  double gearbox_speed_rpm;  // gearbox input speed from the wheels (0 in neutral)
};

// `rpm_per_mps_per_ratio` = final drive · 60/(2π·r): gearbox input rpm per m/s per unit gear ratio.
// `demand_kw` is the engine power needed (for the full-load check). Below kStandstillSpeed_mps the
// vehicle stands: neutral (gear 0), whatever the state.
GearChoice choose_gear(const GearboxParams& gearbox, const EngineParams& engine, double rpm_per_mps_per_ratio,
                       GearState& state, double speed_mps, double accel_mps2, double demand_kw, double dt_s);

// Generic gear ratios: top gear from the overall top-gear ratio, the others in a geometric
// progression over a ratio spread typical of the gear count.
std::vector<double> generic_gear_ratios(int gear_count, double top_gear_ratio);
double typical_ratio_spread(int gear_count);

// Light-load shift speeds for an automatic or DCT: up into g+1 when its engine speed reaches
// `upshift_engine_rpm`, down from g when its speed falls below `downshift_engine_rpm`.
void set_generic_shift_speeds(GearboxParams& gearbox, double rpm_per_mps_per_ratio, double upshift_engine_rpm,
                              double downshift_engine_rpm);

}  // namespace lab2road
