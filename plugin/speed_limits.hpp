// Speed limits a run sets on the network (`--speed-limit`): on named edges, on every edge of a type,
// or on all edges, in km/h. SUMO-free: resolved against the network's edges (SUMO's own list in a
// run), applied by the controller.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lab2road {

struct EdgeSpeedLimit {
  std::string edge;
  double speed_mps;
};

// What one --speed-limit spec set, for the summary: only what took effect is recorded.
struct AppliedSpeedLimit {
  std::string spec;
  double speed_kmh;
  std::size_t edges;
};

// The network's edges (not junction-internal) and their types, from a .net.xml (plain or gzip);
// throws InputError naming the file when it cannot be read.
std::map<std::string, std::string> network_edge_types(const std::filesystem::path& net_file);

// SPEC: "edge:ID=KMH", "type:TYPE=KMH" or "all=KMH", against `edge_types` (edge → type; a type may
// be empty). Throws std::invalid_argument for a malformed spec, InputError (naming `network`) for an
// edge or type the network does not have. `applied`, when given, gets one entry per spec.
std::vector<EdgeSpeedLimit> resolve_speed_limits(const std::map<std::string, std::string>& edge_types,
                                                 const std::string& network, const std::vector<std::string>& specs,
                                                 std::vector<AppliedSpeedLimit>* applied = nullptr);

// The same against a network file.
std::vector<EdgeSpeedLimit> resolve_speed_limits(const std::filesystem::path& net_file,
                                                 const std::vector<std::string>& specs);

}  // namespace lab2road
