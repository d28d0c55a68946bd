// `lab2road cycle`: one vehicle over a driving cycle or a recorded trip; totals and per-phase g/km.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "charge_balance.hpp"
#include "commands.hpp"
#include "install_paths.hpp"
#include "io/atomic_file.hpp"
#include "io/cycles.hpp"
#include "io/text_format.hpp"
#include "io/vehicle_json.hpp"
#include "option_ranges.hpp"
#include "simulation.hpp"
#include "units.hpp"
#include "vehicle_options.hpp"

namespace lab2road::cli {

namespace po = boost::program_options;

namespace {

std::string timeseries_csv(const ProcedureResult& result) {
  std::ostringstream csv;
  csv << "segment,time_s,speed_kmh,accel_mps2,grade_pct,ambient_c,gear,engine_speed_rpm,engine_power_kw,"
         "wheel_power_kw,fuel_gps,co2_gps,coolant_c,soc_pct,engine_on,fuel_cut,power_limited,motor_speed_rpm,"
         "motor_kw,battery_kw,wall_kw\n";
  for (std::size_t s = 0; s < result.segments.size(); ++s) {
    for (const StepRecord& r : result.segments[s].history) {
      csv << format("%zu,%.2f,%.3f,%.4f,%.3f,%.1f,%d,%.1f,%.3f,%.3f,%.5f,%.5f,%.2f,%.4f,%d,%d,%d,%.1f,%.3f,%.4f,%.4f\n",
                    s, r.time_s, mps_to_kmh(r.input.speed_mps), r.input.accel_mps2, r.input.grade_pct,
                    r.input.ambient_c, r.output.gear, r.output.engine_speed_rpm, r.output.engine_power_kw,
                    r.output.wheel_power_kw, r.output.fuel_gps, r.output.co2_gps, r.output.coolant_c,
                    100.0 * r.output.soc, r.output.engine_on, r.output.fuel_cut, r.output.power_limited,
                    r.output.motor_speed_rpm, r.output.motor_kw, r.output.battery_kw, r.output.wall_kw);
    }
  }
  return csv.str();
}

std::size_t power_limited_steps(const ProcedureResult& result) {
  std::size_t steps = 0;
  for (const TripResult& segment : result.segments) steps += segment.power_limited_steps;
  return steps;
}

double power_limited_s(const ProcedureResult& result) {
  double seconds = 0.0;
  for (const TripResult& segment : result.segments) seconds += segment.power_limited_s;
  return seconds;
}

// Time simulated with the engine off in the trips' key-off soaks (src/key_off.hpp).
double key_off_s(const ProcedureResult& result) {
  double seconds = 0.0;
  for (const TripResult& segment : result.segments) seconds += segment.key_off_s;
  return seconds;
}

// The totals and the run's conditions, for any powertrain.
nlohmann::json result_summary_json(const VehicleParams& params, const ProcedureResult& result,
                                   const LoadedVehicle& vehicle, const std::vector<std::string>& warnings,
                                   double step_s) {
  return {{"vehicle_id", params.id},
          {"cycle", result.name},
          {"weighting", result.weighting == Weighting::epa_ftp75 ? "epa_ftp75" : "distance"},
          {"co2_gkm", result.co2_gkm},
          {"fuel_l_per_100km", result.fuel_l_per_100km},
          {"distance_km", result.distance_km},
          {"duration_s", result.duration_s},
          {"co2_g", result.co2_g},
          {"fuel_g", result.fuel_g},
          {"cold_co2_share", result.co2_g > 0 ? result.cold_co2_g / result.co2_g : 0.0},
          {"ambient_c", result.ambient_c},
          {"start_coolant_c", result.start_coolant_c},
          {"step_s", step_s},
          {"power_limited_steps", power_limited_steps(result)},
          {"power_limited_s", power_limited_s(result)},
          {"key_off_s", key_off_s(result)},
          {"derived", vehicle.derived},
          {"warnings", warnings}};
}

// An electric car's energy: at the drive battery's cells and at the wall, per km, and its state of
// charge at both ends (fractions).
void add_electricity(nlohmann::json& json, const ProcedureResult& result) {
  json["battery_wh"] = result.battery_wh;
  json["wall_wh"] = result.wall_wh;
  json["battery_wh_per_km"] = result.battery_wh_per_km;
  json["wall_wh_per_km"] = result.wall_wh_per_km;
  json["start_soc"] = result.start_soc;
  json["end_soc"] = result.end_soc;
  // Of battery_wh, what the cabin's heating or cooling and the pack's heater drew (0 in the lab).
  json["cabin_climate_wh"] = result.cabin_climate_wh;
  json["battery_heating_wh"] = result.battery_heating_wh;
  json["end_battery_c"] = result.end_battery_c;
}

nlohmann::json result_json(const VehicleParams& params, const ProcedureResult& result, const LoadedVehicle& vehicle,
                           const std::vector<std::string>& warnings, double step_s) {
  const double density = params.fuel_constants.density_g_per_l;
  const bool electric = params.powertrain == Powertrain::electric;
  nlohmann::json phases = nlohmann::json::array();
  for (const PhaseResult& phase : result.phases) {
    phases.push_back(
        {{"name", phase.name},
         {"start_s", phase.start_s},
         {"end_s", phase.end_s},
         {"distance_km", phase.distance_km},
         {"co2_g", phase.co2_g},
         {"co2_gkm", phase.co2_gkm()},
         {"fuel_l_per_100km", phase.distance_km > 0 ? phase.fuel_g / density / phase.distance_km * 100 : 0.0}});
    if (electric) {
      phases.back()["battery_wh"] = phase.battery_wh;
      phases.back()["wall_wh"] = phase.wall_wh;
      phases.back()["wall_wh_per_km"] = phase.wall_wh_per_km();
    }
  }
  nlohmann::json json = result_summary_json(params, result, vehicle, warnings, step_s);
  json["phases"] = phases;
  if (electric) add_electricity(json, result);
  return json;
}

// An electric car's table: energy per phase at the battery and at the wall, and the state of charge.
void print_electric_text(const ProcedureResult& result) {
  std::printf("\n%-12s %12s %12s %10s %14s\n", "phase", "distance_km", "battery_wh", "wall_wh", "wall_wh_per_km");
  for (const PhaseResult& phase : result.phases) {
    std::printf("%-12s %12.3f %12.1f %10.1f %14.1f\n", phase.name.c_str(), phase.distance_km, phase.battery_wh,
                phase.wall_wh, phase.wall_wh_per_km());
  }
  std::printf("%-12s %12.3f %12.1f %10.1f %14.1f%s\n", "total", result.distance_km, result.battery_wh, result.wall_wh,
              result.wall_wh_per_km, result.weighting == Weighting::epa_ftp75 ? "   (EPA FTP-75 weighted)" : "");
  std::printf("state of charge %.1f %% to %.1f %%; battery %.1f Wh/km; no tailpipe CO2\n", 100.0 * result.start_soc,
              100.0 * result.end_soc, result.battery_wh_per_km);
  if (result.cabin_climate_wh > 0.0 || result.battery_heating_wh > 0.0) {
    std::printf("of the battery's energy: cabin heating/cooling %.1f Wh, battery heater %.1f Wh; cells at %.1f °C\n",
                result.cabin_climate_wh, result.battery_heating_wh, result.end_battery_c);
  }
}

void print_text(const ProcedureResult& result, const VehicleParams& params, double step_s) {
  const double density = params.fuel_constants.density_g_per_l;
  if (params.powertrain == Powertrain::electric) {
    // Its stand-in engine and gearbox are not the car's: only what the spec says.
    std::printf("vehicle  %s (electric: %.0f kW motor, %.0f kWh %s battery; test mass %.0f kg)\n", params.id.c_str(),
                params.electric_drive.machine.rated_power_kw, params.electric_drive.battery.capacity_kwh,
                std::string(to_string(params.electric_drive.battery.chemistry)).c_str(), params.road_load.mass_kg);
  } else {
    std::printf("vehicle  %s (%s, %s %d, test mass %.0f kg)\n", params.id.c_str(),
                std::string(to_string(params.fuel)).c_str(), std::string(to_string(params.gearbox.type)).c_str(),
                params.gearbox.gear_count, params.road_load.mass_kg);
  }
  std::printf("cycle    %s, %.0f s, %.2f km, ambient %.1f °C, start coolant %.1f °C, step %s\n", result.name.c_str(),
              result.duration_s, result.distance_km, result.ambient_c, result.start_coolant_c,
              step_s > 0 ? (std::to_string(step_s) + " s").c_str() : "as sampled");
  if (params.powertrain == Powertrain::electric) {
    print_electric_text(result);
    if (const double limited_s = power_limited_s(result); limited_s > 0.0)
      std::printf("power-limited %.1f s (the motor or the battery at its limit, short of the demand)\n", limited_s);
    return;
  }
  std::printf("\n%-12s %12s %10s %10s %18s\n", "phase", "distance_km", "co2_g", "co2_gkm", "fuel_l_per_100km");
  for (const PhaseResult& phase : result.phases) {
    std::printf("%-12s %12.3f %10.1f %10.1f %18.2f\n", phase.name.c_str(), phase.distance_km, phase.co2_g,
                phase.co2_gkm(), phase.distance_km > 0 ? phase.fuel_g / density / phase.distance_km * 100 : 0.0);
  }
  std::printf("%-12s %12.3f %10.1f %10.1f %18.2f%s\n", "total", result.distance_km, result.co2_g, result.co2_gkm,
              result.fuel_l_per_100km, result.weighting == Weighting::epa_ftp75 ? "   (EPA FTP-75 weighted)" : "");
  if (const double limited_s = power_limited_s(result); limited_s > 0.0) {
    std::printf("power-limited %.1f s (the engine at full load, short of the demand)\n", limited_s);
  }
}

// The vehicle file's warnings, the cycle's, and the steps the engine (or motor) could not deliver.
std::vector<std::string> run_warnings(const LoadedVehicle& vehicle, const TestProcedure& procedure,
                                      const ProcedureResult& result) {
  std::vector<std::string> warnings = vehicle.warnings;
  for (const auto& segment : procedure.segments)
    warnings.insert(warnings.end(), segment.trip.warnings.begin(), segment.trip.warnings.end());
  if (const std::size_t limited = power_limited_steps(result); limited > 0) {
    const std::string seconds = format("%.1f", power_limited_s(result));
    const bool electric = vehicle.params.powertrain == Powertrain::electric;
    warnings.push_back(std::to_string(limited) + " steps (" + seconds + " s) asked for more than " +
                       (electric ? "the motor's or the battery's power; the motor ran at its limit"
                                 : "the engine's full-load power; the engine ran at full load"));
  }
  return warnings;
}

// A hybrid's charge balance (src/charge_balance.hpp): the drive battery's change, the CO2 raw and
// corrected the way SAE J1711 / UN GTR 15 do.
nlohmann::json charge_balance_json(const ChargeBalance& b) {
  return {{"start_soc", b.start_soc},
          {"end_soc", b.end_soc},
          {"battery_wh", b.cells_wh},
          {"battery_wh_per_km", b.cells_wh_per_km},
          {"net_energy_change", b.net_energy_change},
          {"correction_required", b.correction_required},
          {"k_co2_g_per_wh", b.k_co2_g_per_wh},
          {"raw_co2_gkm", b.raw_co2_gkm},
          {"corrected_co2_gkm", b.corrected_co2_gkm}};
}

void print_charge_balance(const ChargeBalance& b) {
  std::printf("drive battery %.1f %% to %.1f %% (%+.1f Wh out of the cells, %.1f %% of the fuel's energy: %s)\n",
              100.0 * b.start_soc, 100.0 * b.end_soc, b.cells_wh, 100.0 * b.net_energy_change,
              b.correction_required ? "beyond the 1 % of SAE J1711 / UN GTR 15, corrected" : "within 1 %, balanced");
  std::printf("co2 raw %.1f g/km, charge-balance corrected %.1f g/km (K_CO2 %.3f g/Wh)\n", b.raw_co2_gkm,
              b.corrected_co2_gkm, b.k_co2_g_per_wh);
}

// The run's options from the command line; the test cell it names (ambient, humidity, A/C) overrides
// the procedure's (SC03's 35 °C, 40 %, A/C on). The A/C settings are refused where they cannot take
// effect, by run's rule (climate_conflict()), on the mode the cycle will run with.
SimulationOptions simulation_options(const po::variables_map& vm, const TestProcedure& procedure, const Effects& asked,
                                     double step_s, bool history) {
  SimulationOptions sim;
  sim.step_s = step_s;
  sim.ambient_c = checked_option(vm, "ambient-c", kAmbientOption);
  sim.start_coolant_c = checked_option(vm, "start-coolant-c", kStartCoolantOption);
  const auto pct = checked_option(vm, "humidity-pct", kHumidityOption);
  if (pct) sim.relative_humidity = *pct / 100.0;
  if (vm.count("ac")) sim.air_conditioning = ac_mode_option(vm["ac"].as<std::string>());
  const AcMode mode = sim.air_conditioning.value_or(procedure.air_conditioning.value_or(AcMode::off));
  const ClimateConflict conflict =
      climate_conflict(mode, pct.has_value(), asked.auxiliary_load_ambient_kw_per_k != 0.0);
  const std::string reason(climate_conflict_reason(conflict));
  if (conflict == ClimateConflict::humidity_without_ac)
    throw std::invalid_argument("--humidity-pct: " + reason + " on this cycle; add --ac automatic or --ac on");
  if (conflict == ClimateConflict::ac_beside_ambient_effect)
    throw std::invalid_argument("--effect auxiliary_load_ambient: " + reason + " (--ac, or the cycle's own: " +
                                procedure.name + "); give --ac off or leave the effect out");
  sim.record_history = history;
  return sim;
}

struct CycleArguments {
  std::string vehicle_path, cycle, timeseries_path, cycles_dir;
  std::vector<std::string> effects;
  double step_s = 0.0;
  RoadLoadArguments road_load;
};

po::options_description cycle_options(CycleArguments& a) {
  po::options_description options(
      "lab2road cycle: drive one vehicle over a driving cycle or a recorded trip\n\n"
      "usage: lab2road cycle --vehicle V.vehicle.json --cycle NAME|TRIP.csv [options]\n\noptions");
  options.add_options()("help,h", "show this help")("vehicle", po::value(&a.vehicle_path)->required(),
                                                    "vehicle spec (*.vehicle.json) or calibrated model (*.model.json)")(
      "cycle", po::value(&a.cycle)->required(), ("cycle name (" + cycle_names() + ") or a trip CSV path").c_str())(
      "ambient-c", po::value<double>(), "ambient temperature, °C (default: the trip's, else 23)")(
      "humidity-pct", po::value<double>(), "relative humidity, % (default: the cycle's, else 40), for the A/C")(
      "ac", po::value<std::string>(), "A/C: off, automatic (on from 25 °C) or on (default: the cycle's, else off)")(
      "start-coolant-c", po::value<double>(),
      "coolant temperature at the start, °C (default: the trip's first row, else ambient: a cold start)")(
      "step-s", po::value(&a.step_s)->default_value(0.0), "step length, s (0: one step per sample of the cycle)")(
      "effect", po::value(&a.effects)->composing(),
      ("switch on an effect, NAME=STRENGTH; repeatable. NAME: " + effect_names()).c_str())(
      "timeseries", po::value(&a.timeseries_path), "write the per-step signals to this CSV")(
      "json", "print one JSON object on stdout instead of the table")(
      "cycles-dir", po::value(&a.cycles_dir),
      "directory of the cycle CSVs (default: $LAB2ROAD_CYCLES_DIR, else cycles/ in the data directory: "
      "$LAB2ROAD_DATA_DIR, data/ of the build tree or share/lab2road/data/ of the install)");
  add_road_load_options(options, a.road_load);
  return options;
}

// The table, or one JSON object; a hybrid's charge balance with either.
void report_cycle(const LoadedVehicle& vehicle, const ProcedureResult& result, const std::vector<std::string>& warnings,
                  const std::optional<ChargeBalance>& balance, double step_s, bool as_json) {
  if (as_json) {
    nlohmann::json json = result_json(vehicle.params, result, vehicle, warnings, step_s);
    if (balance) json["charge_balance"] = charge_balance_json(*balance);
    std::cout << json.dump(2) << "\n";
  } else {
    print_text(result, vehicle.params, step_s);
    if (balance) print_charge_balance(*balance);
  }
}

}  // namespace

int cycle_command(int argc, const char* const* argv) {
  CycleArguments a;
  const po::options_description options = cycle_options(a);
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, options), vm);
  if (vm.count("help")) {
    std::cout << options << "\nOutputs total and per-phase CO2 g/km and l/100 km; ftp75 is EPA-weighted.\n";
    return kExitOk;
  }
  po::notify(vm);
  if (!kModelStepOption.contains(a.step_s))
    throw std::invalid_argument("--step-s: expected 0 (as sampled) or a step length up to 10 s");

  const RoadLoadOverride road_load = road_load_override(vm, a.road_load);
  LoadedVehicle vehicle = load_vehicle(a.vehicle_path);
  apply_road_load_override(vehicle.params.road_load, road_load);
  Effects asked;
  for (const std::string& effect : a.effects) set_effect_from_assignment(asked, effect);
  require_effects_act(asked, vehicle.params.powertrain);
  vehicle.params.effects = combined(vehicle.params.effects, asked);  // on top of a diagnosed model's
  const TestProcedure procedure =
      load_procedure(a.cycle, a.cycles_dir.empty() ? cli::cycles_dir() : std::filesystem::path(a.cycles_dir));

  const SimulationOptions sim = simulation_options(vm, procedure, asked, a.step_s, !a.timeseries_path.empty());
  const ProcedureResult result = simulate_procedure(vehicle.params, procedure, sim);

  const std::vector<std::string> warnings = run_warnings(vehicle, procedure, result);
  for (const std::string& warning : warnings) std::cerr << "lab2road cycle: warning: " << warning << "\n";

  if (!a.timeseries_path.empty()) write_file_atomically(a.timeseries_path, timeseries_csv(result));
  std::optional<ChargeBalance> balance;
  if (is_hybrid(vehicle.params.powertrain)) {
    SimulationOptions quiet = sim;
    quiet.record_history = false;
    balance = charge_balance(vehicle.params, procedure, quiet, result);
  }
  report_cycle(vehicle, result, warnings, balance, a.step_s, vm.count("json") > 0);
  return kExitOk;
}

}  // namespace lab2road::cli
