// libFuzzer: the fcd reader of `lab2road replay` (replay_fcd): timesteps, vehicles, their attributes,
// with generic models, outputs into the scratch directory.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lab2road::fuzz;
  lab2road::ReplayOptions options;
  options.fcd = fuzz::write_scratch("fuzz.fcd.xml", fuzz::text_of(data, size));
  options.out_dir = fuzz::scratch_dir() / "replay_out";
  options.environment.on_missing = lab2road::OnMissingModel::generic;
  const std::atomic<bool> stop{false};
  try {
    (void)lab2road::replay_fcd(options, stop);
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
