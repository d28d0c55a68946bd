// Compiled twice: embedded (libsumo) for `run`, and as a TraCI client (libtraci, LAB2ROAD_TRACI) for
// `gui`, which drives sumo-gui. The same code; over TraCI a getter is a round trip (~34 µs), so the
// vehicles' values come from subscriptions there instead.
#include "controller.hpp"

#ifdef LAB2ROAD_TRACI
#include <libsumo/libtraci.h>
#else
#include <libsumo/libsumo.h>
#endif

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <thread>

#include "accounting.hpp"
#include "fleet_run.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/text_format.hpp"
#include "network_geometry.hpp"
#include "process.hpp"
#include "run_outputs.hpp"
#include "simulation.hpp"
#include "speed_limits.hpp"
#include "sumo_config.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

namespace S = LIBSUMO_NAMESPACE;

namespace {

constexpr double kProgressPeriod_s = 2.0;

#ifdef LAB2ROAD_TRACI
constexpr bool kOverTraci = true;
#else
constexpr bool kOverTraci = false;
#endif

double result_double(const libsumo::TraCIResults& results, int variable) {
  return static_cast<const libsumo::TraCIDouble*>(results.at(variable).get())->value;
}

std::vector<std::string> sumo_command(const RunOptions& options) {
  std::vector<std::string> command{
      kOverTraci ? "sumo-gui" : "sumo", "-c",  options.sumocfg.string(), "--no-step-log", "true",
      "--duration-log.disable",         "true"};
  if (kOverTraci) {
    command.insert(command.end(), {"--start", "true", "--quit-on-end", "true", "--window-size", "1200,800"});
    // The vehicles' CO2 colours with their legend (docs/sumo.md); absolute, as --key=PATH.
    command.push_back("--gui-settings-file=" +
                      std::filesystem::absolute(options.out_dir / vehicle_co2_colours::kSettingsFile).string());
  }
  if (options.step_length_s) command.insert(command.end(), {"--step-length", std::to_string(*options.step_length_s)});
  if (options.seed) command.insert(command.end(), {"--seed", std::to_string(*options.seed)});
  if (options.demand_scale) command.insert(command.end(), {"--scale", std::to_string(*options.demand_scale)});
  if (options.quiet) command.insert(command.end(), {"--no-warnings", "true"});
  return command;
}

#ifdef LAB2ROAD_TRACI
// A free TCP port on the loopback for sumo-gui's TraCI server (the kernel picks it).
int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  const bool ok = fd >= 0 && bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  if (fd >= 0) close(fd);
  if (!ok) throw std::runtime_error(std::string("no free TCP port for sumo-gui: ") + std::strerror(errno));
  return ntohs(address.sin_port);
}

// libtraci's Simulation::start joins the command into one string for popen(), a shell: a scenario
// named `x';id;'.sumocfg` would run `id`. So sumo-gui starts here from its argument vector (its
// output in OUT/sumo-gui.log) and libtraci connects to it; a sumo-gui that exits first (a scenario
// it cannot load) is an error with its last line, not a minute of retries.
pid_t start_sumo(const RunOptions& options) {
  // A write to sumo-gui's closed socket (it quit, or was never there) is an error to report, not a
  // signal that ends lab2road.
  std::signal(SIGPIPE, SIG_IGN);
  const int port = free_loopback_port();
  std::vector<std::string> command = sumo_command(options);
  command.insert(command.end(), {"--remote-port", std::to_string(port)});
  std::filesystem::create_directories(options.out_dir);
  write_file_atomically(options.out_dir / vehicle_co2_colours::kSettingsFile, vehicle_co2_colours::gui_settings());
  const std::filesystem::path log = options.out_dir / "sumo-gui.log";
  const pid_t pid = start_program(command, log);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ProcessResult ended = process_result_from_status(status);
      ended.output = last_log_line(log);
      throw InputError(
          options.sumocfg.string(), "",
          "sumo-gui could not load the scenario (" + ended.describe() + "; its output: " + log.string() + ")");
    }
    try {
      S::Simulation::init(port, 0);
      return pid;
    } catch (...) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGTERM);
        wait_for_program(pid);
        throw std::runtime_error("sumo-gui did not open its TraCI port within 60 s (its output: " + log.string() + ")");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}
