// Adds emissions up over the network: per edge and interval, per vehicle trip, and per interval for the
// whole network. Every increment goes to all three at once, so their sums agree (conservation).
// SUMO-free: the controller feeds it, the tests check it alone.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace lab2road {

struct Totals {
  double co2_g = 0.0, fuel_g = 0.0, distance_km = 0.0, vehicle_s = 0.0;
  double sumo_co2_g = 0.0;  // SUMO's own model beside ours (--compare-sumo)
  // Electric vehicles' energy at the wall (the grid's side of the charger, what a grid study needs);
  // a step that recuperates more than it draws is negative, so the sums stay exact.
  double electricity_wh = 0.0;
  void add(double co2, double fuel, double distance, double seconds, double sumo_co2 = 0.0, double electricity = 0.0) {
    co2_g += co2;
    fuel_g += fuel;
    distance_km += distance;
    vehicle_s += seconds;
    sumo_co2_g += sumo_co2;
    electricity_wh += electricity;
  }
  void add(const Totals& other) {
    add(other.co2_g, other.fuel_g, other.distance_km, other.vehicle_s, other.sumo_co2_g, other.electricity_wh);
  }
};

enum class TripStatus { running, arrived };

struct TripRecord {
  std::string vehicle_id, vtype, model_file;
  std::string vclass;         // SUMO's vClass of the vType
  std::string vehicle_class;  // what it is counted as (Fleet: a class name, or electric_<class>)
  double depart_s = 0.0, arrival_s = -1.0;
  Totals totals;
  double cold_co2_g = 0.0;  // emitted with the coolant below 70 °C
  int teleports = 0;
  TripStatus status = TripStatus::running;
};

class Accounting {
 public:
  explicit Accounting(double interval_s) : interval_s_(interval_s) {}

  // Index of an edge id, interned on first sight.
  std::size_t edge_index(const std::string& edge_id);
  const std::vector<std::string>& edge_ids() const { return edge_ids_; }

  // One vehicle-step on an edge at a simulation time.
  void add(std::size_t edge, double time_s, const Totals& step, bool cold_engine, TripRecord& trip);

  void finish_trip(TripRecord trip) { trips_.push_back(std::move(trip)); }
  // A vehicle left out of the accounting (a bicycle, a pedestrian, a train), by its vClass.
  void count_excluded(const std::string& vclass) { ++excluded_[vclass]; }
  const std::map<std::string, std::size_t>& excluded() const { return excluded_; }

  double interval_s() const { return interval_s_; }
  std::size_t interval_count() const { return network_.size(); }
  const Totals& network(std::size_t interval) const { return network_[interval]; }
  // Totals of an edge in an interval (zero when nothing drove there).
  const Totals& edge(std::size_t interval, std::size_t edge) const;
  const std::vector<TripRecord>& trips() const { return trips_; }

 private:
  double interval_s_;
  std::vector<std::string> edge_ids_;
  std::unordered_map<std::string, std::size_t> edge_lookup_;
  std::vector<std::vector<Totals>> edges_;  // [interval][edge]
  std::vector<Totals> network_;             // [interval]
  std::vector<TripRecord> trips_;
  std::map<std::string, std::size_t> excluded_;  // ordered: outputs are reproducible
};

}  // namespace lab2road
