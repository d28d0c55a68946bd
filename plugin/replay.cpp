#include "replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <pugixml.hpp>
#include <unordered_set>

#include "accounting.hpp"
#include "fleet_run.hpp"
#include "io/input_error.hpp"
#include "io/text_format.hpp"
#include "network_geometry.hpp"
#include "run_outputs.hpp"
#include "sumo_config.hpp"

namespace lab2road {

namespace {

constexpr std::size_t kReadChunk = 1 << 20;

// Yields the fcd file's <timestep> elements one at a time, reading the file in chunks, with the line
// each starts on (for the errors). At the end, `truncated()` says whether the file stopped before
// its closing </fcd-export> (SUMO killed while writing it, a copy cut short).
class TimestepReader {
 public:
  explicit TimestepReader(const std::filesystem::path& path) : in_(path, std::ios::binary), path_(path) {
    if (!in_) throw InputError(path.string(), "", "cannot open the fcd file");
  }

  // The next timestep's XML text and its first line; false at the end of the file.
  bool next(std::string& element, std::size_t& line) {
    while (true) {
      const std::size_t start = buffer_.find("<timestep", position_);
      if (start != std::string::npos) {
        const std::size_t tag_end = buffer_.find('>', start);
        const bool empty = tag_end != std::string::npos && buffer_[tag_end - 1] == '/';
        const std::size_t end = tag_end == std::string::npos || empty ? tag_end : buffer_.find("</timestep>", tag_end);
        if (end != std::string::npos) {
          const std::size_t after = empty ? end + 1 : end + 11;
          element.assign(buffer_, start, after - start);
          line = line_at(start);
          position_ = after;
          return true;
        }
      }
      if (!in_) {
        rest_ = buffer_.substr(position_);
        return false;
      }
      const std::size_t keep = start == std::string::npos ? position_ : start;
      buffer_line_ +=
          static_cast<std::size_t>(std::count(buffer_.begin(), buffer_.begin() + static_cast<long>(keep), '\n'));
      buffer_.erase(0, keep);
      position_ = 0;
      std::string chunk(kReadChunk, '\0');
      in_.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.resize(static_cast<std::size_t>(in_.gcount()));
      buffer_ += chunk;
    }
  }

  // After next() said false: what follows the last timestep is not the document's end tag.
  bool truncated() const {
    const std::size_t first = rest_.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return true;
    const std::size_t last = rest_.find_last_not_of(" \t\r\n");
    return rest_.compare(first, last + 1 - first, "</fcd-export>") != 0;
  }

  // The line of the buffer's byte `offset`, counting from 1.
  std::size_t line_at(std::size_t offset) const {
    return buffer_line_ +
           static_cast<std::size_t>(std::count(buffer_.begin(), buffer_.begin() + static_cast<long>(offset), '\n'));
  }

 private:
  std::ifstream in_;
  std::filesystem::path path_;
  std::string buffer_, rest_;
  std::size_t position_ = 0;
  std::size_t buffer_line_ = 1;  // the line the buffer's first byte is on
};

// The line of byte `offset` (pugixml's, -1 when unknown) of an element that starts on `line`.
std::size_t line_in(const std::string& element, std::size_t line, std::ptrdiff_t offset) {
  const auto end =
      static_cast<long>(std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, offset)), element.size()));
  return line + static_cast<std::size_t>(std::count(element.begin(), element.begin() + end, '\n'));
}

// A vehicle's number attribute, finite and within its physical range; else an InputError naming the
// file, the line and the attribute.
double fcd_number(const pugi::xml_node vehicle, const char* attribute, double min, double max, const char* unit,
                  const std::filesystem::path& fcd, std::size_t line) {
  const char* text = vehicle.attribute(attribute).value();
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value < min || value > max) {
    const std::string expected = format("expected a number from %g to %g %s, got '%s'", min, max, unit, text);
    throw InputError(fcd.string(),
                     "line " + std::to_string(line) + ", attribute '" + attribute + "' of vehicle '" +
                         vehicle.attribute("id").value() + "'",
                     expected);
  }
  return value;
}

// The timestep's time (s) once its numbers are checked: the time, and each vehicle's speed,
// acceleration, slope and z, finite and physical (a "nan" would otherwise reach every output).
double checked_timestep(const pugi::xml_node timestep, const std::string& element, std::size_t line,
                        const std::filesystem::path& fcd) {
  const double time_s = fcd_number(timestep, "time", 0.0, 1e9, "s", fcd, line);
  for (const pugi::xml_node vehicle : timestep.children("vehicle")) {
    const std::size_t at = line_in(element, line, vehicle.offset_debug());
    if (vehicle.attribute("speed")) fcd_number(vehicle, "speed", 0.0, 100.0, "m/s", fcd, at);
    if (vehicle.attribute("acceleration")) fcd_number(vehicle, "acceleration", -50.0, 50.0, "m/s2", fcd, at);
    if (vehicle.attribute("slope")) fcd_number(vehicle, "slope", -90.0, 90.0, "degrees", fcd, at);
    if (vehicle.attribute("z")) fcd_number(vehicle, "z", -1000.0, 10000.0, "m", fcd, at);
  }
  return time_s;
}

