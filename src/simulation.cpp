#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "key_off.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

constexpr double kGradeBaseline_m = 20.0;

// Value at sample i, holding the last measured one over gaps; `fallback` before the first.
class HeldSignal {
 public:
  HeldSignal(const std::vector<double>& values, double fallback) : values_(values), last_(fallback) {}
  double at(std::size_t i) {
    if (i < values_.size() && !std::isnan(values_[i])) last_ = values_[i];
    return last_;
  }

 private:
  const std::vector<double>& values_;
  double last_;
};

// One step of a soak (key off, parked): no fuel, the coolant cools as a parked engine does, and the
// next start is a new start for start-stop, the gearbox and the winter friction (restart_after_soak).
StepOutput soak_step(const VehicleParams& params, VehicleState& state, const StepInput& input, double dt_s) {
  StepOutput out;
  // Each second of the soak leaves the engine ready to restart at the coolant it has cooled to.
  restart_after_soak(state, soak_coolant_c(params.thermal, state.coolant_c, input.ambient_c, dt_s));
  state.overrun_s = 0.0;
  out.coolant_c = state.coolant_c;
  out.soc = state.soc;
  return out;
}

void add_step(TripResult& result, const StepOutput& out, double distance_km, double h_s, bool cold) {
  const double co2_g = out.co2_gps * h_s;
  result.distance_km += distance_km;
  result.co2_g += co2_g;
  result.fuel_g += out.fuel_gps * h_s;
  result.battery_wh += out.battery_kw * h_s / 3.6;
  result.wall_wh += out.wall_kw * h_s / 3.6;
  result.cabin_climate_wh += out.cabin_climate_kw * h_s / 3.6;
  result.battery_heating_wh += out.battery_heater_kw * h_s / 3.6;
  result.end_battery_c = out.battery_c;
  if (cold) result.cold_co2_g += co2_g;
  result.wheel_energy_kwh += out.wheel_power_kw * h_s / 3600.0;
  result.positive_wheel_energy_kwh += std::max(0.0, out.wheel_power_kw) * h_s / 3600.0;
  result.power_limited_steps += out.power_limited ? 1 : 0;
  result.power_limited_s += out.power_limited ? h_s : 0.0;
  ++result.steps;
}

// The step's amounts into the phase it starts in, if any: the phases in time order, the cursor moving on.
void add_to_phase(std::vector<PhaseResult>& phases, std::size_t& phase_index, double time_s, const StepOutput& out,
                  double distance_km, double h_s) {
  while (phase_index < phases.size() && time_s >= phases[phase_index].end_s) ++phase_index;
  if (phase_index >= phases.size() || time_s < phases[phase_index].start_s) return;
  PhaseResult& phase = phases[phase_index];
  phase.distance_km += distance_km;
  phase.co2_g += out.co2_gps * h_s;
  phase.fuel_g += out.fuel_gps * h_s;
  phase.battery_wh += out.battery_kw * h_s / 3.6;
  phase.wall_wh += out.wall_kw * h_s / 3.6;
}

// A procedure's segment added to its totals.
void add_segment(ProcedureResult& result, TripResult trip) {
  result.distance_km += trip.distance_km;
  result.duration_s += trip.duration_s;
  result.co2_g += trip.co2_g;
  result.fuel_g += trip.fuel_g;
  result.cold_co2_g += trip.cold_co2_g;
  result.battery_wh += trip.battery_wh;
  result.wall_wh += trip.wall_wh;
  result.cabin_climate_wh += trip.cabin_climate_wh;
  result.battery_heating_wh += trip.battery_heating_wh;
  result.end_battery_c = trip.end_battery_c;
  result.phases.insert(result.phases.end(), trip.phases.begin(), trip.phases.end());
  result.segments.push_back(std::move(trip));
}

}  // namespace

std::vector<double> trip_grade_pct(const Trip& trip) {
  const std::size_t n = trip.size();
  std::vector<double> grade(n, 0.0);
  if (!trip.grade_pct.empty()) {
    HeldSignal given(trip.grade_pct, 0.0);
    for (std::size_t i = 0; i < n; ++i) grade[i] = given.at(i);
    return grade;
  }
  if (trip.altitude_m.empty()) return grade;
  std::vector<double> distance_m(n, 0.0), altitude_m(n, 0.0);
  HeldSignal altitude(trip.altitude_m, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    altitude_m[i] = altitude.at(i);
    if (i > 0) {
      const double mean_speed_mps = kmh_to_mps(trip.speed_kmh[i] + trip.speed_kmh[i - 1]) / 2.0;
      distance_m[i] = distance_m[i - 1] + mean_speed_mps * (trip.time_s[i] - trip.time_s[i - 1]);
    }
  }
  // Over a baseline of road, not sample to sample: altitude is noisy and standstill has no distance.
  std::size_t ahead = 0;
  double last_grade = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    ahead = std::max(ahead, i);
    while (ahead + 1 < n && distance_m[ahead] - distance_m[i] < kGradeBaseline_m) ++ahead;
    const double run_m = distance_m[ahead] - distance_m[i];
    if (run_m >= kGradeBaseline_m / 2.0) {
      last_grade = std::clamp(100.0 * (altitude_m[ahead] - altitude_m[i]) / run_m, -kMaxGrade_pct, kMaxGrade_pct);
    }
    grade[i] = last_grade;
  }
  return grade;
}

