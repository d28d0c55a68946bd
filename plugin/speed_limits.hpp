// Speed limits a run sets on the network (`--speed-limit`): on named edges, on every edge of a type,
// or on all edges, in km/h. SUMO-free: resolved against the network file, applied by the controller.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lab2road {

struct EdgeSpeedLimit {
  std::string edge;
  double speed_mps;
};

// SPEC: "edge:ID=KMH", "type:TYPE=KMH" or "all=KMH". Throws std::invalid_argument for a malformed
// spec, InputError (naming the network file) for an edge or type the network does not have.
std::vector<EdgeSpeedLimit> resolve_speed_limits(const std::filesystem::path& net_file,
                                                 const std::vector<std::string>& specs);

}  // namespace lab2road
