// The time to diagnose one case (goal: under 10 s): the base model calibrated on the lab trip, then
// every candidate fitted and cross-validated on five road trips, from the independent test-data
// generator (tests/src/diagnosis_generator.hpp), an A/C load hidden in the road trips.
#include <benchmark/benchmark.h>

#include "diagnosis.hpp"
#include "diagnosis_cases.hpp"

namespace lab2road {
namespace {

namespace truth = test::truth;

void BM_DiagnoseOneCase(benchmark::State& bench) {
  const truth::TrueCar car = truth::gasoline_manual();
  const std::vector<MeasuredTrip> lab = test::measured_lab_test(car);
  const std::vector<MeasuredTrip> road = test::measured_road_trips(
      car, {"auxiliary_load_ambient", truth::hidden_strengths().at("auxiliary_load_ambient")});
  const VehicleParams generic = generic_calibration(car.spec).params;
  const CalibrationOptions options = test::lab_calibration_options(car);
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