#else
// Embedded: libsumo loads the scenario in this process from the argument vector, no process at all.
pid_t start_sumo(const RunOptions& options) {
  S::Simulation::start(sumo_command(options));
  return 0;
}
#endif

// Waits for sumo-gui to quit after the connection closed (--quit-on-end): 10 s at most, then it is
// ended, so that a sumo-gui holding an error dialog open cannot keep lab2road waiting.
void reap_sumo_gui(pid_t sumo_gui) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int status = 0;
  while (waitpid(sumo_gui, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(sumo_gui, SIGTERM);
      wait_for_program(sumo_gui);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// Closes the connection (TraCI) or the simulation (libsumo), and waits for sumo-gui to quit.
void close_sumo(pid_t sumo_gui) {
  try {
    S::Simulation::close();
  } catch (...) {
    if (sumo_gui > 0) reap_sumo_gui(sumo_gui);
    throw;
  }
  if (sumo_gui > 0) reap_sumo_gui(sumo_gui);
}

// A file-list option as SUMO holds it after loading (the configuration's and the command line's,
// names made relative to the working directory by SUMO): SUMO's own reading of the scenario.
std::vector<std::filesystem::path> sumo_files(const char* option) {
  return split_file_list(S::Simulation::getOption(option), std::filesystem::current_path());
}

// The network's edges as SUMO loaded them (junction-internal ones left out), with the types read
// from its network file (SUMO 1.15 has no Edge::getType) only where a --speed-limit names a type.
std::map<std::string, std::string> sumo_edge_types(const std::vector<std::string>& specs) {
  std::map<std::string, std::string> edge_types;
  for (const std::string& edge : S::Edge::getIDList()) {
    if (!edge.empty() && edge[0] != ':') edge_types[edge];
  }
  const bool by_type =
      std::any_of(specs.begin(), specs.end(), [](const std::string& spec) { return spec.rfind("type:", 0) == 0; });
  if (!by_type) return edge_types;
  for (const auto& net : sumo_files("net-file")) {
    for (const auto& [edge, type] : network_edge_types(net)) {
      if (const auto it = edge_types.find(edge); it != edge_types.end()) it->second = type;
    }
  }
  return edge_types;
}

// The network's heights and grades: embedded, from SUMO's lane shapes (3D) once at the start; over
// TraCI (whose shapes are 2D), from the network file SUMO loaded.
NetworkGeometry sumo_network_geometry() {
  NetworkGeometry geometry;
  if (kOverTraci) {
    for (const auto& net : sumo_files("net-file")) geometry = NetworkGeometry(net);
    return geometry;
  }
  for (const std::string& lane : S::Lane::getIDList()) {
    if (lane.empty() || lane[0] == ':') continue;
    const std::string edge = S::Lane::getEdgeID(lane);
    if (lane != edge + "_0") continue;  // an edge's first lane, as the network file's reader takes it
    std::vector<ShapePoint> shape;
    for (const libsumo::TraCIPosition& p : S::Lane::getShape(lane).value) shape.push_back({p.x, p.y, p.z});
    geometry.add(edge, edge_geometry(shape, S::Lane::getLength(lane)));
  }
  return geometry;
}

// What run_scenario loaded before the first step: the fleet, SUMO (sumo-gui's process over TraCI),
// the network's geometry and the speed limits that took effect.
struct LoadedScenario {
  std::unique_ptr<Fleet> fleet;
  pid_t sumo_gui = 0;
  NetworkGeometry geometry;
  std::vector<AppliedSpeedLimit> applied_limits;
};

LoadedScenario load_scenario(const RunOptions& options) {
  const RunEnvironment& environment = options.environment;
  LoadedScenario loaded;
  // Read before SUMO starts, so that a bad model file fails at once; read again below from the
  // files SUMO itself loaded when those differ (a form of configuration or option our reader missed).
  const std::vector<std::filesystem::path> read_files = fleet_type_files(read_scenario_files(options.sumocfg));
  loaded.fleet = std::make_unique<Fleet>(options.sumocfg.string(), read_files, std::filesystem::exists(options.sumocfg),
                                         environment.fleet_file, environment.on_missing, environment.effects,
                                         environment.road_load_override);
  loaded.fleet->load_all_named();        // a bad model file fails before SUMO starts
  prepare_run_outputs(options.out_dir);  // so does an output folder that cannot be written
  try {
    loaded.sumo_gui = start_sumo(options);
  } catch (const libsumo::TraCIException& error) {
    // SUMO has printed its own message on stderr already; this says which file and that we stop.
    throw InputError(options.sumocfg.string(), "", std::string("SUMO could not load the scenario: ") + error.what());
  }
  try {
    // What SUMO loaded is what is accounted: its files, its edges, its lane shapes.
    const std::vector<std::filesystem::path> loaded_files =
        fleet_type_files({{}, sumo_files("route-files"), sumo_files("additional-files")});
    if (loaded_files != read_files) {
      loaded.fleet =
          std::make_unique<Fleet>(options.sumocfg.string(), loaded_files, true, environment.fleet_file,
                                  environment.on_missing, environment.effects, environment.road_load_override);
      loaded.fleet->load_all_named();
    }
    loaded.geometry = sumo_network_geometry();
    const std::vector<EdgeSpeedLimit> speed_limits =
        resolve_speed_limits(sumo_edge_types(options.speed_limits), "the network of " + options.sumocfg.string(),
                             options.speed_limits, &loaded.applied_limits);
    for (const EdgeSpeedLimit& limit : speed_limits) S::Edge::setMaxSpeed(limit.edge, limit.speed_mps);
  } catch (...) {
    close_sumo(loaded.sumo_gui);
    throw;
  }
  return loaded;
}

using Clock = std::chrono::steady_clock;

// A running scenario: the accounting, the fleet's arrays and what the steps add up.
struct ScenarioRun {
  ScenarioRun(const RunOptions& run_options, const LoadedScenario& scenario, Clock::time_point started)
      : options(run_options),
        environment(run_options.environment),
        geometry(scenario.geometry),
        fleet(*scenario.fleet),
        wall_start(started),
        accounting(environment.interval_s),
        running(*scenario.fleet, accounting, environment.departure_coolant_c()) {}
  ScenarioRun(const ScenarioRun&) = delete;  // running holds a reference to accounting
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  const RunOptions& options;
  const RunEnvironment& environment;
  const NetworkGeometry& geometry;
  Fleet& fleet;
  const Clock::time_point wall_start;  // before the scenario was loaded: the run's wall time includes it
  Clock::time_point last_progress = wall_start;
  const double dt_s = S::Simulation::getDeltaT();
  const bool ballistic = S::Simulation::getOption("step-method.ballistic") == "true";
  // The run's end is kept here, not passed to SUMO: SUMO closes its network at its own end time.
  // No end (SUMO's -1): the run ends when SUMO says no vehicle is left (getMinExpectedNumber).
  const double end_s = options.end_s.value_or(S::Simulation::getEndTime());
  const std::string sumo_version = S::Simulation::getVersion().second;
  const bool comparing = !options.compare_sumo_class.empty();
  Accounting accounting;
  FleetRun running;
  std::vector<double> sumo_co2_g;
  RunReport report;
  double climb_m = 0.0;  // Σ grade × distance over all vehicle-steps: the heights the fleet climbed, net
};

void print_progress(ScenarioRun& run, bool final) {
  if (run.options.quiet) return;
  const auto now = Clock::now();
  if (!final && std::chrono::duration<double>(now - run.last_progress).count() < kProgressPeriod_s) return;
  run.last_progress = now;
  const double wall = std::chrono::duration<double>(now - run.wall_start).count();
  const double t = run.report.simulated_s;
  if (run.end_s > 0) {
    const double eta = t > 0 ? wall * (run.end_s - t) / t : 0.0;
    std::fprintf(stderr, "\rlab2road run: t %.0f of %.0f s, %zu running, wall %.0f s, ETA %.0f s   %s", t, run.end_s,
                 run.running.size(), wall, std::max(0.0, eta), final ? "\n" : "");
  } else {  // no end time: it ends with its last vehicle, and no one knows when that is
    std::fprintf(stderr, "\rlab2road run: t %.0f s, %zu running, wall %.0f s   %s", t, run.running.size(), wall,
                 final ? "\n" : "");
  }
  std::fflush(stderr);
}

// The vehicles (and persons) that departed, teleported or arrived in SUMO's last step.
void follow_fleet_changes(ScenarioRun& run, double time_s, double step_start_s) {
  for (const std::string& id : S::Simulation::getDepartedIDList()) {
    const std::string vtype = S::Vehicle::getTypeID(id);
    // The vType's model param as SUMO holds it, once per vType: every form SUMO reads counts.
    if (!run.fleet.has_sumo_vtype_param(vtype)) {
      run.fleet.set_sumo_vtype_param(vtype, S::VehicleType::getParameter(vtype, kVehicleParamKey),
                                     std::filesystem::absolute(run.options.sumocfg).parent_path());
    }
    const std::size_t i = run.running.depart(id, vtype, S::VehicleType::getVehicleClass(vtype), step_start_s,
                                             S::VehicleType::getEmissionClass(vtype));
    if (i == FleetRun::kNotAccounted) continue;  // a bicycle: counted, not followed
    // A vehicle on SUMO's model keeps its emission class: its comparison figure is its own.
    if (run.comparing && !run.running.uses_sumo_model(i)) {
      S::Vehicle::setEmissionClass(id, run.options.compare_sumo_class);
    }
    if (kOverTraci) {
      S::Vehicle::subscribe(id, {libsumo::VAR_SPEED, libsumo::VAR_ROUTE_INDEX, libsumo::VAR_ROAD_ID,
                                 libsumo::VAR_LANEPOSITION, libsumo::VAR_ACCELERATION});
    }
  }
  for (int k = S::Simulation::getDepartedPersonNumber(); k > 0; --k) run.running.count_person();  // pedestrians
  for (const std::string& id : S::Simulation::getStartingTeleportIDList()) run.running.start_teleport(id);
  for (const std::string& id : S::Simulation::getEndingTeleportIDList()) run.running.end_teleport(id);
  for (const std::string& id : S::Simulation::getArrivedIDList()) run.running.arrive(id, time_s);
}

// Vehicle i's step input: its speed and acceleration from SUMO, its edge, and the grade and height
// over the stretch of the lane it drove. Over TraCI, `subscribed` holds the values (a new
// subscription answers from the next step on); embedded, the getters are called.
void read_vehicle_input(ScenarioRun& run, std::size_t i, const libsumo::SubscriptionResults& subscribed) {
  FleetRun& running = run.running;
  const double dt_s = run.dt_s;
  const std::string& id = running.id(i);
  StepInput& input = running.input(i);
  VehicleTrack& track = running.track(i);
  const auto values = kOverTraci ? subscribed.find(id) : subscribed.end();
  const bool have = values != subscribed.end() && !values->second.empty();
  const auto get = [&](int variable, auto getter) {
    return have ? result_double(values->second, variable) : getter(id);
  };
  const double speed_mps = get(libsumo::VAR_SPEED, S::Vehicle::getSpeed);
  if (track.route_index < 0) {
    track.previous_speed_mps = speed_mps - get(libsumo::VAR_ACCELERATION, S::Vehicle::getAcceleration) * dt_s;
  }
  input.accel_mps2 = (speed_mps - track.previous_speed_mps) / dt_s;
  // Euler (SUMO's default) moves a vehicle by its new speed; ballistic by the mean.
  input.speed_mps = run.ballistic ? 0.5 * (speed_mps + track.previous_speed_mps) : speed_mps;
  track.previous_speed_mps = speed_mps;
  double from_position_m = track.edge_position_m;
  const int route_index =
      have ? static_cast<const libsumo::TraCIInt*>(values->second.at(libsumo::VAR_ROUTE_INDEX).get())->value
           : S::Vehicle::getRouteIndex(id);
  if (route_index != track.route_index) {
    track.route_index = route_index;
    const std::string road = have ? values->second.at(libsumo::VAR_ROAD_ID)->getString() : S::Vehicle::getRoadID(id);
    // Junction-internal edges (":…") count to the edge the vehicle came from.
    if (!road.empty() && (road[0] != ':' || running.edge(i) == kNoEdge)) {
      running.edge(i) = run.accounting.edge_index(road);
      track.geometry = &run.geometry.edge(road);
      track.edge_position_m = get(libsumo::VAR_LANEPOSITION, S::Vehicle::getLanePosition);
    }
    from_position_m = track.edge_position_m;
  } else {
    track.edge_position_m += input.speed_mps * dt_s;
  }
  static const EdgeGeometry kUnknownEdge;
  const EdgeGeometry& edge = track.geometry != nullptr ? *track.geometry : kUnknownEdge;
  // The grade over the step's stretch of the lane: over an edge, the climb adds up to its height
  // difference (crests and dips included), as with the end-to-end mean.
  input.grade_pct =
      std::clamp(edge.mean_grade_pct(from_position_m, track.edge_position_m), -kMaxGrade_pct, kMaxGrade_pct);
  input.altitude_m = edge.height_m(track.edge_position_m) + run.environment.altitude_offset_m;
  run.climb_m += input.grade_pct / 100.0 * input.speed_mps * dt_s;
  input.ambient_c = run.environment.ambient_c;
  input.air_conditioning = run.environment.air_conditioning;
  input.relative_humidity = run.environment.relative_humidity;
}

// SUMO's own CO2 where it is asked for: the rate of a vehicle on SUMO's model (--on-missing sumo),
// and every vehicle's grams for the comparison (mg/s, evaluated on every call: only when asked for).
void read_sumo_co2(ScenarioRun& run) {
  const std::size_t n = run.running.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (run.running.uses_sumo_model(i)) {
      run.running.set_sumo_co2_rate(i, S::Vehicle::getCO2Emission(run.running.id(i)));
    }
  }
  if (!run.comparing) return;
  run.sumo_co2_g.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    run.sumo_co2_g[i] = S::Vehicle::getCO2Emission(run.running.id(i)) * run.dt_s / 1000.0;
  }
}

