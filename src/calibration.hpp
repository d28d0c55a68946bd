// Calibration from measured data (the paper's LDC and RWDC): a vehicle's generic model is fitted to
// one or more measured trips, each component from the signals that support it, in the methodology's
// order: time shifts, idle speed, gears and a converter's slip (engine speed), electrics (currents), start-stop
// (engine-off periods), the thermal model (coolant), then the Willans line on the hot part, the
// cold-start term on the cold part, and all together. A component the data cannot support is not
// fitted, and the reason is given; nothing unfitted is reported as fitted.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "validation.hpp"
#include "vehicle_model.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

// The values a calibration replaces in the generic model; what is empty was not fitted.
// Either a speed table (shift speeds per gear, raised by shift_load_gain at full load) or, for a
// manual gearbox, the WLTP-style rule with a fitted minimum drive speed share; whichever reproduces
// the measured engine speed better.
struct GearStrategy {
  std::vector<double> ratios;               // gearbox ratios, 1st to top (overall ÷ final drive)
  std::vector<double> upshift_speed_mps;    // g → g+1, per gear (top gear: none, a large number)
  std::vector<double> downshift_speed_mps;  // g → g−1, per gear (1st: 0)
  double shift_load_gain = 0.0;
  std::optional<double> manual_min_drive_share;  // set: the manual rule, the tables unused
};

struct StartStopFit {
  bool enabled = false;
  double activation_s = 0.0;
  double min_coolant_c = 0.0;
};

// A hybrid's fitted values (issue 16 item 3; src/calibration/hybrid_*.cpp), each set only where fitted:
// the ECMS's price of electricity, the charge it sustains and its penalty's gain, the drive battery's resistance and
// open-circuit voltage at half charge (its charge in Ah kept: the energy follows the voltage), the
// motor's loss scale, the engine's held load (bar BMEP), its warm-up hold (s) and its light load after
// the first start (until s, bar BMEP).
struct HybridFit {
  std::optional<double> equivalence_factor;
  std::optional<double> battery_resistance_ohm;
  std::optional<double> motor_loss_scale;
  std::optional<double> target_soc;
  std::optional<double> penalty_gain;  // the ECMS's k (ecms.hpp)
  std::optional<double> battery_nominal_voltage_v;
  std::optional<double> engine_load_bmep_bar;      // HybridParams::engine_load_bmep_bar
  std::optional<double> warmup_engine_on_until_s;  // HybridParams::warmup_engine_on_until_s
  std::optional<double> warmup_load_until_s;       // HybridParams::warmup_load_until_s
  std::optional<double> warmup_load_bmep_bar;      // HybridParams::warmup_load_bmep_bar
};

struct CalibratedValues {
  std::optional<WillansParams> willans;
  std::optional<double> idle_speed_rpm;
  std::optional<GearStrategy> gears;
  std::optional<ThermalParams> thermal;
  std::optional<double> electric_load_w;
  std::optional<StartStopFit> start_stop;
  std::optional<double> fuel_cut_delay_s;
  std::optional<double> trace_acceleration_smoothing;
  std::optional<double> converter_stall_speed_rpm;
  std::optional<double> converter_standstill_torque_nm;
  std::optional<HybridFit> hybrid;
  std::optional<HighLoadParams> high_load;
};

// Writes the fitted values into a model (a generic one, or one already calibrated).
void apply_calibration(const CalibratedValues& values, VehicleParams& params);

// What was fitted, from which signals; and what was not, with the reason.
struct FitRecord {
  std::string component;   // "willans", "gears", "idle_speed", "thermal", "electrics", "start_stop", "fuel_cut",
                           // "speed_trace", "converter", "time_shift"
  std::string parameters;  // e.g. "a, b, c, a2, l, l2"
  std::string signals;     // e.g. "fuel_ccps (1403 samples, hot part)"
  std::string detail;      // the values, briefly
};
struct NotFitted {
  std::string component;
  std::string reason;
};

// Fit quality per signal and trip: the calibrated model's error next to the generic model's.
struct SignalFitQuality {
  std::string trip;
  std::string signal;  // "co2_gps", "engine_speed_rpm", "coolant_temp_c", "co2_bags_gkm"
  std::string unit;
  double calibrated_mae = 0.0;
  double generic_mae = 0.0;
};

struct TripShift {
  std::string trip;
  std::string signal;
  double shift_s = 0.0;
  double correlation = 0.0;
};

struct CalibrationOptions {
  SimulationOptions simulation;
  double max_time_shift_s = 10.0;
  double min_trip_duration_s = 120.0;
  double min_trip_distance_km = 0.5;
  bool trust_spec_ratios = false;  // the spec gives the gear ratios: identify gears against them
  int spec_gear_count = 0;         // the spec gives the number of gears (0: it does not)
  // The Willans line's shape. Classic (default): one efficiency a for every speed and load, friction
  // l + l2·Cm² rising with piston speed; CO2MPAS's b, c (efficiency over piston speed) and a2 (over
  // load) held at 0. Extended: all six fitted, pulled towards CO2MPAS's values. One test's speeds and
  // loads cannot tell the extended terms from one another, and they extrapolate badly
  // (docs/calibration.md, "The Willans line's shape").
  bool extended_willans_shape = false;
  // Called as each stage begins ("gears", "thermal and Willans, round 1", …), for a progress line: a
  // calibration on 100 000 samples takes minutes. Empty: nothing is called.
  std::function<void(std::string_view stage)> on_stage;
};

struct CalibrationResult {
  CalibratedValues values;
  VehicleParams params;  // the generic model with the values applied
  std::vector<FitRecord> fitted;
  std::vector<NotFitted> not_fitted;
  std::vector<SignalFitQuality> quality;
  std::vector<TripShift> time_shifts;
};

// Throws CalibrationRefused when no component can be fitted (the reasons listed), or when a trip
// is too short or its signals are unusable for everything.
class CalibrationRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

CalibrationResult calibrate(const VehicleParams& generic, std::span<const MeasuredTrip> trips,
                            const CalibrationOptions& options);

// A spec to its calibrated model: its generic model (generic_calibration) calibrated on the trips, the
// gears identified against the spec's ratios and count where it gives them (the options' own
// trust_spec_ratios and spec_gear_count are replaced). What `calibrate` and `diagnose` do.
CalibrationResult calibrate_spec(const VehicleSpec& spec, std::span<const MeasuredTrip> trips,
                                 CalibrationOptions options);

// Gear identification: the gear per sample (0 where unknown: standstill, clutch open, shifting) from
// the ratio of engine speed to vehicle speed, clustered around `ratios` (empty: find the clusters).
struct GearIdentification {
  std::vector<double> ratios;  // gearbox ratios found, 1st to top
  std::vector<int> gear;       // per sample
};
GearIdentification identify_gears(const Trip& trip, double rpm_per_mps_per_ratio, double idle_speed_rpm,
                                  std::span<const double> known_ratios);

}  // namespace lab2road
