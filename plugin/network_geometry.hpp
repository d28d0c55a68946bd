// Heights and grades of a SUMO network's edges, read once from the .net.xml: the controller then
// needs no per-vehicle slope or position getter (those cost more than the model itself).
#pragma once

#include <filesystem>
#include <string>
#include <unordered_map>

namespace lab2road {

struct EdgeGeometry {
  double length_m = 0.0;    // along the first lane's shape, in plan
  double start_z_m = 0.0;
  double grade_pct = 0.0;   // mean grade over the edge: (z_end − z_start) / length
};

class NetworkGeometry {
 public:
  NetworkGeometry() = default;
  // Throws InputError naming the file when it cannot be read.
  explicit NetworkGeometry(const std::filesystem::path& net_file);

  // Flat and at 0 m for an edge the network does not have (junction-internal edges, say).
  const EdgeGeometry& edge(const std::string& edge_id) const;
  std::size_t size() const { return edges_.size(); }

 private:
  std::unordered_map<std::string, EdgeGeometry> edges_;
};

}  // namespace lab2road
