#include "network_geometry.hpp"

#include <cmath>
#include <pugixml.hpp>
#include <sstream>
#include <vector>

#include "io/input_error.hpp"

namespace lab2road {

namespace {

struct Point {
  double x, y, z;
};

std::vector<Point> parse_shape(const char* shape) {
  std::vector<Point> points;
  std::istringstream in(shape);
  for (std::string token; in >> token;) {
    Point p{0, 0, 0};
    if (std::sscanf(token.c_str(), "%lf,%lf,%lf", &p.x, &p.y, &p.z) >= 2) points.push_back(p);
  }
  return points;
}

}  // namespace

NetworkGeometry::NetworkGeometry(const std::filesystem::path& net_file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(net_file.c_str());
  if (!parsed) throw InputError(net_file.string(), "", std::string("cannot read the network: ") + parsed.description());
  for (const pugi::xml_node edge : doc.child("net").children("edge")) {
    if (std::string(edge.attribute("function").value()) == "internal") continue;
    const std::vector<Point> shape = parse_shape(edge.child("lane").attribute("shape").value());
    if (shape.size() < 2) continue;
    EdgeGeometry geometry;
    for (std::size_t i = 1; i < shape.size(); ++i) {
      geometry.length_m += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
    }
    geometry.start_z_m = shape.front().z;
    if (geometry.length_m > 0.0) geometry.grade_pct = 100.0 * (shape.back().z - shape.front().z) / geometry.length_m;
    edges_[edge.attribute("id").value()] = geometry;
  }
}

const EdgeGeometry& NetworkGeometry::edge(const std::string& edge_id) const {
  static const EdgeGeometry kFlat;
  const auto it = edges_.find(edge_id);
  return it == edges_.end() ? kFlat : it->second;
}

}  // namespace lab2road
