// Test data for `lab2road diagnose`: cars whose behaviour is an independent formulation, NOT lab2road's
// model code (no engine/gearbox/thermal/road-load headers of src/ are used). Only the public spec (ratios,
// final drive, road loads, masses) is shared with the model; engine, gear strategy, thermal behaviour and
// auxiliaries are this file's own, so a diagnosis tested on these trips meets a model error as on real data.
// Hidden effects are switched on in road_trips only; their semantics below define the truth strength.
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

#include "io/cycles.hpp"
#include "trip.hpp"
#include "vehicle_spec.hpp"

namespace lab2road::test::truth {

// Catalogue ids: payload_mass (kg), rolling_resistance (-), aero_drag (-), auxiliary_load_ambient (kW/K),
// auxiliary_load_constant (kW), altitude_engine (1/km), cold_start (-), high_load (-), none.
struct HiddenEffect {
  std::string id = "none";
  double strength = 0.0;
};

// The strengths the diagnosis tests and measurements hide, one per catalogue effect (its units), each
// clearly above the noise; and the seeds of their lab test and road trips.
inline const std::map<std::string, double>& hidden_strengths() {
  static const std::map<std::string, double> strengths = {
      {"payload_mass", 250.0},
      {"rolling_resistance", 0.3},
      {"aero_drag", 0.3},
      {"auxiliary_load_ambient", 0.12},
      {"auxiliary_load_constant", 1.0},
      {"altitude_engine", 0.08},
      {"cold_start", 1.0},
  };
  return strengths;
}
inline constexpr std::uint32_t kLabSeed = 1, kRoadSeed = 7;

// high_load (-): the car burns more near full load than its lab test showed (knock-limited timing,
// richer protection, slower boost): fuel *= 1 + strength·(kHighLoadExtra·r²·(1 + lugging) + step), r the load
// above kHighLoadFrom as a share of the rest, lugging the share of the speed range below 40 % of it. Not in
// hidden_strengths: its truth is this generator's own shape, so a fitted strength on the model's shape is not
// comparable to it; the tests hold that it is named and the gap shrinks (diagnosis_test.cpp, HighLoadHiddenEffectTest).
inline constexpr double kHighLoadHiddenStrength = 2.0;
inline constexpr double kHighLoadExtra = 0.5;  // fraction of the fuel at full load, high speed, strength 1
inline constexpr double kHighLoadFrom = 0.5;   // load (fraction of full load) where the extra begins
// And on a step up in load beyond what the boost has built (its lag kBoostLag_s): kHighLoadStepExtra·the step
// above kHighLoadStepFrom, as a share of the rest, per unit of strength.
inline constexpr double kHighLoadStepExtra = 0.2, kHighLoadStepFrom = 0.3, kBoostLag_s = 2.0;

// The car's own engine: indicated efficiency + friction + pumping (Heywood-style mean effective pressures).
// The first line is the public data (copied from the spec); the rest is this generator's own.
struct TrueEngine {
  double displacement_l = 0, idle_rpm = 0, rated_rpm = 0, rated_power_kw = 0, peak_torque_nm = 0;
  double torque_knee_rpm = 1500;       // full-load torque reaches its peak here
  double idle_torque_fraction = 0.45;  // full-load torque at idle / peak (turbo lag; higher for NA)
  double eta_i_max = 0.39;             // indicated efficiency at the best point (fraction)
  double best_rpm = 2200;              // speed of the best indicated efficiency
  double fmep_c0_bar = 0.75, fmep_c1_bar = 0.14, fmep_c2_bar = 0.04;  // FMEP = c0 + c1·(n/1000) + c2·(n/1000)²
  double pmep_throttle_bar = 0.40;  // pumping at zero load from throttling (≈0 for a diesel)
  double pmep_flow_bar_per_krpm = 0.05;
  bool enrich_at_full_load = true;  // gasoline: component protection richens above ~85 % load
  double k_cold = 1.4;              // friction raise at 20 °C coolant (fraction): oil ~5x as viscous as at 90 °C
  double warm_c = 90.0;             // no friction raise from here on
  // Winter: a start below 20 °C has thicker oil all through its warm-up: the cold raise × (1 + this·K).
  double k_winter_per_k = 0.025;
  double co2_per_fuel = 3.17;  // kg CO2 / kg fuel
};

// Shift rule on engine speed: upshift above up + up_load·L, downshift below down + down_load·L (L = load).
struct TrueGearStrategy {
  double up_rpm = 2300, up_load_rpm = 0, down_rpm = 1200, down_load_rpm = 0;
  double first_gear_below_kmh = 15;
  bool torque_converter = false;
  int lockup_min_gear = 3;                              // the converter is bridged from this gear on
  double slip0_rpm = 60, slip_per_sqrt_load_rpm = 500;  // unlocked: slip grows with √(torque/peak)
  double creep_nm_per_krpm2 = 10;                       // converter drag at standstill in D: T = c·(n/1000)²
  double efficiency = 0.94;                             // gearbox + final drive (fraction)
};

struct TrueThermal {
  double heat_capacity_j_per_k = 45e3;  // lumped coolant (6 L) + the block mass near the water jacket
  double heat_share = 0.30;             // fraction of fuel power into the coolant (Heywood: 0.16–0.35)
  double ua_base_w_per_k = 6, ua_per_kmh_w_per_k = 0.3;  // block and hoses, closed thermostat
  double ua_radiator_w_per_k = 400;                      // fully open, at 80 km/h of ram air
  double thermostat_open_c = 89, thermostat_full_c = 93;
  // The cabin heater (drive(..., heater = true), the road and winter trips): an air-side exchanger fed
  // by the coolant: heat = effectiveness × air flow × cp × (coolant − outside air), up to the air mix's
  // share of the core's limit, full at −10 °C, none above 16 °C; the blower in the same share.
  double heater_air_flow_kg_per_s = 0.085, heater_effectiveness = 0.7, heater_max_w = 4000;
  double heater_full_below_c = -10, heater_off_above_c = 16;  // the air mix: full heat at −10 °C, none above 16
  double heater_blower_w = 250;                               // electric, through the alternator
};

struct TrueCar {
  std::string name;
  VehicleSpec spec;  // the public spec a user knows
  TrueEngine engine;
  TrueGearStrategy gears;
  TrueThermal thermal;
  double tyre_radius_m = 0.3;         // dynamic, from the tyre size
  double rotating_mass_share = 0.04;  // wheels, shafts, engine: m·a·(1 + 0.04)
  double aux_electric_kw = 0.35, alternator_efficiency = 0.65, aux_mechanical_kw = 0.3;
  double tyre_rr_per_k = 0.0075;  // cold tyres: F0 × (1 + this·K) below 20 °C (warm tyres at that ambient)
};

// The noiseless truth per sample, for tests.
struct TrueSignals {
  std::vector<double> co2_gps, fuel_gps, engine_speed_rpm, coolant_c, gear, engine_power_kw;
};

inline constexpr double kLhv_mj_per_kg = 43.0;
inline constexpr double kGravity_mps2 = 9.81;
inline constexpr double kRho0_kg_per_m3 = 101325.0 / (287.05 * 293.15);  // coast-down reference, 20 °C

namespace detail {

// Dynamic radius: rim + sidewall, 3 % tyre deflection under load.
inline double tyre_radius_m(double width_mm, double aspect_pct, double rim_in) {
  return 0.97 * (rim_in * 25.4 / 2.0 + width_mm * aspect_pct / 100.0) / 1000.0;
}
inline std::string tyre_name(double width_mm, double aspect_pct, double rim_in) {
  return std::to_string(static_cast<int>(width_mm)) + "/" + std::to_string(static_cast<int>(aspect_pct)) + " R" +
         std::to_string(static_cast<int>(rim_in));
}

// Barometric formula (ISA troposphere) and ideal gas.
inline double air_density_kg_per_m3(double altitude_m, double ambient_c) {
  const double pressure_pa = 101325.0 * std::pow(1.0 - 2.25577e-5 * altitude_m, 5.25588);
  return pressure_pa / (287.05 * (ambient_c + 273.15));
}

inline double rad_s(double rpm) { return rpm * 2.0 * std::numbers::pi / 60.0; }

inline double full_load_kw(const TrueEngine& e, double rpm) {
  const double rise = std::clamp((rpm - e.idle_rpm) / (e.torque_knee_rpm - e.idle_rpm), 0.0, 1.0);
  const double torque_nm = e.peak_torque_nm * (e.idle_torque_fraction + (1.0 - e.idle_torque_fraction) * rise);
  const double over_rated = std::max(0.0, rpm - e.rated_rpm) / (0.5 * e.rated_rpm);  // power falls past rated
  return std::min(torque_nm * rad_s(rpm) / 1000.0, e.rated_power_kw * (1.0 - over_rated));
}

// A mean effective pressure (bar) as power (kW) for a four-stroke: P = mep·V·n/120.
inline double mep_kw(const TrueEngine& e, double mep_bar, double rpm) {
  return mep_bar * 1e5 * e.displacement_l * 1e-3 * rpm / 120.0 / 1000.0;
}

struct OperatingPoint {
  double rpm = 0, brake_kw = 0, full_kw = 1;
  double load() const { return std::clamp(brake_kw / full_kw, 0.0, 1.0); }
};

// Engine speed and shaft power in gear (0 = standstill, idling), for a wheel torque and auxiliary shaft load.
inline OperatingPoint operating_point(const TrueCar& car, int gear, double speed_mps, double wheel_torque_nm,
                                      double aux_kw) {
  const TrueEngine& e = car.engine;
  const TrueGearStrategy& g = car.gears;
  OperatingPoint op;
  if (gear == 0) {
    op.rpm = e.idle_rpm;
    const double creep_nm = g.torque_converter ? g.creep_nm_per_krpm2 * std::pow(e.idle_rpm / 1000.0, 2) : 0.0;
    op.brake_kw = aux_kw + creep_nm * rad_s(op.rpm) / 1000.0;
  } else {
    const double ratio =
        car.spec.transmission.ratios[static_cast<std::size_t>(gear - 1)] * car.spec.transmission.final_drive.value();
    const double input_rpm = speed_mps / car.tyre_radius_m * ratio * 60.0 / (2.0 * std::numbers::pi);
    const double input_nm =
        wheel_torque_nm >= 0 ? wheel_torque_nm / ratio / g.efficiency : wheel_torque_nm / ratio * g.efficiency;
    if (g.torque_converter && (gear < g.lockup_min_gear || input_rpm < e.idle_rpm)) {
      // Open converter, torque ratio 1: the engine turns faster than the turbine by a slip that grows
      // with torque; the slip power is lost as heat.
      const double slip_rpm =
          g.slip0_rpm + g.slip_per_sqrt_load_rpm * std::sqrt(std::max(0.0, input_nm) / e.peak_torque_nm);
      op.rpm = std::max(e.idle_rpm, input_rpm + (input_nm > 0 ? slip_rpm : 0.0));
    } else {
      // Manual: the clutch slips at launch (engine held a little above idle) and opens below idle.
      const double launch_rpm = input_nm > 0 ? 1.15 * e.idle_rpm : e.idle_rpm;
      op.rpm = std::max(input_rpm, launch_rpm);
    }
    op.rpm = std::min(op.rpm, 1.1 * e.rated_rpm);
    op.brake_kw = input_nm * rad_s(op.rpm) / 1000.0 + aux_kw;
  }
  op.full_kw = full_load_kw(e, op.rpm);
  return op;
}

inline double gear_rpm(const TrueCar& car, int gear, double speed_mps) {
  return operating_point(car, gear, speed_mps, 0.0, 0.0).rpm;
}

// The car's own shift logic: one shift per second, hysteresis from the down/up gap, kickdown when the
// current gear cannot deliver. Returns the new gear.
inline int choose_gear(const TrueCar& car, int gear, double speed_kmh, double wheel_torque_nm, double aux_kw) {
  const TrueGearStrategy& s = car.gears;
  const int top = static_cast<int>(car.spec.transmission.ratios.size());
  const double speed_mps = speed_kmh / 3.6;
  if (speed_kmh < 0.5) return 0;
  if (speed_kmh < s.first_gear_below_kmh || gear == 0) return 1;
  const auto at = [&](int g) { return operating_point(car, g, speed_mps, wheel_torque_nm, aux_kw); };
  const OperatingPoint now = at(gear);
  const double load = now.load();
  const double up = s.up_rpm + s.up_load_rpm * load, down = s.down_rpm + s.down_load_rpm * load;
  if (gear > 1 && (now.brake_kw > 0.9 * now.full_kw || now.rpm < down) &&
      gear_rpm(car, gear - 1, speed_mps) < car.engine.rated_rpm)
    return gear - 1;
  if (gear < top && (now.rpm > up || now.rpm > car.engine.rated_rpm)) {
    const OperatingPoint next = at(gear + 1);
    if (next.rpm > s.down_rpm + s.down_load_rpm * next.load() + 50 && next.brake_kw < 0.85 * next.full_kw)
      return gear + 1;
  }
  return gear;
}

inline double effect_strength(const HiddenEffect& effect, const char* id) {
  return effect.id == id ? effect.strength : 0.0;
}

inline void check_effect(const HiddenEffect& effect) {
  for (const char* id : {"none", "payload_mass", "rolling_resistance", "aero_drag", "auxiliary_load_ambient",
                         "auxiliary_load_constant", "altitude_engine", "cold_start", "high_load"}) {
    if (effect.id == id) return;
  }
  throw std::invalid_argument("unknown hidden effect '" + effect.id + "'");
}

// A car's road under a hidden effect, for every generator (combustion, electric, hybrid): the payload
// adds to the test mass; coast-down F0 is mostly rolling resistance, which scales with the wheel load.
struct LoadedRoad {
  double mass_kg, f0_n, f2_n_per_kmh2;
};
inline LoadedRoad loaded_road(const VehicleSpec& spec, const HiddenEffect& effect) {
  const RoadLoadSpec& rl = spec.vehicle.road_load.value();
  const double test_mass_kg = spec.vehicle.test_mass_kg.value();
  const double mass_kg = test_mass_kg + effect_strength(effect, "payload_mass");
  return {mass_kg, rl.f0_n * mass_kg / test_mass_kg * (1.0 + effect_strength(effect, "rolling_resistance")),
          rl.f2_n_per_kmh2 * (1.0 + effect_strength(effect, "aero_drag"))};
}

}  // namespace detail

// Drives a route (time_s, speed_kmh, altitude_m, grade_pct, ambient_temp_c, start_coolant_c) and returns the
// noiseless truth per sample. grade_pct is the route's exact grade (the written trips carry altitude only).
// heater: the cabin heater in use (it heats below 16 °C, at full heat from −10 °C).
inline TrueSignals drive(const TrueCar& car, const Trip& route, const HiddenEffect& effect, bool heater = false) {
  using namespace detail;
  check_effect(effect);
  if (route.size() < 2) throw std::invalid_argument("drive: a route needs at least two samples");
  const TrueEngine& e = car.engine;
  const TrueThermal& th = car.thermal;
  const RoadLoadSpec& rl = car.spec.vehicle.road_load.value();
  const auto [mass_kg, f0_n, f2_n_per_kmh2] = loaded_road(car.spec, effect);
  const double cold_factor = 1.0 + effect_strength(effect, "cold_start");
  const double alt_per_km = effect_strength(effect, "altitude_engine");
  const double high_load = effect_strength(effect, "high_load");

  const std::size_t n = route.size();
  TrueSignals out;
  double reached_load = 0.0;  // the load the boost has built (high_load's steps)
  double coolant_c = route.start_coolant_c.value_or(route.ambient_temp_c.front());
  const double winter_oil = 1.0 + e.k_winter_per_k * std::max(0.0, 20.0 - coolant_c);
  int gear = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dt_s = k + 1 < n ? route.time_s[k + 1] - route.time_s[k] : route.time_s[k] - route.time_s[k - 1];
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(n - 1, k + 1);
    const double accel_mps2 = (route.speed_kmh[hi] - route.speed_kmh[lo]) / 3.6 / (route.time_s[hi] - route.time_s[lo]);
    const double v_kmh = route.speed_kmh[k], v_mps = v_kmh / 3.6, ambient_c = route.ambient_temp_c[k];
    const double phi = std::atan(route.grade_pct[k] / 100.0);
    const double rho_ratio = air_density_kg_per_m3(route.altitude_m[k], ambient_c) / kRho0_kg_per_m3;

    // Road load at the wheels (coast-down form; F0..F2 in km/h), inertia with rotating parts, grade.
    const double tyre_cold = 1.0 + car.tyre_rr_per_k * std::max(0.0, 20.0 - ambient_c);
    double force_n = f0_n * tyre_cold * std::cos(phi) + rl.f1_n_per_kmh * v_kmh +
                     f2_n_per_kmh2 * v_kmh * v_kmh * rho_ratio +
                     mass_kg * accel_mps2 * (1.0 + car.rotating_mass_share) + mass_kg * kGravity_mps2 * std::sin(phi);
    if (v_kmh < 0.5 && accel_mps2 <= 0) force_n = 0;  // standing: brakes hold the car
    const double wheel_torque_nm = force_n * car.tyre_radius_m;

    // The heater's share of full heat at this ambient (0 when off or mild), blower and air mix alike.
    const double heating =
        heater ? std::clamp((th.heater_off_above_c - ambient_c) / (th.heater_off_above_c - th.heater_full_below_c), 0.0,
                            1.0)
               : 0.0;
    const double aux_kw = car.aux_mechanical_kw +
                          effect_strength(effect, "auxiliary_load_ambient") * std::max(0.0, ambient_c - 20.0) +
                          (car.aux_electric_kw + effect_strength(effect, "auxiliary_load_constant") +
                           heating * th.heater_blower_w / 1000.0) /
                              car.alternator_efficiency;
    gear = choose_gear(car, gear, v_kmh, wheel_torque_nm, aux_kw);
    OperatingPoint op = operating_point(car, gear, v_mps, wheel_torque_nm, aux_kw);

    // Friction, raised while cold (viscous oil); the cold extra is what cold_start scales.
    const double krpm = op.rpm / 1000.0;
    const double fmep_warm_bar = e.fmep_c0_bar + e.fmep_c1_bar * krpm + e.fmep_c2_bar * krpm * krpm;
    const double coldness = std::max(0.0, (e.warm_c - coolant_c) / (e.warm_c - 20.0)) * winter_oil;
    const double fmep_bar = fmep_warm_bar * (1.0 + e.k_cold * coldness * cold_factor);

    double fuel_kw = 0.0;
    const bool overrun = op.brake_kw < 0;
    if (!(overrun && op.rpm > 1.3 * e.idle_rpm)) {                       // fuel cut on overrun above 1.3·idle
      const double brake_kw = std::clamp(op.brake_kw, 0.0, op.full_kw);  // at idle speed: friction only
      op.brake_kw = brake_kw;
      const double load = op.load();
      const double pmep_bar = e.pmep_throttle_bar * (1.0 - load) + e.pmep_flow_bar_per_krpm * krpm;
      // Indicated efficiency, mildly lower at part load (heat loss, slower burn) and away from best speed.
      double eta_i = e.eta_i_max * (1.0 - 0.08 * (1.0 - load) * (1.0 - load) -
                                    0.05 * std::pow((op.rpm - e.best_rpm) / e.rated_rpm, 2));
      if (e.enrich_at_full_load && load > 0.85) eta_i *= 1.0 - 0.5 * (load - 0.85);
      fuel_kw = (brake_kw + mep_kw(e, fmep_bar, op.rpm) + mep_kw(e, pmep_bar, op.rpm)) / eta_i;
      if (brake_kw > 0) fuel_kw *= 1.0 + alt_per_km * route.altitude_m[k] / 1000.0;  // thin air, under load
      if (high_load != 0.0) {
        const double lugging = std::clamp(1.0 - (op.rpm - e.idle_rpm) / (0.4 * (e.rated_rpm - e.idle_rpm)), 0.0, 1.0);
        const double steady =
            std::pow(std::max(0.0, load - kHighLoadFrom) / (1.0 - kHighLoadFrom), 2) * (1.0 + lugging);
        const double step = std::max(0.0, load - std::max(reached_load, kHighLoadStepFrom)) / (1.0 - kHighLoadStepFrom);
        fuel_kw *= 1.0 + high_load * (kHighLoadExtra * steady + kHighLoadStepExtra * step);
      }
      // The load the boost has built, for the next step (first order, kBoostLag_s).
      reached_load += (1.0 - std::exp(-dt_s / kBoostLag_s)) * (load - reached_load);
    }
    const double fuel_gps = fuel_kw / kLhv_mj_per_kg;

    out.co2_gps.push_back(fuel_gps * e.co2_per_fuel);
    out.fuel_gps.push_back(fuel_gps);
    out.engine_speed_rpm.push_back(op.rpm);
    out.coolant_c.push_back(coolant_c);
    out.gear.push_back(gear);
    out.engine_power_kw.push_back(op.brake_kw);

    // Lumped coolant, implicit over dt: heat share of the fuel in; losses to ambient that grow with
    // speed; the thermostat opens the radiator (ram air with speed, a fan at standstill).
    const double opening =
        std::clamp((coolant_c - th.thermostat_open_c) / (th.thermostat_full_c - th.thermostat_open_c), 0.0, 1.0);
    const double ua_w_per_k =
        th.ua_base_w_per_k + th.ua_per_kmh_w_per_k * v_kmh + opening * th.ua_radiator_w_per_k * (0.3 + v_kmh / 80.0);
    // The heater's draw at the step's start (explicit: its conductance is small against the mass).
    const double heater_w =
        heater ? std::min(heating * th.heater_max_w, th.heater_effectiveness * th.heater_air_flow_kg_per_s * 1005.0 *
                                                         std::max(0.0, coolant_c - ambient_c))
               : 0.0;
    coolant_c = (th.heat_capacity_j_per_k * coolant_c +
                 dt_s * (th.heat_share * fuel_kw * 1000.0 - heater_w + ua_w_per_k * ambient_c)) /
                (th.heat_capacity_j_per_k + dt_s * ua_w_per_k);
  }
  return out;
}

