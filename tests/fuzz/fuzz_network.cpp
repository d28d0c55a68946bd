// libFuzzer: the network readers that are ours: NetworkGeometry (edge lengths, heights, grades) and
// resolve_speed_limits (edges and types of --speed-limit). The first line is a --speed-limit spec,
// the rest the .net.xml.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "network_geometry.hpp"
#include "speed_limits.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lab2road::fuzz;
  const std::string text = fuzz::text_of(data, size);
  const auto newline = text.find('\n');
  const std::string spec = newline == std::string::npos ? text : text.substr(0, newline);
  const auto net = fuzz::write_scratch("fuzz.net.xml", newline == std::string::npos ? "" : text.substr(newline + 1));
  try {
    const lab2road::NetworkGeometry geometry(net);
    (void)geometry.edge("e0");
  } catch (const lab2road::InputError&) {
  }
  try {
    (void)lab2road::resolve_speed_limits(net, {spec, "all=50"});
  } catch (const lab2road::InputError&) {
  } catch (const std::invalid_argument&) {  // a malformed spec: the documented error of the reader
  }
  return 0;
}
