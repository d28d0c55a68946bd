#include "diagnosis/trips.hpp"

#include <cmath>

namespace lab2road::diagnosis {

std::vector<double> moving_mean(const std::vector<double>& time_s, const std::vector<double>& values, double window_s) {
  const std::size_t n = values.size();
  std::vector<double> out(n, kNaN);
  std::size_t lo = 0, hi = 0;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (hi < n && time_s[hi] <= time_s[i] + window_s / 2.0) {
      if (std::isfinite(values[hi])) sum += values[hi], ++count;
      ++hi;
    }
    while (time_s[lo] < time_s[i] - window_s / 2.0) {
      if (std::isfinite(values[lo])) sum -= values[lo], --count;
      ++lo;
    }
    if (count > 0) out[i] = sum / static_cast<double>(count);
  }
  return out;
}

void per_sample_inputs(const Simulated& s, const Trip& trip, double rated_power_kw, bool electric, TripDiagnosis& t) {
  const std::size_t n = trip.size();
  for (auto* v : {&t.accel_mps2, &t.grade_pct, &t.altitude_m, &t.ambient_c, &t.powertrain_temp_c, &t.powertrain_load})
    v->assign(n, kNaN);
  const std::vector<std::size_t> at = step_samples(trip, s.result);
  for (std::size_t i = 0; i < at.size(); ++i) {
    const StepRecord& r = s.result.history[i];
    const std::size_t k = at[i];
    if (std::isfinite(t.accel_mps2[k])) continue;  // the first step of the interval stands for it
    t.accel_mps2[k] = r.input.accel_mps2;
    t.grade_pct[k] = r.input.grade_pct;
    t.altitude_m[k] = r.input.altitude_m;
    t.ambient_c[k] = r.input.ambient_c;
    t.powertrain_temp_c[k] = electric ? r.output.battery_c : r.output.coolant_c;
    t.powertrain_load[k] = (electric ? r.output.motor_kw : r.output.engine_power_kw) / rated_power_kw;
  }
}

std::vector<double> simulated_battery_terminal_kw(const Trip& trip, const TripResult& simulation) {
  const std::size_t n = trip.size();
  std::vector<double> kw(n, 0.0), steps(n, 0.0);
  const std::vector<std::size_t> at = step_samples(trip, simulation);
  for (std::size_t s = 0; s < at.size(); ++s) {
    kw[at[s]] += simulation.history[s].output.battery_terminal_kw;
    steps[at[s]] += 1.0;
  }
  for (std::size_t i = 0; i < n; ++i) kw[i] = steps[i] > 0.0 ? kw[i] / steps[i] : kNaN;
  return kw;
}

}  // namespace lab2road::diagnosis
