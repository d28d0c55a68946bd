// The physical range of every numeric command-line option, in one table, checked where the options
// are read (docs/formats.md lists them), and the parsing the commands share. NaN and inf are never in
// range.
#pragma once

#include <boost/program_options.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "air_conditioning.hpp"
#include "enum_names.hpp"
#include "io/range.hpp"

namespace lab2road::cli {

inline constexpr Range kAmbientOption{-60, 60, "°C"};           // as on Earth's roads
inline constexpr Range kStartCoolantOption{-60, 150, "°C"};     // a cold start to a boiling system
inline constexpr Range kAltitudeOffsetOption{-500, 9000, "m"};  // the Dead Sea to above the highest road
inline constexpr Range kIntervalOption{0.1, 7 * 86400.0, "s"};  // a few SUMO steps to a week
inline constexpr Range kEndOption{1, 1e7, "s"};                 // as a study's end_s
inline constexpr Range kStepLengthOption{0.001, 10, "s"};       // SUMO's step length
inline constexpr Range kSeedOption{0, 2147483647, "-"};         // SUMO's --seed, an int
inline constexpr Range kModelStepOption{0, 10, "s"};            // --step-s: 0 is "as sampled"
inline constexpr Range kTimeShiftOption{0, 60, "s"};            // --max-time-shift-s
inline constexpr Range kJobsOption{1, 256, "-"};                // study --jobs: runs at a time
// --grid-co2-g-per-kwh: a grid's CO2 per kWh at the socket, from none (hydro, nuclear: 0, as the
// default asks for none) past a coal-fired grid's ~1100 g/kWh.
inline constexpr Range kGridCo2Option{0, 2000, "g/kWh"};
inline constexpr Range kHumidityOption{0, 100, "%"};  // --humidity-pct: dry to saturated air
// --mass-kg and --road-load as a car's spec keys (src/io/vehicle_json.cpp, kCarRanges): they set a
// car's test conditions (a PEMS trip's mass, a coast-down's coefficients).
inline constexpr Range kMassOption{300, 6000, "kg"};
inline constexpr Range kF0Option{0, 2000, "N"};
inline constexpr Range kF1Option{-10, 10, "N/(km/h)"};
inline constexpr Range kF2Option{0, 0.3, "N/(km/h)²"};

// The command line against `options`, its first positional argument taken as the option `first`
// (run's scenario, study's study file).
inline boost::program_options::variables_map parse_with_positional(
    int argc, const char* const* argv, const boost::program_options::options_description& options, const char* first) {
  namespace po = boost::program_options;
  po::positional_options_description positional;
  positional.add(first, 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
  return vm;
}

// Throws std::invalid_argument "--NAME: VALUE is outside MIN..MAX UNIT".
inline double checked_option(const char* name, double value, const Range& range) {
  if (!range.contains(value))
    throw std::invalid_argument(std::string("--") + name + ": " + outside_range("", value, range));
  return value;
}

// The option's value when given, checked.
inline std::optional<double> checked_option(const boost::program_options::variables_map& vm, const char* name,
                                            const Range& range) {
  if (!vm.count(name)) return std::nullopt;
  return checked_option(name, vm[name].as<double>(), range);
}

// --ac: the A/C's mode by its name. Throws std::invalid_argument naming the option and the modes.
inline AcMode ac_mode_option(const std::string& name) {
  if (const auto mode = enum_from_name<AcMode>(kAcModeNames, name)) return *mode;
  throw std::invalid_argument("--ac: unknown mode '" + name + "'; expected one of: " + names_list(kAcModeNames));
}

}  // namespace lab2road::cli
