// Bare libsumo stepping of a scenario, no outputs: the baseline `lab2road run` is measured against
// (scripts/bench-sumo). Usage: bare_sumo SCENARIO.sumocfg [END_S]
#include <libsumo/libsumo.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  namespace S = LIBSUMO_NAMESPACE;
  if (argc < 2) {
    std::fprintf(stderr, "usage: bare_sumo SCENARIO.sumocfg [END_S]\n");
    return 2;
  }
  const double end_s = argc > 2 ? std::stod(argv[2]) : -1.0;
  S::Simulation::start(
      {"sumo", "-c", argv[1], "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", "true"});
  const double scenario_end_s = end_s > 0 ? end_s : S::Simulation::getEndTime();
  long long vehicle_steps = 0;
  while (S::Simulation::getMinExpectedNumber() > 0 &&
         (scenario_end_s < 0 || S::Simulation::getTime() < scenario_end_s - 1e-9)) {
    S::Simulation::step();
    vehicle_steps += S::Vehicle::getIDCount();
  }
  S::Simulation::close();
  std::printf("%lld vehicle-steps\n", vehicle_steps);
  return 0;
}