double start_ambient_c(const Trip& trip, const SimulationOptions& options) {
  if (options.ambient_c) return *options.ambient_c;
  for (const double value : trip.ambient_temp_c) {
    if (!std::isnan(value)) return value;
  }
  return kDefaultAmbient_c;
}

double trace_acceleration_mps2(const Trip& trip, std::size_t k, double smoothing) {
  const auto own = [&trip](std::size_t i) {
    return kmh_to_mps(trip.speed_kmh[i + 1] - trip.speed_kmh[i]) / (trip.time_s[i + 1] - trip.time_s[i]);
  };
  const double this_interval = own(k);
  if (smoothing == 0.0) return this_interval;
  // Central differences at samples k and k+1, averaged: ¼ of each neighbour interval, ½ of this one.
  const double before = k > 0 ? own(k - 1) : this_interval;
  const double after = k + 2 < trip.size() ? own(k + 1) : this_interval;
  const double smoothed = 0.25 * before + 0.5 * this_interval + 0.25 * after;
  return this_interval + smoothing * (smoothed - this_interval);
}

double start_coolant_c(const Trip& trip, const SimulationOptions& options) {
  if (options.start_coolant_c) return *options.start_coolant_c;
  if (trip.start_coolant_c) return *trip.start_coolant_c;
  return start_ambient_c(trip, options);
}

TripResult simulate_trip(const VehicleParams& params, VehicleState& state, const Trip& trip,
                         const SimulationOptions& options) {
  TripResult result;
  for (const Phase& phase : trip.phases) result.phases.push_back({phase.name, phase.start_s, phase.end_s});
  result.start_coolant_c = state.coolant_c;
  result.start_soc = state.soc;
  const std::vector<double> grade_pct = trip_grade_pct(trip);
  static const std::vector<double> kNoSignal;
  HeldSignal ambient(options.ambient_c ? kNoSignal : trip.ambient_temp_c, start_ambient_c(trip, options));
  HeldSignal altitude(trip.altitude_m, 0.0);
  // NaN until the first measured coolant (and with none): the model's own until then.
  HeldSignal coolant(options.coolant_from_trip ? trip.coolant_temp_c : kNoSignal, std::nan(""));
  std::size_t phase_index = 0, key_off_cursor = 0;
  const std::vector<KeyOff> key_offs = find_key_offs(trip);
  if (options.record_history) result.history.reserve(trip.size());

  for (std::size_t k = 0; k + 1 < trip.size(); ++k) {
    const double t0 = trip.time_s[k], t1 = trip.time_s[k + 1];
    const double v0_mps = kmh_to_mps(trip.speed_kmh[k]), v1_mps = kmh_to_mps(trip.speed_kmh[k + 1]);
    const double altitude0_m = altitude.at(k);
    const double altitude1_m =
        trip.altitude_m.empty() || std::isnan(trip.altitude_m[k + 1]) ? altitude0_m : trip.altitude_m[k + 1];
    const long substeps = options.step_s > 0.0 ? std::max(1L, std::lround((t1 - t0) / options.step_s)) : 1L;
    const double h_s = (t1 - t0) / static_cast<double>(substeps);
    StepInput input;
    input.grade_pct = grade_pct[k];
    input.accel_mps2 = trace_acceleration_mps2(trip, k, params.trace_acceleration_smoothing);
    input.ambient_c = ambient.at(k);
    input.relative_humidity = options.relative_humidity.value_or(kDefaultRelativeHumidity);
    input.air_conditioning = options.air_conditioning.value_or(AcMode::off);
    const bool key_off = in_key_off(key_offs, k, key_off_cursor);
    if (key_off) result.key_off_s += t1 - t0;
    if (const double measured_c = coolant.at(k); std::isfinite(measured_c)) state.coolant_c = measured_c;
    for (long j = 0; j < substeps; ++j) {
      const double f0 = double(j) / double(substeps), f1 = double(j + 1) / double(substeps);
      const double va_mps = v0_mps + f0 * (v1_mps - v0_mps), vb_mps = v0_mps + f1 * (v1_mps - v0_mps);
      const double time_s = t0 + f0 * (t1 - t0);
      input.speed_mps = 0.5 * (va_mps + vb_mps);
      input.altitude_m = altitude0_m + (f0 + f1) / 2.0 * (altitude1_m - altitude0_m);
      const bool cold = state.coolant_c < kColdEngineCoolant_c;
      const StepOutput out = key_off ? soak_step(params, state, input, h_s) : step(params, state, input, h_s);

      const double distance_km = input.speed_mps * h_s / 1000.0;
      add_step(result, out, distance_km, h_s, cold);
      add_to_phase(result.phases, phase_index, time_s, out, distance_km, h_s);
      if (options.record_history) result.history.push_back({time_s, input, out});
    }
  }
  result.duration_s = trip.time_s.back() - trip.time_s.front();
  result.end_coolant_c = state.coolant_c;
  result.end_soc = state.soc;
  return result;
}

