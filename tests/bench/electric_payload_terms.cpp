// What a payload costs an electric car, term by term, in the generic model and in the electric
// generator (tests/src/diagnosis_electric_generator.hpp), per road trip of the diagnosis: the
// wheels' energy and its mass-proportional parts (rolling, inertia, grade), the drive's losses, the
// recuperation and what its limits take, the consumers, the cells' I²R. Each term is given without
// the payload and as the payload's extra (kWh), for both sides; docs/diagnosis.md, *Electric cars*.
//
//   build/electric_payload_terms [PAYLOAD_KG]     (default: the hidden 250 kg)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "diagnosis_cases.hpp"
#include "environment.hpp"
#include "power_electronics.hpp"
#include "simulation.hpp"
#include "vehicle_model.hpp"

namespace lab2road {
namespace {

// Terms in kWh over a trip; the same names for both sides.
using Terms = std::map<std::string, double>;
constexpr double kJPerKwh = 3.6e6;

const char* const kTermOrder[] = {"wheel_pos",  "wheel_neg",     "rolling",   "inertia_pos", "grade_pos",
                                  "drive_loss", " reduction",    " machine",  " inverter",   "regen_dc",
                                  "regen_lost", "regen_limited", "consumers", "terminal",    "cells_i2r"};

// The generator's motor DC power for a wheel power (drive_electric's branches), its terms added.
double generator_motor_dc_w(const test::truth::TrueElectricCar& car, double wheel_w, double v_kmh, double cell_c,
                            double dt_s, Terms& t) {
  using namespace test::truth::detail;
  const double v_mps = v_kmh / 3.6, motor_radps = v_mps / car.tyre_radius_m * car.reduction_ratio;
  if (wheel_w >= 0.0) {
    const double shaft_w = v_mps > 0.0 ? wheel_w / car.reduction_efficiency : 0.0;
    const double motor_dc_w = v_mps > 0.0 ? true_motor_dc_w(car, shaft_w, motor_radps) : 0.0;
    t["wheel_pos"] += wheel_w * dt_s;
    t["drive_loss"] += (motor_dc_w - wheel_w) * dt_s;
    t[" reduction"] += (v_mps > 0.0 ? shaft_w - wheel_w : 0.0) * dt_s;
    t[" machine"] += (motor_dc_w - shaft_w) * dt_s;
    return motor_dc_w;
  }
  const double blend = std::clamp((v_kmh - car.regen_zero_kmh) / (car.regen_full_kmh - car.regen_zero_kmh), 0.0, 1.0);
  const double accept_w = 1000.0 * car.charge_max_kw * true_charge_share(cell_c, 0.0);
  const double asked_w = blend * wheel_w * car.reduction_efficiency;
  const double shaft_w = std::max(asked_w, -1000.0 * car.regen_max_kw);
  const double unlimited_w = std::min(true_motor_dc_w(car, asked_w, motor_radps), 0.0);
  const double motor_dc_w = std::min(std::max(true_motor_dc_w(car, shaft_w, motor_radps), -accept_w), 0.0);
  t["wheel_neg"] += wheel_w * dt_s;
  t["regen_dc"] += motor_dc_w * dt_s;
  t["regen_lost"] += (1.0 - blend) * wheel_w * dt_s;
  t["regen_limited"] += (motor_dc_w - unlimited_w) * dt_s;
  return motor_dc_w;
}

double sample_dt_s(const Trip& route, std::size_t k) {
  const std::size_t n = route.size();
  return k + 1 < n ? route.time_s[k + 1] - route.time_s[k] : route.time_s[k] - route.time_s[k - 1];
}

// The copy must be the generator: its terminal energy is drive_electric's.
void check_against_generator(const test::truth::TrueElectricCar& car, const Trip& route,
                             const test::truth::HiddenEffect& effect, double terminal_kwh) {
  const test::truth::TrueElectricSignals truth = drive_electric(car, route, effect);
  double truth_j = 0.0;
  for (std::size_t k = 0; k < route.size(); ++k) truth_j += truth.terminal_w[k] * sample_dt_s(route, k);
  if (std::abs(truth_j / kJPerKwh - terminal_kwh) > 1e-9 * std::abs(truth_j / kJPerKwh)) {
    std::fprintf(stderr, "the copy of drive_electric drifted: %.6f against %.6f kWh\n", terminal_kwh,
                 truth_j / kJPerKwh);
    std::exit(1);
  }
}

// The generator's loop (drive_electric) again, each term kept; its terminal energy is checked against
// drive_electric's own, so the split is of the generator's physics, not of a copy that drifted.
Terms generator_terms(const test::truth::TrueElectricCar& car, const Trip& route,
                      const test::truth::HiddenEffect& effect) {
  using namespace test::truth;
  using namespace test::truth::detail;
  const RoadLoadSpec& rl = car.spec.vehicle.road_load.value();
  const auto [mass_kg, f0_n, f2] = loaded_road(car.spec, effect);
  Terms t;
  double soc = car.start_soc, cell_c = route.ambient_temp_c.front();
  const std::size_t n = route.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double dt_s = sample_dt_s(route, k);
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = std::min(n - 1, k + 1);
    const double accel = (route.speed_kmh[hi] - route.speed_kmh[lo]) / 3.6 / (route.time_s[hi] - route.time_s[lo]);
    const double v_kmh = route.speed_kmh[k], v_mps = v_kmh / 3.6, ambient_c = route.ambient_temp_c[k];
    const double phi = std::atan(route.grade_pct[k] / 100.0);
    const double rho_ratio = air_density_kg_per_m3(route.altitude_m[k], ambient_c) / kRho0_kg_per_m3;
    const double tyre_cold = 1.0 + car.tyre_rr_per_k * std::max(0.0, 20.0 - ambient_c);
    const bool moving = v_kmh > 0.1;
    const double rolling_n = moving ? f0_n * tyre_cold * std::cos(phi) : 0.0;
    const double inertia_n = moving ? mass_kg * accel * (1.0 + car.rotating_mass_share) : 0.0;
    const double grade_n = moving ? mass_kg * test::truth::kGravity_mps2 * std::sin(phi) : 0.0;
    const double force_n =
        moving ? rolling_n + rl.f1_n_per_kmh * v_kmh + f2 * v_kmh * v_kmh * rho_ratio + inertia_n + grade_n : 0.0;
    const double motor_dc_w = generator_motor_dc_w(car, force_n * v_mps, v_kmh, cell_c, dt_s, t);
    t["rolling"] += rolling_n * v_mps * dt_s;
    t["inertia_pos"] += std::max(0.0, inertia_n) * v_mps * dt_s;
    t["grade_pos"] += std::max(0.0, grade_n) * v_mps * dt_s;
    const double heat_w = std::max(0.0, car.cabin_ua_w_per_k * (car.cabin_set_c - ambient_c) - car.cabin_gains_w);
    const double consumers_w =
        car.low_voltage_w / car.dcdc_efficiency + heat_w / car.ptc_efficiency + car.blower_w_per_kw * heat_w / 1000.0;
    const double terminal_w = motor_dc_w + consumers_w;
    t["consumers"] += consumers_w * dt_s;
    t["terminal"] += terminal_w * dt_s;
    const double ocv_v = car.ocv_empty_v + (car.ocv_full_v - car.ocv_empty_v) * soc;
    const double r_ohm = true_cold_resistance(car, cell_c, 0.0);
    const double current_a =
        (ocv_v - std::sqrt(std::max(0.0, ocv_v * ocv_v - 4.0 * r_ohm * terminal_w))) / (2.0 * r_ohm);
    const double loss_w = current_a * current_a * r_ohm;
    t["cells_i2r"] += loss_w * dt_s;
    soc -= (terminal_w + loss_w) * dt_s / (3.6e6 * car.capacity_kwh);
    cell_c += dt_s * (loss_w - car.pack_loss_w_per_k * (cell_c - ambient_c)) / car.pack_j_per_k;
  }
  for (auto& [name, value] : t) value /= kJPerKwh;
  check_against_generator(car, route, effect, t["terminal"]);
  return t;
}

// The model's terms from its step history on the measured trip (as the diagnosis simulates it).
Terms model_terms(const VehicleParams& params, const Trip& trip) {
  SimulationOptions options;
  options.record_history = true;
  VehicleState state = initial_state(params, start_coolant_c(trip, options));
  const TripResult result = simulate_trip(params, state, trip, options);
  const ElectricDriveParams& drive = params.electric_drive;
  const double mass_kg = params.road_load.mass_kg + params.effects.payload_mass_kg;
  Terms t;
  for (std::size_t k = 0; k < result.history.size(); ++k) {
    const StepRecord& r = result.history[k];
    const double dt_s = trip.time_s[k + 1] - trip.time_s[k];
    const StepOutput& o = r.output;
    const double wheel_w = 1000.0 * o.wheel_power_kw, shaft_w = 1000.0 * o.motor_kw;
    const double consumers_w = dcdc_input_w(drive.electronics, params.electrics.electric_load_w) +
                               drive.high_voltage_auxiliary_w + 1000.0 * (o.cabin_climate_kw + o.battery_heater_kw);
    const double motor_dc_w = 1000.0 * o.battery_terminal_kw - consumers_w;
    const double v = r.input.speed_mps;
    if (wheel_w >= 0.0) {
      t["wheel_pos"] += wheel_w * dt_s;
      t["drive_loss"] += (motor_dc_w - wheel_w) * dt_s;
      // The drive's loss split: the reduction, the machine, the inverter (its share of the DC power).
      const double electric_w = inverter_ac_w(drive.electronics, motor_dc_w);
      t[" reduction"] += (shaft_w - wheel_w) * dt_s;
      t[" machine"] += (electric_w - shaft_w) * dt_s;
      t[" inverter"] += (motor_dc_w - electric_w) * dt_s;
    } else {
      const double fade = std::clamp(v / drive.regen_fade_speed_mps, 0.0, 1.0);
      t["wheel_neg"] += wheel_w * dt_s;
      t["regen_dc"] += motor_dc_w * dt_s;
      t["regen_lost"] += (1.0 - fade * drive.regen_share) * wheel_w * dt_s;
      // What the motor's and the cells' limits left of the asked braking, at the shaft.
      const double asked_shaft_w = drive.regen_share * fade * wheel_w * drive.reduction_efficiency;
      t["regen_limited"] += (shaft_w - asked_shaft_w) * dt_s;
    }
    if (v >= kStandstillSpeed_mps) {
      const double grade = r.input.grade_pct / 100.0, cos_grade = 1.0 / std::sqrt(1.0 + grade * grade);
      const double load = mass_kg / params.road_load.mass_kg;
      t["rolling"] +=
          params.road_load.f0_n * load * tyre_rolling_ratio(params.road_load, r.input.ambient_c) * cos_grade * v * dt_s;
      const double grade_n = mass_kg * kGravity_mps2 * grade * cos_grade;
      if (grade_n > 0.0) t["grade_pos"] += grade_n * v * dt_s;
    }
    const double inertia_n = mass_kg * r.input.accel_mps2 * (1.0 + params.road_load.rotating_mass_factor);
    if (inertia_n > 0.0 && v > 0.0) t["inertia_pos"] += inertia_n * v * dt_s;
    t["consumers"] += consumers_w * dt_s;
    t["terminal"] += 1000.0 * o.battery_terminal_kw * dt_s;
    t["cells_i2r"] += 1000.0 * (o.battery_kw - o.battery_terminal_kw) * dt_s;
  }
  for (auto& [name, value] : t) value /= kJPerKwh;
  return t;
}

void print_trip(const std::string& car, const std::string& trip, const Terms& gen0, const Terms& gen1,
                const Terms& mod0, const Terms& mod1) {
  std::printf("\n%s, %s (kWh: generator, model; the payload's extra: generator, model, model/generator)\n", car.c_str(),
              trip.c_str());
  for (const char* name : kTermOrder) {
    const double g0 = gen0.count(name) ? gen0.at(name) : 0.0, g1 = gen1.count(name) ? gen1.at(name) : 0.0;
    const double m0 = mod0.count(name) ? mod0.at(name) : 0.0, m1 = mod1.count(name) ? mod1.at(name) : 0.0;
    const double dg = g1 - g0, dm = m1 - m0;
    std::printf("  %-14s %8.3f %8.3f   %+8.4f %+8.4f  %s\n", name, g0, m0, dg, dm,
                std::abs(dg) > 1e-6 ? std::to_string(dm / dg).substr(0, 5).c_str() : "–");
  }
}

double lab_terminal_kwh(const test::truth::TrueElectricCar& car) {
  return generator_terms(car, test::truth::lab_route(), {}).at("terminal");
}

// --lab SHARE: the factor on the generator's torque-free losses (idle, iron) that keeps its lab WLTC's
// energy with a copper loss at peak torque of SHARE of the rated power.
void lab_balance(double copper_share) {
  for (auto car : {test::truth::bolt_like(), test::truth::model3_like()}) {
    const double target_kwh = lab_terminal_kwh(car);
    const double idle_w = car.idle_loss_w, iron_w = car.iron_loss_w;
    car.copper_loss_w = copper_share * 1000.0 * car.spec.motor.rated_power_kw.value();
    double lo = 0.0, hi = 3.0;
    for (int i = 0; i < 60; ++i) {
      const double k = 0.5 * (lo + hi);
      car.idle_loss_w = k * idle_w, car.iron_loss_w = k * iron_w;
      (lab_terminal_kwh(car) > target_kwh ? hi : lo) = k;
    }
    std::printf("%s: lab %.4f kWh; copper %.0f W, torque-free ×%.3f: idle %.0f W, iron %.0f W\n", car.name.c_str(),
                target_kwh, car.copper_loss_w, lo, lo * idle_w, lo * iron_w);
  }
}

}  // namespace
}  // namespace lab2road

