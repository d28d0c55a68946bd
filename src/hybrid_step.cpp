#include "hybrid_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "environment.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

// The motor's torque levels an engine-on candidate tries, as fractions of its torque limit: charging
// hard, charging gently, the engine alone, assisting (the engine-off candidate is tried besides).
constexpr std::array<double, 5> kParallelMotorLevels{-0.5, -0.2, 0.0, 0.5, 1.0};
// A power split's engine powers beyond the demand, as fractions of the motor's rated power.
constexpr std::array<double, 4> kSplitChargeLevels{-0.15, 0.0, 0.1, 0.25};

// What every candidate of a step shares.
struct Demand {
  double speed_mps = 0.0, wheel_radps = 0.0, wheel_torque_nm = 0.0, wheel_w = 0.0;
  double low_voltage_w = 0.0, high_voltage_w = 0.0, auxiliary_dc_w = 0.0;
  double cold = 1.0, altitude_m = 0.0, coolant_c = 0.0;
  double soc = 0.0, equivalence = 0.0, dt_s = 1.0;
  double start_cost_w = 0.0;  // the start fuel's power over the shortest run, if the engine is off
  bool engine_was_on = false, electric_allowed = true;
  bool warming = false;        // the warm-up hold (HybridParams::warmup_engine_on_until_s) keeps a running engine on
  double held_bmep_bar = 0.0;  // the load a running engine holds (HybridParams::engine_load_bmep_bar)
  GearChoice gear{0, 0.0};
  DrivelineSpeeds speeds;
  // The same for every candidate, so found once: the battery's limits over the step, and for a
  // parallel car the whole demand at the gearbox's output and input and the engine's coupling.
  double max_discharge_w = 0.0, max_charge_w = 0.0;
  double output_nm = 0.0, input_nm = 0.0;
  CouplingPoint coupling{0.0, 0.0};
  // Found once too, each the same for every candidate that uses it: the cells' open-circuit voltage,
  // the engine's speed limit; a parallel car's engine-on candidates share the engine's speed, so its
  // full load and auxiliaries and the motor's speed and torque limit; a power split's engine speeds
  // are bounded by what its generator can turn at against the ring, its ring needs one torque, and its
  // motor turns with the ring.
  double open_circuit_v = 0.0, engine_limit_rpm = 0.0;
  double coupled_full_load_w = 0.0, coupled_auxiliary_w = 0.0, coupled_motor_radps = 0.0;
  double coupled_motor_limit_nm = 0.0;
  double split_low_rpm = 0.0, split_high_rpm = 0.0, ring_demand_nm = 0.0, split_motor_limit_nm = 0.0;
  bool split_motor_too_fast = false;
};

// One way to meet the demand: the engine's point, the machines' shafts and losses, the cells.
struct Candidate {
  bool feasible = false, engine_on = false;
  double engine_speed_rpm = 0.0, engine_brake_w = 0.0, engine_auxiliary_w = 0.0, fuel_gps = 0.0;
  double motor_torque_nm = 0.0, motor_radps = 0.0, motor_shaft_w = 0.0, generator_shaft_w = 0.0;
  double machine_loss_w = 0.0, inverter_loss_w = 0.0, machines_dc_w = 0.0;
  double friction_brake_w = 0.0, unmet_w = 0.0;
  BatteryFlow battery;
  double cost_w = 0.0;
};

double engine_auxiliary_w(const EngineParams& engine, double speed_rpm) {
  return 1000.0 * engine.auxiliary_power_kw + engine.auxiliary_torque_nm * rpm_to_radps(speed_rpm);
}

// The engine's fuel (g/s) at a brake power (W, its auxiliaries included) and speed, as the
// conventional step's fuel_at_load; false beyond its full load (full_load_w, at that speed).
bool engine_fuel_below(const VehicleParams& p, const Demand& d, double speed_rpm, double full_load_w, double brake_w,
                       double& fuel_gps) {
  const EngineParams& engine = p.engine;
  if (brake_w > full_load_w || speed_rpm > d.engine_limit_rpm) return false;
  // A brake power between the unfuelled engine's drag and zero takes some fuel: the Willans line says so.
  const double bmep = bmep_bar(brake_w / 1000.0, speed_rpm, engine.capacity_cc);
  const double x_bar = fuel_mep_bar(p.willans, bmep, mean_piston_speed_mps(engine.stroke_mm, speed_rpm), d.cold);
  fuel_gps = fuel_rate_gps(x_bar, speed_rpm, engine.capacity_cc, p.fuel_constants.lower_heating_value_kj_per_kg);
  if (d.altitude_m > 0.0) fuel_gps *= 1.0 + p.effects.altitude_engine_per_km * d.altitude_m / 1000.0;
  return true;
}