// sumo-gui: each vehicle coloured by its CO2 rate through a parameter the gui settings' scheme reads
// (with its legend), sent only when its bin changes.
void colour_vehicles(ScenarioRun& run) {
  for (std::size_t i = 0; i < run.running.size(); ++i) {
    const double co2_gps = run.running.output(i).co2_gps;
    const int bin = vehicle_co2_colours::bin(co2_gps);
    if (bin != run.running.track(i).colour_bin) {
      run.running.track(i).colour_bin = bin;
      S::Vehicle::setParameter(run.running.id(i), vehicle_co2_colours::kParameter, format("%.3f", co2_gps));
    }
  }
}

// Close on the traffic (around the first vehicle still driving), taken when the view is next drawn:
// after one more step.
void take_screenshot(ScenarioRun& run) {
  if (run.running.size() > 0) {
    const libsumo::TraCIPosition at = S::Vehicle::getPosition(run.running.id(0));
    S::GUI::setOffset("View #0", at.x, at.y);
    S::GUI::setZoom("View #0", 1200.0);
  }
  S::GUI::screenshot("View #0", run.options.screenshot.string());
  S::Simulation::step();
}

// SUMO's steps until its end, the run's end or a stop; each step's vehicles into the models and the
// accounting.
void step_scenario(ScenarioRun& run, const std::atomic<bool>& stop) {
  RunReport& report = run.report;
  while (S::Simulation::getMinExpectedNumber() > 0 && (run.end_s < 0 || report.simulated_s < run.end_s - 1e-9)) {
    if (stop.load()) {
      report.partial = true;
      report.partial_reason = "interrupted (SIGINT or SIGTERM)";
      break;
    }
    S::Simulation::step();
    const double time_s = S::Simulation::getTime();
    const double step_start_s = time_s - run.dt_s;
    report.simulated_s = time_s;
    follow_fleet_changes(run, time_s, step_start_s);
    const libsumo::SubscriptionResults subscribed =
        kOverTraci ? S::Vehicle::getAllSubscriptionResults() : libsumo::SubscriptionResults();
    for (std::size_t i = 0; i < run.running.size(); ++i) read_vehicle_input(run, i, subscribed);
    read_sumo_co2(run);
    run.running.advance(run.dt_s, step_start_s, run.comparing ? &run.sumo_co2_g : nullptr);
    if (kOverTraci) colour_vehicles(run);
    print_progress(run, false);
  }
  if (kOverTraci && !run.options.screenshot.empty()) take_screenshot(run);
}