// What the instruments record: CO2 through a first-order lag (analyser + transport, τ = 1.5 s) with 3 % +
// 0.02 g/s noise; engine speed ±15 rpm; coolant 0.3 °C noise, 1 °C quantisation. grade_pct is removed.
inline Trip measure(Trip route, const TrueSignals& truth, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> rpm_noise(-15.0, 15.0);
  const std::size_t n = route.size();
  route.co2_gps.resize(n);
  route.engine_speed_rpm.resize(n);
  route.coolant_temp_c.resize(n);
  double lagged_gps = truth.co2_gps.front();
  for (std::size_t k = 0; k < n; ++k) {
    const double dt_s = k == 0 ? 1.0 : route.time_s[k] - route.time_s[k - 1];
    lagged_gps += (1.0 - std::exp(-dt_s / 1.5)) * (truth.co2_gps[k] - lagged_gps);
    const double relative = normal(rng), absolute = normal(rng);  // drawn always: same stream for any effect
    route.co2_gps[k] = std::max(0.0, lagged_gps * (1.0 + 0.03 * relative) + 0.02 * absolute);
    route.engine_speed_rpm[k] = truth.engine_speed_rpm[k] + rpm_noise(rng);
    route.coolant_temp_c[k] = std::round(truth.coolant_c[k] + 0.3 * normal(rng));
  }
  route.start_coolant_c = route.coolant_temp_c.front();
  route.grade_pct.clear();
  return route;
}