bool engine_fuel(const VehicleParams& p, const Demand& d, double speed_rpm, double brake_w, double& fuel_gps) {
  return engine_fuel_below(p, d, speed_rpm, 1000.0 * full_load_power_kw(p.engine, speed_rpm), brake_w, fuel_gps);
}

// The brake power (W, negative) of an unfuelled engine turned at speed_rpm: the Willans line's
// constant term, the friction and pumping its fuel would otherwise cover.
double engine_drag_w(const VehicleParams& p, const Demand& d, double speed_rpm) {
  const double cm_mps = mean_piston_speed_mps(p.engine.stroke_mm, speed_rpm);
  const double drag_bmep = std::min(0.0, (p.willans.l + p.willans.l2 * cm_mps * cm_mps) * d.cold);
  return 1000.0 * drag_bmep * speed_rpm * p.engine.capacity_cc / 1.2e6;
}

// A machine's electric power for a shaft torque at a speed of either sign (its loss map is by |ω|).
double electric_w(const ElectricMachineParams& machine, double torque_nm, double speed_radps) {
  return speed_radps < 0.0 ? machine_electric_w(machine, -torque_nm, -speed_radps)
                           : machine_electric_w(machine, torque_nm, speed_radps);
}

// The torque a node needs of the motor behind its gear (delivering: divided by the gear's
// efficiency; taking: times it).
double motor_torque_for_node_nm(const HybridParams& h, double node_torque_nm) {
  const double e = h.motor_gear_efficiency;
  return node_torque_nm >= 0.0 ? node_torque_nm / (h.motor_ratio * e) : node_torque_nm * e / h.motor_ratio;
}

double node_torque_from_motor_nm(const HybridParams& h, double motor_torque_nm) {
  const double e = h.motor_gear_efficiency;
  return motor_torque_nm >= 0.0 ? motor_torque_nm * h.motor_ratio * e : motor_torque_nm * h.motor_ratio / e;
}

// The final drive's input torque for a wheel torque (losses against the flow).
double final_drive_input_nm(const DrivetrainParams& drivetrain, double wheel_torque_nm) {
  const double e = drivetrain.final_drive_efficiency;
  return wheel_torque_nm / drivetrain.final_drive_ratio * (wheel_torque_nm >= 0.0 ? 1.0 / e : e);
}

// The gearbox input torque for its output torque in the chosen gear.
double gearbox_input_nm(const VehicleParams& p, const Demand& d, double output_torque_nm) {
  if (d.gear.gear <= 0 || d.speeds.gearbox_output_radps <= 0.0) return 0.0;
  const double ratio = d.speeds.gearbox_input_radps / d.speeds.gearbox_output_radps;
  return gearbox_input_torque_nm(p.drivetrain, output_torque_nm / ratio, d.gear.gearbox_speed_rpm, d.coolant_c);
}

// The motor's and the cells' part of a candidate: its electric power, the inverter, the battery's
// limits (false beyond them) and the equivalent fuel power.
bool close_electric(const HybridParams& h, const Demand& d, Candidate& c, double generator_electric_w) {
  const double motor_electric_w = electric_w(h.motor, c.motor_torque_nm, c.motor_radps);
  const double dc_w =
      inverter_dc_w(h.electronics, motor_electric_w) + inverter_dc_w(h.electronics, generator_electric_w);
  c.motor_shaft_w = c.motor_torque_nm * c.motor_radps;
  c.machine_loss_w = motor_electric_w + generator_electric_w - c.motor_shaft_w - c.generator_shaft_w;
  c.inverter_loss_w = dc_w - motor_electric_w - generator_electric_w;
  c.machines_dc_w = dc_w;
  const double terminal_w = dc_w + d.auxiliary_dc_w;
  if (terminal_w > d.max_discharge_w || -terminal_w > d.max_charge_w) return false;
  c.battery = battery_flow_at_ocv(h.battery, d.open_circuit_v, terminal_w);
  return true;
}

double fuel_power_w(const VehicleParams& p, double fuel_gps) {
  return fuel_gps * p.fuel_constants.lower_heating_value_kj_per_kg;  // kJ/kg = J/g
}

double price_w(const VehicleParams& p, const Demand& d, const Candidate& c) {
  return equivalent_fuel_w(fuel_power_w(p, c.fuel_gps), c.battery.chemical_w, d.equivalence) +
         (c.engine_on && !d.engine_was_on ? d.start_cost_w : 0.0);
}

