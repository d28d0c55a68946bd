// Test data for `lab2road diagnose` on a battery-electric car (issue 16): a car whose energy is this
// file's own formulation, NOT lab2road's electric model (no electric_drive, battery, battery_thermal,
// cabin_climate or road_load code of src/ is used). Only the public spec (test mass, road loads, motor
// power, reduction ratio, battery capacity, tyre) is shared with the model; the motor's and inverter's
// losses, the battery's circuit, the regenerative braking's blend and fade, the cells' and the cabin's
// heat are this file's own. What the instruments record is the drive battery's voltage and current at
// its terminals, with noise. Hidden effects are switched on in the road trips only; their semantics
// below define the truth strength, in the catalogue's units.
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

namespace lab2road::test::truth {

// The strengths hidden in the electric cases (catalogue units), each clearly above the noise.
//   battery_cold (-): what the cold does to the cells, the resistance's rise and the charge acceptance's
//     shortfall, × (1 + strength);
//   cabin_heating (-): the cabin heater's electric power × (1 + strength) (a driver at 26 °C, a window open);
//   auxiliary_load_constant (kW): consumers added on the 12 V side (a heated seat pad, a fridge box);
//   payload_mass (kg): as for the combustion cars.
inline const std::map<std::string, double>& electric_hidden_strengths() {
  static const std::map<std::string, double> strengths = {
      {"battery_cold", 1.0},
      {"cabin_heating", 0.5},
      {"auxiliary_load_constant", 1.0},
      {"payload_mass", 250.0},
  };
  return strengths;
}

struct TrueElectricCar {
  std::string name;
  VehicleSpec spec;  // the public spec a user knows
  double tyre_radius_m = 0.32;
  double reduction_ratio = 9.0;         // motor over wheel speed (public: the spec's)
  double reduction_efficiency = 0.975;  // gear and differential, each way
  double rotating_mass_share = 0.03;    // wheels, shafts, rotor: m·a·(1 + 0.03)
  double tyre_rr_per_k = 0.008;         // cold tyres: F0 × (1 + this·K) below 20 °C
  // Motor and inverter together, loss (W) = idle + copper·(T/T_peak)² + iron·(ω/ω_base)^1.6: the
  // copper loss at peak torque, the iron and switching loss at base speed.
  double peak_torque_nm = 0, base_speed_radps = 0;
  double idle_loss_w = 175, copper_loss_w = 6300, iron_loss_w = 840;
  double regen_full_kmh = 12, regen_zero_kmh = 3;  // the blend: full recuperation above, none below
  double regen_max_kw = 70;                        // the motor's generating limit
  // The battery: OCV linear in the state of charge, resistance at 23 °C; cold cells (below 23 °C) a
  // resistance doubling per 20 K (at most ×8), charge acceptance full from 15 °C to nothing at −20 °C.
  double capacity_kwh = 60, ocv_empty_v = 320, ocv_full_v = 400, resistance_ohm = 0.07;
  double pack_j_per_k = 0, pack_loss_w_per_k = 15;
  double charge_max_kw = 90;
  double start_soc = 0.8;
  // The 12 V side through the DC/DC (its efficiency), and the cabin's heater: heat = UA·(22 °C −
  // ambient) − gains, from a PTC heater (its efficiency) with a blower per kW of heat.
  double low_voltage_w = 600, dcdc_efficiency = 0.92;
  double cabin_ua_w_per_k = 100, cabin_gains_w = 900, cabin_set_c = 22, ptc_efficiency = 0.98;
  double blower_w_per_kw = 60;
};

// The noiseless truth per sample: the battery's terminal power (W, positive discharging), its current
// and voltage, the cells' temperature.
struct TrueElectricSignals {
  std::vector<double> terminal_w, current_a, voltage_v, cell_c, heater_w;
};

namespace detail {

inline double true_cold_resistance(const TrueElectricCar& car, double cell_c, double cold) {
  const double rise = std::min(8.0, std::exp2(std::max(0.0, 23.0 - cell_c) / 20.0)) - 1.0;
  return car.resistance_ohm * (1.0 + (1.0 + cold) * rise);
}

inline double true_charge_share(double cell_c, double cold) {
  const double share = std::clamp((cell_c + 20.0) / 35.0, 0.0, 1.0);
  return std::clamp(1.0 - (1.0 + cold) * (1.0 - share), 0.0, 1.0);
}

// Motor + inverter DC power (W) for a shaft power at a motor speed: losses added driving, taken off
// the recuperated power braking.
inline double true_motor_dc_w(const TrueElectricCar& car, double shaft_w, double motor_radps) {
  const double torque_nm = motor_radps > 1.0 ? shaft_w / motor_radps : 0.0;
  const double loss_w = car.idle_loss_w + car.copper_loss_w * std::pow(torque_nm / car.peak_torque_nm, 2) +
                        car.iron_loss_w * std::pow(motor_radps / car.base_speed_radps, 1.6);
  return shaft_w + loss_w;
}

inline void check_electric_effect(const HiddenEffect& effect) {
  for (const char* id : {"none", "payload_mass", "rolling_resistance", "aero_drag", "auxiliary_load_constant",
                         "battery_cold", "cabin_heating"}) {
    if (effect.id == id) return;
  }
  throw std::invalid_argument("unknown hidden effect for an electric car '" + effect.id + "'");
}

}  // namespace detail

// Drives a route (as drive() of diagnosis_generator.hpp takes one) and returns the truth per sample.
inline TrueElectricSignals drive_electric(const TrueElectricCar& car, const Trip& route, const HiddenEffect& effect) {
  using namespace detail;
  check_electric_effect(effect);
  const RoadLoadSpec& rl = car.spec.vehicle.road_load.value();
  const auto [mass_kg, f0_n, f2] = loaded_road(car.spec, effect);
  const double cold = effect_strength(effect, "battery_cold");
  const double cabin = 1.0 + effect_strength(effect, "cabin_heating");
  const double low_voltage_w = car.low_voltage_w + 1000.0 * effect_strength(effect, "auxiliary_load_constant");
  const std::size_t n = route.size();
  TrueElectricSignals out;
  double soc = car.start_soc, cell_c = route.ambient_temp_c.front();
  for (std::size_t k = 0; k < n; ++k) {
    const double dt_s = k + 1 < n ? route.time_s[k + 1] - route.time_s[k] : route.time_s[k] - route.time_s[k - 1];
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(n - 1, k + 1);
    const double accel = (route.speed_kmh[hi] - route.speed_kmh[lo]) / 3.6 / (route.time_s[hi] - route.time_s[lo]);
    const double v_kmh = route.speed_kmh[k], v_mps = v_kmh / 3.6, ambient_c = route.ambient_temp_c[k];
    const double phi = std::atan(route.grade_pct[k] / 100.0);
    const double rho_ratio = air_density_kg_per_m3(route.altitude_m[k], ambient_c) / kRho0_kg_per_m3;
    const double tyre_cold = 1.0 + car.tyre_rr_per_k * std::max(0.0, 20.0 - ambient_c);
    const double force_n =
        v_kmh > 0.1 ? f0_n * tyre_cold * std::cos(phi) + rl.f1_n_per_kmh * v_kmh + f2 * v_kmh * v_kmh * rho_ratio +
                          mass_kg * accel * (1.0 + car.rotating_mass_share) + mass_kg * kGravity_mps2 * std::sin(phi)
                    : 0.0;
    const double wheel_w = force_n * v_mps;
    const double motor_radps = v_mps / car.tyre_radius_m * car.reduction_ratio;
    const double ocv_v = car.ocv_empty_v + (car.ocv_full_v - car.ocv_empty_v) * soc;
    const double r_ohm = true_cold_resistance(car, cell_c, cold);
    double motor_dc_w = 0.0;
    if (wheel_w >= 0.0) {
      motor_dc_w = v_mps > 0.0 ? true_motor_dc_w(car, wheel_w / car.reduction_efficiency, motor_radps) : 0.0;
    } else {
      // Recuperation: blended in above walking pace, bounded by the motor and by what the cells accept.
      const double blend =
          std::clamp((v_kmh - car.regen_zero_kmh) / (car.regen_full_kmh - car.regen_zero_kmh), 0.0, 1.0);
      const double accept_w = 1000.0 * car.charge_max_kw * true_charge_share(cell_c, cold);
      const double shaft_w = std::max(blend * wheel_w * car.reduction_efficiency, -1000.0 * car.regen_max_kw);
      motor_dc_w = std::max(true_motor_dc_w(car, shaft_w, motor_radps), -accept_w);
      motor_dc_w = std::min(motor_dc_w, 0.0);
    }
    const double heat_w = std::max(0.0, car.cabin_ua_w_per_k * (car.cabin_set_c - ambient_c) - car.cabin_gains_w);
    const double heater_w = cabin * (heat_w / car.ptc_efficiency + car.blower_w_per_kw * heat_w / 1000.0);
    const double terminal_w = motor_dc_w + low_voltage_w / car.dcdc_efficiency + heater_w;
    // The current for the terminal power: P = (OCV − I·R)·I.
    const double current_a =
        (ocv_v - std::sqrt(std::max(0.0, ocv_v * ocv_v - 4.0 * r_ohm * terminal_w))) / (2.0 * r_ohm);
    const double loss_w = current_a * current_a * r_ohm;
    out.terminal_w.push_back(terminal_w);
    out.current_a.push_back(current_a);
    out.voltage_v.push_back(ocv_v - current_a * r_ohm);
    out.cell_c.push_back(cell_c);
    out.heater_w.push_back(heater_w);
    soc -= (terminal_w + loss_w) * dt_s / (3.6e6 * car.capacity_kwh);
    cell_c += dt_s * (loss_w - car.pack_loss_w_per_k * (cell_c - ambient_c)) / car.pack_j_per_k;
  }
  return out;
}

// The instruments: voltage ±0.3 V, current 1 % + 0.3 A of noise; grade_pct removed as for the others.
inline Trip measure_electric(Trip route, const TrueElectricSignals& truth, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t n = route.size();
  route.drive_battery_voltage_v.resize(n);
  route.drive_battery_current_a.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double dv = normal(rng), relative = normal(rng), absolute = normal(rng);
    route.drive_battery_voltage_v[k] = truth.voltage_v[k] + 0.3 * dv;
    route.drive_battery_current_a[k] = truth.current_a[k] * (1.0 + 0.01 * relative) + 0.3 * absolute;
  }
  route.grade_pct.clear();
  route.start_coolant_c.reset();
  return route;
}

