#include "vehicle_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "environment.hpp"
#include "hybrid_step.hpp"
#include "units.hpp"

namespace lab2road {

VehicleState initial_state(const VehicleParams& params, double start_coolant_c) {
  VehicleState state;
  state.coolant_c = start_coolant_c;
  state.start_coolant_c = start_coolant_c;
  state.soc =
      params.powertrain == Powertrain::electric ? params.electric_drive.initial_soc : params.electrics.balance_soc;
  if (is_hybrid(params.powertrain)) state.soc = params.hybrid.initial_soc;
  return state;
}

void restart_after_soak(VehicleState& state, double coolant_c) {
  state.coolant_c = coolant_c;
  state.start_coolant_c = coolant_c;
  state.time_since_start_s = 0.0;
  state.gear = {};
}

namespace {
// Rough drivetrain efficiency for the gear's full-load check, before the gear (and its losses) is known.
constexpr double kDemandDrivetrainEfficiency = 0.93;
constexpr double kInertiaMinSpeed_mps = 1.0;

// The air density ratio and the tyres' rolling factor, recomputed only when altitude or ambient change.
void update_ambient_factors(const VehicleParams& params, VehicleState& state, double altitude_m, double ambient_c) {
  if (altitude_m != state.cached_altitude_m || ambient_c != state.cached_ambient_c) {
    state.cached_altitude_m = altitude_m;
    state.cached_ambient_c = ambient_c;
    state.air_density_ratio = air_density_ratio(altitude_m, ambient_c);
    state.tyre_rolling_ratio = tyre_rolling_ratio(params.road_load, ambient_c);
  }
}

const AcLoad& cached_ac_load(const AirConditioningParams& ac, VehicleState& state, const StepInput& input) {
  if (input.air_conditioning != state.cached_ac_mode || input.ambient_c != state.cached_ac_ambient_c ||
      input.relative_humidity != state.cached_ac_humidity) {
    state.cached_ac_mode = input.air_conditioning;
    state.cached_ac_ambient_c = input.ambient_c;
    state.cached_ac_humidity = input.relative_humidity;
    state.ac_load = ac_load(ac, input.ambient_c, input.relative_humidity, input.air_conditioning);
  }
  return state.ac_load;
}

// The engine's operating point from the wheels' demand, through the gearbox and the coupling.
struct CrankPoint {
  double engine_speed_rpm;
  double drive_kw;   // the drivetrain's demand at the crankshaft, inertia included
  bool over_revved;  // the trace asks for more speed than the engine has in this gear
};

inline CrankPoint crank_point(const VehicleParams& params, const VehicleState& state, const GearChoice& choice,
                              double force_n, double speed_mps, double accel_mps2, double rpm_per_mps_per_ratio) {
  const EngineParams& engine = params.engine;
  CrankPoint point{engine.idle_speed_rpm, 0.0, false};
  if (choice.gear <= 0) return point;
  const double wheel_torque_nm = force_n * params.dynamic_radius_m;
  const double overall_ratio =
      choice.gearbox_speed_rpm / (speed_mps * rpm_per_mps_per_ratio) * params.drivetrain.final_drive_ratio;
  const double fd_efficiency = params.drivetrain.final_drive_efficiency;
  const double output_torque_at_input_nm =
      wheel_torque_nm / overall_ratio * (wheel_torque_nm >= 0.0 ? 1.0 / fd_efficiency : fd_efficiency);
  const double gearbox_torque_nm =
      gearbox_input_torque_nm(params.drivetrain, output_torque_at_input_nm, choice.gearbox_speed_rpm, state.coolant_c);
  const CouplingPoint coupling = couple_engine(params.drivetrain, choice.gearbox_speed_rpm, gearbox_torque_nm,
                                               speed_mps, engine.idle_speed_rpm, engine.max_torque_nm, choice.gear);
  point.engine_speed_rpm = coupling.engine_speed_rpm;
  point.drive_kw = coupling.engine_torque_nm * rpm_to_radps(point.engine_speed_rpm) / 1000.0;
  // Faster than the engine can turn in this gear (a trace beyond the car's top speed): the engine runs
  // at its highest speed and, the demand beyond its power there, at full load: it never costs nothing.
  if (point.engine_speed_rpm > engine_speed_limit_rpm(engine)) {
    point.engine_speed_rpm = engine_speed_limit_rpm(engine);
    point.over_revved = true;
  }
  const bool locked = coupling.engine_speed_rpm == choice.gearbox_speed_rpm;
  if (locked && speed_mps > kInertiaMinSpeed_mps) {
    // Same gear, engine speed ∝ vehicle speed: dω/dt = ω·a/v. Shifts add no spike.
    const double omega_radps = rpm_to_radps(point.engine_speed_rpm);
    point.drive_kw += engine.inertia_kgm2 * omega_radps * omega_radps * accel_mps2 / speed_mps / 1000.0;
  }
  return point;
}

// The high-load extra's multiplier on the Willans fuel at engine_kw (≤ full_load_kw); moves the lagged load.
inline double high_load_multiplier(const VehicleParams& params, VehicleState& state, double engine_speed_rpm,
                                   double engine_kw, double full_load_kw, double dt_s) {
  const EngineParams& engine = params.engine;
  const double load_fraction = full_load_kw > 0.0 ? std::max(0.0, engine_kw) / full_load_kw : 0.0;
  const double speed_share =
      (engine_speed_rpm - engine.idle_speed_rpm) / std::max(1.0, engine.rated_speed_rpm - engine.idle_speed_rpm);
  const double power_fraction = engine.rated_power_kw > 0.0 ? std::max(0.0, engine_kw) / engine.rated_power_kw : 0.0;
  const double multiplier =
      high_load_fuel_multiplier(params.high_load, params.high_load_shape, params.effects.high_load_factor,
                                load_fraction, power_fraction, speed_share, state.lagged_load_fraction);
  state.lagged_load_fraction = next_lagged_load_fraction(high_load_lag_params(params.high_load, params.high_load_shape),
                                                         state.lagged_load_fraction, load_fraction, dt_s);
  return multiplier;
}

// The fuel of a fuelled engine (not in overrun cut-off) at engine_kw, capped at full load.
inline void fuel_at_load(const VehicleParams& params, VehicleState& state, const StepInput& input,
                         const CrankPoint& point, double engine_kw, double dt_s, StepOutput& out) {
  const EngineParams& engine = params.engine;
  const double full_load_kw = full_load_power_kw(engine, point.engine_speed_rpm);
  if (engine_kw > full_load_kw || point.over_revved) {
    engine_kw = std::min(engine_kw, full_load_kw);
    out.power_limited = true;
  }
  const double bmep = bmep_bar(std::max(0.0, engine_kw), point.engine_speed_rpm, engine.capacity_cc);
  const double cold = cold_friction_multiplier(params.willans, state.coolant_c, params.effects.cold_start_factor,
                                               state.start_coolant_c);
  const double x_bar =
      fuel_mep_bar(params.willans, bmep, mean_piston_speed_mps(engine.stroke_mm, point.engine_speed_rpm), cold);
  out.high_load_multiplier = high_load_multiplier(params, state, point.engine_speed_rpm, engine_kw, full_load_kw, dt_s);
  out.fuel_gps = fuel_rate_gps(x_bar, point.engine_speed_rpm, engine.capacity_cc,
                               params.fuel_constants.lower_heating_value_kj_per_kg) *
                 out.high_load_multiplier;
  if (engine_kw > 0.0 && input.altitude_m > 0.0) {
    out.fuel_gps *= 1.0 + params.effects.altitude_engine_per_km * input.altitude_m / 1000.0;
  }
  out.engine_power_kw = engine_kw;
}

// A running engine's power, overrun cut-off and fuel; returns the alternator's power (W).
inline double run_engine(const VehicleParams& params, VehicleState& state, const StepInput& input,
                         const CrankPoint& point, int gear, double auxiliary_kw, double electric_load_w, double dt_s,
                         StepOutput& out) {
  const EngineParams& engine = params.engine;
  const double mechanical_kw =
      point.drive_kw + auxiliary_kw + engine.auxiliary_torque_nm * rpm_to_radps(point.engine_speed_rpm) / 1000.0;
  double alternator_w = alternator_power_w(params.electrics, state.soc, electric_load_w, true, false);
  const double engine_kw = mechanical_kw + alternator_w / params.electrics.alternator_efficiency / 1000.0;
  const bool overrun =
      engine_kw < 0.0 && gear > 0 && point.engine_speed_rpm > engine.fuel_cutoff_speed_ratio * engine.idle_speed_rpm;
  out.fuel_cut = overrun && state.overrun_s >= engine.fuel_cut_delay_s;
  state.overrun_s = overrun ? state.overrun_s + dt_s : 0.0;
  if (out.fuel_cut) {
    // Overrun: the wheels drive the engine; the alternator recuperates at full power.
    alternator_w = alternator_power_w(params.electrics, state.soc, electric_load_w, true, true);
    out.engine_power_kw = mechanical_kw + alternator_w / params.electrics.alternator_efficiency / 1000.0;
    state.lagged_load_fraction = next_lagged_load_fraction(
        high_load_lag_params(params.high_load, params.high_load_shape), state.lagged_load_fraction, 0.0, dt_s);
  } else {
    fuel_at_load(params, state, input, point, engine_kw, dt_s, out);
  }
  out.engine_speed_rpm = point.engine_speed_rpm;
  return alternator_w;
}

// An electric car's consumers on the drive battery (W): the effects' loads, the cabin's heating and
// cooling, and the pack's heater in the cold.
struct ElectricConsumers {
  double low_voltage_w = 0.0;   // through the DC/DC
  double high_voltage_w = 0.0;  // on the pack itself
  CabinClimateLoad climate;
  double battery_heater_w = 0.0;
};

ElectricConsumers electric_consumers(const VehicleParams& params, VehicleState& state, const StepInput& input) {
  const Effects& effects = params.effects;
  const ElectricDriveParams& drive = params.electric_drive;
  ElectricConsumers consumers;
  // The 12 V consumers and the effects' loads are the battery's too: no engine carries them.
  consumers.low_voltage_w = params.electrics.electric_load_w + 1000.0 * effects.auxiliary_load_constant_kw;
  consumers.climate = cabin_climate_load(drive.cabin_climate, params.thermal,
                                         cached_ac_load(params.air_conditioning, state, input), input.ambient_c);
  consumers.climate.heating_w *= std::max(0.0, 1.0 + effects.cabin_heating_factor);
  consumers.battery_heater_w = battery_heater_w(drive.battery_thermal, state.battery_c);
  consumers.high_voltage_w =
      drive.high_voltage_auxiliary_w + consumers.climate.total_w() + consumers.battery_heater_w +
      1000.0 * effects.auxiliary_load_ambient_kw_per_k * std::max(0.0, input.ambient_c - kAuxiliaryAmbientThreshold_c);
  return consumers;
}

// A battery-electric car's step: the wheels' demand through electric_drive to the drive battery, its
// cells at their temperature (battery_thermal.hpp).
StepOutput step_electric(const VehicleParams& params, VehicleState& state, const StepInput& input, double dt_s) {
  const ElectricDriveParams& rated = params.electric_drive;
  const double speed_mps = std::max(0.0, input.speed_mps);
  StepOutput out;
  update_ambient_factors(params, state, input.altitude_m, input.ambient_c);  // cold tyres roll harder here too
  const double force_n = wheel_force_n(params.road_load, params.effects, speed_mps, input.accel_mps2, input.grade_pct,
                                       state.air_density_ratio, state.tyre_rolling_ratio);
  out.wheel_power_kw = force_n * speed_mps / 1000.0;
  if (std::isnan(state.battery_c)) state.battery_c = input.ambient_c;
  const ElectricConsumers consumers = electric_consumers(params, state, input);
  // Cold cells: a copy of the drive with the pack derated; at and above the lab the rated one.
  ElectricDriveParams cold;
  const ElectricDriveParams* drive = &rated;
  if (state.battery_c < rated.battery_thermal.reference_c) {
    cold = rated;
    cold.battery = battery_at_temperature(rated.battery, rated.battery_thermal, state.battery_c,
                                          params.effects.battery_cold_factor);
    drive = &cold;
  }
  const ElectricDriveFlow flow = electric_drive_flow(*drive, state.soc, force_n, speed_mps, params.dynamic_radius_m,
                                                     consumers.low_voltage_w, consumers.high_voltage_w, dt_s);
  out.power_limited = flow.power_limited;
  out.motor_kw = flow.shaft_w / 1000.0;
  out.motor_speed_rpm = flow.machine_speed_rpm;
  out.battery_kw = flow.battery.chemical_w / 1000.0;
  out.battery_terminal_kw = flow.battery.terminal_w / 1000.0;
  out.cabin_climate_kw = consumers.climate.total_w() / 1000.0;
  out.battery_heater_kw = consumers.battery_heater_w / 1000.0;
  // The car is charged afterwards, its pack warm again: the wall's losses are the rated pack's.
  out.wall_kw = out.battery_kw * wall_energy_per_cell_energy(rated.charger, rated.battery, state.soc);
  state.soc = next_battery_soc(rated.battery, state.soc, flow.battery.chemical_w, dt_s);
  state.battery_c = next_battery_c(rated.battery_thermal, state.battery_c,
                                   flow.battery.loss_w + consumers.battery_heater_w, input.ambient_c, dt_s);
  // No engine heat: the stand-in coolant only follows the ambient, as the state's other users expect.
  state.coolant_c = next_coolant_c(params.thermal, state.coolant_c, 0.0, input.ambient_c, speed_mps, dt_s);
  state.time_since_start_s += dt_s;
  out.coolant_c = state.coolant_c;
  out.soc = state.soc;
  out.battery_c = state.battery_c;
  return out;
}

// A combustion car's consumers: the 12 V side's (through the alternator) and the engine's accessories.
struct Consumers {
  double electric_load_w, auxiliary_kw;
};

Consumers conventional_consumers(const VehicleParams& params, VehicleState& state, const StepInput& input) {
  const Effects& effects = params.effects;
  const AcLoad& ac = cached_ac_load(params.air_conditioning, state, input);
  // The heater's blower runs in proportion to the heat the cabin asks (0 in mild weather).
  const double blower_w =
      params.thermal.heater_blower_w_per_kw * heater_demand_w(params.thermal, input.ambient_c) / 1000.0;
  return {params.electrics.electric_load_w + 1000.0 * effects.auxiliary_load_constant_kw + ac.electric_w + blower_w,
          params.engine.auxiliary_power_kw + ac.compressor_kw +
              effects.auxiliary_load_ambient_kw_per_k * std::max(0.0, input.ambient_c - kAuxiliaryAmbientThreshold_c)};
}

}  // namespace

const AcLoad& update_ambient_caches(const VehicleParams& params, VehicleState& state, const StepInput& input) {
  update_ambient_factors(params, state, input.altitude_m, input.ambient_c);
  return cached_ac_load(params.air_conditioning, state, input);
}

StepOutput step(const VehicleParams& params, VehicleState& state, const StepInput& input, double dt_s) {
  if (params.powertrain == Powertrain::electric) return step_electric(params, state, input, dt_s);
  if (is_hybrid(params.powertrain)) {
    StepOutput out;
    (void)hybrid_step(params, state, input, dt_s, out);
    return out;
  }
  const EngineParams& engine = params.engine;
  const double speed_mps = std::max(0.0, input.speed_mps);
  StepOutput out;

  update_ambient_factors(params, state, input.altitude_m, input.ambient_c);
  const double force_n = wheel_force_n(params.road_load, params.effects, speed_mps, input.accel_mps2, input.grade_pct,
                                       state.air_density_ratio, state.tyre_rolling_ratio);
  const double wheel_power_kw = force_n * speed_mps / 1000.0;
  out.wheel_power_kw = wheel_power_kw;

  const auto [electric_load_w, auxiliary_kw] = conventional_consumers(params, state, input);

  // Gear and the gearbox input speed.
  const double rpm_per_mps_per_ratio = params.drivetrain.final_drive_ratio * kRpmPerRadps / params.dynamic_radius_m;
  const double demand_kw = std::max(0.0, wheel_power_kw) / kDemandDrivetrainEfficiency + auxiliary_kw +
                           electric_load_w / params.electrics.alternator_efficiency / 1000.0;
  const GearChoice choice = choose_gear(params.gearbox, engine, rpm_per_mps_per_ratio, state.gear, speed_mps,
                                        input.accel_mps2, demand_kw, dt_s);
  out.gear = choice.gear;
  CrankPoint point = crank_point(params, state, choice, force_n, speed_mps, input.accel_mps2, rpm_per_mps_per_ratio);

  const bool stopped = speed_mps < kStandstillSpeed_mps;
  if (stopped && params.drivetrain.torque_converter) {
    point.drive_kw = params.drivetrain.converter_standstill_torque_nm * rpm_to_radps(point.engine_speed_rpm) / 1000.0;
  }
  const bool engine_on =
      !start_stop_engine_off(params.electrics, stopped, state.time_since_start_s, state.coolant_c, state.soc);
  double alternator_w = 0.0;
  if (engine_on) {
    alternator_w = run_engine(params, state, input, point, choice.gear, auxiliary_kw, electric_load_w, dt_s, out);
  } else {
    state.overrun_s = 0.0;
    state.lagged_load_fraction = 0.0;
  }
  out.engine_on = engine_on;
  out.co2_gps = out.fuel_gps * params.fuel_constants.co2_g_per_fuel_g;

  const double fuel_power_w = out.fuel_gps * params.fuel_constants.lower_heating_value_kj_per_kg;
  state.coolant_c = next_coolant_c(params.thermal, state.coolant_c, fuel_power_w, input.ambient_c, speed_mps, dt_s);
  state.soc = next_soc(params.electrics, state.soc, alternator_w, electric_load_w, dt_s);
  state.time_since_start_s += dt_s;
  out.coolant_c = state.coolant_c;
  out.soc = state.soc;
  return out;
}

void step_batch(std::span<const VehicleParams* const> params, std::span<VehicleState> states,
                std::span<const StepInput> inputs, double dt_s, std::span<StepOutput> outputs) {
  assert(params.size() == states.size() && states.size() == inputs.size() && inputs.size() == outputs.size());
  for (std::size_t i = 0; i < states.size(); ++i) outputs[i] = step(*params[i], states[i], inputs[i], dt_s);
}

}  // namespace lab2road
