// The model's per-step cost: one vehicle-step through the single call and through the batch form,
// over the inputs of a real cycle (WLTC 3b at 1 s), for a manual, a DCT and an automatic car, and
// for a battery-electric car.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "generic_calibration.hpp"
#include "io/cycles.hpp"
#include "io/vehicle_json.hpp"
#include "simulation.hpp"
#include "test_vehicles.hpp"

namespace lab2road {
namespace {

const char* const kVehicles[] = {"paper_vehicle_3.vehicle.json", "paper_vehicle_7.vehicle.json",
                                 "camry_2018_xle.vehicle.json"};

VehicleParams vehicle(int index) {
  return load_vehicle(std::string(LAB2ROAD_SOURCE_DIR) + "/calibrations/" + kVehicles[index]).params;
}

// The step inputs of WLTC 3b, as the simulation feeds them.
std::vector<StepInput> wltc_inputs() {
  const TestProcedure procedure = load_procedure("wltc3b", std::string(LAB2ROAD_DATA_DIR) + "/cycles");
  SimulationOptions options;
  options.record_history = true;
  const VehicleParams params = vehicle(0);
  const ProcedureResult result = simulate_procedure(params, procedure, options);
  std::vector<StepInput> inputs;
  for (const StepRecord& record : result.segments[0].history) inputs.push_back(record.input);
  return inputs;
}

// Steps `params` through `inputs` as long as the benchmark asks, from `start_coolant_c` again at the
// end of each lap of the cycle.
void step_through(benchmark::State& bench, const VehicleParams& params, const std::vector<StepInput>& inputs,
                  double start_coolant_c) {
  VehicleState state = initial_state(params, start_coolant_c);
  std::size_t i = 0;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(step(params, state, inputs[i], 1.0));
    if (++i == inputs.size()) {
      i = 0;
      state = initial_state(params, start_coolant_c);
    }
  }
  bench.SetItemsProcessed(bench.iterations());
}

void BM_Step(benchmark::State& bench) {
  step_through(bench, vehicle(static_cast<int>(bench.range(0))), wltc_inputs(), 23.0);
  bench.SetLabel(kVehicles[bench.range(0)]);
}
BENCHMARK(BM_Step)->DenseRange(0, 2);

// The automatic car on a hot day with the A/C running: its load is cached in the state (docs/model.md),
// so it should cost what BM_Step/2 does.
void BM_StepAcOn(benchmark::State& bench) {
  std::vector<StepInput> inputs = wltc_inputs();
  for (StepInput& input : inputs) {
    input.ambient_c = 35.0;
    input.air_conditioning = AcMode::on;
  }
  step_through(bench, vehicle(2), inputs, 85.0);
  bench.SetLabel(kVehicles[2]);
}
BENCHMARK(BM_StepAcOn);

// A battery-electric compact (the EPA list's 2022 Bolt: road load, test mass, motor and reduction).
void BM_StepElectric(benchmark::State& bench) {
  step_through(bench, generic_calibration(test::electric_compact_spec()).params, wltc_inputs(), 23.0);
  bench.SetLabel("electric_compact (2022 Bolt)");
}
BENCHMARK(BM_StepElectric);

// The same car at −7 °C: the cabin heater, the cold cells' resistance and limits, the pack's heat balance.
void BM_StepElectricCold(benchmark::State& bench) {
  std::vector<StepInput> inputs = wltc_inputs();
  for (StepInput& input : inputs) input.ambient_c = -7.0;
  step_through(bench, generic_calibration(test::electric_compact_spec()).params, inputs, -7.0);
  bench.SetLabel("electric_compact (2022 Bolt) at -7 C");
}
BENCHMARK(BM_StepElectricCold);
// Hybrids: the EPA list's 2022 Prius as a power split, and a parallel car with its motor at P2 (the
// Ioniq's layout): the ECMS tries five or six ways to meet each step's demand.
VehicleParams hybrid(bool power_split) {
  VehicleSpec spec;
  spec.id = power_split ? "prius_2022" : "parallel_p2";
  spec.powertrain = Powertrain::hybrid;
  spec.engine.capacity_cc = power_split ? 1798 : 1580;
  spec.engine.rated_power_kw = power_split ? 72 : 77;
  spec.transmission.type = power_split ? TransmissionType::cvt : TransmissionType::dct;
  spec.transmission.gears = power_split ? 1 : 6;
  spec.vehicle.test_mass_kg = power_split ? 1587.6 : 1530;
  spec.vehicle.road_load = RoadLoadSpec{113.83, 0.43859, 0.025889};
  spec.motor.rated_power_kw = power_split ? 53 : 32;
  spec.battery.capacity_kwh = 1.3;
  return generic_calibration(spec).params;
}

void BM_StepHybrid(benchmark::State& bench) {
  const bool power_split = bench.range(0) == 0;
  step_through(bench, hybrid(power_split), wltc_inputs(), 23.0);
  bench.SetLabel(power_split ? "hybrid power split (2022 Prius)" : "hybrid parallel P2");
}
BENCHMARK(BM_StepHybrid)->DenseRange(0, 1);

// 1000 vehicles of the three models, each at its own point of the cycle, advanced together.
void BM_StepBatch(benchmark::State& bench) {
  constexpr std::size_t kFleet = 1000;
  const std::vector<VehicleParams> models{vehicle(0), vehicle(1), vehicle(2)};
  const std::vector<StepInput> cycle = wltc_inputs();
  std::vector<const VehicleParams*> params(kFleet);
  std::vector<VehicleState> states(kFleet);
  std::vector<StepInput> inputs(kFleet);
  std::vector<StepOutput> outputs(kFleet);
  for (std::size_t v = 0; v < kFleet; ++v) {
    params[v] = &models[v % models.size()];
    states[v] = initial_state(*params[v], 23.0);
  }
  std::size_t t = 0;
  for (auto _ : bench) {
    for (std::size_t v = 0; v < kFleet; ++v) inputs[v] = cycle[(t + 7 * v) % cycle.size()];
    step_batch(params, states, inputs, 1.0, outputs);
    benchmark::DoNotOptimize(outputs.data());
    ++t;
  }
  bench.SetItemsProcessed(static_cast<std::int64_t>(bench.iterations() * kFleet));
}
BENCHMARK(BM_StepBatch);

}  // namespace
}  // namespace lab2road

BENCHMARK_MAIN();
