#include "calibration/hybrid_trace.hpp"

#include <cmath>
#include <string>

#include "io/input_error.hpp"

namespace lab2road::calibration {

namespace {

// The column or an InputError naming the file, the column and why a hybrid needs it.
const std::vector<double>& required_column(const Trip& trip, const std::vector<double>& values, const char* name,
                                           const char* co2mpas_name, const char* what_for) {
  if (values.empty()) {
    throw InputError(trip.source, std::string("column '") + name + "'",
                     std::string("missing (CO2MPAS: '") + co2mpas_name + "'); a hybrid's calibration needs the drive " +
                         "battery's " + what_for);
  }
  return values;
}

}  // namespace

double pack_capacity_ah(const BatteryParams& battery) {
  return battery.capacity_kwh * 1000.0 / battery.nominal_voltage_v;
}

HybridTrace hybrid_trace(const Trip& trip, const HybridParams& hybrid) {
  HybridTrace trace;
  trace.current_a = required_column(trip, trip.drive_battery_current_a, "drive_battery_current_a",
                                    "drive_battery_currents_A", "current (its state of charge, its resistance)");
  trace.voltage_v = required_column(trip, trip.drive_battery_voltage_v, "drive_battery_voltage_v",
                                    "drive_battery_voltages_V", "voltage (its resistance and open-circuit voltage)");
  const double capacity_as = pack_capacity_ah(hybrid.battery) * 3600.0;
  trace.soc.resize(trip.size());
  double soc = hybrid.initial_soc;
  for (std::size_t k = 0; k < trip.size(); ++k) {
    trace.soc[k] = soc;
    // A sample's current covers the interval it starts, as the simulation's steps do.
    const double current_a = std::isfinite(trace.current_a[k]) ? trace.current_a[k] : 0.0;
    if (k + 1 < trip.size()) soc -= current_a * (trip.time_s[k + 1] - trip.time_s[k]) / capacity_as;
  }
  if (!trip.engine_speed_rpm.empty()) {
    trace.engine_on.resize(trip.size());
    for (std::size_t k = 0; k < trip.size(); ++k) trace.engine_on[k] = trip.engine_speed_rpm[k] > kHybridEngineOn_rpm;
  }
  return trace;
}

}  // namespace lab2road::calibration