// ---------------------------------------------------------------------------------------------------------
// The cars. Spec values are public-data-like; the True* parameters are this generator's own.

namespace detail {

// The spec's engine and tyre data are the same engine's and tyre's: taken over, not repeated.
inline void take_public_data(TrueCar& car, double width_mm, double aspect_pct, double rim_in) {
  const EngineSpec& spec = car.spec.engine;
  car.engine.displacement_l = spec.capacity_cc / 1000.0;
  car.engine.idle_rpm = spec.idle_speed_rpm.value(), car.engine.rated_rpm = spec.rated_speed_rpm.value();
  car.engine.rated_power_kw = spec.rated_power_kw, car.engine.peak_torque_nm = spec.peak_torque_nm.value();
  car.spec.vehicle.tyre = tyre_name(width_mm, aspect_pct, rim_in);
  car.tyre_radius_m = tyre_radius_m(width_mm, aspect_pct, rim_in);
}

}  // namespace detail

inline TrueCar gasoline_manual() {
  TrueCar car;
  car.name = "gasoline_manual";
  VehicleSpec& s = car.spec;
  s.id = "truth_gasoline_1.4t_manual6";
  s.fuel = FuelType::gasoline;
  s.engine.capacity_cc = 1395, s.engine.rated_power_kw = 110, s.engine.rated_speed_rpm = 5000;
  s.engine.peak_torque_nm = 250, s.engine.idle_speed_rpm = 750, s.engine.stroke_mm = 80.0;
  s.engine.cylinders = 4, s.engine.turbo = true;
  s.transmission = {TransmissionType::manual, 6, {3.62, 2.08, 1.36, 1.03, 0.84, 0.69}, 3.94, false};
  s.vehicle.mass_kg = 1250;
  s.vehicle.test_mass_kg = 1350;
  s.vehicle.road_load = RoadLoadSpec{140, 0.25, 0.029};
  detail::take_public_data(car, 205, 55, 16);  // TrueEngine's other defaults are this 1.4 L turbo gasoline
  car.gears = {};                              // manual: 2300 up, 1200 down, 1st below 15 km/h
  return car;
}

