#include "hybrid_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine.hpp"
#include "generic_calibration.hpp"
#include "io/vehicle_json.hpp"
#include "simulation.hpp"
#include "test_vehicles.hpp"
#include "units.hpp"

namespace lab2road {
namespace {

// The EPA list's 2022 Prius (road load, test mass; engine and motor from Toyota's data) as a spec.
std::string prius_json(const std::string& extra = "") {
  return R"({"id": "prius", "powertrain": "hybrid", "fuel": "gasoline",
    "engine": {"capacity_cc": 1798, "rated_power_kw": 72, "rated_speed_rpm": 5200, "peak_torque_nm": 142},
    "transmission": {"type": "cvt", "final_drive": 3.22},
    "vehicle": {"test_mass_kg": 1587.6, "f0_n": 113.83, "f1_n_per_kmh": 0.43859, "f2_n_per_kmh2": 0.025889,
                "tyre": "195/65 R15"},
    "motor": {"rated_power_kw": 53, "peak_torque_nm": 163},
    "battery": {"capacity_kwh": 1.3, "voltage_v": 201.6})" +
         extra + "}";
}

// A parallel hybrid with a 6-speed DCT (the Ioniq's layout), its motor at `position`.
std::string parallel_json(const std::string& position, const std::string& powertrain = "hybrid") {
  return R"({"id": "parallel", "powertrain": ")" + powertrain + R"(", "fuel": "gasoline",
    "engine": {"capacity_cc": 1580, "rated_power_kw": 77, "rated_speed_rpm": 5700, "peak_torque_nm": 147},
    "transmission": {"type": "dct", "gears": 6},
    "vehicle": {"test_mass_kg": 1530, "f0_n": 100, "f1_n_per_kmh": 0.3, "f2_n_per_kmh2": 0.027},
    "motor": {"rated_power_kw": 32},
    "hybrid": {"architecture": "parallel", "motor_position": ")" +
         position + R"("}})";
}

VehicleParams params_of(const std::string& json) {
  return generic_calibration(parse_vehicle_spec(json, "test.json").spec).params;
}

struct Totals {
  double fuel_j = 0, cells_j = 0, unmet_j = 0, out_j = 0, scale_j = 0;
  double battery_side_j = 0, machines_and_consumers_j = 0;
  double min_loss_w = 0, min_soc = 1, max_soc = 0, start_soc = 0, end_soc = 0;
  double co2_g = 0, distance_km = 0;
  double max_regen_over_limit = -1e9, max_charge_over_limit = -1e9;
  int engine_starts = 0, engine_on_steps = 0, steps = 0;
};

