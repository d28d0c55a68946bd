// lab2road: per-vehicle calibrated CO2 models for SUMO. `lab2road SUBCOMMAND --help` for each.
#include <boost/program_options/errors.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string_view>

#include "commands.hpp"
#include "io/input_error.hpp"

#ifndef LAB2ROAD_VERSION
#define LAB2ROAD_VERSION "0.0.0"
#endif

namespace {
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }
}  // namespace

const std::atomic<bool>& lab2road::cli::stop_on_interrupt() {
  static const bool installed = [] {
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    return true;
  }();
  (void)installed;
  return g_stop;
}

namespace {

struct Subcommand {
  std::string_view name;
  int (*run)(int, const char* const*);
  std::string_view summary;
};

constexpr Subcommand kSubcommands[] = {
    {"cycle", lab2road::cli::cycle_command, "drive one vehicle over a driving cycle or a recorded trip"},
    {"run", lab2road::cli::run_command, "step a SUMO scenario, every vehicle with its own model"},
    {"gui", lab2road::cli::gui_command, "the same in sumo-gui (TraCI), vehicles coloured by CO2 rate"},
    {"replay", lab2road::cli::replay_command, "the same models and outputs from a SUMO fcd-output (offline)"},
    {"calibrate", lab2road::cli::calibrate_command, "fit a vehicle's model to measured trips (lab test or road)"},
    {"validate", lab2road::cli::validate_command, "a model over measured trips, beside the measurement"},
    {"diagnose", lab2road::cli::diagnose_command, "which effect explains where a model and road trips disagree"},
    {"study", lab2road::cli::study_command, "a baseline and variants of a scenario, side by side, with seeds"},
};

void print_usage(std::ostream& out) {
  out << "lab2road " << LAB2ROAD_VERSION << ": calibrated vehicle CO2 models for SUMO\n\n"
      << "usage: lab2road SUBCOMMAND [OPTIONS]   (lab2road SUBCOMMAND --help for its options)\n\nsubcommands:\n";
  for (const auto& sub : kSubcommands)
    out << "  " << sub.name << std::string(11 - sub.name.size(), ' ') << sub.summary << "\n";
}

// The subcommand's exit status; its errors said on stderr.
int run_subcommand(const Subcommand& sub, int argc, char** argv) {
  using namespace lab2road::cli;
  try {
    return sub.run(argc - 1, argv + 1);
  } catch (const lab2road::InputError& error) {
    std::cerr << "lab2road " << sub.name << ": error: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const boost::program_options::error& error) {
    std::cerr << "lab2road " << sub.name << ": " << error.what() << " (see lab2road " << sub.name << " --help)\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& error) {
    std::cerr << "lab2road " << sub.name << ": " << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "lab2road " << sub.name << ": error: " << error.what() << "\n";
    return kExitFailure;
  }
}

// What a command printed must have reached its destination: `lab2road cycle --json > full_disk`
// otherwise exits 0 with an empty file. A failed flush turns a success into a failure.
int with_stdout_checked(std::string_view name, int status) {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && std::cout && !std::ferror(stdout)) return status;
  std::cerr << "lab2road " << name << ": error: cannot write the standard output"
            << (error != 0 ? std::string(": ") + std::strerror(error) : std::string(" (a full disk or a closed pipe?)"))
            << "\n";
  return status == lab2road::cli::kExitOk ? lab2road::cli::kExitFailure : status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lab2road::cli;
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG and is reported, and the
  // temporary removed, instead of the process being killed mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::cout << "lab2road " << LAB2ROAD_VERSION << "\n";
    return kExitOk;
  }
  for (const auto& sub : kSubcommands) {
    if (sub.name == argv[1]) return with_stdout_checked(sub.name, run_subcommand(sub, argc, argv));
  }
  std::cerr << "lab2road: unknown subcommand '" << argv[1] << "'\n\n";
  print_usage(std::cerr);
  return kExitBadInput;
}
