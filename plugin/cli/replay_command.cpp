// `lab2road replay`: the models and outputs of `run`, from an fcd trajectory file SUMO wrote.
#include <boost/program_options.hpp>
#include <iostream>

#include "commands.hpp"
#include "replay.hpp"

namespace lab2road::cli {

namespace po = boost::program_options;

int replay_command(int argc, const char* const* argv) {
  po::options_description options(
      "lab2road replay: the per-vehicle models over a trajectory SUMO wrote (offline coupling)\n\n"
      "usage: lab2road replay --fcd FCD.xml --out DIR [--scenario S.sumocfg | --fleet F.csv] [options]\n"
      "The fcd needs: sumo ... --fcd-output FCD.xml --fcd-output.attributes speed,acceleration,slope,z,type,lane\n\noptions");
  ReplayOptions replay;
  std::string fcd, scenario, out_dir, fleet_file, on_missing = "error";
  std::vector<std::string> effects;
  options.add_options()
      ("help,h", "show this help")
      ("fcd", po::value(&fcd)->required(), "SUMO fcd-output file")
      ("out", po::value(&out_dir)->required(), "output directory: the files of lab2road run")
      ("scenario", po::value(&scenario), "the sumocfg that made the fcd: its files name the models (lab2road.vehicle)")
      ("net", po::value<std::string>(), "the network (accepted for symmetry with SUMO's tools; edges come from the fcd's lanes)")
      ("fleet", po::value(&fleet_file), "fleet mapping CSV: VTYPE,MODEL_FILE per line")
      ("on-missing", po::value(&on_missing)->default_value("error"), "a vehicle without a model: error, or generic")
      ("interval", po::value(&replay.interval_s)->default_value(300.0), "aggregation interval, s")
      ("ambient-c", po::value(&replay.ambient_c)->default_value(20.0), "ambient temperature, °C")
      ("altitude-offset-m", po::value(&replay.altitude_offset_m)->default_value(0.0), "added to the fcd's heights, m")
      ("start-coolant-c", po::value<double>(), "coolant temperature at departure, °C (default: ambient)")
      ("effect", po::value(&effects)->composing(), ("an effect for the whole fleet, NAME=STRENGTH; NAME: " + effect_names()).c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, options), vm);
  if (vm.count("help")) {
    std::cout << options;
    return kExitOk;
  }
  po::notify(vm);
  replay.fcd = fcd;
  replay.scenario = scenario;
  replay.out_dir = out_dir;
  replay.fleet_file = fleet_file;
  if (on_missing != "error" && on_missing != "generic") throw std::invalid_argument("--on-missing: expected error or generic");
  replay.on_missing = on_missing == "generic" ? OnMissingModel::generic : OnMissingModel::error;
  if (vm.count("start-coolant-c")) replay.start_coolant_c = vm["start-coolant-c"].as<double>();
  for (const std::string& effect : effects) set_effect_from_assignment(replay.effects, effect);
  replay.effect_assignments = effects;
  const RunReport report = replay_fcd(replay, stop_on_interrupt());
  std::cerr << "lab2road replay: " << (report.partial ? "stopped early; partial " : "") << "outputs in " << out_dir
            << " (" << report.vehicle_steps << " vehicle-steps)\n";
  return report.partial ? kExitFailure : kExitOk;
}

}  // namespace lab2road::cli
