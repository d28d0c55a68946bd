// libFuzzer: the trip CSV reader (parse_trip_csv).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "io/trip_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)lab2road::parse_trip_csv(lab2road::fuzz::text_of(data, size), "fuzz.trip.csv");
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
