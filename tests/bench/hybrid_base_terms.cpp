// Where a hybrid's base model differs from the hybrid generator (tests/src/diagnosis_hybrid_generator.hpp)
// without a hidden effect, term by term, per road trip of the diagnosis and on the lab test: the
// wheels' energy (driving, braking), the electric machines' and inverters' losses, the recuperation,
// the gears' and split's mechanical losses, the consumers, the battery's energy out of its terminals
// and its cells' I²R, the engine's on share, starts, brake energy and fuel, the charge correction's
// slope (the diagnosis's K_CO2: the base model from three start charges) and the CO2 before and after
// it. The generator's side is its loop again with each term kept (its fuel and terminal energy checked
// against drive_hybrid's to 1e-9), the model's the hybrid step's flows replayed from its history on the
// measured trip, as the diagnosis simulates it; docs/diagnosis.md, *Hybrids*.
//
//   build/hybrid_base_terms [prius_like | p2_like]     (default: both)
//   build/hybrid_base_terms --lab SHARE               the idle and iron factor that keeps each car's lab
//                                                      CO2 at a copper loss of SHARE of the motor's rating
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "charge_balance.hpp"
#include "diagnosis_cases.hpp"
#include "engine.hpp"
#include "fuel.hpp"
#include "hybrid_step.hpp"
#include "simulation.hpp"
#include "vehicle_model.hpp"

