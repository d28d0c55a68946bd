// libFuzzer: what lab2road reads of a sumocfg itself (sumocfg_inputs: the files under <input>) and of
// the route/additional files it names (the Fleet's lab2road.vehicle params). The input is the sumocfg;
// its route file is the input again, so the route-side reading is fuzzed with the same bytes.
#include <cstddef>
#include <cstdint>

#include "fleet.hpp"
#include "fuzz_support.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lab2road::fuzz;
  const std::string text = fuzz::text_of(data, size);
  const auto sumocfg = fuzz::write_scratch("fuzz.sumocfg", text);
  for (const char* key : {"net-file", "route-files", "additional-files"}) (void)lab2road::sumocfg_inputs(sumocfg, key);
  // The Fleet opens every file the sumocfg names: only the scratch copy, never a path from the input
  // (a fuzzed name could be /dev/zero).
  const auto routes_cfg = fuzz::write_scratch(
      "routes.sumocfg", "<configuration><input><route-files value=\"fuzz.rou.xml\"/></input></configuration>\n");
  fuzz::write_scratch("fuzz.rou.xml", text);
  try {
    lab2road::Fleet fleet(routes_cfg, {}, lab2road::OnMissingModel::generic, {});
    (void)fleet.model_for("v0", "t0", "passenger");
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