// The motor's torque limit at a speed, none beyond its top speed.
double motor_limit_nm(const ElectricMachineParams& motor, double motor_radps) {
  return motor_radps * kRpmPerRadps > motor.max_speed_rpm ? 0.0 : torque_limit_nm(motor, motor_radps);
}

// A parallel driveline's candidate: the motor's torque, the engine on or off. The engine's torque is
// what the gearbox input still needs after the motor (P0–P2) or what the wheels still need through
// the gearbox (P3, P4).
Candidate parallel_candidate(const VehicleParams& p, const Demand& d, bool engine_on, double motor_level,
                             bool electric_only) {
  const HybridParams& h = p.hybrid;
  Candidate c;
  c.engine_on = engine_on;
  const double output_nm = d.output_nm, input_nm = d.input_nm;
  const CouplingPoint& coupling = d.coupling;
  double limit_nm = d.coupled_motor_limit_nm;
  c.motor_radps = d.coupled_motor_radps;
  if (!engine_on) {
    DrivelineSpeeds speeds = d.speeds;
    speeds.crank_radps = 0.0;
    c.motor_radps = motor_speed_at_position_radps(h.position, speeds, h.motor_ratio);
    limit_nm = motor_limit_nm(h.motor, c.motor_radps);
  }
  // The torque the motor's node needs for the whole demand: electric-only means exactly that.
  double node_demand_nm = input_nm;
  if (h.position == MotorPosition::p3) node_demand_nm = output_nm;
  if (h.position == MotorPosition::p4) node_demand_nm = d.wheel_torque_nm;
  c.motor_torque_nm = electric_only ? motor_torque_for_node_nm(h, node_demand_nm) : motor_level * limit_nm;
  if (std::abs(c.motor_torque_nm) > limit_nm + 1e-9) return c;
  const double motor_node_nm = node_torque_from_motor_nm(h, c.motor_torque_nm);
  double engine_nm = 0.0;
  if (electric_only && !before_gearbox(h.position)) {
    engine_nm = 0.0;  // P3, P4 driving alone: the engine's clutch is open, its gearbox in neutral
  } else if (before_gearbox(h.position)) {
    engine_nm = input_nm - motor_node_nm;
  } else if (h.position == MotorPosition::p3) {
    engine_nm = gearbox_input_nm(p, d, output_nm - motor_node_nm);
  } else {
    engine_nm = gearbox_input_nm(p, d, final_drive_input_nm(p.drivetrain, d.wheel_torque_nm - motor_node_nm));
  }
  if (engine_on) {
    if (engine_nm < 0.0) return c;  // assisting beyond the demand: the engine would be dragged
    c.engine_speed_rpm = coupling.engine_speed_rpm;
    c.engine_auxiliary_w = d.coupled_auxiliary_w;
    c.engine_brake_w = engine_nm * rpm_to_radps(coupling.engine_speed_rpm) + c.engine_auxiliary_w;
    if (!engine_fuel_below(p, d, c.engine_speed_rpm, d.coupled_full_load_w, c.engine_brake_w, c.fuel_gps)) return c;
  } else if (std::abs(engine_nm) > 1e-6 * (1.0 + std::abs(input_nm))) {
    return c;
  }
  c.feasible = close_electric(h, d, c, 0.0);
  return c;
}

// A parallel P0–P2 car's engine-on candidate at the engine's held load (HybridParams::
// engine_load_bmep_bar): the motor's torque that leaves the engine that brake torque, as a level of
// its limit, at most the limit either way (the engine then gives more or less). Not feasible where
// the motor cannot turn or the battery cannot take or give its power.
Candidate held_load_candidate(const VehicleParams& p, const Demand& d) {
  const double engine_radps = rpm_to_radps(d.coupling.engine_speed_rpm);
  if (!(d.coupled_motor_limit_nm > 0.0) || !(engine_radps > 0.0)) return Candidate{};
  // bmep_bar's inverse (engine.hpp): the brake power at the held load and this speed, over the speed.
  const double brake_w = 1000.0 * d.held_bmep_bar * d.coupling.engine_speed_rpm * p.engine.capacity_cc / 1.2e6;
  const double engine_nm = (brake_w - d.coupled_auxiliary_w) / engine_radps;
  const double motor_nm = motor_torque_for_node_nm(p.hybrid, d.input_nm - engine_nm);
  const double level = std::clamp(motor_nm / d.coupled_motor_limit_nm, -1.0, 1.0);
  return parallel_candidate(p, d, true, level, false);
}

