#include "fleet_run.hpp"

#include "simulation.hpp"

namespace lab2road {

void FleetRun::add(std::string id, const VehicleParams* params, VehicleState state, TripRecord trip, std::size_t edge,
                   Treatment treatment) {
  index_[id] = ids_.size();
  ids_.push_back(std::move(id));
  params_.push_back(params);
  states_.push_back(state);
  inputs_.emplace_back();
  outputs_.emplace_back();
  edges_.push_back(edge);
  tracks_.emplace_back();
  trips_.push_back(std::move(trip));
  treatments_.push_back(treatment);
  sumo_rates_mg_per_s_.push_back(0.0);
}

FleetRun::Parked FleetRun::remove(std::size_t i) {
  Parked removed{params_[i], states_[i], std::move(trips_[i]), edges_[i], treatments_[i]};
  const std::size_t last = ids_.size() - 1;
  index_.erase(ids_[i]);
  if (i != last) {
    ids_[i] = std::move(ids_[last]);
    params_[i] = params_[last];
    states_[i] = states_[last];
    edges_[i] = edges_[last];
    tracks_[i] = tracks_[last];
    trips_[i] = std::move(trips_[last]);
    treatments_[i] = treatments_[last];
    sumo_rates_mg_per_s_[i] = sumo_rates_mg_per_s_[last];
    index_[ids_[i]] = i;
  }
  ids_.pop_back();
  params_.pop_back();
  states_.pop_back();
  inputs_.pop_back();
  outputs_.pop_back();
  edges_.pop_back();
  tracks_.pop_back();
  trips_.pop_back();
  treatments_.pop_back();
  sumo_rates_mg_per_s_.pop_back();
  return removed;
}

std::optional<std::size_t> FleetRun::find(const std::string& id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::size_t FleetRun::depart(const std::string& id, const std::string& vtype, const std::string& vclass, double time_s,
                             const std::string& emission_class) {
  const FleetModel model = fleet_.model_for(id, vtype, vclass, emission_class);
  if (model.treatment == Treatment::excluded) {
    accounting_.count_excluded(model.vehicle_class);
    return kNotAccounted;
  }
  TripRecord trip;
  trip.vehicle_id = id;
  trip.vtype = vtype;
  trip.model_file = model.file;
  trip.vclass = vclass;
  trip.vehicle_class = model.vehicle_class;
  trip.depart_s = time_s;
  add(id, model.params, initial_state(*model.params, start_coolant_c_), std::move(trip), kNoEdge, model.treatment);
  return ids_.size() - 1;
}

void FleetRun::arrive(const std::string& id, double time_s) {
  const auto finish_trip = [&](TripRecord trip) {
    trip.status = TripStatus::arrived;
    trip.arrival_s = time_s;
    accounting_.finish_trip(std::move(trip));
  };
  if (const auto i = find(id)) {
    finish_trip(remove(*i).trip);
  } else if (const auto parked = teleporting_.find(id); parked != teleporting_.end()) {
    finish_trip(std::move(parked->second.trip));  // removed while teleporting
    teleporting_.erase(parked);
  }
}

void FleetRun::start_teleport(const std::string& id) {
  const auto i = find(id);
  if (!i) return;
  Parked parked = remove(*i);
  ++parked.trip.teleports;
  teleporting_.insert_or_assign(id, std::move(parked));
}

void FleetRun::end_teleport(const std::string& id) {
  const auto parked = teleporting_.find(id);
  if (parked == teleporting_.end()) return;
  // Until it reaches its next edge, it counts to the one it left.
  add(id, parked->second.params, parked->second.state, std::move(parked->second.trip), parked->second.edge,
      parked->second.treatment);
  teleporting_.erase(parked);
}

void FleetRun::advance(double dt_s, double step_start_s, const std::vector<double>* sumo_co2_g) {
  step_batch(params_, states_, inputs_, dt_s, outputs_);
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    StepOutput& out = outputs_[i];
    if (treatments_[i] == Treatment::electric) {
      out.co2_gps = out.fuel_gps = 0.0;  // no tailpipe
    } else if (treatments_[i] == Treatment::sumo) {
      // SUMO's CO2 (mg/s); the fuel burnt for it by the fuel's carbon balance.
      out.co2_gps = sumo_rates_mg_per_s_[i] / 1000.0;
      out.fuel_gps = out.co2_gps / params_[i]->fuel_constants.co2_g_per_fuel_g;
    }
    // kW·s to Wh: the wall's energy (zero for a combustion car, negative while recuperating).
    const Totals step{out.co2_gps * dt_s,
                      out.fuel_gps * dt_s,
                      inputs_[i].speed_mps * dt_s / 1000.0,
                      dt_s,
                      sumo_co2_g != nullptr ? (*sumo_co2_g)[i] : 0.0,
                      out.wall_kw * dt_s / 3.6};
    accounting_.add(edges_[i], step_start_s, step, out.coolant_c < kColdEngineCoolant_c, trips_[i]);
    if (out.power_limited && treatments_[i] == Treatment::modelled) power_limited_s_ += dt_s;
  }
  vehicle_steps_ += ids_.size();
}

void FleetRun::finish() {
  for (TripRecord& trip : trips_) accounting_.finish_trip(std::move(trip));
  for (auto& [id, parked] : teleporting_) accounting_.finish_trip(std::move(parked.trip));
  teleporting_.clear();
  ids_.clear();
  params_.clear();
  states_.clear();
  inputs_.clear();
  outputs_.clear();
  edges_.clear();
  tracks_.clear();
  trips_.clear();
  treatments_.clear();
  sumo_rates_mg_per_s_.clear();
  index_.clear();
}

}  // namespace lab2road
