// The subcommands of the `lab2road` executable. Each parses its own options (Boost.Program_options)
// and returns the process exit status.
#pragma once

#include <atomic>

namespace lab2road::cli {

// Installs the SIGINT/SIGTERM handler (once) and returns the flag it sets: long runs stop after the
// current step and write what they have, marked partial.
const std::atomic<bool>& stop_on_interrupt();

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the run itself failed
inline constexpr int kExitBadInput = 2;  // bad arguments or input files

int cycle_command(int argc, const char* const* argv);
int run_command(int argc, const char* const* argv);
int gui_command(int argc, const char* const* argv);
int replay_command(int argc, const char* const* argv);
int calibrate_command(int argc, const char* const* argv);
int validate_command(int argc, const char* const* argv);
int diagnose_command(int argc, const char* const* argv);
int study_command(int argc, const char* const* argv);

}  // namespace lab2road::cli
