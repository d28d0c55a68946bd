#include "controller.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <nlohmann/json.hpp>
#include <map>
#include <unordered_map>

#include "accounting.hpp"
#include "io/input_error.hpp"
#include "network_geometry.hpp"
#include "run_outputs.hpp"
#include "simulation.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

namespace S = LIBSUMO_NAMESPACE;

namespace {

// A steeper mean grade over an edge is a network error, not a road: hold grades to ±20 %.
constexpr double kMaxGrade_pct = 20.0;
constexpr double kProgressPeriod_s = 2.0;
constexpr std::size_t kNoEdge = static_cast<std::size_t>(-1);

// Where a vehicle is, kept here so that each step needs only two getters (speed, route index): the
// route index changes when the vehicle enters its next edge; grade and height come from the network.
struct Track {
  int route_index = -1;           // -1: not known yet (just departed, or back from a teleport)
  double previous_speed_mps = 0.0;
  double edge_position_m = 0.0;   // distance driven on the current edge
  const EdgeGeometry* geometry = nullptr;
};

// The running vehicles, as parallel arrays: the model's batch form takes the middle four as spans.
struct Running {
  std::vector<std::string> ids;
  std::vector<const VehicleParams*> params;
  std::vector<VehicleState> states;
  std::vector<StepInput> inputs;
  std::vector<StepOutput> outputs;
  std::vector<std::size_t> edges;  // accounting index of the current (last normal) edge
  std::vector<Track> tracks;
  std::vector<TripRecord> trips;
  std::unordered_map<std::string, std::size_t> index;

  void add(std::string id, const VehicleParams* model, VehicleState state, TripRecord trip) {
    index[id] = ids.size();
    ids.push_back(std::move(id));
    params.push_back(model);
    states.push_back(state);
    inputs.emplace_back();
    outputs.emplace_back();
    edges.push_back(kNoEdge);
    tracks.emplace_back();
    trips.push_back(std::move(trip));
  }

  // Swap-remove; returns the vehicle's trip and state.
  std::pair<TripRecord, VehicleState> remove(std::size_t i) {
    std::pair<TripRecord, VehicleState> removed{std::move(trips[i]), states[i]};
    const std::size_t last = ids.size() - 1;
    index.erase(ids[i]);
    if (i != last) {
      ids[i] = std::move(ids[last]);
      params[i] = params[last];
      states[i] = states[last];
      edges[i] = edges[last];
      tracks[i] = tracks[last];
      trips[i] = std::move(trips[last]);
      index[ids[i]] = i;
    }
    ids.pop_back();
    params.pop_back();
    states.pop_back();
    inputs.pop_back();
    outputs.pop_back();
    edges.pop_back();
    tracks.pop_back();
    trips.pop_back();
    return removed;
  }
};

struct Teleporting {
  const VehicleParams* params;
  VehicleState state;
  TripRecord trip;
  std::size_t edge;
};

std::vector<std::string> sumo_command(const RunOptions& options) {
  std::vector<std::string> command{"sumo", "-c", options.sumocfg.string(), "--no-step-log", "true",
                                   "--duration-log.disable", "true"};
  if (options.step_length_s) command.insert(command.end(), {"--step-length", std::to_string(*options.step_length_s)});
  if (options.seed) command.insert(command.end(), {"--seed", std::to_string(*options.seed)});
  if (options.quiet) command.insert(command.end(), {"--no-warnings", "true"});
  return command;
}

}  // namespace

