// The subcommands of the `lab2road` executable. Each parses its own options (Boost.Program_options)
// and returns the process exit status.
#pragma once

namespace lab2road::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // the run itself failed
inline constexpr int kExitBadInput = 2;    // bad arguments or input files

int cycle_command(int argc, const char* const* argv);
int run_command(int argc, const char* const* argv);

}  // namespace lab2road::cli
