#include "calibration/context.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

namespace lab2road::calibration {

void Context::stage(std::string_view name) const {
  if (options.on_stage) options.on_stage(name);
}

void Context::refuse(const std::string& component, const std::string& reason) {
  const bool known = std::any_of(result.not_fitted.begin(), result.not_fitted.end(),
                                 [&](const NotFitted& n) { return n.component == component; });
  if (!known) result.not_fitted.push_back({component, reason});
}

bool Context::any_engine_speed() const {
  return std::any_of(prepared.begin(), prepared.end(), [](const PreparedTrip& p) { return p.engine_speed_usable; });
}

bool Context::any_co2_rate() const {
  return std::any_of(prepared.begin(), prepared.end(), [](const PreparedTrip& p) { return p.co2_usable; });
}

TripResult simulate(const VehicleParams& params, const Trip& trip, const SimulationOptions& options, bool history) {
  SimulationOptions sim = options;
  sim.record_history = history;
  VehicleState state = initial_state(params, start_coolant_c(trip, sim));
  return simulate_trip(params, state, trip, sim);
}

std::string trip_name(const Trip& trip) { return std::filesystem::path(trip.source).filename().string(); }

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace lab2road::calibration