inline TrueCar diesel_automatic() {
  TrueCar car;
  car.name = "diesel_automatic";
  VehicleSpec& s = car.spec;
  s.id = "truth_diesel_2.0_auto8";
  s.fuel = FuelType::diesel;
  s.engine.capacity_cc = 1968, s.engine.rated_power_kw = 140, s.engine.rated_speed_rpm = 4000;
  s.engine.peak_torque_nm = 400, s.engine.idle_speed_rpm = 800, s.engine.stroke_mm = 95.5;
  s.engine.cylinders = 4, s.engine.turbo = true;
  s.transmission = {
      TransmissionType::automatic, 8, {4.714, 3.143, 2.106, 1.667, 1.285, 1.000, 0.839, 0.667}, 2.813, true};
  s.vehicle.mass_kg = 1580;
  s.vehicle.test_mass_kg = 1700;
  s.vehicle.road_load = RoadLoadSpec{160, 0.35, 0.031};
  detail::take_public_data(car, 225, 50, 17);
  TrueEngine& e = car.engine;
  e.torque_knee_rpm = 1750, e.idle_torque_fraction = 0.40;
  e.eta_i_max = 0.445, e.best_rpm = 1900;
  e.fmep_c0_bar = 0.80, e.fmep_c1_bar = 0.15, e.fmep_c2_bar = 0.05;  // heavier rings and bearings (high peak pressure)
  e.pmep_throttle_bar = 0.05, e.pmep_flow_bar_per_krpm = 0.08;       // unthrottled; turbine back pressure
  e.enrich_at_full_load = false;
  e.k_cold = 1.2;
  e.co2_per_fuel = 3.16;
  TrueGearStrategy& g = car.gears;  // shifts later under load; the converter locks from 3rd
  g.up_rpm = 1500, g.up_load_rpm = 1500, g.down_rpm = 1000, g.down_load_rpm = 900, g.first_gear_below_kmh = 10;
  g.torque_converter = true, g.lockup_min_gear = 3, g.efficiency = 0.92;
  car.thermal.heat_capacity_j_per_k = 65e3;  // bigger block; a diesel also rejects less heat
  car.thermal.heat_share = 0.26;
  return car;
}