RunReport run_scenario(const RunOptions& options, const std::atomic<bool>& stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  Fleet fleet(options.sumocfg, options.fleet_file, options.on_missing, options.effects);
  fleet.load_all_named();  // a bad model file fails before SUMO starts
  const auto net_files = sumocfg_inputs(options.sumocfg, "net-file");
  const NetworkGeometry geometry = net_files.empty() ? NetworkGeometry() : NetworkGeometry(net_files.front());

  try {
    S::Simulation::start(sumo_command(options));
  } catch (const libsumo::TraCIException& error) {
    // SUMO has printed its own message on stderr already; this says which file and that we stop.
    throw InputError(options.sumocfg.string(), "", std::string("SUMO could not load the scenario: ") + error.what());
  }
  const double dt_s = S::Simulation::getDeltaT();
  const bool ballistic = S::Simulation::getOption("step-method.ballistic") == "true";
  // The run's end is kept here, not passed to SUMO: SUMO closes its network at its own end time.
  const double end_s = options.end_s.value_or(S::Simulation::getEndTime());
  const std::string sumo_version = S::Simulation::getVersion().second;

  Accounting accounting(options.interval_s);
  Running running;
  std::map<std::string, Teleporting> teleporting;  // ordered: outputs are reproducible
  RunReport report;
  auto last_progress = wall_start;
  const auto progress = [&](bool final) {
    if (options.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (!final && std::chrono::duration<double>(now - last_progress).count() < kProgressPeriod_s) return;
    last_progress = now;
    const double wall = std::chrono::duration<double>(now - wall_start).count();
    const double t = report.simulated_s;
    const double eta = end_s > 0 && t > 0 ? wall * (end_s - t) / t : 0.0;
    std::fprintf(stderr, "\rlab2road run: t %.0f of %.0f s, %zu running, wall %.0f s, ETA %.0f s   %s", t, end_s,
                 running.ids.size(), wall, std::max(0.0, eta), final ? "\n" : "");
    std::fflush(stderr);
  };

  try {
    while (S::Simulation::getMinExpectedNumber() > 0 && (end_s < 0 || report.simulated_s < end_s - 1e-9)) {
      if (stop.load()) {
        report.partial = true;
        break;
      }
      S::Simulation::step();
      const double time_s = S::Simulation::getTime();
      const double step_start_s = time_s - dt_s;
      report.simulated_s = time_s;

      for (const std::string& id : S::Simulation::getDepartedIDList()) {
        const std::string vtype = S::Vehicle::getTypeID(id);
        const FleetModel model = fleet.model_for(id, vtype, S::VehicleType::getVehicleClass(vtype));
        TripRecord trip;
        trip.vehicle_id = id;
        trip.vtype = vtype;
        trip.model_file = model.file;
        trip.depart_s = step_start_s;
        running.add(id, model.params, initial_state(*model.params, options.start_coolant_c.value_or(options.ambient_c)),
                    std::move(trip));
      }
      // A teleport moves a vehicle without driving: no emissions, no distance, counted.
      for (const std::string& id : S::Simulation::getStartingTeleportIDList()) {
        const auto it = running.index.find(id);
        if (it == running.index.end()) continue;
        const std::size_t edge = running.edges[it->second];
        const VehicleParams* params = running.params[it->second];
        auto [trip, state] = running.remove(it->second);
        ++trip.teleports;
        teleporting[id] = {params, state, std::move(trip), edge};
      }
      for (const std::string& id : S::Simulation::getEndingTeleportIDList()) {
        const auto it = teleporting.find(id);
        if (it == teleporting.end()) continue;
        running.add(id, it->second.params, it->second.state, std::move(it->second.trip));
        running.edges.back() = it->second.edge;  // until it reaches its next edge
        teleporting.erase(it);
      }
      for (const std::string& id : S::Simulation::getArrivedIDList()) {
        auto finish = [&](TripRecord trip) {
          trip.status = TripStatus::arrived;
          trip.arrival_s = time_s;
          accounting.finish_trip(std::move(trip));
        };
        if (const auto it = running.index.find(id); it != running.index.end()) {
          finish(running.remove(it->second).first);
        } else if (const auto t = teleporting.find(id); t != teleporting.end()) {
          finish(std::move(t->second.trip));  // removed while teleporting
          teleporting.erase(t);
        }
      }

      const std::size_t n = running.ids.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::string& id = running.ids[i];
        StepInput& input = running.inputs[i];
        Track& track = running.tracks[i];
        const double speed_mps = S::Vehicle::getSpeed(id);
        if (track.route_index < 0) track.previous_speed_mps = speed_mps - S::Vehicle::getAcceleration(id) * dt_s;
        input.accel_mps2 = (speed_mps - track.previous_speed_mps) / dt_s;
        // Euler (SUMO's default) moves a vehicle by its new speed; ballistic by the mean.
        input.speed_mps = ballistic ? 0.5 * (speed_mps + track.previous_speed_mps) : speed_mps;
        track.previous_speed_mps = speed_mps;
        const int route_index = S::Vehicle::getRouteIndex(id);
        if (route_index != track.route_index) {
          track.route_index = route_index;
          const std::string road = S::Vehicle::getRoadID(id);
          // Junction-internal edges (":…") count to the edge the vehicle came from.
          if (!road.empty() && (road[0] != ':' || running.edges[i] == kNoEdge)) {
            running.edges[i] = accounting.edge_index(road);
            track.geometry = &geometry.edge(road);
            track.edge_position_m = S::Vehicle::getLanePosition(id);
          }
        } else {
          track.edge_position_m += input.speed_mps * dt_s;
        }
        static const EdgeGeometry kUnknownEdge;
        const EdgeGeometry& edge = track.geometry != nullptr ? *track.geometry : kUnknownEdge;
        input.grade_pct = std::clamp(edge.grade_pct, -kMaxGrade_pct, kMaxGrade_pct);
        input.altitude_m = edge.start_z_m + edge.grade_pct / 100.0 * std::min(track.edge_position_m, edge.length_m) +
                           options.altitude_offset_m;
        input.ambient_c = options.ambient_c;
      }
      step_batch(running.params, running.states, running.inputs, dt_s, running.outputs);
      for (std::size_t i = 0; i < n; ++i) {
        const StepOutput& out = running.outputs[i];
        const bool cold = out.coolant_c < kColdEngineCoolant_c;
        accounting.add(running.edges[i], step_start_s, out.co2_gps * dt_s, out.fuel_gps * dt_s,
                       running.inputs[i].speed_mps * dt_s / 1000.0, dt_s, cold, running.trips[i]);
      }
      report.vehicle_steps += n;
      progress(false);
    }
  } catch (...) {
    S::Simulation::close();
    throw;
  }
  S::Simulation::close();
  progress(true);

  for (TripRecord& trip : running.trips) accounting.finish_trip(std::move(trip));
  for (auto& [id, parked] : teleporting) accounting.finish_trip(std::move(parked.trip));
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary;
  summary["scenario"] = options.sumocfg.string();
  summary["sumo_version"] = sumo_version;
  summary["parameters"] = {{"step_length_s", dt_s},
                           {"interval_s", options.interval_s},
                           {"ambient_c", options.ambient_c},
                           {"altitude_offset_m", options.altitude_offset_m},
                           {"start_coolant_c", options.start_coolant_c.value_or(options.ambient_c)},
                           {"effects", options.effect_assignments},
                           {"end_s", end_s},
                           {"seed", options.seed ? nlohmann::json(*options.seed) : nlohmann::json(nullptr)},
                           {"fleet", options.fleet_file.string()},
                           {"on_missing", options.on_missing == OnMissingModel::generic ? "generic" : "error"}};
  summary["simulated_s"] = report.simulated_s;
  summary["wall_s"] = report.wall_s;
  summary["vehicle_steps"] = report.vehicle_steps;
  summary["counts"]["generic_model_vehicles"] = fleet.generic_vehicle_count();
  write_run_outputs(options.out_dir, accounting, summary, report.partial);
  return report;
}

}  // namespace lab2road

extern "C" lab2road::RunReport lab2road_run_scenario(const lab2road::RunOptions& options,
                                                    const std::atomic<bool>& stop) {
  return lab2road::run_scenario(options, stop);
}