// The power split's engine speed on its operating line for a brake power, within the speeds its
// generator can turn at and the engine's own.
double operating_line_rpm(const VehicleParams& p, const Demand& d, double brake_w) {
  const EngineParams& engine = p.engine;
  const double share = brake_w / (1000.0 * p.hybrid.operating_line_load * engine.rated_power_kw);
  const double rpm =
      engine.idle_speed_rpm + (engine.rated_speed_rpm - engine.idle_speed_rpm) * std::clamp(share, 0.0, 1.0);
  return std::clamp(rpm, d.split_low_rpm, d.split_high_rpm);
}

// The bounds of operating_line_rpm for the step: the engine's speeds at which the generator turns at
// its top speed either way against the ring, neither below idle.
void split_speed_bounds(const VehicleParams& p, Demand& d) {
  const HybridParams& h = p.hybrid;
  const double ring_radps = d.speeds.gearbox_output_radps;
  const double generator_max_radps = rpm_to_radps(h.generator.max_speed_rpm);
  const double low_rpm = engine_speed_radps(h.split, -generator_max_radps, ring_radps) * kRpmPerRadps;
  const double high_rpm = engine_speed_radps(h.split, generator_max_radps, ring_radps) * kRpmPerRadps;
  d.split_low_rpm = std::max(low_rpm, p.engine.idle_speed_rpm);
  d.split_high_rpm = std::max(high_rpm, p.engine.idle_speed_rpm);
  d.ring_demand_nm = final_drive_input_nm(p.drivetrain, d.wheel_torque_nm);
  const double motor_radps = ring_radps * h.motor_ratio;
  d.split_motor_too_fast = motor_radps * kRpmPerRadps > h.motor.max_speed_rpm;
  d.split_motor_limit_nm = torque_limit_nm(h.motor, motor_radps);
}

// A power split's candidate: the engine off, or on at a brake power on its operating line; the
// generator holds the engine's torque on the sun, the motor gives the ring what it still needs.
Candidate split_candidate(const VehicleParams& p, const Demand& d, bool engine_on, double brake_w) {
  const HybridParams& h = p.hybrid;
  Candidate c;
  c.engine_on = engine_on;
  const double ring_radps = d.speeds.gearbox_output_radps;
  const double ring_demand_nm = d.ring_demand_nm;
  double engine_radps = 0.0, engine_nm = 0.0;
  if (engine_on) {
    c.engine_speed_rpm = operating_line_rpm(p, d, brake_w);
    engine_radps = rpm_to_radps(c.engine_speed_rpm);
    c.engine_auxiliary_w = engine_auxiliary_w(p.engine, c.engine_speed_rpm);
    c.engine_brake_w = std::max(brake_w, c.engine_auxiliary_w);
    engine_nm = (c.engine_brake_w - c.engine_auxiliary_w) / engine_radps;
    if (!engine_fuel(p, d, c.engine_speed_rpm, c.engine_brake_w, c.fuel_gps)) return c;
  }
  const double generator_radps = generator_speed_radps(h.split, engine_radps, ring_radps);
  if (std::abs(generator_radps) * kRpmPerRadps > h.generator.max_speed_rpm) return c;
  const double generator_nm = generator_reaction_torque_nm(h.split, engine_nm);
  if (std::abs(generator_nm) > torque_limit_nm(h.generator, std::abs(generator_radps))) return c;
  c.generator_shaft_w = generator_nm * generator_radps;
  c.motor_radps = ring_radps * h.motor_ratio;
  if (d.split_motor_too_fast) return c;
  c.motor_torque_nm = motor_torque_for_node_nm(h, ring_demand_nm - ring_torque_from_engine_nm(h.split, engine_nm));
  if (std::abs(c.motor_torque_nm) > d.split_motor_limit_nm) return c;
  c.feasible = close_electric(h, d, c, electric_w(h.generator, generator_nm, generator_radps));
  return c;
}

// The torque and speed at the node where the machine joins the driveline, for a wheel torque: the
// gearbox input (P0–P2), its output (P3; a power split's ring), the wheels (P4).
double node_torque_nm(const VehicleParams& p, const Demand& d, double wheel_torque_nm, double& node_radps) {
  const HybridParams& h = p.hybrid;
  const bool parallel = h.architecture == HybridArchitecture::parallel;
  if (parallel && h.position == MotorPosition::p4) {
    node_radps = d.speeds.wheel_radps;
    return wheel_torque_nm;
  }
  const double output_nm = final_drive_input_nm(p.drivetrain, wheel_torque_nm);
  if (!parallel || h.position == MotorPosition::p3) {
    node_radps = d.speeds.gearbox_output_radps;
    return output_nm;
  }
  node_radps = d.speeds.gearbox_input_radps;
  return gearbox_input_nm(p, d, output_nm);
}