inline TrueCar gasoline_automatic() {
  TrueCar car;
  car.name = "gasoline_automatic";
  VehicleSpec& s = car.spec;
  s.id = "truth_gasoline_2.5_auto8";
  s.fuel = FuelType::gasoline;
  s.engine.capacity_cc = 2487, s.engine.rated_power_kw = 152, s.engine.rated_speed_rpm = 6600;
  s.engine.peak_torque_nm = 243, s.engine.idle_speed_rpm = 650, s.engine.stroke_mm = 103.0;
  s.engine.cylinders = 4, s.engine.turbo = false;
  s.transmission = {TransmissionType::automatic, 8, {5.25, 3.03, 1.95, 1.46, 1.22, 1.00, 0.81, 0.67}, 2.80, true};
  s.vehicle.mass_kg = 1500;
  s.vehicle.test_mass_kg = 1600;
  s.vehicle.road_load = RoadLoadSpec{150, 0.30, 0.030};
  detail::take_public_data(car, 215, 55, 17);
  TrueEngine& e = car.engine;
  e.torque_knee_rpm = 4000, e.idle_torque_fraction = 0.75;  // naturally aspirated: a flat, early curve
  e.eta_i_max = 0.40, e.best_rpm = 2000;
  e.fmep_c0_bar = 0.70, e.fmep_c1_bar = 0.12, e.fmep_c2_bar = 0.04;
  e.pmep_throttle_bar = 0.40;  // large NA engine at part load: more throttling
  e.k_cold = 1.4;
  TrueGearStrategy& g = car.gears;  // an NA engine needs speed for power: a strong load term
  g.up_rpm = 1700, g.up_load_rpm = 2500, g.down_rpm = 1050, g.down_load_rpm = 1200, g.first_gear_below_kmh = 10;
  g.torque_converter = true, g.lockup_min_gear = 2, g.slip_per_sqrt_load_rpm = 450, g.efficiency = 0.92;
  car.thermal.heat_capacity_j_per_k = 60e3;
  return car;
}