// summary.json's parameters and network: what the run used, as it took effect.
nlohmann::json run_summary(const ScenarioRun& run, const LoadedScenario& scenario) {
  const RunOptions& options = run.options;
  nlohmann::json summary;
  summary["scenario"] = options.sumocfg.string();
  summary["sumo_version"] = run.sumo_version;
  summary["parameters"] = environment_json(run.environment);
  summary["parameters"]["step_length_s"] = run.dt_s;
  // end_s: the simulation time the run reached (the configured end, or when the last vehicle left,
  // or where it stopped); configured_end_s: what was asked for (null: none, SUMO's -1).
  summary["parameters"]["end_s"] = run.report.simulated_s;
  summary["parameters"]["configured_end_s"] = run.end_s > 0 ? nlohmann::json(run.end_s) : nlohmann::json(nullptr);
  summary["parameters"]["seed"] = options.seed ? nlohmann::json(*options.seed) : nlohmann::json(nullptr);
  // Only what took effect: each spec with the edges it set (an unknown edge or type stopped the run).
  summary["parameters"]["speed_limits"] = nlohmann::json::array();
  for (const AppliedSpeedLimit& limit : scenario.applied_limits) {
    summary["parameters"]["speed_limits"].push_back(
        {{"spec", limit.spec}, {"speed_kmh", limit.speed_kmh}, {"edges", limit.edges}});
  }
  summary["parameters"]["demand_scale"] =
      options.demand_scale ? nlohmann::json(*options.demand_scale) : nlohmann::json(1.0);
  summary["parameters"]["compare_sumo"] = options.compare_sumo_class;
  // The heights as used: how many edges have a grade along them, and the net climb of all vehicles
  // (m g times it is the potential energy the fleet gained).
  const NetworkGeometry& geometry = scenario.geometry;
  summary["network"] = {{"edges", geometry.size()},
                        {"edges_with_heights", geometry.edges_with_heights()},
                        {"vehicle_climb_m", run.climb_m}};
  return summary;
}

}  // namespace

