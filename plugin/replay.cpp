#include "replay.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <pugixml.hpp>
#include <unordered_set>

#include "accounting.hpp"
#include "fleet_run.hpp"
#include "io/input_error.hpp"
#include "run_outputs.hpp"

namespace lab2road {

namespace {

constexpr double kMaxGrade_pct = 20.0;
constexpr std::size_t kReadChunk = 1 << 20;

// Yields the fcd file's <timestep> elements one at a time, reading the file in chunks.
class TimestepReader {
 public:
  explicit TimestepReader(const std::filesystem::path& path) : in_(path, std::ios::binary), path_(path) {
    if (!in_) throw InputError(path.string(), "", "cannot open the fcd file");
  }

  // The next timestep's XML text; false at the end of the file.
  bool next(std::string& element) {
    while (true) {
      const std::size_t start = buffer_.find("<timestep", position_);
      if (start != std::string::npos) {
        const std::size_t tag_end = buffer_.find('>', start);
        if (tag_end != std::string::npos && buffer_[tag_end - 1] == '/') {  // an empty timestep
          element.assign(buffer_, start, tag_end + 1 - start);
          position_ = tag_end + 1;
          return true;
        }
        const std::size_t end = tag_end == std::string::npos ? tag_end : buffer_.find("</timestep>", tag_end);
        if (end != std::string::npos) {
          element.assign(buffer_, start, end + 11 - start);
          position_ = end + 11;
          return true;
        }
      }
      if (!in_) return false;
      buffer_.erase(0, start == std::string::npos ? position_ : start);
      position_ = 0;
      std::string chunk(kReadChunk, '\0');
      in_.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.resize(static_cast<std::size_t>(in_.gcount()));
      if (chunk.empty()) return false;
      buffer_ += chunk;
    }
  }

 private:
  std::ifstream in_;
  std::filesystem::path path_;
  std::string buffer_;
  std::size_t position_ = 0;
};

std::string edge_of_lane(const std::string& lane) {
  const auto underscore = lane.rfind('_');
  return underscore == std::string::npos ? lane : lane.substr(0, underscore);
}

}  // namespace

RunReport replay_fcd(const ReplayOptions& options, const std::atomic<bool>& stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RunEnvironment& environment = options.environment;
  Fleet fleet(options.scenario, environment.fleet_file, environment.on_missing, environment.effects,
              environment.road_load_override);
  fleet.load_all_named();
  Accounting accounting(environment.interval_s);
  FleetRun running(fleet, accounting, environment.departure_coolant_c());
  TimestepReader reader(options.fcd);
  RunReport report;

  // fcd time T is SUMO's step from T to T + dt, as `run` counts it: a timestep is processed once the
  // next one gives its dt (the last one takes the dt before it).
  std::unordered_set<std::string> present, seen;
  const auto process = [&](const pugi::xml_node timestep, double time_s, double dt_s) {
    std::unordered_set<std::string> now;
    for (const pugi::xml_node vehicle : timestep.children("vehicle")) {
      const std::string id = vehicle.attribute("id").value();
      now.insert(id);
      if (running.find(id) || seen.count(id) > 0) continue;  // a vehicle back from a teleport stays out
      for (const char* attribute : {"speed", "acceleration", "slope", "lane", "type"}) {
        if (!vehicle.attribute(attribute)) {
          throw InputError(options.fcd.string(), "vehicle '" + id + "' at time " + std::to_string(time_s),
                           std::string("no '") + attribute +
                               "' attribute; write the fcd with --fcd-output.attributes speed,acceleration,slope,z,type,lane");
        }
      }
      running.depart(id, vehicle.attribute("type").value(), "passenger", time_s);
      seen.insert(id);
    }
    for (const std::string& id : present) {
      if (now.count(id) == 0) running.arrive(id, time_s + dt_s);  // left during this step
    }
    present = std::move(now);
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
      const std::string lane = vehicle.attribute("lane").value();
      // Junction-internal lanes (":…") count to the edge the vehicle came from.
      if (lane.empty() || lane[0] != ':' || running.edge(*i) == kNoEdge) {
        running.edge(*i) = accounting.edge_index(edge_of_lane(lane));
      }
    }
    running.advance(dt_s, time_s);
    report.simulated_s = time_s + dt_s;
  };

  std::string element;
  pugi::xml_document pending;
  double pending_time_s = std::nan("");
  double dt_s = 0.0;
  std::size_t timesteps = 0;
  while (reader.next(element)) {
    if (stop.load()) {
      report.partial = true;
      break;
    }
    pugi::xml_document doc;
    if (!doc.load_buffer(element.data(), element.size())) {
      throw InputError(options.fcd.string(), "timestep " + std::to_string(timesteps + 1), "not well-formed XML");
    }
    const double time_s = doc.child("timestep").attribute("time").as_double();
    ++timesteps;
    if (!std::isnan(pending_time_s)) {
      if (!(time_s > pending_time_s)) {
        throw InputError(options.fcd.string(), "timestep time=" + std::to_string(time_s), "times must increase");
      }
      dt_s = time_s - pending_time_s;
      process(pending.child("timestep"), pending_time_s, dt_s);
    }
    pending.reset(doc);
    pending_time_s = time_s;
  }
  if (!report.partial && timesteps > 0) process(pending.child("timestep"), pending_time_s, dt_s > 0.0 ? dt_s : 1.0);
  if (timesteps == 0) throw InputError(options.fcd.string(), "", "no <timestep> elements: is it an fcd-output file?");
  running.finish();
  report.vehicle_steps = running.vehicle_steps();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json summary;
  summary["source"] = {{"fcd", options.fcd.string()}, {"scenario", options.scenario.string()}};
  summary["parameters"] = environment_json(environment);
  summary["parameters"]["step_length_s"] = dt_s;
  write_run_outputs(options.out_dir, accounting, summary, report, fleet.generic_vehicle_count(), false);
  return report;
}

}  // namespace lab2road