// ---------------------------------------------------------------------------------------------------------
// Routes: speed traces from the shared cycles, altitude from a smooth profile over distance.

struct CyclePiece {
  const char* cycle;
  double start_s, end_s;
  const char* phase;
};

// Altitude over distance d: base + climb·sin(π·d/(1.25·D)) (up, then partly down) + two hill waves.
struct AltitudeProfile {
  double base_m = 0, climb_m = 0, hill1_m = 20, hill1_length_m = 4000, hill2_m = 6, hill2_length_m = 1500;
};

struct RoutePlan {
  const char* name;
  double ambient_c;
  bool cold_start;  // coolant = ambient, else a warm engine at 88 °C
  AltitudeProfile profile;
  std::vector<CyclePiece> pieces;
};

namespace detail {

// Each cycle read once (std::map: references stay valid as it grows).
inline const Trip& cycle_trip(const std::string& name) {
  static std::map<std::string, Trip> cache;
  auto found = cache.find(name);
  if (found == cache.end()) {
    const std::string dir = std::string(LAB2ROAD_DATA_DIR) + "/cycles";
    found = cache.emplace(name, load_procedure(name, dir).segments[0].trip).first;
  }
  return found->second;
}

// Concatenates the pieces (each starts and ends at standstill), lays the altitude profile over the
// distance, and sets ambient and start coolant. Hill phases come from the seed.
inline Trip build_route(const RoutePlan& plan, std::mt19937& rng) {
  Trip route;
  for (const CyclePiece& piece : plan.pieces) {
    const Trip& cycle = cycle_trip(piece.cycle);
    const double offset_s = route.time_s.empty() ? 0.0 : route.time_s.back() + 1.0;
    route.phases.push_back({piece.phase, offset_s, offset_s + piece.end_s - piece.start_s});
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      if (cycle.time_s[k] < piece.start_s || cycle.time_s[k] > piece.end_s) continue;
      route.time_s.push_back(offset_s + cycle.time_s[k] - piece.start_s);
      route.speed_kmh.push_back(cycle.speed_kmh[k]);
    }
  }
  const std::size_t n = route.size();
  std::vector<double> distance_m(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    distance_m[k] = distance_m[k - 1] +
                    (route.speed_kmh[k] + route.speed_kmh[k - 1]) / 7.2 * (route.time_s[k] - route.time_s[k - 1]);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  const double phase1 = phase(rng), phase2 = phase(rng);
  const AltitudeProfile& p = plan.profile;
  const double climb_length_m = 1.25 * distance_m.back();
  const double w1 = 2 * std::numbers::pi / p.hill1_length_m, w2 = 2 * std::numbers::pi / p.hill2_length_m,
               wc = std::numbers::pi / climb_length_m;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = distance_m[k];
    route.altitude_m.push_back(p.base_m + p.climb_m * std::sin(wc * d) + p.hill1_m * std::sin(w1 * d + phase1) +
                               p.hill2_m * std::sin(w2 * d + phase2));
    const double slope = p.climb_m * wc * std::cos(wc * d) + p.hill1_m * w1 * std::cos(w1 * d + phase1) +
                         p.hill2_m * w2 * std::cos(w2 * d + phase2);
    route.grade_pct.push_back(100.0 * slope);
    route.ambient_temp_c.push_back(plan.ambient_c);
  }
  route.start_coolant_c = plan.cold_start ? plan.ambient_c : 88.0;
  return route;
}

}  // namespace detail

