// The time to diagnose one case (goal: under 10 s): the base model calibrated on the lab trip, then
// every candidate fitted and cross-validated on five road trips, from the independent test-data
// generator (tests/src/diagnosis_generator.hpp), an A/C load hidden in the road trips.
#include <benchmark/benchmark.h>

#include "calibration.hpp"
#include "diagnosis.hpp"
#include "diagnosis_generator.hpp"
#include "generic_calibration.hpp"

namespace lab2road {
namespace {

namespace truth = test::truth;

void BM_DiagnoseOneCase(benchmark::State& bench) {
  const truth::TrueCar car = truth::gasoline_manual();
  const std::vector<MeasuredTrip> lab{{truth::lab_test(car, 1), {}}};
  std::vector<MeasuredTrip> road;
  for (Trip& trip : truth::road_trips(car, {"auxiliary_load_ambient", 0.12}, 7)) road.push_back({std::move(trip), {}});
  const VehicleParams generic = generic_calibration(car.spec).params;
  CalibrationOptions options;
  options.trust_spec_ratios = true;
  options.spec_gear_count = car.spec.transmission.gears.value_or(0);
  std::string effect;
  for (auto _ : bench) {
    const CalibrationResult base = calibrate(generic, lab, options);
    const DiagnosisResult result = diagnose(base.params, road, {});
    effect = result.effect;
    benchmark::DoNotOptimize(result);
  }
  bench.SetLabel("named " + effect);
}
BENCHMARK(BM_DiagnoseOneCase)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace lab2road

BENCHMARK_MAIN();