// ---------------------------------------------------------------------------------------------------------
// The cars: the public spec from the EPA list's 2022 rows (data/real/epa_test_cars_2022/
// epa_electric_cars_2022_dev.csv), the rest this file's own.

namespace detail {

inline void take_public_electric_data(TrueElectricCar& car, double width_mm, double aspect_pct, double rim_in) {
  car.spec.powertrain = Powertrain::electric;
  car.spec.vehicle.tyre = tyre_name(width_mm, aspect_pct, rim_in);
  car.tyre_radius_m = tyre_radius_m(width_mm, aspect_pct, rim_in);
  car.spec.battery.capacity_kwh = car.capacity_kwh;
  car.pack_j_per_k = 1000.0 * car.capacity_kwh / 0.14;  // 0.14 kWh per kg of pack, 1000 J/kg/K
  const double rated_kw = car.spec.motor.rated_power_kw.value();
  car.base_speed_radps = 4500.0 * std::numbers::pi / 30.0;
  car.peak_torque_nm = 1000.0 * rated_kw / car.base_speed_radps;
}

}  // namespace detail

// A Chevrolet Bolt EV: 1758 kg, 149 kW, 7.05:1, 65 kWh; 215/50 R17.
inline TrueElectricCar bolt_like() {
  TrueElectricCar car;
  car.name = "bolt_like";
  car.spec.id = "truth_bolt_like";
  car.spec.vehicle.test_mass_kg = 1757.7;
  car.spec.vehicle.road_load = RoadLoadSpec{135.7, 0.042, 0.0369};
  car.spec.motor.rated_power_kw = 149.0;
  car.spec.motor.reduction_ratio = car.reduction_ratio = 7.05;
  car.capacity_kwh = 65.0, car.resistance_ohm = 0.065, car.charge_max_kw = 55.0, car.regen_max_kw = 70.0;
  detail::take_public_electric_data(car, 215, 50, 17);
  return car;
}