// The five road routes: together they separate the effects. Ambient 8/18/26/33/36 °C (A/C only on the last
// three), one mountain route (altitude effect), two cold starts at different ambients (cold start), city
// versus highway mixes (mass and rolling versus aero).
// clang-format off
inline std::vector<RoutePlan> road_plans() {
  return {
      {"city_cold_8c", 8.0, true, {40, 0, 20, 4000, 6, 1500},
       {{"udds", 0, 1369, "udds"}, {"wltc3b", 0, 589, "wltc3b_low"}}},
      {"mountain_warm_18c", 18.0, false, {910, 980, 6, 4000, 2, 1500},
       {{"hwfet", 0, 765, "hwfet"}, {"wltc3b", 589, 1022, "wltc3b_medium"}, {"wltc3b", 1022, 1477, "wltc3b_high"},
        {"nedc", 780, 1180, "nedc_eudc"}}},
      {"mixed_cold_26c", 26.0, true, {60, 0, 25, 5000, 6, 1500},
       {{"nedc", 0, 1180, "nedc"}, {"us06", 0, 600, "us06"}}},
      {"highway_warm_33c", 33.0, false, {80, 0, 30, 6000, 8, 2000},
       {{"hwfet", 0, 765, "hwfet"}, {"us06", 0, 600, "us06"}, {"wltc3b", 1477, 1800, "wltc3b_extra_high"}}},
      {"city_warm_36c", 36.0, false, {30, 0, 15, 3000, 5, 1200},
       {{"udds", 505, 1369, "udds_bag2"}, {"wltc3b", 0, 589, "wltc3b_low"}, {"wltc3b", 589, 1022, "wltc3b_medium"}}},
  };
}
// clang-format on

