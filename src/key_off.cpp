#include "key_off.hpp"

#include <cmath>

#include "road_load.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

// Measured at sample i (the column exists and the cell is not empty)?
bool measured(const std::vector<double>& signal, std::size_t i) { return i < signal.size() && !std::isnan(signal[i]); }

bool engine_stopped(const Trip& trip, std::size_t i) {
  if (kmh_to_mps(trip.speed_kmh[i]) >= kStandstillSpeed_mps) return false;
  if (measured(trip.engine_speed_rpm, i)) return trip.engine_speed_rpm[i] < kStoppedEngine_rpm;
  bool any = false;
  for (const std::vector<double>* signal : {&trip.fuel_ccps, &trip.fuel_gps, &trip.co2_gps}) {
    if (!measured(*signal, i)) continue;
    // A metered flow reads exactly zero only when nothing flows: an idling engine never does.
    if ((*signal)[i] > 0.0) return false;
    any = true;
  }
  return any;
}

}  // namespace

std::vector<KeyOff> find_key_offs(const Trip& trip) {
  std::vector<KeyOff> key_offs;
  const std::size_t n = trip.size();
  std::size_t i = 0;
  while (i < n) {
    if (!engine_stopped(trip, i)) {
      ++i;
      continue;
    }
    std::size_t last = i;
    while (last + 1 < n && engine_stopped(trip, last + 1)) ++last;
    if (trip.time_s[last] - trip.time_s[i] >= kKeyOffMinStandstill_s) key_offs.push_back({i, last});
    i = last + 1;
  }
  return key_offs;
}

bool in_key_off(const std::vector<KeyOff>& key_offs, std::size_t k, std::size_t& cursor) {
  while (cursor < key_offs.size() && key_offs[cursor].last <= k) ++cursor;
  return cursor < key_offs.size() && key_offs[cursor].first <= k;
}

}  // namespace lab2road
