// Key-off soaks in a measured trip: stretches where the car stood with its engine switched off (a
// laboratory's soak between two tests, a parked stop on a road trip). The simulation turns the engine
// off over them and lets the coolant cool (simulate_trip), instead of idling through them.
#pragma once

#include <cstddef>
#include <vector>

#include "trip.hpp"

namespace lab2road {

// A standstill with the engine stopped must last this long to count as a key-off: start-stop stops the
// engine at traffic lights too, for up to a minute or two, and the model's own start-stop handles those.
inline constexpr double kKeyOffMinStandstill_s = 120.0;
// Below this engine speed (rpm) an engine counts as stopped: a cranking or stalled engine reads a few
// rpm, a running one several hundred.
inline constexpr double kStoppedEngine_rpm = 50.0;

// Samples `first` to `last` (inclusive) of a trip: the engine is off over every interval between them.
struct KeyOff {
  std::size_t first = 0;
  std::size_t last = 0;
};

// The key-off soaks of a trip, in time order. A sample shows a stopped engine when the car stands
// (below kStandstillSpeed_mps) and its engine speed, where measured, is below kStoppedEngine_rpm, or,
// without an engine speed, every measured fuel and CO2 signal of the sample (fuel_ccps, fuel_gps,
// co2_gps) is zero; a sample with none of these signals shows nothing. A run of such samples spanning at
// least kKeyOffMinStandstill_s is a soak.
std::vector<KeyOff> find_key_offs(const Trip& trip);

// Is the interval from sample k to k + 1 inside one of `key_offs`? `cursor` walks them in time order
// (start it at 0 and pass increasing k).
bool in_key_off(const std::vector<KeyOff>& key_offs, std::size_t k, std::size_t& cursor);

}  // namespace lab2road
