// A hybrid's measured drive battery and engine, as its fits compare them with the model: the current
// and voltage at the pack's terminals, the state of charge from the current and whether the engine
// runs. Internal to the calibration.
#pragma once

#include <vector>

#include "hybrid_drive.hpp"
#include "trip.hpp"

namespace lab2road::calibration {

// A hybrid's engine runs where its measured speed is above this (rpm); it is 0 when stopped.
inline constexpr double kHybridEngineOn_rpm = 100.0;

struct HybridTrace {
  std::vector<double> current_a;  // at the terminals, positive discharging (the trip format's sign)
  std::vector<double> voltage_v;  // at the terminals
  // The state of charge at each sample (fraction): the start's (the spec's hybrid.initial_soc) less
  // the current integrated over the pack's capacity in Ah. No voltage enters it: the lab measures the
  // current, and the model's state of charge counts the same charge (next_battery_soc).
  std::vector<double> soc;
  std::vector<bool> engine_on;  // engine_speed_rpm above kHybridEngineOn_rpm; empty without it
};

// The pack's capacity in Ah: its energy at the nominal voltage.
double pack_capacity_ah(const BatteryParams& battery);

// The trace of a trip. Throws InputError naming the trip's file and the missing column when the trip
// has no drive_battery_current_a or no drive_battery_voltage_v (CO2MPAS: drive_battery_currents_A,
// drive_battery_voltages_V).
HybridTrace hybrid_trace(const Trip& trip, const HybridParams& hybrid);

}  // namespace lab2road::calibration