// Winter (issue 15): cold starts at −10, −5 and 0 °C and a warm restart at −5 °C, the heater on in all:
// a winter week of commutes. Cold start and warm-up dominate three of them; the warm one separates the
// cold engine from what winter does to a warm car.
// clang-format off
inline std::vector<RoutePlan> winter_plans() {
  return {
      {"city_cold_m10c", -10.0, true, {40, 0, 20, 4000, 6, 1500},
       {{"udds", 0, 1369, "udds"}, {"wltc3b", 0, 589, "wltc3b_low"}}},
      {"mixed_cold_m5c", -5.0, true, {60, 0, 25, 5000, 6, 1500},
       {{"udds", 0, 505, "udds_bag1"}, {"hwfet", 0, 765, "hwfet"}, {"wltc3b", 589, 1022, "wltc3b_medium"}}},
      {"city_cold_0c", 0.0, true, {30, 0, 15, 3000, 5, 1200},
       {{"wltc3b", 0, 589, "wltc3b_low"}, {"wltc3b", 589, 1022, "wltc3b_medium"}, {"udds", 505, 1369, "udds_bag2"}}},
      {"highway_warm_m5c", -5.0, false, {80, 0, 30, 6000, 8, 2000},
       {{"hwfet", 0, 765, "hwfet"}, {"wltc3b", 1022, 1477, "wltc3b_high"}}},
  };
}
// clang-format on

// The route of the lab test: WLTC class 3b, 23 °C, sea level, flat, cold start at 23 °C.
// The lab test: a cold WLTC 3b and, straight after it, a second one hot (as a lab runs a
// preconditioning cycle): the cold start and the warm engine at every load, so that a calibration can
// tell the cold penalty from the warm engine's light-load fuel.
inline Trip lab_route() {
  Trip route;
  const Trip& cycle = detail::cycle_trip("wltc3b");
  for (int repeat = 0; repeat < 2; ++repeat) {
    const double offset_s = repeat == 0 ? 0.0 : route.time_s.back() + 1.0;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      route.time_s.push_back(cycle.time_s[i] + offset_s);
      route.speed_kmh.push_back(cycle.speed_kmh[i]);
    }
  }
  route.altitude_m.assign(route.size(), 0.0);
  route.grade_pct.assign(route.size(), 0.0);
  route.ambient_temp_c.assign(route.size(), 23.0);
  route.start_coolant_c = 23.0;
  return route;
}

inline std::vector<Trip> road_routes(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Trip> routes;
  for (const RoutePlan& plan : road_plans()) routes.push_back(detail::build_route(plan, rng));
  return routes;
}

namespace detail {

// The lab test's route measured by `measure_route(route, rng)`: a combustion or an electric car.
template <class MeasureRoute>
Trip measured_lab_test(const std::string& car_name, std::uint32_t seed, MeasureRoute measure_route) {
  const Trip route = lab_route();
  std::mt19937 rng(seed);
  Trip trip = measure_route(route, rng);
  trip.source = "truth_" + car_name + "_lab_wltc3b_x2.csv";
  return trip;
}

// The plans' routes, each measured by `measure_route(route, rng)`; the hills from `seed`, each trip
// its own noise stream.
template <class MeasureRoute>
std::vector<Trip> measured_routes(const std::string& car_name, const std::vector<RoutePlan>& plans, std::uint32_t seed,
                                  MeasureRoute measure_route) {
  std::mt19937 hills(seed);
  std::vector<Trip> trips;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const Trip route = build_route(plans[i], hills);
    std::mt19937 rng(seed * 7919u + 101u * static_cast<std::uint32_t>(i + 1));  // own noise stream per trip
    Trip trip = measure_route(route, rng);
    trip.source = "truth_" + car_name + "_" + plans[i].name + ".csv";
    trips.push_back(std::move(trip));
  }
  return trips;
}

// The plans' routes driven by the combustion car and measured.
inline std::vector<Trip> measured_trips(const TrueCar& car, const std::vector<RoutePlan>& plans,
                                        const HiddenEffect& effect, std::uint32_t seed, bool heater) {
  return measured_routes(car.name, plans, seed, [&](const Trip& route, std::mt19937& rng) {
    return measure(route, drive(car, route, effect, heater), rng);
  });
}

}  // namespace detail

inline Trip lab_test(const TrueCar& car, std::uint32_t seed) {
  return detail::measured_lab_test(car.name, seed, [&](const Trip& route, std::mt19937& rng) {
    return measure(route, drive(car, route, HiddenEffect{}), rng);
  });
}

inline std::vector<Trip> road_trips(const TrueCar& car, const HiddenEffect& effect, std::uint32_t seed) {
  return detail::measured_trips(car, road_plans(), effect, seed, true);
}

// The winter trips (winter_plans), the heater in use as on the road trips.
inline std::vector<Trip> winter_trips(const TrueCar& car, const HiddenEffect& effect, std::uint32_t seed) {
  return detail::measured_trips(car, winter_plans(), effect, seed, true);
}

}  // namespace lab2road::test::truth
