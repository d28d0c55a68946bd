#include "calibration/context.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

namespace lab2road::calibration {

TripResult simulate(const VehicleParams& params, const Trip& trip, const SimulationOptions& options, bool history) {
  SimulationOptions sim = options;
  sim.record_history = history;
  VehicleState state = initial_state(params, start_coolant_c(trip, sim));
  return simulate_trip(params, state, trip, sim);
}

std::string trip_name(const Trip& trip) { return std::filesystem::path(trip.source).filename().string(); }

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace lab2road::calibration
