// lab2road: per-vehicle calibrated CO2 models for SUMO. `lab2road SUBCOMMAND --help` for each.
#include <boost/program_options/errors.hpp>
#include <csignal>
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
  for (const auto& sub : kSubcommands) out << "  " << sub.name << std::string(11 - sub.name.size(), ' ') << sub.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lab2road::cli;
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::cout << "lab2road " << LAB2ROAD_VERSION << "\n";
    return kExitOk;
  }
  for (const auto& sub : kSubcommands) {
    if (sub.name != argv[1]) continue;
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
    } catch (const std::runtime_error& error) {
      std::cerr << "lab2road " << sub.name << ": error: " << error.what() << "\n";
      return kExitFailure;
    } catch (const std::exception& error) {
      std::cerr << "lab2road " << sub.name << ": error: " << error.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << "lab2road: unknown subcommand '" << argv[1] << "'\n\n";
  print_usage(std::cerr);
  return kExitBadInput;
}