// No candidate meets the demand: the engine gives its full load at the speed the demand would run it
// at, the motor its torque limit where the battery allows it, and what neither covers is unmet (the
// car is slower than the trace, as the conventional step's power_limited).
Candidate power_limited(const VehicleParams& p, const Demand& d) {
  const HybridParams& h = p.hybrid;
  const bool parallel = h.architecture == HybridArchitecture::parallel;
  Demand alone = d;
  alone.electric_allowed = false;
  double node_radps = 0.0;
  const double node_w = node_torque_nm(p, d, d.wheel_torque_nm, node_radps) * node_radps;
  Candidate c;
  c.engine_on = true;
  // The motor's share, if the battery carries it; the engine the rest, up to its full load.
  for (const double level : {1.0, 0.0}) {
    c = parallel ? parallel_candidate(p, alone, true, level, false) : split_candidate(p, alone, true, 0.0);
    c.engine_speed_rpm = parallel ? c.engine_speed_rpm : p.engine.rated_speed_rpm;
    const double full_w = 1000.0 * full_load_power_kw(p.engine, c.engine_speed_rpm);
    c.engine_auxiliary_w = engine_auxiliary_w(p.engine, c.engine_speed_rpm);
    c.engine_brake_w = full_w;
    Candidate engine_only = c;
    (void)engine_fuel(p, d, c.engine_speed_rpm, full_w, c.fuel_gps);
    if (!parallel) c.motor_torque_nm = 0.0, c.motor_radps = d.speeds.gearbox_output_radps * h.motor_ratio;
    if (close_electric(h, d, c, 0.0)) break;
    c = engine_only;
  }
  c.unmet_w = std::max(0.0, node_w - (c.engine_brake_w - c.engine_auxiliary_w) - c.motor_shaft_w);
  c.feasible = true;
  return c;
}

// The driving candidates, the least equivalent fuel power of the feasible ones; none feasible (the
// demand beyond the engine's full load and the battery's power): the engine at full load with the
// motor at its limit, the rest unmet.
Candidate choose_driving(const VehicleParams& p, const Demand& d) {
  const HybridParams& h = p.hybrid;
  const bool parallel = h.architecture == HybridArchitecture::parallel;
  Candidate best;
  // By reference, and copied only when it is the best so far: a candidate is 19 values.
  auto consider = [&](const Candidate& c) {
    if (!c.feasible) return;
    const double cost_w = price_w(p, d, c);
    if (best.feasible && !(cost_w < best.cost_w)) return;
    best = c;
    best.cost_w = cost_w;
  };
  if (d.electric_allowed)
    consider(parallel ? parallel_candidate(p, d, false, 0.0, true) : split_candidate(p, d, false, 0.0));
  if (parallel) {
    bool held = false;  // the engine on at its held load, where the car has one and it is feasible
    if (h.engine_load_bmep_bar > 0.0 && before_gearbox(h.position)) {
      const Candidate c = held_load_candidate(p, d);
      held = c.feasible;
      consider(c);
    }
    // Without a held load, or where the engine cannot hold it: the motor's fixed levels.
    if (!held)
      for (const double level : kParallelMotorLevels) consider(parallel_candidate(p, d, true, level, false));
  } else {
    const double demand_w = std::max(0.0, d.wheel_w) / p.drivetrain.final_drive_efficiency + d.auxiliary_dc_w;
    for (const double level : kSplitChargeLevels)
      consider(split_candidate(p, d, true, demand_w + level * 1000.0 * h.motor.rated_power_kw));
  }
  if (!best.feasible) best = power_limited(p, d);
  return best;
}

