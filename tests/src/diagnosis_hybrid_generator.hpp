// Test data for `lab2road diagnose` on a hybrid (issue 16): a car whose energy is this file's own
// formulation, NOT lab2road's hybrid model (no hybrid_step, ecms, power_split, motor_position, battery
// or electric_machine code of src/ is used). Its engine is the combustion generator's (indicated
// efficiency + friction + pumping, its cold friction and coolant, diagnosis_generator.hpp); its
// electric half and its energy management are this file's own: a rule-based controller (electric
// below a speed and a power, the engine on above them, its load shifted to charge toward a target
// charge), not an equivalent-consumption minimisation. Only the public spec (masses, road loads,
// engine, ratios, the battery's capacity and voltage, the motor's power) is shared with the model.
// What the instruments record: the CO2 (lagged, noisy), the coolant, the engine speed and the drive
// battery's voltage and current at its terminals. Hidden effects are switched on in the road trips only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "diagnosis_generator.hpp"
#include "io/bags_csv.hpp"

namespace lab2road::test::truth {

// The strengths hidden in the hybrid cases (catalogue units): the electric generator's that act on a
// hybrid's model (payload_mass, auxiliary_load_constant: the consumers on the DC/DC) and cold_start.
inline const std::map<std::string, double>& hybrid_hidden_strengths() {
  static const std::map<std::string, double> strengths = {
      {"payload_mass", 250.0},
      {"auxiliary_load_constant", 1.0},
      {"cold_start", 1.0},
  };
  return strengths;
}

struct TrueHybridCar {
  TrueCar car;  // engine, thermal, gear strategy (parallel only), public spec, tyre
  bool power_split = true;
  // The drive battery: OCV linear in the charge, a resistance; its power limits.
  double capacity_kwh = 1.3, ocv_empty_v = 190, ocv_full_v = 225, resistance_ohm = 0.30;
  double max_discharge_kw = 25, max_charge_kw = 22;
  double start_soc = 0.55, target_soc = 0.55, low_soc = 0.40, high_soc = 0.75;
  // The traction motor and inverter: loss = idle + copper·(T/T_peak)² + iron·(ω/ω_base)^1.6 (W). The
  // copper loss at peak torque is a share of the rated power (a drive carries its rated current there,
  // so its I²R grows with the machine: the electric generator's 8 %), set with the rating
  // (size_the_motor_losses()).
  double motor_kw = 53, motor_peak_nm = 163, motor_base_rpm = 3100, motor_ratio = 1.0;  // over its shaft
  double motor_copper_loss_share = 0.08;
  double motor_idle_loss_w = 120, motor_copper_loss_w = 0, motor_iron_loss_w = 500;
  // Power split: the share of the engine's power through the generator and back (more at low speed),
  // that path's efficiency, the planetary's and final drive's mechanical efficiency.
  double split_electric_share_low = 0.45, split_electric_share_high = 0.15, split_share_speed_kmh = 100;
  double electric_path_efficiency = 0.86, mechanical_efficiency = 0.965;
  // The energy management: electric below ev_max_kmh and ev_max_kw at the wheels (with the charge
  // above low_soc); the engine on from there, its load shifted by charge_kw_per_soc·(target − SOC);
  // once on, it runs at least min_on_s; each start costs start_fuel_g. A cold engine (below
  // warmup_below_c) stays on while driving, for its catalyst and the cabin's heat.
  double ev_max_kmh = 55, ev_max_kw = 9, engine_off_kw = 5, charge_kw_per_soc = 60, min_on_s = 6;
  double start_fuel_g = 0.35, warmup_below_c = 35;
  // Power split: its engine's own operating line, n = idle + (rated − idle)·(P/P_rated)^0.7.
  double line_exponent = 0.7;
  // Recuperation blended in from regen_zero_kmh to regen_full_kmh, up to the motor's power.
  double regen_zero_kmh = 4, regen_full_kmh = 12;
  // The 12 V side through the DC/DC; the A/C compressor is not modelled (the trips need none).
  double low_voltage_w = 350, dcdc_efficiency = 0.92;
};

// The noiseless truth per sample: CO2, the battery's terminal power (W, positive discharging), current
// and voltage, the engine's speed and power, the coolant, the state of charge.
struct TrueHybridSignals {
  std::vector<double> co2_gps, terminal_w, current_a, voltage_v, engine_speed_rpm, engine_kw, coolant_c, soc;
  std::vector<double> fuel_gps;
};

namespace detail {

// The combustion generator's engine at a speed and brake power (kW, beyond friction), coolant-cold
// friction × (1 + cold_start): fuel power (kW).
inline double true_engine_fuel_kw(const TrueEngine& e, double rpm, double brake_kw, double full_kw, double coldness,
                                  double cold_factor) {
  const double krpm = rpm / 1000.0;
  const double fmep_bar =
      (e.fmep_c0_bar + e.fmep_c1_bar * krpm + e.fmep_c2_bar * krpm * krpm) * (1.0 + e.k_cold * coldness * cold_factor);
  const double load = std::clamp(brake_kw / full_kw, 0.0, 1.0);
  const double pmep_bar = e.pmep_throttle_bar * (1.0 - load) + e.pmep_flow_bar_per_krpm * krpm;
  double eta_i =
      e.eta_i_max * (1.0 - 0.08 * (1.0 - load) * (1.0 - load) - 0.05 * std::pow((rpm - e.best_rpm) / e.rated_rpm, 2));
  if (e.enrich_at_full_load && load > 0.85) eta_i *= 1.0 - 0.5 * (load - 0.85);
  return (std::max(0.0, brake_kw) + mep_kw(e, fmep_bar, rpm) + mep_kw(e, pmep_bar, rpm)) / eta_i;
}

// Motor + inverter DC power (W) for a shaft power at a motor speed (rad/s): losses added driving,
// taken off the recuperated power generating.
inline double true_hybrid_motor_dc_w(const TrueHybridCar& h, double shaft_w, double motor_radps) {
  const double torque_nm = motor_radps > 1.0 ? shaft_w / motor_radps : 0.0;
  const double base_radps = rad_s(h.motor_base_rpm);
  const double loss_w = h.motor_idle_loss_w + h.motor_copper_loss_w * std::pow(torque_nm / h.motor_peak_nm, 2) +
                        h.motor_iron_loss_w * std::pow(motor_radps / base_radps, 1.6);
  return shaft_w + loss_w;
}

inline void check_hybrid_effect(const HiddenEffect& effect) {
  for (const char* id :
       {"none", "payload_mass", "rolling_resistance", "aero_drag", "auxiliary_load_constant", "cold_start"}) {
    if (effect.id == id) return;
  }
  throw std::invalid_argument("unknown hidden effect for a hybrid '" + effect.id + "'");
}

// What one sample asks of the powertrain, before the energy management splits it.
struct HybridDemand {
  double v_kmh = 0, v_mps = 0, wheel_w = 0, wheel_torque_nm = 0, aux_dc_w = 0;
};

// The engine and motor of one sample: the engine's speed and brake power (0 off), the motor's shaft
// power and speed.
struct HybridSplit {
  double engine_rpm = 0, engine_kw = 0, full_kw = 1, motor_shaft_w = 0, motor_radps = 0, generator_dc_w = 0;
};

// Power split: the engine on its line at the power asked, a share of it through the generator; the
// motor on the ring makes up the wheels' rest.
inline HybridSplit power_split_point(const TrueHybridCar& h, const HybridDemand& d, double engine_kw) {
  const TrueEngine& e = h.car.engine;
  HybridSplit s;
  const double ring_w = d.wheel_w >= 0 ? d.wheel_w / h.mechanical_efficiency : d.wheel_w * h.mechanical_efficiency;
  s.motor_radps = d.v_mps / h.car.tyre_radius_m * h.car.spec.transmission.final_drive.value() * h.motor_ratio;
  if (engine_kw > 0) {
    const double share = std::pow(std::clamp(engine_kw / e.rated_power_kw, 0.0, 1.0), h.line_exponent);
    s.engine_rpm = e.idle_rpm + (e.rated_rpm - e.idle_rpm) * share;
    s.full_kw = full_load_kw(e, s.engine_rpm);
    s.engine_kw = std::min(engine_kw, s.full_kw);
    const double electric_share =
        h.split_electric_share_low + (h.split_electric_share_high - h.split_electric_share_low) *
                                         std::clamp(d.v_kmh / h.split_share_speed_kmh, 0.0, 1.0);
    const double through_generator_w = 1000.0 * s.engine_kw * (d.v_kmh > 1.0 ? electric_share : 1.0);
    s.generator_dc_w = through_generator_w * h.electric_path_efficiency;
    s.motor_shaft_w = ring_w - (1000.0 * s.engine_kw - through_generator_w);
  } else {
    s.motor_shaft_w = ring_w;
  }
  return s;
}

// Parallel P2: the engine on the gearbox's input in the car's gear (its clutch slipping at launch),
// the motor on the same shaft; off, the clutch open and the motor alone in that gear.
inline HybridSplit parallel_point(const TrueHybridCar& h, const HybridDemand& d, int gear, double engine_kw) {
  HybridSplit s;
  const int g = std::max(1, gear);
  const double ratio =
      h.car.spec.transmission.ratios[static_cast<std::size_t>(g - 1)] * h.car.spec.transmission.final_drive.value();
  const double input_radps = d.v_mps / h.car.tyre_radius_m * ratio;
  const double input_w = d.wheel_w >= 0 ? d.wheel_w / h.car.gears.efficiency : d.wheel_w * h.car.gears.efficiency;
  s.motor_radps = input_radps * h.motor_ratio;
  if (engine_kw > 0) {
    const OperatingPoint op = operating_point(h.car, g, d.v_mps, d.wheel_torque_nm, 0.0);
    s.engine_rpm = op.rpm;
    s.full_kw = op.full_kw;
    s.engine_kw = std::min(engine_kw, s.full_kw);
    s.motor_shaft_w = input_w - 1000.0 * s.engine_kw;
  } else {
    s.motor_shaft_w = input_w;
  }
  return s;
}

// The rule-based energy management's engine power (kW, 0 off) for a demand at a charge; `on` the
// engine's state, updated with its hysteresis.
inline double true_engine_request_kw(const TrueHybridCar& h, const HybridDemand& d, double soc, double coolant_c,
                                     double on_s, bool& on) {
  const double drive_kw = std::max(0.0, d.wheel_w) / 1000.0;
  if (d.v_kmh < 0.5 || d.wheel_w < 0) {
    // Standing or braking: the engine stops once its minimum run is over (a cold one at standstill too).
    if (!(on && on_s < h.min_on_s && d.v_kmh >= 0.5)) on = false;
  } else {
    const bool must =
        d.v_kmh > h.ev_max_kmh || drive_kw > h.ev_max_kw || soc < h.low_soc || coolant_c < h.warmup_below_c;
    const bool may_stop = drive_kw < h.engine_off_kw && d.v_kmh <= h.ev_max_kmh && soc > h.low_soc + 0.03 &&
                          coolant_c >= h.warmup_below_c && on_s >= h.min_on_s;
    if (must) on = true;
    if (on && may_stop) on = false;
  }
  if (!on) return 0.0;
  const double charge_kw = h.charge_kw_per_soc * (h.target_soc - soc);
  return std::max(2.0, drive_kw / h.mechanical_efficiency + d.aux_dc_w / 1000.0 + charge_kw);
}

// The coolant after a step: the combustion generator's lumped balance (drive()), the heater drawing on it.
inline double next_true_coolant_c(const TrueThermal& th, double coolant_c, double fuel_kw, double ambient_c,
                                  double v_kmh, double heating, double dt_s) {
  const double opening =
      std::clamp((coolant_c - th.thermostat_open_c) / (th.thermostat_full_c - th.thermostat_open_c), 0.0, 1.0);
  const double ua_w_per_k =
      th.ua_base_w_per_k + th.ua_per_kmh_w_per_k * v_kmh + opening * th.ua_radiator_w_per_k * (0.3 + v_kmh / 80.0);
  const double heater_w = std::min(heating * th.heater_max_w, th.heater_effectiveness * th.heater_air_flow_kg_per_s *
                                                                  1005.0 * std::max(0.0, coolant_c - ambient_c));
  return (th.heat_capacity_j_per_k * coolant_c +
          dt_s * (th.heat_share * fuel_kw * 1000.0 - heater_w + ua_w_per_k * ambient_c)) /
         (th.heat_capacity_j_per_k + dt_s * ua_w_per_k);
}

// The wheels' demand at sample k (the combustion generator's road load: coast-down form, cold tyres,
// inertia with the rotating parts, grade, the air's density), and the consumers on the DC/DC.
inline HybridDemand true_hybrid_demand(const TrueHybridCar& h, const Trip& route, std::size_t k, double mass_kg,
                                       double f0_n, double f2, double consumers_w) {
  const TrueCar& car = h.car;
  const RoadLoadSpec& rl = car.spec.vehicle.road_load.value();
  const std::size_t n = route.size(), lo = k == 0 ? 0 : k - 1, hi = std::min(n - 1, k + 1);
  const double accel = (route.speed_kmh[hi] - route.speed_kmh[lo]) / 3.6 / (route.time_s[hi] - route.time_s[lo]);
  HybridDemand d;
  d.v_kmh = route.speed_kmh[k], d.v_mps = d.v_kmh / 3.6;
  const double ambient_c = route.ambient_temp_c[k], phi = std::atan(route.grade_pct[k] / 100.0);
  const double rho_ratio = air_density_kg_per_m3(route.altitude_m[k], ambient_c) / kRho0_kg_per_m3;
  const double tyre_cold = 1.0 + car.tyre_rr_per_k * std::max(0.0, 20.0 - ambient_c);
  double force_n = f0_n * tyre_cold * std::cos(phi) + rl.f1_n_per_kmh * d.v_kmh + f2 * d.v_kmh * d.v_kmh * rho_ratio +
                   mass_kg * accel * (1.0 + car.rotating_mass_share) + mass_kg * kGravity_mps2 * std::sin(phi);
  if (d.v_kmh < 0.5 && accel <= 0) force_n = 0;
  d.wheel_w = force_n * d.v_mps;
  d.wheel_torque_nm = force_n * car.tyre_radius_m;
  d.aux_dc_w = consumers_w / h.dcdc_efficiency;
  return d;
}

// The battery's terminal power (W) for a split: the motor's DC side less the generator's, the
// consumers; braking with the engine off, recuperation blended in above walking pace up to the motor's
// power (the friction brakes take the rest); within the battery's limits (little charge when full).
inline double true_terminal_w(const TrueHybridCar& h, const HybridDemand& d, HybridSplit s, double soc) {
  if (s.motor_shaft_w < 0 && s.engine_kw <= 0) {
    const double blend = std::clamp((d.v_kmh - h.regen_zero_kmh) / (h.regen_full_kmh - h.regen_zero_kmh), 0.0, 1.0);
    s.motor_shaft_w *= blend;
  }
  s.motor_shaft_w = std::clamp(s.motor_shaft_w, -1000.0 * h.motor_kw, 1000.0 * h.motor_kw);
  const double motor_dc_w = s.motor_shaft_w != 0 ? true_hybrid_motor_dc_w(h, s.motor_shaft_w, s.motor_radps) : 0.0;
  return std::clamp(motor_dc_w - s.generator_dc_w + d.aux_dc_w,
                    -1000.0 * h.max_charge_kw * (soc < h.high_soc ? 1.0 : 0.1), 1000.0 * h.max_discharge_kw);
}

}  // namespace detail

// Drives a route and returns the truth per sample. The heater is in use (the combustion generator's:
// from the coolant below 16 °C, its blower on the 12 V side).
inline TrueHybridSignals drive_hybrid(const TrueHybridCar& h, const Trip& route, const HiddenEffect& effect) {
  using namespace detail;
  check_hybrid_effect(effect);
  const TrueCar& car = h.car;
  const TrueEngine& e = car.engine;
  const TrueThermal& th = car.thermal;
  const auto [mass_kg, f0_n, f2] = loaded_road(car.spec, effect);
  const double cold_factor = 1.0 + effect_strength(effect, "cold_start");
  const double extra_w = 1000.0 * effect_strength(effect, "auxiliary_load_constant");
  const std::size_t n = route.size();
  TrueHybridSignals out;
  double soc = h.start_soc, coolant_c = route.start_coolant_c.value_or(route.ambient_temp_c.front());
  const double winter_oil = 1.0 + e.k_winter_per_k * std::max(0.0, 20.0 - coolant_c);
  bool on = false;
  double on_s = 0.0;
  int gear = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dt_s = k + 1 < n ? route.time_s[k + 1] - route.time_s[k] : route.time_s[k] - route.time_s[k - 1];
    const double ambient_c = route.ambient_temp_c[k];
    const double heating =
        std::clamp((th.heater_off_above_c - ambient_c) / (th.heater_off_above_c - th.heater_full_below_c), 0.0, 1.0);
    const HybridDemand d =
        true_hybrid_demand(h, route, k, mass_kg, f0_n, f2, h.low_voltage_w + extra_w + heating * th.heater_blower_w);

    const bool was_on = on;
    const double request_kw = true_engine_request_kw(h, d, soc, coolant_c, on_s, on);
    if (!h.power_split) gear = choose_gear(car, gear, d.v_kmh, d.wheel_torque_nm, 0.0);
    const HybridSplit s = h.power_split ? power_split_point(h, d, request_kw) : parallel_point(h, d, gear, request_kw);
    const double terminal_w = true_terminal_w(h, d, s, soc);
    const double coldness = std::max(0.0, (e.warm_c - coolant_c) / (e.warm_c - 20.0)) * winter_oil;
    double fuel_kw =
        s.engine_kw > 0 ? true_engine_fuel_kw(e, s.engine_rpm, s.engine_kw, s.full_kw, coldness, cold_factor) : 0.0;
    if (on && !was_on) fuel_kw += h.start_fuel_g * kLhv_mj_per_kg / dt_s;
    on_s = on ? (was_on ? on_s + dt_s : dt_s) : 0.0;

    const double ocv_v = h.ocv_empty_v + (h.ocv_full_v - h.ocv_empty_v) * soc;
    const double r = h.resistance_ohm;
    const double current_a = (ocv_v - std::sqrt(std::max(0.0, ocv_v * ocv_v - 4.0 * r * terminal_w))) / (2.0 * r);
    const double fuel_gps = fuel_kw / kLhv_mj_per_kg;
    out.co2_gps.push_back(fuel_gps * e.co2_per_fuel);
    out.fuel_gps.push_back(fuel_gps);
    out.terminal_w.push_back(terminal_w);
    out.current_a.push_back(current_a);
    out.voltage_v.push_back(ocv_v - current_a * r);
    out.engine_speed_rpm.push_back(s.engine_kw > 0 ? s.engine_rpm : 0.0);
    out.engine_kw.push_back(s.engine_kw);
    out.coolant_c.push_back(coolant_c);
    out.soc.push_back(soc);
    soc -= (terminal_w + current_a * current_a * r) * dt_s / (3.6e6 * h.capacity_kwh);

    coolant_c = next_true_coolant_c(th, coolant_c, fuel_kw, ambient_c, d.v_kmh, heating, dt_s);
  }
  return out;
}