std::string edge_of_lane(const std::string& lane) {
  const auto underscore = lane.rfind('_');
  return underscore == std::string::npos ? lane : lane.substr(0, underscore);
}

// What a replay carries from timestep to timestep: the vehicles in the last one, and every vehicle
// seen (one back from a teleport stays out, as it would in the running total).
struct ReplayState {
  const ReplayOptions& options;
  Accounting& accounting;
  FleetRun& running;
  RunReport& report;
  std::unordered_set<std::string> present, seen;
};

// The timestep's new vehicles depart, once their attributes are there; those of the last timestep
// missing from it arrive (they left during the last step).
void follow_departures_and_arrivals(ReplayState& replay, const pugi::xml_node timestep, double time_s, double dt_s) {
  std::unordered_set<std::string> now;
  for (const pugi::xml_node vehicle : timestep.children("vehicle")) {
    const std::string id = vehicle.attribute("id").value();
    now.insert(id);
    if (replay.running.find(id) || replay.seen.count(id) > 0) continue;  // a vehicle back from a teleport stays out
    for (const char* attribute : {"speed", "acceleration", "slope", "lane", "type"}) {
      if (!vehicle.attribute(attribute)) {
        throw InputError(
            replay.options.fcd.string(), "vehicle '" + id + "' at time " + std::to_string(time_s),
            std::string("no '") + attribute +
                "' attribute; write the fcd with --fcd-output.attributes speed,acceleration,slope,z,type,lane");
      }
    }
    replay.running.depart(id, vehicle.attribute("type").value(), "passenger", time_s);
    replay.seen.insert(id);
  }
  for (const std::string& id : replay.present) {
    if (now.count(id) == 0) replay.running.arrive(id, time_s + dt_s);  // left during this step
  }
  replay.present = std::move(now);
}

// fcd time T is SUMO's step from T to T + dt, as `run` counts it.
void replay_timestep(ReplayState& replay, const pugi::xml_node timestep, double time_s, double dt_s) {
  follow_departures_and_arrivals(replay, timestep, time_s, dt_s);
  const RunEnvironment& environment = replay.options.environment;
  FleetRun& running = replay.running;
  for (const pugi::xml_node vehicle : timestep.children("vehicle")) {
    const auto i = running.find(vehicle.attribute("id").value());
    if (!i) continue;
    StepInput& input = running.input(*i);
    input.speed_mps = vehicle.attribute("speed").as_double();  // SUMO's Euler step moves by the new speed
    input.accel_mps2 = vehicle.attribute("acceleration").as_double();
    const double slope_rad = vehicle.attribute("slope").as_double() * std::numbers::pi / 180.0;
    input.grade_pct = std::clamp(100.0 * std::tan(slope_rad), -kMaxGrade_pct, kMaxGrade_pct);
    input.altitude_m = vehicle.attribute("z").as_double() + environment.altitude_offset_m;
    input.ambient_c = environment.ambient_c;
    input.air_conditioning = environment.air_conditioning;
    input.relative_humidity = environment.relative_humidity;
    const std::string lane = vehicle.attribute("lane").value();
    // Junction-internal lanes (":…") count to the edge the vehicle came from.
    if (lane.empty() || lane[0] != ':' || running.edge(*i) == kNoEdge) {
      running.edge(*i) = replay.accounting.edge_index(edge_of_lane(lane));
    }
  }
  running.advance(dt_s, time_s);
  replay.report.simulated_s = time_s + dt_s;
}

// The timestep read last: it is processed once the next one gives its dt.
struct PendingTimestep {
  pugi::xml_document document;
  double time_s = std::nan("");
  double dt_s = 0.0;
  std::size_t timesteps = 0;  // read and checked, this one included
};

