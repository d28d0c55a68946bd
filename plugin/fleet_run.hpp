// The vehicles of a run, from departure to arrival: each with its model, state and trip record, kept
// as parallel arrays so that one batch call advances them all; each step's results go to the
// accounting. SUMO-free: the live controller and the fcd replay both fill the inputs.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "accounting.hpp"
#include "fleet.hpp"
#include "network_geometry.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

inline constexpr std::size_t kNoEdge = static_cast<std::size_t>(-1);

// Where a vehicle is, as its coupling tracks it between the few values it reads from SUMO.
struct VehicleTrack {
  int route_index = -1;  // -1: not known yet (just departed, or back from a teleport)
  double previous_speed_mps = 0.0;
  double edge_position_m = 0.0;  // distance driven on the current edge
  const EdgeGeometry* geometry = nullptr;
  int colour_bin = -1;  // gui: the CO2 colour last sent
};

class FleetRun {
 public:
  FleetRun(Fleet& fleet, Accounting& accounting, double start_coolant_c)
      : fleet_(fleet), accounting_(accounting), start_coolant_c_(start_coolant_c) {}

  // A new vehicle; returns its index (valid until the next arrival or teleport), or kNotAccounted for
  // a vehicle left out (a bicycle: counted, not simulated).
  static constexpr std::size_t kNotAccounted = static_cast<std::size_t>(-1);
  std::size_t depart(const std::string& id, const std::string& vtype, const std::string& vclass, double time_s,
                     const std::string& emission_class = "");
  // A person (a pedestrian): counted by its vClass, not accounted.
  void count_person() { accounting_.count_excluded("pedestrian"); }
  void arrive(const std::string& id, double time_s);
  // A teleport takes a vehicle out of the accounting until it ends: no emissions, no distance.
  void start_teleport(const std::string& id);
  void end_teleport(const std::string& id);

  std::size_t size() const { return ids_.size(); }
  const std::string& id(std::size_t i) const { return ids_[i]; }
  StepInput& input(std::size_t i) { return inputs_[i]; }
  const StepOutput& output(std::size_t i) const { return outputs_[i]; }
  VehicleTrack& track(std::size_t i) { return tracks_[i]; }
  std::size_t& edge(std::size_t i) { return edges_[i]; }
  // Whether vehicle i takes its CO2 from SUMO's model (--on-missing sumo): the caller sets the rate
  // SUMO gives for the step before advance().
  bool uses_sumo_model(std::size_t i) const { return treatments_[i] == Treatment::sumo; }
  void set_sumo_co2_rate(std::size_t i, double co2_mg_per_s) { sumo_rates_mg_per_s_[i] = co2_mg_per_s; }
  std::optional<std::size_t> find(const std::string& id) const;

  // Advances every vehicle by dt (batch form) and adds the step to the accounting. `extra_co2_g`,
  // when given, is SUMO's own CO2 per vehicle for the comparison.
  void advance(double dt_s, double step_start_s, const std::vector<double>* sumo_co2_g = nullptr);
  // The trips of vehicles still on the road (or teleporting) go to the accounting as running at end.
  void finish();

  std::size_t vehicle_steps() const { return vehicle_steps_; }
  // Vehicle-seconds whose demand exceeded the engine's full-load power (run at full load instead).
  double power_limited_s() const { return power_limited_s_; }

 private:
  struct Parked {  // a teleporting vehicle
    const VehicleParams* params;
    VehicleState state;
    TripRecord trip;
    std::size_t edge;
    Treatment treatment;
  };
  void add(std::string id, const VehicleParams* params, VehicleState state, TripRecord trip, std::size_t edge,
           Treatment treatment);
  Parked remove(std::size_t i);

  Fleet& fleet_;
  Accounting& accounting_;
  double start_coolant_c_;
  std::vector<std::string> ids_;
  std::vector<const VehicleParams*> params_;
  std::vector<VehicleState> states_;
  std::vector<StepInput> inputs_;
  std::vector<StepOutput> outputs_;
  std::vector<std::size_t> edges_;  // accounting index of the current (last normal) edge
  std::vector<VehicleTrack> tracks_;
  std::vector<TripRecord> trips_;
  std::vector<Treatment> treatments_;
  std::vector<double> sumo_rates_mg_per_s_;  // SUMO's CO2 of the step, for Treatment::sumo
  std::unordered_map<std::string, std::size_t> index_;
  std::map<std::string, Parked> teleporting_;  // ordered: outputs are reproducible
  std::size_t vehicle_steps_ = 0;
  double power_limited_s_ = 0.0;
};

}  // namespace lab2road
