// libFuzzer: loading a vehicle from a file (load_vehicle), which reads model files (*.model.json: the
// spec, the fitted values, the effects) as well as specs.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "io/vehicle_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = lab2road::fuzz::text_of(data, size);
  const auto path = lab2road::fuzz::write_scratch("fuzz.model.json", text);
  try {
    (void)lab2road::load_vehicle(path);
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
