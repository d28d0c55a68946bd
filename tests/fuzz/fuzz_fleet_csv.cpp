// libFuzzer: the fleet mapping file (vType,model[,share] rows), read by the Fleet constructor against
// a small scenario whose route file has a vTypeDistribution.
#include <cstddef>
#include <cstdint>

#include "fleet.hpp"
#include "fuzz_support.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lab2road::fuzz;
  static const std::filesystem::path sumocfg = [] {
    fuzz::write_scratch("fleet.rou.xml",
                        "<routes><vTypeDistribution id=\"mix\"><vType id=\"a\"/><vType id=\"b\"/></vTypeDistribution>"
                        "<vType id=\"c\"/></routes>\n");
    return fuzz::write_scratch(
        "fleet.sumocfg", "<configuration><input><route-files value=\"fleet.rou.xml\"/></input></configuration>\n");
  }();
  const auto fleet_file = fuzz::write_scratch("fuzz.fleet.csv", fuzz::text_of(data, size));
  try {
    lab2road::Fleet fleet(sumocfg, fleet_file, lab2road::OnMissingModel::generic, {});
    (void)fleet.model_for("v0", "a", "passenger");
    (void)fleet.model_for("v1", "mix", "passenger");
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