namespace {
const PhaseResult* find_phase(const std::vector<PhaseResult>& phases, const char* name) {
  const auto it = std::find_if(phases.begin(), phases.end(), [name](const PhaseResult& p) { return p.name == name; });
  return it == phases.end() ? nullptr : &*it;
}
}  // namespace

ProcedureResult simulate_procedure(const VehicleParams& params, const TestProcedure& procedure,
                                   const SimulationOptions& run_options) {
  // The procedure's test cell, where the run does not set its own.
  SimulationOptions options = run_options;
  if (!options.ambient_c) options.ambient_c = procedure.ambient_c;
  if (!options.relative_humidity) options.relative_humidity = procedure.relative_humidity;
  if (!options.air_conditioning) options.air_conditioning = procedure.air_conditioning;
  ProcedureResult result;
  result.name = procedure.name;
  result.weighting = procedure.weighting;
  const Trip& first = procedure.segments.front().trip;
  result.ambient_c = start_ambient_c(first, options);
  result.start_coolant_c =
      procedure.hot_start && !options.start_coolant_c ? params.thermal.thermostat_c : start_coolant_c(first, options);
  VehicleState state = initial_state(params, result.start_coolant_c);
  result.start_soc = state.soc;
  for (const ProcedureSegment& segment : procedure.segments) {
    if (segment.soak_before_s > 0.0) {
      // Key off, parked: the engine cools; the next start is a new start for start-stop and gears.
      restart_after_soak(state,
                         soak_coolant_c(params.thermal, state.coolant_c, result.ambient_c, segment.soak_before_s));
    }
    add_segment(result, simulate_trip(params, state, segment.trip, options));
  }

  const double density_g_per_l = params.fuel_constants.density_g_per_l;
  const auto litres_per_100km = [density_g_per_l](double fuel_g, double distance_km) {
    return distance_km > 0.0 ? fuel_g / density_g_per_l / distance_km * 100.0 : 0.0;
  };
  const PhaseResult* bag1 = find_phase(result.phases, "bag1");
  const PhaseResult* bag2 = find_phase(result.phases, "bag2");
  const PhaseResult* bag3 = find_phase(result.phases, "bag3");
  if (procedure.weighting == Weighting::epa_ftp75 && bag1 && bag2 && bag3) {
    const auto weighted = [&](double PhaseResult::*mass) {
      return 0.43 * (bag1->*mass + bag2->*mass) / (bag1->distance_km + bag2->distance_km) +
             0.57 * (bag3->*mass + bag2->*mass) / (bag3->distance_km + bag2->distance_km);
    };
    result.co2_gkm = weighted(&PhaseResult::co2_g);
    result.fuel_l_per_100km = weighted(&PhaseResult::fuel_g) / density_g_per_l * 100.0;
    result.battery_wh_per_km = weighted(&PhaseResult::battery_wh);
    result.wall_wh_per_km = weighted(&PhaseResult::wall_wh);
  } else {
    const auto per_km = [&result](double amount) {
      return result.distance_km > 0.0 ? amount / result.distance_km : 0.0;
    };
    result.co2_gkm = per_km(result.co2_g);
    result.fuel_l_per_100km = litres_per_100km(result.fuel_g, result.distance_km);
    result.battery_wh_per_km = per_km(result.battery_wh);
    result.wall_wh_per_km = per_km(result.wall_wh);
  }
  result.end_soc = state.soc;
  return result;
}

}  // namespace lab2road