// Braking: the wheels' braking reaches the node through the driveline (its losses on the way); there
// a P0/P1 engine, turned unfuelled, takes its drag first, and of the rest the machine takes the share
// φ (fading out at walking pace) that its torque and the battery's charge power allow; the friction
// brakes take the remainder (counted at the node: the driveline losses are the same either way).
// Below idle a P0/P1 car declutches: its engine stops and its machine, on the engine's side, stands.
Candidate braking(const VehicleParams& p, const Demand& d) {
  const HybridParams& h = p.hybrid;
  const bool parallel = h.architecture == HybridArchitecture::parallel;
  const bool engine_side = parallel && turns_with_engine(h.position);
  const bool dragged = engine_side && d.gear.gear > 0 && d.gear.gearbox_speed_rpm >= p.engine.idle_speed_rpm;
  Candidate c;
  double node_radps = 0.0;
  double remainder_nm = node_torque_nm(p, d, d.wheel_torque_nm, node_radps);
  DrivelineSpeeds speeds = d.speeds;
  if (dragged) {
    c.engine_on = true;
    c.engine_speed_rpm = d.gear.gearbox_speed_rpm;
    speeds.crank_radps = node_radps;
    c.engine_auxiliary_w = engine_auxiliary_w(p.engine, c.engine_speed_rpm);
    const double drag_crank_nm = (engine_drag_w(p, d, c.engine_speed_rpm) - c.engine_auxiliary_w) / node_radps;
    const double crank_nm = std::max(remainder_nm, drag_crank_nm);
    c.engine_brake_w = crank_nm * node_radps + c.engine_auxiliary_w;
    if (!engine_fuel(p, d, c.engine_speed_rpm, c.engine_brake_w, c.fuel_gps)) c.fuel_gps = 0.0;
    remainder_nm -= crank_nm;
  }
  c.motor_radps = parallel ? motor_speed_at_position_radps(h.position, speeds, h.motor_ratio)
                           : d.speeds.gearbox_output_radps * h.motor_ratio;
  double limit_nm = 0.0;
  if (c.motor_radps > 0.0 && c.motor_radps * kRpmPerRadps <= h.motor.max_speed_rpm && (!engine_side || dragged)) {
    const double lowest_dc_w = -d.max_charge_w - d.auxiliary_dc_w;
    const double charge_limit_nm =
        -machine_torque_for_electric_nm(h.motor, inverter_ac_w(h.electronics, lowest_dc_w), c.motor_radps);
    limit_nm = std::max(0.0, std::min(generating_torque_limit_nm(h.motor, c.motor_radps), charge_limit_nm));
  }
  double share = std::clamp(d.speed_mps / h.regen_fade_speed_mps, 0.0, 1.0);
  c.motor_torque_nm = motor_torque_for_node_nm(h, std::min(0.0, share * remainder_nm));
  if (-c.motor_torque_nm > limit_nm) {
    share *= limit_nm / -c.motor_torque_nm;  // the torque is linear in the share
    c.motor_torque_nm = -limit_nm;
  }
  c.friction_brake_w = -(1.0 - share) * std::min(0.0, remainder_nm) * node_radps;
  if (d.warming && !dragged) {  // held on to warm up, declutched: the engine idles on its own fuel
    c.engine_on = true;
    c.engine_speed_rpm = p.engine.idle_speed_rpm;
    c.engine_auxiliary_w = engine_auxiliary_w(p.engine, c.engine_speed_rpm);
    c.engine_brake_w = c.engine_auxiliary_w;
    if (!engine_fuel(p, d, c.engine_speed_rpm, c.engine_brake_w, c.fuel_gps)) c.fuel_gps = 0.0;
  }
  c.feasible = close_electric(h, d, c, 0.0);
  if (!c.feasible) {  // a hair beyond the charge limit: the friction brakes take it all
    c.motor_torque_nm = 0.0;
    c.friction_brake_w = -std::min(0.0, remainder_nm) * node_radps;
    c.feasible = close_electric(h, d, c, 0.0);
  }
  return c;
}

// At a standstill the engine is off and the machines stand; the battery feeds the consumers (an empty
// one too: the consumers' draw is not the energy management's to refuse).
Candidate standing(const HybridParams& h, const Demand& d) {
  Candidate c;
  if (!close_electric(h, d, c, 0.0))
    c.battery = battery_flow_at_ocv(h.battery, d.open_circuit_v, c.machines_dc_w + d.auxiliary_dc_w);
  c.feasible = true;
  return c;
}

// What a parallel car's engine-on candidates share: the engine's speed, so its full load and
// auxiliaries, and the motor's speed (on the crank at P0/P1) and torque limit.
void coupled_engine(const VehicleParams& p, Demand& d) {
  const HybridParams& h = p.hybrid;
  const double speed_rpm = d.coupling.engine_speed_rpm;
  d.coupled_full_load_w = 1000.0 * full_load_power_kw(p.engine, speed_rpm);
  d.coupled_auxiliary_w = engine_auxiliary_w(p.engine, speed_rpm);
  DrivelineSpeeds speeds = d.speeds;
  speeds.crank_radps = rpm_to_radps(speed_rpm);
  d.coupled_motor_radps = motor_speed_at_position_radps(h.position, speeds, h.motor_ratio);
  d.coupled_motor_limit_nm = motor_limit_nm(h.motor, d.coupled_motor_radps);
}