// Every power of every step over a cycle, summed; each loss's most negative value; the regeneration's
// torque and charge power against their limits.
Totals drive(const VehicleParams& p, const std::string& cycle_name, int repeats = 1) {
  const TestProcedure procedure = test::cycle(cycle_name);
  const Trip& trip = procedure.segments.front().trip;
  VehicleState state = initial_state(p, 23.0);
  Totals t;
  t.start_soc = state.soc;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t k = 0; k + 1 < trip.size(); ++k) {
      const double dt_s = trip.time_s[k + 1] - trip.time_s[k];
      const double v0 = kmh_to_mps(trip.speed_kmh[k]), v1 = kmh_to_mps(trip.speed_kmh[k + 1]);
      StepInput input;
      input.speed_mps = 0.5 * (v0 + v1);
      input.accel_mps2 = (v1 - v0) / dt_s;
      const double soc = state.soc;
      StepOutput out;
      const HybridFlow f = hybrid_step(p, state, input, dt_s, out);
      const double out_w = f.wheel_w + f.friction_brake_w + f.transmission_loss_w + f.engine_loss_w +
                           f.engine_auxiliary_w + f.machine_loss_w + f.inverter_loss_w + f.auxiliary_w + f.dcdc_loss_w +
                           f.battery.loss_w;
      t.fuel_j += f.fuel_w * dt_s;
      t.cells_j += f.battery.chemical_w * dt_s;
      t.unmet_j += f.unmet_w * dt_s;
      t.out_j += out_w * dt_s;
      t.scale_j += (std::abs(f.fuel_w) + std::abs(f.battery.chemical_w) + std::abs(f.wheel_w)) * dt_s;
      t.battery_side_j += f.battery.chemical_w * dt_s;
      t.machines_and_consumers_j += (f.machine_shaft_w + f.machine_loss_w + f.inverter_loss_w + f.auxiliary_w +
                                     f.dcdc_loss_w + f.battery.loss_w) *
                                    dt_s;
      for (const double loss : {f.friction_brake_w, f.transmission_loss_w, f.engine_loss_w, f.machine_loss_w,
                                f.inverter_loss_w, f.dcdc_loss_w, f.battery.loss_w})
        t.min_loss_w = std::min(t.min_loss_w, loss);
      if (f.wheel_w < 0.0 && f.motor_speed_rpm > 0.0) {
        const double motor_radps = rpm_to_radps(f.motor_speed_rpm);
        const double torque_nm = f.motor_shaft_w / motor_radps;
        t.max_regen_over_limit =
            std::max(t.max_regen_over_limit, -torque_nm - torque_limit_nm(p.hybrid.motor, motor_radps));
        t.max_charge_over_limit = std::max(t.max_charge_over_limit,
                                           -f.battery.terminal_w - max_terminal_charge_w(p.hybrid.battery, soc, dt_s));
      }
      t.engine_starts += f.engine_started ? 1 : 0;
      t.engine_on_steps += f.engine_on ? 1 : 0;
      t.co2_g += out.co2_gps * dt_s;
      t.distance_km += input.speed_mps * dt_s / 1000.0;
      t.min_soc = std::min(t.min_soc, state.soc);
      t.max_soc = std::max(t.max_soc, state.soc);
      ++t.steps;
    }
  }
  t.end_soc = state.soc;
  return t;
}

// A P2 car whose engine holds 6.5 bar while it runs (HybridParams::engine_load_bmep_bar, as the
// CO2MPAS hybrid demo's calibration has it).
VehicleParams held_load_p2() {
  VehicleParams p = params_of(parallel_json("P2"));
  p.hybrid.engine_load_bmep_bar = 6.5;
  return p;
}

std::vector<std::pair<std::string, VehicleParams>> hybrids() {
  return {{"power_split", params_of(prius_json())}, {"P0", params_of(parallel_json("P0"))},
          {"P2", params_of(parallel_json("P2"))},   {"P3", params_of(parallel_json("P3"))},
          {"P4", params_of(parallel_json("P4"))},   {"plugin_P2", params_of(parallel_json("P2", "plugin_hybrid"))},
          {"P2_held_load", held_load_p2()}};
}

// Fuel and the cells' energy in = the wheels' energy, the friction brakes and every loss out, to 1e-9
// of the energy that flowed; no loss negative at any step; nothing unmet on cycles the cars can drive.
TEST(HybridStep, FuelCellsWheelsAndLossesAddUp) {
  for (const auto& [name, p] : hybrids()) {
    for (const char* cycle : {"ftp75", "hwfet", "wltc3b", "us06"}) {
      const Totals t = drive(p, cycle);
      EXPECT_NEAR(t.fuel_j + t.cells_j + t.unmet_j, t.out_j, 1e-9 * t.scale_j) << name << " " << cycle;
      EXPECT_GE(t.min_loss_w, -1e-6) << name << " " << cycle;
      EXPECT_GT(t.fuel_j, 0.0) << name << " " << cycle;
      if (std::string(cycle) != "us06") {
        EXPECT_EQ(t.unmet_j, 0.0) << name << " " << cycle;
      }
    }
  }
}

// The battery's side alone: the cells' energy = the machines' shafts and losses, the inverters, the
// consumers, the DC/DC and the battery's own loss.
TEST(HybridStep, BatteryEnergyIsMotorAuxiliaryAndLosses) {
  for (const auto& [name, p] : hybrids()) {
    const Totals t = drive(p, "wltc3b");
    EXPECT_NEAR(t.battery_side_j, t.machines_and_consumers_j, 1e-9 * t.scale_j) << name;
  }
}

