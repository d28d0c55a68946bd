// libFuzzer: the bags CSV reader (parse_bags_csv).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "io/bags_csv.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)lab2road::parse_bags_csv(lab2road::fuzz::text_of(data, size), "fuzz.bags.csv");
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