// Called through dlopen (the extern "C" entries below, by plugin/cli/run_command.cpp), not by name.
RunReport run_scenario(const RunOptions& options, const std::atomic<bool>& stop) {
  const Clock::time_point wall_start = Clock::now();
  const LoadedScenario scenario = load_scenario(options);
  ScenarioRun run(options, scenario, wall_start);
  RunReport& report = run.report;
  try {
    step_scenario(run, stop);
  } catch (const InputError&) {
    close_sumo(scenario.sumo_gui);
    throw;
  } catch (const std::exception& error) {
    // SUMO failing mid-run (a route it cannot use, a broken input it reads as it goes): what was
    // simulated until then is accounted and written, marked partial, and the run fails.
    report.partial = true;
    report.partial_reason = format("SUMO failed after %g s: ", report.simulated_s) + error.what();
  }
  try {
    close_sumo(scenario.sumo_gui);
  } catch (const std::exception&) {
    if (!report.partial) throw;  // closing after SUMO's own failure may fail too; the first error is the one to say
  }
  print_progress(run, true);

  run.running.finish();
  report.vehicle_steps = run.running.vehicle_steps();
  report.power_limited_s = run.running.power_limited_s();
  report.wall_s = std::chrono::duration<double>(Clock::now() - run.wall_start).count();
  report.class_lines = class_summary_lines(run.accounting);
  const NetworkGeometry& geometry = scenario.geometry;
  write_run_outputs(options.out_dir, run.accounting, run_summary(run, scenario), report,
                    scenario.fleet->generic_vehicle_count(), run.comparing, run.environment.grid_co2_g_per_kwh,
                    [&geometry](const std::string& edge) { return geometry.edge(edge).lane_length_m; });
  return report;
}

}  // namespace lab2road

#ifdef LAB2ROAD_TRACI
extern "C" lab2road::RunReport lab2road_run_scenario_traci(const lab2road::RunOptions& options,
                                                           const std::atomic<bool>& stop) {
  return lab2road::run_scenario(options, stop);
}
#else
extern "C" lab2road::RunReport lab2road_run_scenario(const lab2road::RunOptions& options,
                                                     const std::atomic<bool>& stop) {
  return lab2road::run_scenario(options, stop);
}
#endif
