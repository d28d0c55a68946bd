#include "diagnosis/locate.hpp"

#include <algorithm>
#include <cmath>

namespace lab2road::diagnosis {

namespace {

struct SignalBins {
  const char* name;
  const char* unit;
  std::vector<double> edges;
  std::vector<double> TripDiagnosis::*values;
};

// The bins' edges: where a cause would show (standstill, urban and motorway speeds, warm-up, …).
const SignalBins kSignals[] = {
    {"speed_kmh", "km/h", {0, 1, 20, 40, 60, 80, 100, 120, 200}, &TripDiagnosis::speed_kmh},
    {"accel_mps2", "m/s²", {-5, -1, -0.3, 0.3, 1, 5}, &TripDiagnosis::accel_mps2},
    {"grade_pct", "%", {-30, -4, -1.5, 1.5, 4, 30}, &TripDiagnosis::grade_pct},
    {"altitude_m", "m", {-500, 300, 600, 900, 1200, 1500, 2000, 5000}, &TripDiagnosis::altitude_m},
    {"ambient_c", "°C", {-40, 0, 10, 20, 25, 30, 35, 60}, &TripDiagnosis::ambient_c},
    {"coolant_c", "°C", {-40, 40, 60, 75, 85, 150}, &TripDiagnosis::powertrain_temp_c},
    {"engine_load", "share of rated power", {-1, 0, 0.1, 0.2, 0.4, 0.6, 2}, &TripDiagnosis::powertrain_load},
};

// An electric car's: the cells' temperature (in the coolant's slot) where the cold derates them, and the
// motor's load (in the engine's).
const SignalBins kElectricSignals[] = {
    {"battery_c", "°C", {-40, -10, 0, 10, 20, 30, 60}, &TripDiagnosis::powertrain_temp_c},
    {"motor_load", "share of rated power", {-2, -0.1, 0, 0.1, 0.2, 0.4, 2}, &TripDiagnosis::powertrain_load},
};

ConditionAnalysis bin_residual(const SignalBins& s, std::span<const PreparedRoadTrip> trips,
                               std::span<const Simulated> before, std::span<const TripDiagnosis> signals) {
  ConditionAnalysis analysis{s.name, s.unit, 0.0, {}};
  std::vector<double> bin_residual(s.edges.size() - 1, 0.0), bin_measured(s.edges.size() - 1, 0.0);
  std::vector<std::size_t> bin_count(s.edges.size() - 1, 0);
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t j = 0; j < trips.size(); ++j) {
    if (!trips[j].bags.empty()) continue;  // bags say nothing per second
    const std::vector<double>& x = signals[j].*(s.values);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double r = before[j].smooth[i] - trips[j].measured_smooth[i];
      if (!std::isfinite(r) || !std::isfinite(x[i])) continue;
      n += 1, sx += x[i], sy += r, sxx += x[i] * x[i], syy += r * r, sxy += x[i] * r;
      const auto it = std::upper_bound(s.edges.begin(), s.edges.end(), x[i]);
      if (it == s.edges.begin() || it == s.edges.end()) continue;
      const auto b = static_cast<std::size_t>(it - s.edges.begin()) - 1;
      bin_residual[b] += r;
      bin_measured[b] += trips[j].measured_smooth[i];
      ++bin_count[b];
    }
  }
  const double vx = sxx - sx * sx / std::max(1.0, n), vy = syy - sy * sy / std::max(1.0, n);
  analysis.correlation = vx > 0 && vy > 0 ? (sxy - sx * sy / n) / std::sqrt(vx * vy) : 0.0;
  for (std::size_t b = 0; b + 1 < s.edges.size(); ++b) {
    if (bin_count[b] == 0) continue;
    analysis.bins.push_back({s.edges[b], s.edges[b + 1], bin_count[b], bin_residual[b] / double(bin_count[b]),
                             bin_measured[b] > 0 ? bin_residual[b] / bin_measured[b] : 0.0});
  }
  return analysis;
}

// One trip's windows: the largest growth of the cumulative error, then the largest not overlapping it.
std::vector<ErrorWindow> trip_windows(const PreparedRoadTrip& prepared, const Simulated& before, double window_s) {
  const Trip& trip = *prepared.trip;
  std::vector<double> cumulative(trip.size(), 0.0), measured(trip.size(), 0.0);
  for (std::size_t i = 0; i + 1 < trip.size(); ++i) {
    const double dt = trip.time_s[i + 1] - trip.time_s[i];
    const double sim = before.signals.co2_gps[i], meas = prepared.measured_gps[i];
    const double r = std::isfinite(sim) && std::isfinite(meas) ? sim - meas : 0.0;
    cumulative[i + 1] = cumulative[i] + r * dt;
    measured[i + 1] = measured[i] + (std::isfinite(meas) ? meas * dt : 0.0);
  }
  std::vector<ErrorWindow> own;
  std::size_t end = 0;
  for (std::size_t i = 0; i < trip.size(); ++i) {
    while (end + 1 < trip.size() && trip.time_s[end] < trip.time_s[i] + window_s) ++end;
    if (end <= i) break;
    own.push_back(
        {trip.source, trip.time_s[i], trip.time_s[end], cumulative[end] - cumulative[i], measured[end] - measured[i]});
  }
  std::stable_sort(own.begin(), own.end(),
                   [](const auto& a, const auto& b) { return std::abs(a.error_g) > std::abs(b.error_g); });
  std::vector<ErrorWindow> kept;
  for (const ErrorWindow& w : own) {
    const bool overlaps = std::any_of(kept.begin(), kept.end(),
                                      [&](const ErrorWindow& k) { return w.from_s < k.to_s && k.from_s < w.to_s; });
    if (!overlaps) kept.push_back(w);
    if (kept.size() == 3) break;
  }
  return kept;
}

}  // namespace

std::vector<ConditionAnalysis> locate_in_conditions(std::span<const PreparedRoadTrip> trips,
                                                    std::span<const Simulated> before,
                                                    std::span<const TripDiagnosis> signals, bool electric) {
  std::vector<ConditionAnalysis> conditions;
  for (const SignalBins& s : kSignals) {
    if (electric && (s.values == &TripDiagnosis::powertrain_temp_c || s.values == &TripDiagnosis::powertrain_load))
      continue;
    conditions.push_back(bin_residual(s, trips, before, signals));
  }
  if (electric) {
    for (const SignalBins& s : kElectricSignals) conditions.push_back(bin_residual(s, trips, before, signals));
  }
  std::stable_sort(conditions.begin(), conditions.end(),
                   [](const auto& a, const auto& b) { return std::abs(a.correlation) > std::abs(b.correlation); });
  return conditions;
}

std::vector<ErrorWindow> locate_in_time(std::span<const PreparedRoadTrip> trips, std::span<const Simulated> before,
                                        double window_s) {
  std::vector<ErrorWindow> windows;
  for (std::size_t j = 0; j < trips.size(); ++j) {
    if (!trips[j].bags.empty()) continue;
    const std::vector<ErrorWindow> kept = trip_windows(trips[j], before[j], window_s);
    windows.insert(windows.end(), kept.begin(), kept.end());
  }
  std::stable_sort(windows.begin(), windows.end(),
                   [](const auto& a, const auto& b) { return std::abs(a.error_g) > std::abs(b.error_g); });
  if (windows.size() > 5) windows.resize(5);
  return windows;
}

}  // namespace lab2road::diagnosis