// A charge-sustaining hybrid stays in its window and ends a cycle near where it began; a plug-in from
// full ends four WLTCs depleted to its sustaining charge, never below its window.
TEST(HybridStep, ChargeSustainingStaysInTheWindow) {
  for (const auto& [name, p] : hybrids()) {
    const Totals t = drive(p, "wltc3b", p.hybrid.plug_in ? 4 : 1);
    EXPECT_GE(t.min_soc, p.hybrid.battery.min_soc - 1e-9) << name;
    EXPECT_LE(t.max_soc, p.hybrid.battery.max_soc + 1e-9) << name;
    if (p.hybrid.plug_in) {
      EXPECT_LT(t.end_soc, p.hybrid.ecms.target_soc + 0.1) << name;
    } else {
      EXPECT_LT(std::abs(t.end_soc - t.start_soc), 0.5 * (p.hybrid.battery.max_soc - p.hybrid.battery.min_soc)) << name;
    }
  }
}

// Braking, the motor never takes more torque than it has, nor the battery more power than it takes.
TEST(HybridStep, RegenerationWithinTheMotorAndBatteryLimits) {
  for (const auto& [name, p] : hybrids()) {
    for (const char* cycle : {"ftp75", "us06"}) {
      const Totals t = drive(p, cycle);
      EXPECT_LE(t.max_regen_over_limit, 1e-6) << name << " " << cycle;
      EXPECT_LE(t.max_charge_over_limit, 1e-6) << name << " " << cycle;
    }
  }
}

StepOutput one_step(const VehicleParams& p, double speed_kmh, double accel_mps2, double soc) {
  VehicleState state = initial_state(p, 85.0);
  state.soc = soc;
  StepInput input;
  input.speed_mps = kmh_to_mps(speed_kmh);
  input.accel_mps2 = accel_mps2;
  StepOutput out;
  (void)hybrid_step(p, state, input, 1.0, out);
  return out;
}

// At the target charge: creeping at 20 km/h (a few kW) is electric; 100 km/h accelerating (40 kW and
// more) runs the engine. A motor that turns with the engine (P0) cannot drive alone.
TEST(HybridStep, EcmsDrivesElectricAtLowPowerAndTheEngineAtHigh) {
  for (const auto& [name, p] : hybrids()) {
    const double soc = p.hybrid.ecms.target_soc;
    const StepOutput low = one_step(p, 20.0, 0.0, soc);
    const StepOutput high = one_step(p, 100.0, 0.8, soc);
    EXPECT_EQ(low.engine_on, name == "P0") << name;
    EXPECT_EQ(low.fuel_gps > 0.0, name == "P0") << name;
    EXPECT_TRUE(high.engine_on) << name;
    EXPECT_GT(high.fuel_gps, 0.0) << name;
  }
}

// One step with the engine running since 20 s (beyond its minimum run).
StepOutput running_step(const VehicleParams& p, double speed_kmh, double accel_mps2, double soc) {
  VehicleState state = initial_state(p, 85.0);
  state.soc = soc;
  state.hybrid_engine_on = true;
  state.hybrid_engine_on_s = 20.0;
  StepInput input;
  input.speed_mps = kmh_to_mps(speed_kmh);
  input.accel_mps2 = accel_mps2;
  StepOutput out;
  (void)hybrid_step(p, state, input, 1.0, out);
  return out;
}

// With a held load, the running engine gives it where the motor can take the rest or give the
// shortfall: cruising at 70 km/h (about 10 kW at the wheels) the motor charges, accelerating at
// 100 km/h (about 50 kW) it assists; the engine's load is the held one either way.
TEST(HybridStep, AHeldLoadShiftsTheEnginesPointByTheMotor) {
  const VehicleParams p = held_load_p2();
  VehicleParams ecms_only = p;
  ecms_only.hybrid.engine_load_bmep_bar = 0.0;
  for (const auto& [speed_kmh, accel_mps2] : {std::pair{70.0, 0.0}, std::pair{100.0, 0.6}}) {
    // Nearly empty, the engine already running: electricity is dear, the engine stays on.
    const double soc = p.hybrid.battery.min_soc + 0.02;
    const StepOutput out = running_step(p, speed_kmh, accel_mps2, soc);
    ASSERT_TRUE(out.engine_on) << speed_kmh;
    EXPECT_NEAR(bmep_bar(out.engine_power_kw, out.engine_speed_rpm, p.engine.capacity_cc), 6.5, 1e-6) << speed_kmh;
    const double wheel_kw = out.wheel_power_kw;
    // Charging when the wheels ask less than the engine gives, assisting when more.
    EXPECT_EQ(out.battery_kw<0.0, out.engine_power_kw> wheel_kw) << speed_kmh;
    const StepOutput free = running_step(ecms_only, speed_kmh, accel_mps2, soc);
    EXPECT_NE(free.engine_power_kw, out.engine_power_kw) << speed_kmh;
  }
}