// The instruments: the combustion generator's CO2, engine speed and coolant (measure()), and the
// drive battery's voltage ±0.3 V and current 1 % + 0.3 A, as the electric generator's.
inline Trip measure_hybrid(const Trip& route, const TrueHybridSignals& truth, std::mt19937& rng) {
  TrueSignals engine;
  engine.co2_gps = truth.co2_gps;
  engine.engine_speed_rpm = truth.engine_speed_rpm;
  engine.coolant_c = truth.coolant_c;
  Trip trip = measure(route, engine, rng);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t n = trip.size();
  trip.drive_battery_voltage_v.resize(n);
  trip.drive_battery_current_a.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double dv = normal(rng), relative = normal(rng), absolute = normal(rng);
    trip.drive_battery_voltage_v[k] = truth.voltage_v[k] + 0.3 * dv;
    trip.drive_battery_current_a[k] = truth.current_a[k] * (1.0 + 0.01 * relative) + 0.3 * absolute;
  }
  return trip;
}

// ---------------------------------------------------------------------------------------------------------
// The cars: a Prius-like power split and a P2 parallel with a six-speed dual-clutch gearbox. The public
// spec is what the model gets; the engine's and the electric half's other numbers are this file's own.

namespace detail {

// The spec states the car's 12 V consumers, as a user with its data sheet or a measured idle current
// gives them: without it the model takes the generic hybrid's (generic_hybrid.cpp: 600 W, an average
// of the EPA list's cars that drive electrically), another car than the one this file drives, and
// the diagnosis would be asked about a difference the spec, not the road, makes.
inline void state_the_low_voltage_load(TrueHybridCar& h) { h.car.spec.vehicle.electric_load_w = h.low_voltage_w; }

// The motor's copper loss at peak torque from its rating; its torque-free losses (idle, iron) times
// `torque_free_factor`, chosen per car so that its lab test's charge-corrected CO2 stays where the
// fixed 3500 W copper loss had it (build/hybrid_base_terms --lab 0.08).
inline void size_the_motor_losses(TrueHybridCar& h, double torque_free_factor) {
  h.motor_copper_loss_w = h.motor_copper_loss_share * 1000.0 * h.motor_kw;
  h.motor_idle_loss_w *= torque_free_factor, h.motor_iron_loss_w *= torque_free_factor;
}

}  // namespace detail

