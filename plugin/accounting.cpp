#include "accounting.hpp"

#include <cmath>

namespace lab2road {

std::size_t Accounting::edge_index(const std::string& edge_id) {
  const auto [it, inserted] = edge_lookup_.try_emplace(edge_id, edge_ids_.size());
  if (inserted) edge_ids_.push_back(edge_id);
  return it->second;
}

void Accounting::add(std::size_t edge, double time_s, const Totals& step, bool cold_engine, TripRecord& trip) {
  const auto interval = static_cast<std::size_t>(std::max(0.0, std::floor(time_s / interval_s_)));
  if (interval >= network_.size()) {
    network_.resize(interval + 1);
    edges_.resize(interval + 1);
  }
  std::vector<Totals>& edges = edges_[interval];
  if (edge >= edges.size()) edges.resize(edge_ids_.size());
  edges[edge].add(step);
  network_[interval].add(step);
  trip.totals.add(step);
  if (cold_engine) trip.cold_co2_g += step.co2_g;
}

const Totals& Accounting::edge(std::size_t interval, std::size_t edge) const {
  static const Totals kNothing;
  const std::vector<Totals>& edges = edges_[interval];
  return edge < edges.size() ? edges[edge] : kNothing;
}

}  // namespace lab2road