// Before the warm-up load's end the running engine holds that light load, after it the held one; the
// motor gives the difference either way (the warm-up hold keeps the engine on at both times).
TEST(HybridStep, AWarmupLoadIsHeldUntilItsEnd) {
  VehicleParams p = held_load_p2();
  p.hybrid.warmup_engine_on_until_s = 100.0;  // the engine kept running through both times
  p.hybrid.warmup_load_until_s = 60.0;
  p.hybrid.warmup_load_bmep_bar = 1.0;
  for (const double time_s : {30.0, 90.0}) {
    VehicleState state = initial_state(p, 85.0);
    state.soc = p.hybrid.ecms.target_soc;
    state.time_since_start_s = time_s;
    state.hybrid_engine_on = true;
    state.hybrid_engine_on_s = 20.0;
    StepInput input;
    input.speed_mps = kmh_to_mps(50.0);
    input.accel_mps2 = 0.5;
    StepOutput out;
    (void)hybrid_step(p, state, input, 1.0, out);
    ASSERT_TRUE(out.engine_on) << time_s;
    EXPECT_NEAR(bmep_bar(out.engine_power_kw, out.engine_speed_rpm, p.engine.capacity_cc), time_s < 60.0 ? 1.0 : 6.5,
                1e-6)
        << time_s;
    if (time_s < 60.0) {
      EXPECT_GT(out.battery_kw, 0.0) << "the motor drives: the battery discharges";
    }
  }
}

// A warm-up hold keeps a running engine on at a low demand that the ECMS drives electrically once
// the hold is over.
TEST(HybridStep, AWarmupHoldKeepsTheFirstRunGoing) {
  VehicleParams p = params_of(parallel_json("P2"));
  p.hybrid.warmup_engine_on_until_s = 100.0;
  for (const double time_s : {50.0, 150.0}) {
    VehicleState state = initial_state(p, 85.0);
    state.soc = p.hybrid.ecms.target_soc;
    state.time_since_start_s = time_s;
    state.hybrid_engine_on = true;
    state.hybrid_engine_on_s = 20.0;  // beyond the minimum run
    StepInput input;
    input.speed_mps = kmh_to_mps(20.0);
    StepOutput out;
    (void)hybrid_step(p, state, input, 1.0, out);
    EXPECT_EQ(out.engine_on, time_s < 100.0) << time_s;
  }
}

// The hybrid burns less than the same car with its engine alone on the city cycle (the reason it
// exists), and a plug-in from full burns less on its first WLTC than once depleted.
TEST(HybridStep, HybridSavesFuelInTheCity) {
  const VehicleParams hybrid = params_of(parallel_json("P2"));
  VehicleParams conventional = hybrid;
  conventional.powertrain = Powertrain::conventional;
  const ProcedureResult h = simulate_procedure(hybrid, test::cycle("udds"), {});
  const ProcedureResult c = simulate_procedure(conventional, test::cycle("udds"), {});
  EXPECT_LT(h.co2_gkm, 0.85 * c.co2_gkm);
  const VehicleParams plugin = params_of(parallel_json("P2", "plugin_hybrid"));
  const Totals first = drive(plugin, "wltc3b", 1);
  const Totals four = drive(plugin, "wltc3b", 4);
  EXPECT_LT(first.co2_g / first.distance_km, 0.5 * (four.co2_g - first.co2_g) / (four.distance_km - first.distance_km));
}

}  // namespace
}  // namespace lab2road