// The step's demand: the wheels' force, the consumers on the drive battery, the engine's cold, the
// ECMS's price of electricity, the gear.
Demand step_demand(const VehicleParams& p, VehicleState& state, const StepInput& input, const AcLoad& ac, double dt_s) {
  const HybridParams& h = p.hybrid;
  const Effects& effects = p.effects;
  Demand d;
  d.speed_mps = std::max(0.0, input.speed_mps);
  const double force_n = wheel_force_n(p.road_load, effects, d.speed_mps, input.accel_mps2, input.grade_pct,
                                       state.air_density_ratio, state.tyre_rolling_ratio);
  d.wheel_radps = d.speed_mps / p.dynamic_radius_m;
  d.wheel_torque_nm = force_n * p.dynamic_radius_m;
  d.wheel_w = force_n * d.speed_mps;
  // A hybrid has no alternator: the 12 V consumers hang on the DC/DC, the A/C's compressor is electric.
  const double blower_w = p.thermal.heater_blower_w_per_kw * heater_demand_w(p.thermal, input.ambient_c) / 1000.0;
  d.low_voltage_w =
      p.electrics.electric_load_w + 1000.0 * effects.auxiliary_load_constant_kw + ac.electric_w + blower_w;
  d.high_voltage_w = 1000.0 * ac.compressor_kw + 1000.0 * effects.auxiliary_load_ambient_kw_per_k *
                                                     std::max(0.0, input.ambient_c - kAuxiliaryAmbientThreshold_c);
  d.auxiliary_dc_w = dcdc_input_w(h.electronics, d.low_voltage_w) + d.high_voltage_w;
  d.altitude_m = input.altitude_m;
  d.coolant_c = state.coolant_c;
  d.soc = state.soc;
  d.equivalence = equivalence_at_soc(h.ecms, state.soc);
  d.dt_s = dt_s;
  d.start_cost_w = h.engine_start_fuel_g * p.fuel_constants.lower_heating_value_kj_per_kg / h.min_engine_on_s;
  d.engine_was_on = state.hybrid_engine_on;
  const bool parallel = h.architecture == HybridArchitecture::parallel;
  // The cold friction (a pow) only where the engine may run: driving, or braking with a P0/P1 engine
  // dragged; standing and a P2–P4 or power split's braking never read it (docs/performance.md).
  const bool engine_side = parallel && turns_with_engine(h.position);
  d.warming = state.hybrid_engine_on && state.time_since_start_s < h.warmup_engine_on_until_s;
  d.held_bmep_bar = state.time_since_start_s < h.warmup_load_until_s ? h.warmup_load_bmep_bar : h.engine_load_bmep_bar;
  if (d.speed_mps >= kStandstillSpeed_mps && (!(d.wheel_w < 0.0) || engine_side || d.warming))
    d.cold = cold_friction_multiplier(p.willans, state.coolant_c, effects.cold_start_factor, state.start_coolant_c);
  d.electric_allowed =
      !engine_side && !d.warming && !(state.hybrid_engine_on && state.hybrid_engine_on_s < h.min_engine_on_s);
  if (parallel) {
    const double rpm_per_mps_per_ratio = p.drivetrain.final_drive_ratio * kRpmPerRadps / p.dynamic_radius_m;
    d.gear = choose_gear(p.gearbox, p.engine, rpm_per_mps_per_ratio, state.gear, d.speed_mps, input.accel_mps2,
                         std::max(0.0, d.wheel_w) / 1000.0, dt_s);
  }
  d.speeds.wheel_radps = d.wheel_radps;
  d.speeds.gearbox_output_radps = d.wheel_radps * p.drivetrain.final_drive_ratio;
  d.speeds.gearbox_input_radps = rpm_to_radps(d.gear.gearbox_speed_rpm);
  d.open_circuit_v = open_circuit_voltage_v(h.battery, state.soc);
  d.max_discharge_w = max_terminal_discharge_at_ocv_w(h.battery, state.soc, d.open_circuit_v, dt_s);
  d.max_charge_w = max_terminal_charge_at_ocv_w(h.battery, state.soc, d.open_circuit_v, dt_s);
  d.engine_limit_rpm = engine_speed_limit_rpm(p.engine);
  if (parallel && d.speed_mps >= kStandstillSpeed_mps) {
    d.output_nm = final_drive_input_nm(p.drivetrain, d.wheel_torque_nm);
    d.input_nm = gearbox_input_nm(p, d, d.output_nm);
    d.coupling = couple_engine(p.drivetrain, d.gear.gearbox_speed_rpm, d.input_nm, d.speed_mps, p.engine.idle_speed_rpm,
                               p.engine.max_torque_nm, d.gear.gear);
    coupled_engine(p, d);
  }
  if (!parallel) split_speed_bounds(p, d);
  return d;
}

