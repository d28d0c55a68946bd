// Steps a SUMO scenario with libsumo and drives every vehicle's own lab2road CO2 model with SUMO's
// speed, acceleration and slope; prints the fleet's total CO2. The model of a vehicle is its vType's
// `lab2road.vehicle` parameter (a path relative to the scenario's directory, as lab2road's scenarios
// keep it in fleet.add.xml beside the .sumocfg), else the vehicle file given on the command line.
//
// usage: libsumo_vehicle_models SCENARIO.sumocfg DEFAULT.vehicle.json [END_S]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include <libsumo/libsumo.h>
#include <lab2road/io/vehicle_json.hpp>
#include <lab2road/vehicle_model.hpp>

namespace {

struct RunningVehicle {
  const lab2road::VehicleParams* params = nullptr;
  lab2road::VehicleState state;
};

// One loaded model per file: vehicles of a vType share their parameters, as the batch call expects.
class Models {
 public:
  Models(std::filesystem::path scenario_dir, std::filesystem::path default_file)
      : scenario_dir_(std::move(scenario_dir)), default_file_(std::move(default_file)) {}

  const lab2road::VehicleParams& for_type(const std::string& vtype) {
    const std::string named = libsumo::VehicleType::getParameter(vtype, "lab2road.vehicle");
    const std::filesystem::path file = named.empty() ? default_file_ : scenario_dir_ / named;
    auto it = loaded_.find(file);
    if (it == loaded_.end()) it = loaded_.emplace(file, lab2road::load_vehicle(file).params).first;
    return it->second;
  }
  std::size_t size() const { return loaded_.size(); }

 private:
  std::filesystem::path scenario_dir_, default_file_;
  std::map<std::filesystem::path, lab2road::VehicleParams> loaded_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SCENARIO.sumocfg DEFAULT.vehicle.json [END_S]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path scenario = argv[1];
  const double end_s = argc > 3 ? std::atof(argv[3]) : 300.0;
  const double ambient_c = 20.0;
  try {
    Models models(scenario.parent_path(), argv[2]);
    libsumo::Simulation::start({"sumo", "-c", scenario.string(), "--no-step-log", "true", "--no-warnings", "true"});
    const double dt_s = libsumo::Simulation::getDeltaT();
    std::map<std::string, RunningVehicle> running;
    double co2_g = 0.0, distance_m = 0.0;
    std::size_t vehicles = 0;
    while (libsumo::Simulation::getMinExpectedNumber() > 0 && libsumo::Simulation::getTime() < end_s) {
      libsumo::Simulation::step();
      for (const std::string& id : libsumo::Simulation::getDepartedIDList()) {
        const lab2road::VehicleParams& params = models.for_type(libsumo::Vehicle::getTypeID(id));
        running[id] = {&params, lab2road::initial_state(params, ambient_c)};  // a cold start
        ++vehicles;
      }
      for (const std::string& id : libsumo::Simulation::getArrivedIDList()) running.erase(id);
      for (auto& [id, vehicle] : running) {
        lab2road::StepInput input;
        input.speed_mps = libsumo::Vehicle::getSpeed(id);
        input.accel_mps2 = libsumo::Vehicle::getAcceleration(id);
        // SUMO's slope is an angle in degrees; the model takes rise over run in percent.
        input.grade_pct = 100.0 * std::tan(libsumo::Vehicle::getSlope(id) * std::numbers::pi / 180.0);
        input.ambient_c = ambient_c;
        co2_g += lab2road::step(*vehicle.params, vehicle.state, input, dt_s).co2_gps * dt_s;
        distance_m += input.speed_mps * dt_s;
      }
    }
    const double simulated_s = libsumo::Simulation::getTime();
    libsumo::Simulation::close();
    std::printf("vehicles %zu, models %zu, simulated %.0f s, distance %.1f km\n", vehicles, models.size(), simulated_s,
                distance_m / 1000.0);
    std::printf("total CO2 %.3f kg (%.1f g/km)\n", co2_g / 1000.0,
                distance_m > 0 ? co2_g / (distance_m / 1000.0) : 0.0);
    return co2_g > 0.0 ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "libsumo_vehicle_models: %s\n", error.what());
    return 1;
  }
}
