// libFuzzer: the study file reader (parse_study) and the run list it gives. The study sits in the
// scratch directory beside an (empty) scenario.sumocfg and fleet.csv, so that seeds naming those get
// past the existence checks.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "io/input_error.hpp"
#include "study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lab2road::fuzz;
  const std::string text = fuzz::text_of(data, size);
  static const bool scenario_written = [] {
    fuzz::write_scratch("scenario.sumocfg", "<configuration/>\n");
    fuzz::write_scratch("fleet.csv", "vtype,model\n");
    return true;
  }();
  (void)scenario_written;
  try {
    const lab2road::Study study = lab2road::parse_study(text, fuzz::scratch_dir() / "fuzz.study.json");
    (void)lab2road::study_runs(study, fuzz::scratch_dir() / "out");
  } catch (const lab2road::InputError&) {
  }
  return 0;
}
