// Heights and grades of a SUMO network's edges, taken once when the run starts (from SUMO's own lane
// shapes, or from the .net.xml where no SUMO runs): the controller then needs no per-vehicle slope
// or position getter (those cost more than the model itself).
#pragma once

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

namespace lab2road {

struct ShapePoint {
  double x_m, y_m, z_m;
};

// An edge's height profile along its first lane: the shape's points by distance in plan, so that a
// vehicle's grade and height come from where it is, not from the edge's end-to-end mean.
struct EdgeGeometry {
  double length_m = 0.0;       // along the first lane's shape, in plan
  double lane_length_m = 0.0;  // SUMO's length of that lane (positions run over it); 0: length_m
  double start_z_m = 0.0;
  double grade_pct = 0.0;           // mean grade over the edge: (z_end − z_start) / length
  std::vector<double> profile_s_m;  // distance in plan of each shape point (empty: flat at start_z_m)
  std::vector<double> profile_z_m;

  // Height at a lane position (SUMO's, 0 to the lane's length; beyond it, the end's height).
  double height_m(double lane_position_m) const;
  // Mean grade between two lane positions: their height difference over the distance in plan, so
  // that over a whole edge the climb adds up to its height difference whatever the steps (crests
  // included); the local grade where the two coincide.
  double mean_grade_pct(double from_position_m, double to_position_m) const;
  // Grade of the shape's segment at a lane position.
  double local_grade_pct(double lane_position_m) const;

 private:
  double plan_distance_m(double lane_position_m) const;
};

// One edge as SUMO reports it: its id, its first lane's length and shape (with heights).
EdgeGeometry edge_geometry(const std::vector<ShapePoint>& shape, double lane_length_m);

class NetworkGeometry {
 public:
  NetworkGeometry() = default;
  // From a .net.xml (plain or gzip); throws InputError naming the file when it cannot be read.
  explicit NetworkGeometry(const std::filesystem::path& net_file);
  void add(const std::string& edge_id, EdgeGeometry geometry) { edges_[edge_id] = std::move(geometry); }

  // Flat and at 0 m for an edge the network does not have (junction-internal edges, say).
  const EdgeGeometry& edge(const std::string& edge_id) const;
  std::size_t size() const { return edges_.size(); }
  // Edges whose shape is not flat (a grade somewhere along it).
  std::size_t edges_with_heights() const;

 private:
  std::unordered_map<std::string, EdgeGeometry> edges_;
};

}  // namespace lab2road
