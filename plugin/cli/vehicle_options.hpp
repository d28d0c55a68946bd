// --mass-kg and --road-load, shared by cycle, run, gui, replay, validate: they replace the model's test
// mass and road load for that run.
#pragma once

#include <boost/program_options.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "road_load.hpp"

namespace lab2road::cli {

struct RoadLoadArguments {
  std::string road_load;
};

inline void add_road_load_options(boost::program_options::options_description& options, RoadLoadArguments& arguments) {
  namespace po = boost::program_options;
  options.add_options()("mass-kg", po::value<double>(), "replace the model's simulated (test) mass, kg")(
      "road-load", po::value(&arguments.road_load),
      "replace the model's road load: F0,F1,F2 in N, N/(km/h), N/(km/h)²");
}

// Throws std::invalid_argument naming the option and what was expected.
inline RoadLoadOverride road_load_override(const boost::program_options::variables_map& vm,
                                           const RoadLoadArguments& arguments) {
  RoadLoadOverride result;
  if (vm.count("mass-kg")) {
    const double mass_kg = vm["mass-kg"].as<double>();
    if (!(mass_kg >= 300.0 && mass_kg <= 6000.0)) {
      throw std::invalid_argument("--mass-kg: expected a mass between 300 and 6000 kg, got " + std::to_string(mass_kg));
    }
    result.mass_kg = mass_kg;
  }
  if (!arguments.road_load.empty()) {
    std::istringstream in(arguments.road_load);
    double f[3];
    char comma1 = 0, comma2 = 0;
    in >> f[0] >> comma1 >> f[1] >> comma2 >> f[2];
    if (!in || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof() || !std::isfinite(f[0] + f[1] + f[2])) {
      throw std::invalid_argument("--road-load: expected F0,F1,F2 (three numbers, e.g. 110,0.35,0.031), got '" +
                                  arguments.road_load + "'");
    }
    if (f[0] < 0.0 || f[0] > 2000.0) throw std::invalid_argument("--road-load: F0 expected 0 to 2000 N");
    if (f[1] < -10.0 || f[1] > 10.0) throw std::invalid_argument("--road-load: F1 expected -10 to 10 N/(km/h)");
    if (f[2] < 0.0 || f[2] > 0.3) {
      throw std::invalid_argument(
          "--road-load: F2 expected 0 to 0.3 N/(km/h)² (a value above 0.3 looks like N/(m/s)²: "
          "divide by 12.96)");
    }
    result.coefficients = RoadLoadCoefficients{f[0], f[1], f[2]};
  }
  return result;
}

}  // namespace lab2road::cli