namespace lab2road {
namespace {

namespace truth = test::truth;
using Terms = std::map<std::string, double>;  // kWh, except where the name says otherwise
constexpr double kJPerKwh = 3.6e6;

const char* const kTermOrder[] = {"wheel_pos", "wheel_neg",   "machine_loss", "split_path_loss", "mechanical_loss",
                                  "regen_dc",  "consumers",   "terminal",     "cells_i2r",       "engine_brake",
                                  "fuel",      "engine_on_s", "starts",       "co2_kg"};

double sample_dt_s(const Trip& route, std::size_t k) {
  const std::size_t n = route.size();
  return k + 1 < n ? route.time_s[k + 1] - route.time_s[k] : route.time_s[k] - route.time_s[k - 1];
}

// true_terminal_w's branches again, its terms added: the motor's loss, the recuperation.
double generator_terminal_w(const truth::TrueHybridCar& h, const truth::detail::HybridDemand& d,
                            truth::detail::HybridSplit s, double soc, double dt_s, Terms& t) {
  if (s.motor_shaft_w < 0 && s.engine_kw <= 0) {
    const double blend = std::clamp((d.v_kmh - h.regen_zero_kmh) / (h.regen_full_kmh - h.regen_zero_kmh), 0.0, 1.0);
    s.motor_shaft_w *= blend;
  }
  s.motor_shaft_w = std::clamp(s.motor_shaft_w, -1000.0 * h.motor_kw, 1000.0 * h.motor_kw);
  const double motor_dc_w =
      s.motor_shaft_w != 0 ? truth::detail::true_hybrid_motor_dc_w(h, s.motor_shaft_w, s.motor_radps) : 0.0;
  const double terminal_w =
      std::clamp(motor_dc_w - s.generator_dc_w + d.aux_dc_w, -1000.0 * h.max_charge_kw * (soc < h.high_soc ? 1.0 : 0.1),
                 1000.0 * h.max_discharge_kw);
  t["machine_loss"] += (motor_dc_w - s.motor_shaft_w) * dt_s;
  if (s.engine_kw <= 0 && motor_dc_w < 0) t["regen_dc"] += motor_dc_w * dt_s;
  t["consumers"] += d.aux_dc_w * dt_s;
  return terminal_w;
}

// The mechanical and split losses of one sample: the ring's or the gearbox's efficiency, the
// generator's path.
void generator_drive_losses(const truth::TrueHybridCar& h, const truth::detail::HybridDemand& d,
                            const truth::detail::HybridSplit& s, double dt_s, Terms& t) {
  const double eta = h.power_split ? h.mechanical_efficiency : h.car.gears.efficiency;
  t["mechanical_loss"] += (d.wheel_w >= 0 ? d.wheel_w / eta - d.wheel_w : -d.wheel_w * (1.0 - eta)) * dt_s;
  if (h.power_split && s.engine_kw > 0)
    t["split_path_loss"] += s.generator_dc_w * (1.0 / h.electric_path_efficiency - 1.0) * dt_s;
}

// drive_hybrid's loop again (no hidden effect), each term kept.
Terms generator_terms(const truth::TrueHybridCar& h, const Trip& route) {
  using namespace truth::detail;
  const truth::TrueCar& car = h.car;
  const truth::TrueEngine& e = car.engine;
  const truth::TrueThermal& th = car.thermal;
  const truth::HiddenEffect none{};
  const auto [mass_kg, f0_n, f2] = loaded_road(car.spec, none);
  Terms t;
  double soc = h.start_soc, coolant_c = route.start_coolant_c.value_or(route.ambient_temp_c.front());
  const double winter_oil = 1.0 + e.k_winter_per_k * std::max(0.0, 20.0 - coolant_c);
  bool on = false;
  double on_s = 0.0;
  int gear = 0;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const double dt_s = sample_dt_s(route, k), ambient_c = route.ambient_temp_c[k];
    const double heating =
        std::clamp((th.heater_off_above_c - ambient_c) / (th.heater_off_above_c - th.heater_full_below_c), 0.0, 1.0);
    const HybridDemand d =
        true_hybrid_demand(h, route, k, mass_kg, f0_n, f2, h.low_voltage_w + heating * th.heater_blower_w);
    const bool was_on = on;
    const double request_kw = true_engine_request_kw(h, d, soc, coolant_c, on_s, on);
    if (!h.power_split) gear = choose_gear(car, gear, d.v_kmh, d.wheel_torque_nm, 0.0);
    const HybridSplit s = h.power_split ? power_split_point(h, d, request_kw) : parallel_point(h, d, gear, request_kw);
    const double terminal_w = generator_terminal_w(h, d, s, soc, dt_s, t);
    generator_drive_losses(h, d, s, dt_s, t);
    const double coldness = std::max(0.0, (e.warm_c - coolant_c) / (e.warm_c - 20.0)) * winter_oil;
    double fuel_kw =
        s.engine_kw > 0 ? true_engine_fuel_kw(e, s.engine_rpm, s.engine_kw, s.full_kw, coldness, 1.0) : 0.0;
    if (on && !was_on) fuel_kw += h.start_fuel_g * truth::kLhv_mj_per_kg / dt_s, t["starts"] += 1.0;
    on_s = on ? (was_on ? on_s + dt_s : dt_s) : 0.0;
    const double ocv_v = h.ocv_empty_v + (h.ocv_full_v - h.ocv_empty_v) * soc, r = h.resistance_ohm;
    const double current_a = (ocv_v - std::sqrt(std::max(0.0, ocv_v * ocv_v - 4.0 * r * terminal_w))) / (2.0 * r);
    t[d.wheel_w >= 0 ? "wheel_pos" : "wheel_neg"] += d.wheel_w * dt_s;
    t["terminal"] += terminal_w * dt_s;
    t["cells_i2r"] += current_a * current_a * r * dt_s;
    t["engine_brake"] += 1000.0 * s.engine_kw * dt_s;
    t["fuel"] += 1000.0 * fuel_kw * dt_s;
    t["co2_kg"] += fuel_kw / truth::kLhv_mj_per_kg * e.co2_per_fuel * dt_s * kJPerKwh / 1000.0;  // g → kg below
    if (s.engine_kw > 0) t["engine_on_s"] += dt_s * kJPerKwh, t["engine_rpm_s"] += s.engine_rpm * dt_s * kJPerKwh;
    soc -= (terminal_w + current_a * current_a * r) * dt_s / (3.6e6 * h.capacity_kwh);
    coolant_c = next_true_coolant_c(th, coolant_c, fuel_kw, ambient_c, d.v_kmh, heating, dt_s);
  }
  for (auto& [name, value] : t) value /= kJPerKwh;
  t["starts"] *= kJPerKwh;
  return t;
}

// The copy must be the generator: its fuel and terminal energy are drive_hybrid's.
void check_against_generator(const truth::TrueHybridCar& h, const Trip& route, const Terms& t) {
  const truth::TrueHybridSignals exact = truth::drive_hybrid(h, route, {});
  double terminal_j = 0.0, co2_g = 0.0;
  for (std::size_t k = 0; k < route.size(); ++k) {
    terminal_j += exact.terminal_w[k] * sample_dt_s(route, k);
    co2_g += exact.co2_gps[k] * sample_dt_s(route, k);
  }
  const double terminal_kwh = terminal_j / kJPerKwh, co2_kg = co2_g / 1000.0;
  if (std::abs(terminal_kwh - t.at("terminal")) > 1e-9 * std::max(1.0, std::abs(terminal_kwh)) ||
      std::abs(co2_kg - t.at("co2_kg")) > 1e-9 * co2_kg) {
    std::fprintf(stderr, "the copy of drive_hybrid drifted: %.9f / %.9f kWh, %.9f / %.9f kg\n", t.at("terminal"),
                 terminal_kwh, t.at("co2_kg"), co2_kg);
    std::exit(1);
  }
}

// The model's terms: its history on the measured trip, the hybrid step's flows replayed from the
// same start (checked against the simulation's CO2).
Terms model_terms(const VehicleParams& params, const Trip& trip) {
  SimulationOptions options;
  options.record_history = true;
  VehicleState state = initial_state(params, start_coolant_c(trip, options));
  VehicleState replay = state;
  const TripResult result = simulate_trip(params, state, trip, options);
  Terms t;
  double co2_g = 0.0;
  for (std::size_t k = 0; k < result.history.size(); ++k) {
    const StepRecord& r = result.history[k];
    const double dt_s = trip.time_s[k + 1] - trip.time_s[k];
    StepOutput out;
    const HybridFlow f = hybrid_step(params, replay, r.input, dt_s, out);
    co2_g += out.co2_gps * dt_s;
    t[f.wheel_w >= 0 ? "wheel_pos" : "wheel_neg"] += f.wheel_w * dt_s;
    t["machine_loss"] += (f.machine_loss_w + f.inverter_loss_w) * dt_s;
    t["mechanical_loss"] += f.transmission_loss_w * dt_s;
    if (!f.engine_on && f.battery.terminal_w - f.auxiliary_w - f.dcdc_loss_w < 0)
      t["regen_dc"] += (f.battery.terminal_w - f.auxiliary_w - f.dcdc_loss_w) * dt_s;
    t["consumers"] += (f.auxiliary_w + f.dcdc_loss_w) * dt_s;
    t["terminal"] += f.battery.terminal_w * dt_s;
    t["cells_i2r"] += f.battery.loss_w * dt_s;
    t["engine_brake"] += std::max(0.0, f.engine_brake_w) * dt_s;
    t["fuel"] += f.fuel_w * dt_s;
    t["co2_kg"] += out.co2_gps * dt_s * kJPerKwh / 1000.0;
    if (f.engine_on) t["engine_on_s"] += dt_s * kJPerKwh, t["engine_rpm_s"] += f.engine_speed_rpm * dt_s * kJPerKwh;
    if (f.engine_started) t["starts"] += kJPerKwh;
  }
  if (std::abs(co2_g - result.co2_g) > 1e-6 * result.co2_g) {
    std::fprintf(stderr, "the replayed hybrid step drifted: %.3f / %.3f g\n", co2_g, result.co2_g);
    std::exit(1);
  }
  for (auto& [name, value] : t) value /= kJPerKwh;
  return t;
}

// The diagnosis's K_CO2 (diagnosis.cpp, charge_correction_g_per_wh): the base model from its start
// charge and a tenth of its window either side, the line of its CO2 (g) against its terminal energy (Wh).
double k_co2_g_per_wh(const VehicleParams& base, const Trip& trip) {
  std::array<double, 3> x{}, y{};
  for (std::size_t i = 0; i < 3; ++i) {
    const Terms t = model_terms(with_start_charge_side(base, static_cast<int>(i) - 1), trip);
    x[i] = 1000.0 * t.at("terminal"), y[i] = 1000.0 * t.at("co2_kg");
  }
  const ChargeLine line = charge_line(x, y);
  return line.x_spread > 1e-6 ? line.slope : 0.0;
}

double term(const Terms& t, const char* name) { return t.count(name) ? t.at(name) : 0.0; }

// One trip's table: each term for the generator and the model, and the CO2 before and after the
// charge correction (the same slope on both sides, as in the diagnosis).
void print_trip(const std::string& car, const Trip& route, const Terms& g, const Terms& m, double k) {
  std::printf("\n%s, %s (kWh; engine_on_s in s; co2 in kg): generator, model, model − generator\n", car.c_str(),
              route.source.c_str());
  for (const char* name : kTermOrder) {
    const double a = term(g, name), b = term(m, name);
    std::printf("  %-16s %9.3f %9.3f  %+9.3f\n", name, a, b, b - a);
  }
  const double duration_s = route.time_s.back() - route.time_s.front();
  const double g_co2 = 1000.0 * term(g, "co2_kg"), m_co2 = 1000.0 * term(m, "co2_kg");
  const double g_corr = g_co2 - k * 1000.0 * term(g, "terminal"), m_corr = m_co2 - k * 1000.0 * term(m, "terminal");
  std::printf(
      "  engine on %.0f / %.0f %% of the time, at %.0f / %.0f rpm and %.1f / %.1f kW; brake / fuel %.3f / %.3f\n",
      100.0 * term(g, "engine_on_s") / duration_s, 100.0 * term(m, "engine_on_s") / duration_s,
      term(g, "engine_rpm_s") / term(g, "engine_on_s"), term(m, "engine_rpm_s") / term(m, "engine_on_s"),
      3600.0 * term(g, "engine_brake") / term(g, "engine_on_s"),
      3600.0 * term(m, "engine_brake") / term(m, "engine_on_s"), term(g, "engine_brake") / term(g, "fuel"),
      term(m, "engine_brake") / term(m, "fuel"));
  std::printf("  CO2 %+.1f %% raw; K_CO2 %.3f g/Wh; corrected %.0f / %.0f g: %+.1f %%\n", 100.0 * (m_co2 / g_co2 - 1.0),
              k, g_corr, m_corr, 100.0 * (m_corr / g_corr - 1.0));
}

// The model's engine map (its calibrated Willans line) at the generator's own fuelled points (its
// engine speed, brake power and coolant; a start's second left out), by the generator's power: the
// engine alone, without the energy management's choices.
struct MapSums {
  double model_g = 0.0, truth_g = 0.0, seconds = 0.0;
};

void add_engine_map(const VehicleParams& model, const truth::TrueHybridCar& h, const Trip& route,
                    std::map<int, MapSums>& by_power) {
  const truth::TrueHybridSignals exact = truth::drive_hybrid(h, route, {});
  for (std::size_t k = 1; k < route.size(); ++k) {
    if (exact.engine_kw[k] <= 0.0 || exact.engine_kw[k - 1] <= 0.0) continue;
    const double rpm = exact.engine_speed_rpm[k], dt_s = sample_dt_s(route, k);
    const double bmep = bmep_bar(exact.engine_kw[k], rpm, model.engine.capacity_cc);
    const double cold = cold_friction_multiplier(model.willans, exact.coolant_c[k], 0.0);
    const double x_bar = fuel_mep_bar(model.willans, bmep, mean_piston_speed_mps(model.engine.stroke_mm, rpm), cold);
    MapSums& bin = by_power[static_cast<int>(std::floor(exact.engine_kw[k] / 10.0))];
    bin.model_g +=
        fuel_rate_gps(x_bar, rpm, model.engine.capacity_cc, model.fuel_constants.lower_heating_value_kj_per_kg) *
        model.fuel_constants.co2_g_per_fuel_g * dt_s;
    bin.truth_g += exact.co2_gps[k] * dt_s;
    bin.seconds += dt_s;
  }
}

void print_engine_map(const VehicleParams& base, const truth::TrueHybridCar& h, const std::vector<Trip>& routes) {
  std::map<int, MapSums> lab, road;
  add_engine_map(base, h, routes.front(), lab);
  for (std::size_t i = 1; i < routes.size(); ++i) add_engine_map(base, h, routes[i], road);
  std::printf("\n%s: the model's engine map at the generator's points (model − generator CO2; seconds)\n",
              h.car.name.c_str());
  for (const auto& [bin, r] : road) {
    const auto l = lab.find(bin);
    const std::string lab_text =
        l == lab.end() ? "–"
                       : std::to_string(100.0 * (l->second.model_g / l->second.truth_g - 1.0)).substr(0, 5) + " % (" +
                             std::to_string(static_cast<int>(l->second.seconds)) + " s)";
    std::printf("  %3d to %3d kW  lab %-16s road %+.1f %% (%.0f s)\n", bin * 10, bin * 10 + 10, lab_text.c_str(),
                100.0 * (r.model_g / r.truth_g - 1.0), r.seconds);
  }
}

void report(const truth::TrueHybridCar& h) {
  const VehicleParams base = test::hybrid_base_model(h);
  std::vector<Trip> routes, measured;
  routes.push_back(truth::lab_route());
  routes.back().source = "lab WLTC x2";
  measured.push_back(truth::hybrid_lab_test(h, truth::kLabSeed));
  std::mt19937 hills(truth::kRoadSeed);
  const std::vector<truth::RoutePlan> plans = truth::hybrid_plans();
  for (std::size_t i = 0; i < plans.size(); ++i) {
    routes.push_back(truth::detail::build_route(plans[i], hills));
    routes.back().source = plans[i].name;
  }
  for (Trip& trip : truth::hybrid_road_trips(h, {}, truth::kRoadSeed)) measured.push_back(std::move(trip));
  for (std::size_t i = 0; i < routes.size(); ++i) {
    const Terms g = generator_terms(h, routes[i]);
    check_against_generator(h, routes[i], g);
    print_trip(h.car.name, routes[i], g, model_terms(base, measured[i]), k_co2_g_per_wh(base, measured[i]));
  }
  print_engine_map(base, h, routes);
}

// The generator's lab CO2 corrected to a zero charge change with its own slope (two runs from start
// charges 0.05 apart), the measure a change of its motor's losses is held to.
double generator_lab_corrected_g(const truth::TrueHybridCar& h) {
  const Trip lab = truth::lab_route();
  truth::TrueHybridCar other = h;
  other.start_soc += 0.05;
  const Terms a = generator_terms(h, lab), b = generator_terms(other, lab);
  const double k = (b.at("co2_kg") - a.at("co2_kg")) / (b.at("terminal") - a.at("terminal"));  // kg/kWh
  return 1000.0 * (a.at("co2_kg") - k * a.at("terminal"));
}

// --lab SHARE: the factor on the generator motor's torque-free losses (idle, iron) that keeps its lab
// test's charge-corrected CO2 where the old generator had it (a fixed 3500 W copper loss at peak
// torque, 120 W idle, 500 W iron on both cars) with a copper loss of SHARE of the rated power.
void lab_balance(double copper_share) {
  for (auto h : {truth::prius_like(), truth::p2_like()}) {
    constexpr double kOldIdle_w = 120, kOldCopper_w = 3500, kOldIron_w = 500;
    h.motor_idle_loss_w = kOldIdle_w, h.motor_copper_loss_w = kOldCopper_w, h.motor_iron_loss_w = kOldIron_w;
    const double target_g = generator_lab_corrected_g(h);
    h.motor_copper_loss_w = copper_share * 1000.0 * h.motor_kw;
    double lo = 0.0, hi = 3.0;
    for (int i = 0; i < 50; ++i) {
      const double f = 0.5 * (lo + hi);
      h.motor_idle_loss_w = f * kOldIdle_w, h.motor_iron_loss_w = f * kOldIron_w;
      (generator_lab_corrected_g(h) > target_g ? hi : lo) = f;
    }
    h.motor_idle_loss_w = lo * kOldIdle_w, h.motor_iron_loss_w = lo * kOldIron_w;
    std::printf(
        "%s: lab %.1f g corrected with %.0f W copper; %.0f W copper, torque-free x%.3f (idle %.0f W, iron "
        "%.0f W): %.1f g\n",
        h.car.name.c_str(), target_g, kOldCopper_w, h.motor_copper_loss_w, lo, h.motor_idle_loss_w, h.motor_iron_loss_w,
        generator_lab_corrected_g(h));
  }
}

}  // namespace
}  // namespace lab2road

int main(int argc, char** argv) {
  using namespace lab2road;
  if (argc == 3 && std::string(argv[1]) == "--lab") {
    lab_balance(std::atof(argv[2]));
    return 0;
  }
  for (const char* name : {"prius_like", "p2_like"}) {
    if (argc > 1 && std::string(argv[1]) != name) continue;
    report(test::truth::hybrid_car_named(name));
  }
  return 0;
}
