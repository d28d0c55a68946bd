// The cost of one calibration (calibrate(), everything it fits and the fit quality it reports), on real data:
// the CO2MPAS demo car's WLTP-H test (1 Hz, engine speed, coolant, currents, 4 bags) and the Camry's warm UDDS
// on the ANL dynamometer (per-second fuel). The files are read once, outside the timed loop.
// The goal: a WLTP calibration under 2 s on one core.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "calibration.hpp"
#include "io/bags_csv.hpp"
#include "io/trip_csv.hpp"
#include "io/vehicle_json.hpp"

namespace lab2road {
namespace {

std::string calibration_file(const std::string& name) {
  return std::string(LAB2ROAD_SOURCE_DIR) + "/calibrations/" + name;
}
std::string data_file(const std::string& relative) { return std::string(LAB2ROAD_DATA_DIR) + "/" + relative; }

void run_calibration(benchmark::State& bench, const VehicleParams& generic, const std::vector<MeasuredTrip>& trips) {
  const CalibrationOptions options{};
  std::size_t fitted = 0;
  for (auto _ : bench) {
    CalibrationResult result = calibrate(generic, trips, options);
    fitted = result.fitted.size();
    benchmark::DoNotOptimize(result);
  }
  bench.counters["fitted"] = static_cast<double>(fitted);
  std::size_t samples = 0;
  for (const MeasuredTrip& m : trips) samples += m.trip.size();
  bench.counters["samples"] = static_cast<double>(samples);
}

void BM_CalibrateWltpDemo(benchmark::State& bench) {
  const VehicleParams generic = load_vehicle(calibration_file("co2mpas_demo_wltp_h.vehicle.json")).params;
  const std::vector<MeasuredTrip> trips{{read_trip_csv(data_file("co2mpas_demo/conventional_wltp_h.csv")),
                                         read_bags_csv(calibration_file("co2mpas_demo_wltp_h.bags.csv"))}};
  run_calibration(bench, generic, trips);
}
BENCHMARK(BM_CalibrateWltpDemo)->Unit(benchmark::kMillisecond);

void BM_CalibrateCamryUdds(benchmark::State& bench) {
  const VehicleParams generic = load_vehicle(calibration_file("camry_2018_xle.vehicle.json")).params;
  const std::vector<MeasuredTrip> trips{
      {read_trip_csv(data_file("real/anl_d3_2018_toyota_camry/61811012_udds_warm.trip.csv")), {}}};
  run_calibration(bench, generic, trips);
}
BENCHMARK(BM_CalibrateCamryUdds)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lab2road

BENCHMARK_MAIN();