// Every timestep but the last, each once the next one gives its dt; `stop` ends early.
void replay_timesteps(ReplayState& replay, TimestepReader& reader, const std::atomic<bool>& stop,
                      PendingTimestep& pending) {
  const std::filesystem::path& fcd = replay.options.fcd;
  std::string element;
  std::size_t line = 0;
  while (reader.next(element, line)) {
    if (stop.load()) {
      replay.report.partial = true;
      replay.report.partial_reason = "interrupted (SIGINT or SIGTERM)";
      break;
    }
    pugi::xml_document doc;
    if (const pugi::xml_parse_result parsed = doc.load_buffer(element.data(), element.size()); !parsed) {
      const std::size_t at = line_in(element, line, parsed.offset);
      throw InputError(fcd.string(),
                       "line " + std::to_string(at) + " (timestep " + std::to_string(pending.timesteps + 1) + ")",
                       std::string("not well-formed XML: ") + parsed.description());
    }
    const double time_s = checked_timestep(doc.child("timestep"), element, line, fcd);
    ++pending.timesteps;
    if (!std::isnan(pending.time_s)) {
      if (!(time_s > pending.time_s)) {
        throw InputError(fcd.string(), "timestep time=" + std::to_string(time_s), "times must increase");
      }
      pending.dt_s = time_s - pending.time_s;
      replay_timestep(replay, pending.document.child("timestep"), pending.time_s, pending.dt_s);
    }
    pending.document.reset(doc);
    pending.time_s = time_s;
  }
}

// The network the edge lengths come from: --net, else the scenario's (none: edgedata without the
// per-length figures, as SUMO writes it without lengths).
std::vector<std::filesystem::path> replay_networks(const ReplayOptions& options) {
  if (!options.net.empty()) return {options.net};
  if (options.scenario.empty()) return {};
  return read_scenario_files(options.scenario).net_files;
}

// The files of `run`, with the source and the network's edge lengths (none: no per-length figures).
void write_replay_outputs(const ReplayOptions& options, const Accounting& accounting, const RunReport& report,
                          std::size_t generic_vehicles, double dt_s, const std::vector<std::filesystem::path>& networks,
                          const NetworkGeometry& network) {
  nlohmann::json summary;
  summary["source"] = {{"fcd", options.fcd.string()},
                       {"scenario", options.scenario.string()},
                       {"net", networks.empty() ? nlohmann::json(nullptr) : nlohmann::json(networks.back().string())}};
  summary["parameters"] = environment_json(options.environment);
  summary["parameters"]["step_length_s"] = dt_s;
  EdgeLengthFunction edge_length_m;
  if (!networks.empty())
    edge_length_m = [&network](const std::string& edge) { return network.edge(edge).lane_length_m; };
  write_run_outputs(options.out_dir, accounting, summary, report, generic_vehicles, false,
                    options.environment.grid_co2_g_per_kwh, edge_length_m);
}

}  // namespace

RunReport replay_fcd(const ReplayOptions& options, const std::atomic<bool>& stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RunEnvironment& environment = options.environment;
  if (environment.on_missing == OnMissingModel::sumo) {
    throw std::invalid_argument("--on-missing sumo: a replay has no SUMO to evaluate its model; use error or generic");
  }
  NetworkGeometry network;  // read first: a network that cannot be read fails before any work
  const std::vector<std::filesystem::path> networks = replay_networks(options);
  for (const auto& net : networks) network = NetworkGeometry(net);
  Fleet fleet(options.scenario, environment.fleet_file, environment.on_missing, environment.effects,
              environment.road_load_override);
  fleet.load_all_named();
  prepare_run_outputs(options.out_dir);
  Accounting accounting(environment.interval_s);
  FleetRun running(fleet, accounting, environment.departure_coolant_c());
  TimestepReader reader(options.fcd);
  RunReport report;
  ReplayState replay{options, accounting, running, report, {}, {}};
  PendingTimestep pending;
  replay_timesteps(replay, reader, stop, pending);
  if (pending.timesteps == 0) {
    throw InputError(options.fcd.string(), "", "no <timestep> elements: is it an fcd-output file?");
  }
  if (!report.partial) {
    // Every complete timestep is accounted (the last one takes the dt before it); a file cut short
    // (SUMO killed while writing it) gives those outputs marked partial, as an interrupted run does,
    // and the command fails.
    replay_timestep(replay, pending.document.child("timestep"), pending.time_s,
                    pending.dt_s > 0.0 ? pending.dt_s : 1.0);
    if (reader.truncated()) {
      report.partial = true;
      const std::string accounted =
          format("; the %zu complete timesteps up to time %g s are accounted", pending.timesteps, pending.time_s);
      report.partial_reason = options.fcd.string() + ": the file ends before </fcd-export> (truncated?)" + accounted;
    }
  }
  running.finish();
  report.vehicle_steps = running.vehicle_steps();
  report.power_limited_s = running.power_limited_s();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  report.class_lines = class_summary_lines(accounting);
  write_replay_outputs(options, accounting, report, fleet.generic_vehicle_count(), pending.dt_s, networks, network);
  return report;
}

}  // namespace lab2road