// A Toyota Prius (2022): 1.8 L Atkinson 72 kW, MG2 53 kW, 1.3 kWh NiMH at 201.6 V, final drive 3.27;
// 1474 kg equivalent test weight, 195/65 R15.
inline TrueHybridCar prius_like() {
  TrueHybridCar h;
  TrueCar& car = h.car;
  car.name = "prius_like";
  VehicleSpec& s = car.spec;
  s.id = "truth_prius_like";
  s.powertrain = Powertrain::hybrid;
  s.fuel = FuelType::gasoline;
  s.engine.capacity_cc = 1798, s.engine.rated_power_kw = 72, s.engine.rated_speed_rpm = 5200;
  s.engine.peak_torque_nm = 142, s.engine.idle_speed_rpm = 1000, s.engine.stroke_mm = 88.3;
  s.engine.cylinders = 4, s.engine.turbo = false;
  s.transmission.type = TransmissionType::cvt;
  s.transmission.final_drive = 3.267;
  s.transmission.torque_converter = false;
  s.vehicle.mass_kg = 1380;
  s.vehicle.test_mass_kg = 1474;
  s.vehicle.road_load = RoadLoadSpec{82, 0.45, 0.0215};
  s.battery.capacity_kwh = h.capacity_kwh;
  s.battery.voltage_v = 201.6;
  s.motor.rated_power_kw = h.motor_kw;
  s.hybrid.architecture = HybridArchitecture::power_split;
  detail::take_public_data(car, 195, 65, 15);
  detail::state_the_low_voltage_load(h);
  TrueEngine& e = car.engine;  // Atkinson: late intake closing, little throttling, a high efficiency
  e.torque_knee_rpm = 3600, e.idle_torque_fraction = 0.75, e.eta_i_max = 0.43, e.best_rpm = 2000;
  e.pmep_throttle_bar = 0.22, e.fmep_c0_bar = 0.65;
  h.motor_ratio = 2.636;  // MG2's reduction over the ring
  detail::size_the_motor_losses(h, 0.986);
  return h;
}

