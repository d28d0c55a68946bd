// What limits the diagnosis goals: the base model's own error on the test-data generator's road trips,
// with no hidden effect. Per car it calibrates on the generator's lab test, as the diagnosis does, and
// prints per trip and phase the CO2 error and the mean engine-speed difference, then, over all road
// trips, where the CO2 differs from the generator's noiseless truth: by the truth's engine power and by
// the pair (truth gear, model gear); last, the calibrated engine map (Willans line) evaluated at the
// generator's own operating points (its engine speed, shaft power and coolant), on the lab route and
// the road routes: the engine alone, without the model's drivetrain, gears and auxiliaries.
// `build/diagnosis_base_error [car]`, car = gasoline_manual,
// diesel_automatic, gasoline_automatic (default: all three). Markdown on stdout.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "diagnosis_cases.hpp"
#include "engine.hpp"
#include "fuel.hpp"
#include "validation.hpp"

using namespace lab2road;
namespace truth = lab2road::test::truth;

namespace {

constexpr double kPowerBin_kw = 10.0;

struct Sums {
  double model_g = 0.0, truth_g = 0.0;
  int samples = 0;
  void add(double model_gps, double truth_gps, double dt_s) {
    model_g += model_gps * dt_s;
    truth_g += truth_gps * dt_s;
    ++samples;
  }
};

std::string percent(const Sums& s) {
  if (s.truth_g <= 0.0) return s.model_g > 0.0 ? "truth 0" : "–";
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f %%", 100.0 * (s.model_g / s.truth_g - 1.0));
  return text;
}

// The model's engine map at the generator's fuelled operating points, by the generator's shaft power.
void add_engine_map(const VehicleParams& model, const truth::TrueCar& car, const Trip& route,
                    std::map<int, Sums>& by_power) {
  const truth::TrueSignals exact = truth::drive(car, route, {"none", 0.0});
  for (std::size_t k = 0; k + 1 < route.size(); ++k) {
    if (exact.fuel_gps[k] <= 0.0) continue;
    const double rpm = exact.engine_speed_rpm[k];
    const double bmep = bmep_bar(std::max(0.0, exact.engine_power_kw[k]), rpm, model.engine.capacity_cc);
    const double cold = cold_friction_multiplier(model.willans, exact.coolant_c[k], 0.0);
    const double x_bar = fuel_mep_bar(model.willans, bmep, mean_piston_speed_mps(model.engine.stroke_mm, rpm), cold);
    const double co2_gps =
        fuel_rate_gps(x_bar, rpm, model.engine.capacity_cc, model.fuel_constants.lower_heating_value_kj_per_kg) *
        model.fuel_constants.co2_g_per_fuel_g;
    by_power[static_cast<int>(std::floor(exact.engine_power_kw[k] / kPowerBin_kw))].add(
        co2_gps, exact.co2_gps[k], route.time_s[k + 1] - route.time_s[k]);
  }
}

void report(const truth::TrueCar& car) {
  const VehicleParams base = test::calibrated_on_lab(car);

  std::printf("## %s\n\n| trip / phase | measured g/km | model error | engine speed, model − measured (moving) |\n",
              car.name.c_str());
  std::printf("|---|---|---|---|\n");
  const std::vector<Trip> routes = truth::road_routes(truth::kRoadSeed);
  const std::vector<Trip> trips = truth::road_trips(car, {"none", 0.0}, truth::kRoadSeed);
  std::map<int, Sums> by_power;
  std::map<std::pair<int, int>, Sums> by_gears;
  double mean_abs_error_pct = 0.0;
  for (std::size_t t = 0; t < trips.size(); ++t) {
    const MeasuredTrip measured{trips[t], {}};
    const TripValidation v = validate_trip(base, measured, {});
    mean_abs_error_pct += std::abs(v.error_pct.value_or(0.0)) / static_cast<double>(trips.size());
    std::printf("| **%s** | %.1f | %+.2f %% | %.0f rpm MAE |\n", trips[t].source.c_str(), v.measured_gkm.value_or(0.0),
                v.error_pct.value_or(0.0), v.engine_speed_mae_rpm.value_or(0.0));
    const SimulatedSignals model = simulated_per_sample(trips[t], v.simulation);
    for (const Phase& phase : trips[t].phases) {
      const TripIntegral m = integrate_trip(trips[t], model.co2_gps, phase.start_s, phase.end_s);
      const TripIntegral x = integrate_trip(trips[t], v.measured_co2_gps_aligned, phase.start_s, phase.end_s);
      double rpm_difference = 0.0;
      int moving = 0;
      for (std::size_t k = 0; k < trips[t].size(); ++k) {
        const double time_s = trips[t].time_s[k];
        if (time_s < phase.start_s || time_s >= phase.end_s || trips[t].speed_kmh[k] < 1.0) continue;
        rpm_difference += model.engine_speed_rpm[k] - trips[t].engine_speed_rpm[k];
        ++moving;
      }
      std::printf("| %s | %.1f | %+.2f %% | %+.0f rpm |\n", phase.name.c_str(), x.co2_g / x.distance_km,
                  100.0 * (m.co2_g / x.co2_g - 1.0), moving > 0 ? rpm_difference / moving : 0.0);
    }
    // Against the noiseless truth, step by step (the model's steps start at the trip's samples).
    const truth::TrueSignals exact = truth::drive(car, routes[t], {"none", 0.0});
    for (std::size_t k = 0; k + 1 < trips[t].size(); ++k) {
      const StepRecord& step = v.simulation.history[k];
      const double dt_s = trips[t].time_s[k + 1] - trips[t].time_s[k];
      const int power_bin =
          trips[t].speed_kmh[k] < 1.0 ? -1000 : static_cast<int>(std::floor(exact.engine_power_kw[k] / kPowerBin_kw));
      by_power[power_bin].add(step.output.co2_gps, exact.co2_gps[k], dt_s);
      by_gears[{static_cast<int>(exact.gear[k]), step.output.gear}].add(step.output.co2_gps, exact.co2_gps[k], dt_s);
    }
  }
  std::printf("\nMean absolute trip error: %.2f %%.\n\n", mean_abs_error_pct);

  std::printf("| generator's engine power | seconds | model g | generator g | model error |\n|---|---|---|---|---|\n");
  for (const auto& [bin, s] : by_power) {
    if (bin == -1000) {
      std::printf("| standing | %d | %.0f | %.0f | %s |\n", s.samples, s.model_g, s.truth_g, percent(s).c_str());
    } else {
      std::printf("| %.0f to %.0f kW | %d | %.0f | %.0f | %s |\n", bin * kPowerBin_kw, (bin + 1) * kPowerBin_kw,
                  s.samples, s.model_g, s.truth_g, percent(s).c_str());
    }
  }
  std::printf("\n| generator's gear → model's gear | seconds | model − generator g |\n|---|---|---|\n");
  for (const auto& [gears, s] : by_gears) {
    if (s.samples < 20) continue;
    std::printf("| %d → %d | %d | %+.0f |\n", gears.first, gears.second, s.samples, s.model_g - s.truth_g);
  }
  std::map<int, Sums> map_lab, map_road;
  add_engine_map(base, car, truth::lab_route(), map_lab);
  for (const Trip& route : routes) add_engine_map(base, car, route, map_road);
  std::printf(
      "\n| generator's shaft power (fuelled) | model's engine map at the generator's points, lab route | road routes "
      "|\n"
      "|---|---|---|\n");
  for (const auto& [bin, road] : map_road) {
    const auto lab = map_lab.find(bin);
    std::printf("| %.0f to %.0f kW | %s | %s |\n", bin * kPowerBin_kw, (bin + 1) * kPowerBin_kw,
                lab == map_lab.end() ? "–" : percent(lab->second).c_str(), percent(road).c_str());
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  bool any = false;
  for (const truth::TrueCar& car : {truth::gasoline_manual(), truth::diesel_automatic(), truth::gasoline_automatic()}) {
    if (!only.empty() && car.name != only) continue;
    report(car);
    any = true;
  }
  if (!any) {
    std::fprintf(stderr, "unknown car '%s': gasoline_manual, diesel_automatic or gasoline_automatic\n", only.c_str());
    return 2;
  }
  return 0;
}