int main(int argc, char** argv) {
  using namespace lab2road;
  namespace truth = lab2road::test::truth;
  if (argc == 3 && std::string(argv[1]) == "--lab") {
    lab_balance(std::atof(argv[2]));
    return 0;
  }
  const double payload_kg = argc > 1 ? std::atof(argv[1]) : truth::electric_hidden_strengths().at("payload_mass");
  for (const auto& car : {truth::bolt_like(), truth::model3_like()}) {
    const VehicleParams base = test::electric_base_model(car);
    VehicleParams loaded = base;
    loaded.effects.payload_mass_kg = payload_kg;
    const std::vector<Trip> measured0 = truth::electric_road_trips(car, {}, truth::kRoadSeed);
    const std::vector<Trip> measured1 = truth::electric_road_trips(car, {"payload_mass", payload_kg}, truth::kRoadSeed);
    // The routes as the generator drove them (the same hills as electric_road_trips draws).
    std::mt19937 hills(truth::kRoadSeed);
    const std::vector<truth::RoutePlan> plans = truth::electric_plans();
    for (std::size_t i = 0; i < plans.size(); ++i) {
      const Trip route = truth::detail::build_route(plans[i], hills);
      print_trip(car.name, plans[i].name, generator_terms(car, route, {}),
                 generator_terms(car, route, {"payload_mass", payload_kg}), model_terms(base, measured0[i]),
                 model_terms(loaded, measured1[i]));
    }
  }
  return 0;
}