// A P2 parallel hybrid (Hyundai Ioniq-like, 2022): 1.6 L 77 kW, a 32 kW motor between clutch and a
// six-speed dual-clutch box, 1.56 kWh lithium-ion at 240 V; 1475 kg, 225/45 R17.
inline TrueHybridCar p2_like() {
  TrueHybridCar h;
  h.power_split = false;
  TrueCar& car = h.car;
  car.name = "p2_like";
  VehicleSpec& s = car.spec;
  s.id = "truth_p2_like";
  s.powertrain = Powertrain::hybrid;
  s.fuel = FuelType::gasoline;
  s.engine.capacity_cc = 1580, s.engine.rated_power_kw = 77, s.engine.rated_speed_rpm = 5700;
  s.engine.peak_torque_nm = 147, s.engine.idle_speed_rpm = 800, s.engine.stroke_mm = 97.0;
  s.engine.cylinders = 4, s.engine.turbo = false;
  s.transmission = {TransmissionType::dct, 6, {3.867, 2.217, 1.371, 0.930, 0.956, 0.767}, 3.65, false};
  s.vehicle.mass_kg = 1380;
  s.vehicle.test_mass_kg = 1475;
  s.vehicle.road_load = RoadLoadSpec{95, 0.40, 0.0235};
  h.capacity_kwh = 1.56, h.ocv_empty_v = 225, h.ocv_full_v = 255, h.resistance_ohm = 0.25;
  h.max_discharge_kw = 32, h.max_charge_kw = 30;
  h.motor_kw = 32, h.motor_peak_nm = 170, h.motor_base_rpm = 1800;
  h.ev_max_kmh = 45, h.ev_max_kw = 7;
  s.battery.capacity_kwh = h.capacity_kwh;
  s.battery.voltage_v = 240;
  s.motor.rated_power_kw = h.motor_kw;
  s.hybrid.architecture = HybridArchitecture::parallel;
  s.hybrid.motor_position = MotorPosition::p2;
  detail::take_public_data(car, 225, 45, 17);
  detail::state_the_low_voltage_load(h);
  TrueEngine& e = car.engine;  // Hyundai's Kappa 1.6 GDi, an Atkinson engine built for the hybrid
  e.torque_knee_rpm = 4000, e.idle_torque_fraction = 0.75, e.eta_i_max = 0.41, e.best_rpm = 2000;
  e.pmep_throttle_bar = 0.30;
  car.gears.up_rpm = 2000, car.gears.down_rpm = 1150, car.gears.first_gear_below_kmh = 10;
  car.gears.efficiency = 0.95;
  detail::size_the_motor_losses(h, 1.063);
  return h;
}

