// What the calibration's fits share (src/calibration/*.cpp): a measured trip prepared for them, the
// simulation they compare with, and small helpers. Internal to the calibration.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "calibration.hpp"
#include "units.hpp"

namespace lab2road::calibration {

// The fits' shared thresholds; each file has its own beside them.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kEngineOff_rpm = 100.0;
inline constexpr double kWarmIdleCoolant_c = 70.0;  // idle is read on a warm engine (cold idle is raised)
inline constexpr std::size_t kMinFuelSamples = 60;
// A converter's stall speed or drag replaces the generic only when it lowers its error by this share.
inline constexpr double kConverterMinGain = 0.01;

struct PreparedTrip {
  const MeasuredTrip* source;
  Trip trip;                    // measured signals shifted into line with the speed
  std::vector<double> co2_gps;  // measured CO2 rate (aligned), empty if none
  bool co2_usable = false;
  bool engine_speed_usable = false;
  bool gear_usable = false;
  bool coolant_usable = false;
  bool currents_usable = false;
};

// What every fit reads and writes: the inputs, the options, the model as fitted so far, the result.
// The fits run in calibrate()'s order (src/calibration.cpp), each on what the ones before it fitted.
struct Context {
  Context(const VehicleParams& generic_model, const CalibrationOptions& calibration_options)
      : generic(generic_model), params(generic_model), options(calibration_options) {}
  const VehicleParams& generic;
  VehicleParams params;  // the generic model with what was fitted so far applied
  CalibrationOptions options;
  std::vector<PreparedTrip> prepared;
  CalibrationResult result;

  void stage(std::string_view name) const;
  // One reason per component: the first, most specific one (a frozen sensor before "no usable signal").
  void refuse(const std::string& component, const std::string& reason);
  bool any_engine_speed() const;
  bool any_co2_rate() const;
};

inline double rpm_per_mps_per_ratio(const VehicleParams& params) {
  return params.drivetrain.final_drive_ratio * kRpmPerRadps / params.dynamic_radius_m;
}

inline bool has(const std::vector<double>& signal) { return !signal.empty(); }

// The model on a trip from its start temperature, with the per-step history or without.
TripResult simulate(const VehicleParams& params, const Trip& trip, const SimulationOptions& options, bool history);

std::string trip_name(const Trip& trip);

// The middle value (the upper one of an even count); NaN for none.
double median(std::vector<double> values);

}  // namespace lab2road::calibration
