#include "speed_limits.hpp"

#include <pugixml.hpp>

#include <charconv>
#include <map>
#include <stdexcept>

#include "io/input_error.hpp"
#include "units.hpp"

namespace lab2road {

std::vector<EdgeSpeedLimit> resolve_speed_limits(const std::filesystem::path& net_file,
                                                 const std::vector<std::string>& specs) {
  std::vector<EdgeSpeedLimit> limits;
  if (specs.empty()) return limits;
  pugi::xml_document net;
  if (!net.load_file(net_file.c_str())) throw InputError(net_file.string(), "", "cannot read the network");
  std::map<std::string, std::string> edge_type;  // the network's edges (not junction-internal) → type
  for (const pugi::xml_node edge : net.child("net").children("edge")) {
    if (std::string(edge.attribute("function").value()) == "internal") continue;
    edge_type[edge.attribute("id").value()] = edge.attribute("type").value();
  }
  for (const std::string& spec : specs) {
    const auto eq = spec.rfind('=');
    double kmh = 0.0;
    const char* first = spec.data() + (eq == std::string::npos ? 0 : eq + 1);
    const auto [end, error] = std::from_chars(first, spec.data() + spec.size(), kmh);
    if (eq == std::string::npos || error != std::errc{} || end != spec.data() + spec.size() ||
        !(kmh > 0.0 && kmh <= 300.0)) {
      throw std::invalid_argument("--speed-limit '" + spec +
                                  "': expected edge:ID=KMH, type:TYPE=KMH or all=KMH, with 0 < KMH <= 300");
    }
    const std::string target = spec.substr(0, eq);
    const double speed_mps = kmh_to_mps(kmh);
    if (target == "all") {
      for (const auto& [edge, type] : edge_type) limits.push_back({edge, speed_mps});
    } else if (target.rfind("edge:", 0) == 0) {
      const std::string edge = target.substr(5);
      if (!edge_type.count(edge)) {
        throw InputError(net_file.string(), "edge '" + edge + "'", "no such edge (from --speed-limit " + spec + ")");
      }
      limits.push_back({edge, speed_mps});
    } else if (target.rfind("type:", 0) == 0) {
      const std::string type = target.substr(5);
      const std::size_t before = limits.size();
      for (const auto& [edge, t] : edge_type) {
        if (t == type) limits.push_back({edge, speed_mps});
      }
      if (limits.size() == before) {
        throw InputError(net_file.string(), "type '" + type + "'",
                         "no edge has this type (from --speed-limit " + spec + ")");
      }
    } else {
      throw std::invalid_argument("--speed-limit '" + spec + "': expected edge:ID=KMH, type:TYPE=KMH or all=KMH");
    }
  }
  return limits;
}

}  // namespace lab2road