// The chosen candidate as the step's flows.
HybridFlow flows_of(const VehicleParams& p, const Demand& d, const Candidate& c, bool started) {
  HybridFlow f;
  f.fuel_w = fuel_power_w(p, c.fuel_gps) + (started ? fuel_power_w(p, p.hybrid.engine_start_fuel_g) / d.dt_s : 0.0);
  f.engine_brake_w = c.engine_brake_w;
  f.engine_auxiliary_w = c.engine_auxiliary_w;
  f.engine_loss_w = f.fuel_w - f.engine_brake_w;
  f.wheel_w = d.wheel_w;
  f.friction_brake_w = c.friction_brake_w;
  f.machine_shaft_w = c.motor_shaft_w + c.generator_shaft_w;
  f.machine_loss_w = c.machine_loss_w;
  f.inverter_loss_w = c.inverter_loss_w;
  f.auxiliary_w = d.low_voltage_w + d.high_voltage_w;
  f.dcdc_loss_w = d.auxiliary_dc_w - f.auxiliary_w;
  f.unmet_w = c.unmet_w;
  f.transmission_loss_w =
      (f.engine_brake_w - f.engine_auxiliary_w + f.unmet_w) + f.machine_shaft_w - f.wheel_w - f.friction_brake_w;
  f.battery = c.battery;
  f.engine_on = c.engine_on;
  f.engine_started = started;
  f.engine_speed_rpm = c.engine_on ? c.engine_speed_rpm : 0.0;
  f.motor_speed_rpm = c.motor_radps * kRpmPerRadps;
  f.motor_shaft_w = c.motor_shaft_w;
  f.gear = d.gear.gear;
  return f;
}

void write_outputs(const VehicleParams& p, const VehicleState& state, const HybridFlow& f, StepOutput& out) {
  out.fuel_gps = f.fuel_w / p.fuel_constants.lower_heating_value_kj_per_kg;
  out.co2_gps = out.fuel_gps * p.fuel_constants.co2_g_per_fuel_g;
  out.engine_speed_rpm = f.engine_speed_rpm;
  out.engine_power_kw = f.engine_on ? f.engine_brake_w / 1000.0 : 0.0;
  out.wheel_power_kw = f.wheel_w / 1000.0;
  out.gear = f.gear;
  out.engine_on = f.engine_on;
  out.fuel_cut = f.engine_on && out.fuel_gps <= 0.0;
  out.power_limited = f.unmet_w > 0.0;
  out.battery_kw = f.battery.chemical_w / 1000.0;
  out.battery_terminal_kw = f.battery.terminal_w / 1000.0;
  // A plug-in's electricity comes from the wall; a hybrid's only from its fuel (its CO2 carries it).
  out.wall_kw = p.hybrid.plug_in
                    ? out.battery_kw * wall_energy_per_cell_energy(p.hybrid.charger, p.hybrid.battery, state.soc)
                    : 0.0;
  out.motor_kw = f.motor_shaft_w / 1000.0;
  out.motor_speed_rpm = f.motor_speed_rpm;
}

}  // namespace

HybridFlow hybrid_step(const VehicleParams& params, VehicleState& state, const StepInput& input, double dt_s,
                       StepOutput& out) {
  const HybridParams& h = params.hybrid;
  const AcLoad& ac = update_ambient_caches(params, state, input);
  const Demand d = step_demand(params, state, input, ac, dt_s);
  // Initialised from the chosen branch's result, not assigned over a default: one candidate fewer zeroed and copied.
  const Candidate c = d.speed_mps < kStandstillSpeed_mps ? standing(h, d)
                      : d.wheel_w < 0.0                  ? braking(params, d)
                                                         : choose_driving(params, d);
  const bool started = c.engine_on && !d.engine_was_on && c.fuel_gps > 0.0;
  const HybridFlow flow = flows_of(params, d, c, started);
  write_outputs(params, state, flow, out);
  state.soc = next_battery_soc(h.battery, state.soc, flow.battery.chemical_w, dt_s);
  state.hybrid_engine_on_s = c.engine_on ? (d.engine_was_on ? state.hybrid_engine_on_s + dt_s : dt_s) : 0.0;
  state.hybrid_engine_on = c.engine_on;
  state.overrun_s = 0.0;
  state.coolant_c = next_coolant_c(params.thermal, state.coolant_c, flow.fuel_w, input.ambient_c, d.speed_mps, dt_s);
  state.time_since_start_s += dt_s;
  out.coolant_c = state.coolant_c;
  out.soc = state.soc;
  return flow;
}

}  // namespace lab2road
