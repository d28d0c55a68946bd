// Where a model's fuel departs from a measured per-second fuel (issue 15, docs/validation.md "US06:
// where the Camry's missing fuel sits"): a model (spec or calibrated) over measured trips, as
// `lab2road validate` simulates them, and per sample the model's CO2 beside the measured one (after the
// validation's time shift), summed in bins of wheel power, vehicle speed, acceleration × speed, the
// model's engine speed, gear and load (engine power over full-load power at that speed), and of the
// load's rise over the last second (transients). Per bin: seconds, measured and modelled g, the error and
// the bin's share of the trip's whole gap.
//   build/fuel_gap MODEL.json TRIP.csv [TRIP.csv ...]   (FUEL_GAP_SAMPLES=1: also every sample, CSV)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "engine.hpp"
#include "io/text_format.hpp"
#include "io/trip_csv.hpp"
#include "io/vehicle_json.hpp"
#include "validation.hpp"

using namespace lab2road;

namespace {

// What a bin is read from: the model's step and its input at one sample.
struct Sample {
  double dt_s, measured_g, model_g, wheel_kw, speed_kmh, accel_power_m2ps3, rpm, load, load_rise;
  int gear;
};

struct Axis {
  const char* name;
  std::vector<double> edges;  // bin k is [edges[k−1], edges[k]), the first and last open
  std::function<double(const Sample&)> value;
};

std::vector<Axis> axes() {
  return {{"wheel power kW", {0, 10, 20, 30, 45, 60, 80}, [](const Sample& s) { return s.wheel_kw; }},
          {"speed km/h", {1, 30, 60, 90, 110, 125}, [](const Sample& s) { return s.speed_kmh; }},
          {"accel x speed m2/s3", {0, 5, 10, 15, 20, 30}, [](const Sample& s) { return s.accel_power_m2ps3; }},
          {"engine speed rpm", {1000, 1500, 2000, 2500, 3000, 4000}, [](const Sample& s) { return s.rpm; }},
          {"gear", {1, 2, 3, 4, 5, 6, 7, 8}, [](const Sample& s) { return static_cast<double>(s.gear); }},
          {"load (of full load)", {0, 0.2, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.99}, [](const Sample& s) { return s.load; }},
          {"load rise over 1 s", {-0.05, 0.05, 0.15, 0.3}, [](const Sample& s) { return s.load_rise; }}};
}

std::size_t bin_of(const Axis& axis, double value) {
  return static_cast<std::size_t>(std::upper_bound(axis.edges.begin(), axis.edges.end(), value) - axis.edges.begin());
}

std::vector<Sample> samples_of(const VehicleParams& params, const MeasuredTrip& measured) {
  const TripValidation v = validate_trip(params, measured, ValidationOptions{});
  const std::vector<StepRecord>& history = v.simulation.history;
  const std::size_t n = std::min({history.size(), v.measured_co2_gps_aligned.size(), measured.trip.size()});
  std::vector<Sample> samples;
  std::vector<double> load(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const StepRecord& r = history[k];
    const double dt_s = measured.trip.time_s[k + 1] - measured.trip.time_s[k];
    const double full_kw = full_load_power_kw(params.engine, r.output.engine_speed_rpm);
    load[k] = r.output.engine_on && full_kw > 0.0 ? std::max(0.0, r.output.engine_power_kw) / full_kw : 0.0;
    std::size_t back = k;  // the sample a second ago
    while (back > 0 && measured.trip.time_s[k] - measured.trip.time_s[back] < 1.0 - 1e-9) --back;
    const double meas = v.measured_co2_gps_aligned[k];
    if (!std::isfinite(meas)) continue;
    samples.push_back({dt_s, meas * dt_s, r.output.co2_gps * dt_s, r.output.wheel_power_kw, r.input.speed_mps * 3.6,
                       std::max(0.0, r.input.accel_mps2) * r.input.speed_mps, r.output.engine_speed_rpm, load[k],
                       load[k] - load[back], r.output.gear});
  }
  std::printf("%s: measured %.1f g/km, model %.1f g/km (%+.2f %%)\n", measured.trip.source.c_str(),
              v.measured_gkm.value_or(NAN), v.simulated_gkm, v.error_pct.value_or(NAN));
  return samples;
}

std::string bin_label(const Axis& axis, std::size_t k) {
  if (k == 0) return format("< %g", axis.edges.front());
  if (k == axis.edges.size()) return format(">= %g", axis.edges.back());
  return format("%g - %g", axis.edges[k - 1], axis.edges[k]);
}

void print_axis(const Axis& axis, const std::vector<Sample>& samples) {
  const std::size_t bins = axis.edges.size() + 1;
  std::vector<double> s(bins, 0.0), meas(bins, 0.0), model(bins, 0.0);
  double gap_g = 0.0;
  for (const Sample& x : samples) {
    const std::size_t b = bin_of(axis, axis.value(x));
    s[b] += x.dt_s, meas[b] += x.measured_g, model[b] += x.model_g;
    gap_g += x.model_g - x.measured_g;
  }
  std::printf("  %-22s %8s %9s %9s %8s %10s\n", axis.name, "s", "meas g", "model g", "error %", "gap share");
  for (std::size_t b = 0; b < bins; ++b) {
    if (s[b] <= 0.0) continue;
    std::printf("  %-22s %8.0f %9.0f %9.0f %+8.1f %9.0f%%\n", bin_label(axis, b).c_str(), s[b], meas[b], model[b],
                meas[b] > 0.0 ? 100.0 * (model[b] / meas[b] - 1.0) : NAN, 100.0 * (model[b] - meas[b]) / gap_g);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MODEL.json TRIP.csv [TRIP.csv ...]\n", argv[0]);
    return 2;
  }
  const LoadedVehicle vehicle = load_vehicle(argv[1]);
  for (int i = 2; i < argc; ++i) {
    const MeasuredTrip measured{read_trip_csv(argv[i]), {}};
    const std::vector<Sample> samples = samples_of(vehicle.params, measured);
    double meas_g = 0.0, model_g = 0.0;
    for (const Sample& x : samples) meas_g += x.measured_g, model_g += x.model_g;
    std::printf("  gap: model %.0f g − measured %.0f g = %+.0f g\n", model_g, meas_g, model_g - meas_g);
    for (const Axis& axis : axes()) print_axis(axis, samples);
    if (std::getenv("FUEL_GAP_SAMPLES") == nullptr) continue;  // the samples themselves, for a closer look
    for (const Sample& x : samples) {
      std::printf("sample,%.2f,%.4f,%.4f,%.2f,%.2f,%.2f,%.0f,%.3f,%.3f,%d\n", x.dt_s, x.measured_g, x.model_g,
                  x.wheel_kw, x.speed_kmh, x.accel_power_m2ps3, x.rpm, x.load, x.load_rise, x.gear);
    }
  }
  return 0;
}
