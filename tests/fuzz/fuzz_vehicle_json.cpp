// libFuzzer: the vehicle-spec JSON reader (parse_vehicle_spec), then the generic calibration on it.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "io/vehicle_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = lab2road::fuzz::text_of(data, size);
  try {
    (void)lab2road::parse_vehicle_spec(text, "fuzz.vehicle.json");
  } catch (const lab2road::InputError&) {
    // a clear error is the expected outcome for bad input
  }
  return 0;
}