// A Tesla Model 3 Long Range AWD: 1928 kg, 293 kW, 9.0:1, 75 kWh; 235/45 R18. Two motors, as one.
inline TrueElectricCar model3_like() {
  TrueElectricCar car;
  car.name = "model3_like";
  car.spec.id = "truth_model3_like";
  car.spec.vehicle.test_mass_kg = 1927.8;
  car.spec.vehicle.road_load = RoadLoadSpec{155.6, 0.239, 0.0254};
  car.spec.motor.rated_power_kw = 293.0;
  car.spec.motor.reduction_ratio = car.reduction_ratio = 9.0;
  car.capacity_kwh = 75.0, car.ocv_empty_v = 300, car.ocv_full_v = 395, car.resistance_ohm = 0.06;
  car.charge_max_kw = 100.0, car.regen_max_kw = 90.0;
  car.copper_loss_w = 6300, car.iron_loss_w = 800, car.idle_loss_w = 140;
  detail::take_public_electric_data(car, 235, 45, 18);
  return car;
}

inline TrueElectricCar electric_car_named(const std::string& name) {
  if (name == "bolt_like") return bolt_like();
  if (name == "model3_like") return model3_like();
  throw std::invalid_argument("unknown generator electric car '" + name + "': bolt_like or model3_like");
}

// The electric road trips: a winter week (winter_plans: −10, −5, 0 °C and a warm restart at −5 °C; an
// electric car's "cold start" is its cold cells and cabin) and the mild mountain trip (18 °C: no heating,
// the descent recuperated).
inline std::vector<RoutePlan> electric_plans() {
  std::vector<RoutePlan> plans = winter_plans();
  plans.push_back(road_plans()[1]);  // mountain_warm_18c
  return plans;
}

inline std::vector<Trip> electric_road_trips(const TrueElectricCar& car, const HiddenEffect& effect,
                                             std::uint32_t seed) {
  return detail::measured_routes(car.name, electric_plans(), seed, [&](const Trip& route, std::mt19937& rng) {
    return measure_electric(route, drive_electric(car, route, effect), rng);
  });
}

// The lab: a WLTC 3b at 23 °C, warm cells, no heating; what the generic model is compared on first.
inline Trip electric_lab_test(const TrueElectricCar& car, std::uint32_t seed) {
  return detail::measured_lab_test(car.name, seed, [&](const Trip& route, std::mt19937& rng) {
    return measure_electric(route, drive_electric(car, route, HiddenEffect{}), rng);
  });
}

}  // namespace lab2road::test::truth