inline TrueHybridCar hybrid_car_named(const std::string& name) {
  if (name == "prius_like") return prius_like();
  if (name == "p2_like") return p2_like();
  throw std::invalid_argument("unknown generator hybrid '" + name + "': prius_like or p2_like");
}

// The hybrid's road trips: the combustion cars' five (road_plans: 8 to 36 °C, the mountain, cold
// starts at 8 and 26 °C, city to motorway).
inline std::vector<RoutePlan> hybrid_plans() { return road_plans(); }

inline std::vector<Trip> hybrid_road_trips(const TrueHybridCar& h, const HiddenEffect& effect, std::uint32_t seed) {
  return detail::measured_routes(h.car.name, hybrid_plans(), seed, [&](const Trip& route, std::mt19937& rng) {
    return measure_hybrid(route, drive_hybrid(h, route, effect), rng);
  });
}

// The lab: the combustion cars' two WLTCs at 23 °C (a cold start, then hot), and its bags: the
// measured CO2 per WLTC phase (low, medium, high, extra high of each), what a hybrid's Willans line is
// calibrated on.
inline Trip hybrid_lab_test(const TrueHybridCar& h, std::uint32_t seed) {
  return detail::measured_lab_test(h.car.name, seed, [&](const Trip& route, std::mt19937& rng) {
    return measure_hybrid(route, drive_hybrid(h, route, HiddenEffect{}), rng);
  });
}

inline std::vector<Bag> hybrid_lab_bags(const Trip& lab) {
  constexpr double kPhaseEnd_s[] = {0, 589, 1022, 1477, 1800};
  const double second_s = lab.time_s.back() / 2.0 + 0.5;  // the second WLTC's start (1801 s)
  std::vector<Bag> bags;
  for (int repeat = 0; repeat < 2; ++repeat) {
    for (std::size_t phase = 0; phase < 4; ++phase) {
      const double from_s = kPhaseEnd_s[phase] + repeat * second_s, to_s = kPhaseEnd_s[phase + 1] + repeat * second_s;
      double g = 0.0, km = 0.0;
      for (std::size_t k = 0; k < lab.size(); ++k) {
        if (lab.time_s[k] < from_s || lab.time_s[k] >= to_s) continue;
        g += lab.co2_gps[k];  // 1-s samples
        km += lab.speed_kmh[k] / 3600.0;
      }
      bags.push_back(
          {"wltc" + std::to_string(repeat + 1) + "_phase" + std::to_string(phase + 1), from_s, to_s, g / km});
    }
  }
  return bags;
}

}  // namespace lab2road::test::truth
