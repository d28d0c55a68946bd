#include "generic_hybrid.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "io/text_format.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

// Generic sizes (not yet chosen on data; docs/formats.md gives their sources). A full hybrid's pack:
// the Prius's (2016) 1.3 kWh at 201.6 V, the Ioniq's 1.56 kWh at 240 V, for 1400–1600 kg: about
// 0.0009 kWh per kg of test mass; a plug-in's: the Prius Prime's 8.8 kWh, the RAV4 Prime's 18.1 kWh
// for 1600–2100 kg, about 0.007 kWh/kg, at about 350 V.
constexpr double kHybridCapacity_kwh_per_kg = 0.0009, kPluginCapacity_kwh_per_kg = 0.007;
constexpr double kHybridPackVoltage_v = 200.0, kPluginPackVoltage_v = 350.0;
// Power cells: a hybrid's pack gives about 20 times its capacity in kW (the Prius's 27 kW from
// 1.3 kWh), a plug-in's about 6 times (the RAV4 Prime's ~110 kW from 18 kWh); their resistance per
// capacity is a fraction of an energy cell's (the Prius's NiMH pack: about 0.3 Ω at 6.5 Ah).
constexpr double kHybridDischargeRate_c = 20.0, kPluginDischargeRate_c = 6.0;
constexpr double kChargeOverDischarge = 0.8;
constexpr double kHybridResistanceFactor = 0.3, kPluginResistanceFactor = 0.5;
// The SOC windows: a full hybrid keeps 40–80 % around 60 % (Toyota's, as measured by Argonne's D3
// tests of the Prius); a plug-in uses 15–95 %, then sustains its charge near 20 %.
constexpr double kHybridMinSoc = 0.4, kHybridMaxSoc = 0.8, kHybridTargetSoc = 0.6;
constexpr double kPluginMinSoc = 0.15, kPluginMaxSoc = 0.95, kPluginTargetSoc = 0.2;
// The traction motor per test mass: the Prius's MG2 53 kW for 1500 kg (0.035 kW/kg); a plug-in's
// stronger (the Prius Prime 68 kW + MG1, the RAV4 Prime 134 kW front motor: about 0.06 kW/kg). Base
// speed 3000 rpm, top speed 14000 rpm (the Prius's MG2: 207 N·m to 2450 rpm, 13500 rpm).
constexpr double kHybridMotor_kw_per_kg = 0.035, kPluginMotor_kw_per_kg = 0.06;
// A full hybrid with a stepped gearbox (P2: Hyundai's, Kia's, Ford's) has a smaller motor beside its
// engine: Sonata 38 kW for 1650 kg, Sorento 44 kW for 1930 kg, Explorer 35 kW for 2400 kg (about
// 0.015-0.023 kW/kg); 0.02 chosen on the EPA list's even hybrid rows (docs/validation.md).
constexpr double kParallelHybridMotor_kw_per_kg = 0.02;
// A power split's engine is an Atkinson-cycle engine built for it: Toyota's 2ZR-FXE (1.8 l, Prius
// 2016) and A25A-FXS (2.5 l) reach 40 % and 41 % peak brake efficiency (Toyota's press releases,
// December 2015 and 2016), where a conventional engine of the list reaches about 36 %: its Willans
// conversion a scaled by this factor, chosen on the EPA list's even hybrid rows (docs/validation.md).
constexpr double kAtkinsonConversionFactor = 0.40 / 0.36;
// Those 40 % engines are four-cylinder ones; Toyota gives no such figure for the V6 of its large
// power splits (the Lexus RX 450h's and LC 500h's 3.5 l), which came out 11 and 26 % below their
// FTP-75 with the factor: more than four cylinders keep the conventional conversion (1.0, 1.04, 1.08
// tried on the even rows: FTP MAE 8.3, 8.5, 8.7 %; docs/validation.md).
constexpr int kAtkinsonMaxCylinders = 4;
// Hyundai's and Kia's P2 hybrids (Ioniq, Niro, Elantra) have the Kappa 1.6 GDi built for them, an
// Atkinson engine of 40 % (Hyundai, 2016), 48 kW per litre; their turbo 1.6 (Santa Fe, Sorento:
// 82 kW/l) and the Sonata's 2.0 (56 kW/l) are not such engines. A parallel hybrid's engine of at most
// this specific power has the factor too (50 and 60 tried on the even rows, FTP MAE 6.8, 7.0 %).
constexpr double kAtkinsonMaxSpecificPower_kw_per_l = 50.0;
// A stepped parallel hybrid with an engine of this much power per test mass or more (the Audi A7
// 55 TFSIe's 0.082 kW/kg, the Panamera 4S E-Hybrid's 0.13, where Hyundai's and Kia's reach 0.066)
// measures as the converter automatics do, 30 % above the P2 model: engine-coupled (P1) without a
// word, as they are. Chosen on the even rows between those two (0.07 and 0.08 score the same).
constexpr double kPerformanceEngine_kw_per_kg = 0.075;
constexpr double kMotorBaseSpeed_rpm = 3000.0, kMotorMaxSpeed_rpm = 14000.0;
// The generator (MG1) of a power split: the Prius's 42 kW beside its 53 kW MG2, 10000 rpm.
constexpr double kGeneratorOverMotorPower = 0.8, kGeneratorBaseSpeed_rpm = 3500.0, kGeneratorMaxSpeed_rpm = 10000.0;
// The motor's gear by position: a belt's 2.5 (P0), on the shaft (P1, P2), a gearbox-output gear of 2
// (P3), an electric axle's 9 (P4); a power split's MG2 reduction to the ring, the Prius's 2.636.
constexpr std::array<double, 5> kPositionMotorRatio{2.5, 1.0, 1.0, 2.0, 9.0};
constexpr double kSplitMotorRatio = 2.636;
// A warm restart's fuel: the engine's spin-up and its first firing cycles, about a second of idling
// (0.2–0.4 g for 1.5–2.5 l engines; Argonne's and Toyota's restart figures).
constexpr double kStartFuel_g_per_l = 0.15;
// The 12 V consumers of a hybrid that drives electrically (P2–P4, power split): a conventional car's
// generic load (590 W + 60 W per litre, chosen on the list's conventional rows) holds the engine's
// electrics, its fuel pump, ignition, injection and fan, which run only while the engine does, about
// a quarter of an FTP-75 here (docs/validation.md); what stays is an electric car's, whose generic
// value, chosen on the list's battery-electric even rows (generic_electric.cpp), is taken as it is.
// An engine-coupled hybrid (P0, P1) runs its engine whenever it moves and keeps the conventional load.
constexpr double kElectricDrivingLowVoltageLoad_w = 600.0;
constexpr double kChargePathEfficiency = 0.88;

void set_hybrid_battery(const VehicleSpec& spec, const VehicleParams& p, HybridParams& h,
                        std::vector<std::string>& derived) {
  const bool plug_in = spec.powertrain == Powertrain::plugin_hybrid;
  const BatterySpec& bs = spec.battery;
  BatteryParams& battery = h.battery;
  battery.chemistry = bs.chemistry.value_or(BatteryChemistry::nmc);
  battery.capacity_kwh = bs.capacity_kwh.value_or((plug_in ? kPluginCapacity_kwh_per_kg : kHybridCapacity_kwh_per_kg) *
                                                  p.road_load.mass_kg);
  if (!bs.capacity_kwh) derived.push_back(format("drive battery %.1f kWh (from the test mass)", battery.capacity_kwh));
  battery.nominal_voltage_v = bs.voltage_v.value_or(plug_in ? kPluginPackVoltage_v : kHybridPackVoltage_v);
  battery.resistance_ohm = bs.resistance_ohm.value_or(
      (plug_in ? kPluginResistanceFactor : kHybridResistanceFactor) *
      generic_pack_resistance_ohm(battery.chemistry, battery.capacity_kwh, battery.nominal_voltage_v));
  if (!bs.resistance_ohm)
    derived.push_back(format("drive battery resistance %.3f Ω (power cells)", battery.resistance_ohm));
  const double rate_c = plug_in ? kPluginDischargeRate_c : kHybridDischargeRate_c;
  battery.max_discharge_kw =
      bs.max_discharge_kw.value_or(std::min(rate_c * battery.capacity_kwh, 1.2 * h.motor.rated_power_kw));
  battery.max_charge_kw = bs.max_charge_kw.value_or(kChargeOverDischarge * battery.max_discharge_kw);
  battery.charge_taper_soc = 1.0;  // a hybrid's window ends well below full
  const HybridSpec& hs = spec.hybrid;
  battery.min_soc = hs.min_soc.value_or(plug_in ? kPluginMinSoc : kHybridMinSoc);
  battery.max_soc = hs.max_soc.value_or(plug_in ? kPluginMaxSoc : kHybridMaxSoc);
  h.ecms.target_soc = hs.target_soc.value_or(plug_in ? kPluginTargetSoc : kHybridTargetSoc);
  // The penalty doubles the price of electricity at the window's floor, as a full hybrid's does at
  // 40 %. A plug-in's window above its target is its charge-depleting range, so its half window is
  // the distance below: with twice that (as before 2026-12-18) electricity at the floor cost only
  // 1.125 times its price, the charge ran down to the floor in every charge-sustaining test and the
  // car drove on with a battery that could give nothing (docs/validation.md, the plug-ins' rows).
  h.ecms.half_window =
      std::max(0.05, std::min(h.ecms.target_soc - battery.min_soc, battery.max_soc - h.ecms.target_soc));
  if (plug_in) h.ecms.half_window = std::max(0.05, h.ecms.target_soc - battery.min_soc);
  // The price of the cells' energy in fuel: what the engine's margin spends to put it there, 1/a of
  // the Willans line (fuel per brake energy at the margin) over the electric path's efficiency
  // (machine, inverter and cells, about 0.88), so that charging at the target SOC just breaks even.
  h.ecms.equivalence_factor = hs.equivalence_factor.value_or(1.0 / (p.willans.a * kChargePathEfficiency));
  h.initial_soc = hs.initial_soc.value_or(plug_in ? battery.max_soc : h.ecms.target_soc);
}

ElectricMachineParams generic_machine(double rated_kw, std::optional<double> torque_nm, double base_rpm,
                                      double max_rpm) {
  ElectricMachineParams m;
  m.rated_power_kw = rated_kw;
  m.peak_torque_nm = torque_nm.value_or(1000.0 * rated_kw / rpm_to_radps(base_rpm));
  m.max_speed_rpm = max_rpm;
  m.spin_loss_kw = 0.0075 * rated_kw;  // electric_machine.hpp's 0.75 % of rated
  return m;
}

void set_hybrid_machines(const VehicleSpec& spec, const VehicleParams& p, HybridParams& h,
                         std::vector<std::string>& derived) {
  const bool plug_in = spec.powertrain == Powertrain::plugin_hybrid;
  const MotorSpec& ms = spec.motor;
  const bool parallel = h.architecture == HybridArchitecture::parallel;
  const double motor_kw_per_kg = plug_in    ? kPluginMotor_kw_per_kg
                                 : parallel ? kParallelHybridMotor_kw_per_kg
                                            : kHybridMotor_kw_per_kg;
  const double motor_kw = ms.rated_power_kw.value_or(motor_kw_per_kg * p.road_load.mass_kg);
  if (!ms.rated_power_kw) derived.push_back(format("motor %.0f kW (from the test mass)", motor_kw));
  h.motor =
      generic_machine(motor_kw, ms.peak_torque_nm, kMotorBaseSpeed_rpm, ms.max_speed_rpm.value_or(kMotorMaxSpeed_rpm));
  const HybridSpec& hs = spec.hybrid;
  const double generator_kw = hs.generator_power_kw.value_or(kGeneratorOverMotorPower * motor_kw);
  h.generator = generic_machine(generator_kw, std::nullopt, kGeneratorBaseSpeed_rpm, kGeneratorMaxSpeed_rpm);
  const bool split = h.architecture == HybridArchitecture::power_split;
  const double generic_ratio = split ? kSplitMotorRatio : kPositionMotorRatio[static_cast<std::size_t>(h.position)];
  h.motor_ratio = hs.motor_ratio.value_or(ms.reduction_ratio.value_or(generic_ratio));
  h.motor_gear_efficiency =
      (!split && (h.position == MotorPosition::p1 || h.position == MotorPosition::p2)) ? 1.0 : 0.97;
}

// Whether the engine is one built for a hybrid, of Toyota's, Honda's or Hyundai's 40 %: a power
// split's four-cylinder, or a parallel hybrid's low-specific-power engine that drives electrically.
bool atkinson_engine(const VehicleSpec& spec, const HybridParams& h) {
  if (spec.engine.cylinders.value_or(kAtkinsonMaxCylinders) > kAtkinsonMaxCylinders) return false;
  if (h.architecture == HybridArchitecture::power_split) return true;
  const double specific_power_kw_per_l = spec.engine.rated_power_kw / (spec.engine.capacity_cc / 1000.0);
  return h.position == MotorPosition::p2 && specific_power_kw_per_l <= kAtkinsonMaxSpecificPower_kw_per_l;
}

}  // namespace

void set_hybrid_drive(const VehicleSpec& spec, VehicleParams& p, std::vector<std::string>& derived) {
  HybridParams& h = p.hybrid;
  const HybridSpec& hs = spec.hybrid;
  h.plug_in = spec.powertrain == Powertrain::plugin_hybrid;
  // Without a word, a CVT-like (or no) gearbox is the planetary e-CVT, a stepped one a P2 parallel.
  const bool stepped = spec.transmission.type != TransmissionType::cvt;
  h.architecture = hs.architecture.value_or(stepped ? HybridArchitecture::parallel : HybridArchitecture::power_split);
  if (!hs.architecture)
    derived.push_back(
        format("hybrid architecture %s (from the transmission)", std::string(to_string(h.architecture)).c_str()));
  // A parallel hybrid on a torque-converter automatic (the EPA list's "Automatic", "Semi-Automatic":
  // Ford's, BMW's, Porsche's Cayenne, Volvo's and Mini's plug-ins, Jeep's) is a P1 without a word:
  // engine-coupled, no electric driving. As P2 cars these came out 13–36 % below their charge-
  // sustaining FTP-75 while the dual-clutch ones (Hyundai's, Kia's) were within 10 %; chosen on the
  // list's even hybrid rows (docs/validation.md). Why they drive so (a converter kept behind the
  // motor, a strategy that keeps the engine running) the list does not say.
  const bool converter_automatic = stepped && spec.transmission.type == TransmissionType::automatic;
  const bool performance_engine =
      stepped && spec.engine.rated_power_kw >= kPerformanceEngine_kw_per_kg * p.road_load.mass_kg;
  h.position =
      hs.motor_position.value_or(converter_automatic || performance_engine ? MotorPosition::p1 : MotorPosition::p2);
  if (!hs.motor_position && h.architecture == HybridArchitecture::parallel)
    derived.push_back(format("motor position %s (from the transmission and the engine's power per mass)",
                             std::string(to_string(h.position)).c_str()));
  if (atkinson_engine(spec, h)) {
    p.willans.a *= kAtkinsonConversionFactor;
    derived.push_back(
        format("Atkinson-cycle engine: conversion %.2f times a conventional one's", kAtkinsonConversionFactor));
  }
  set_hybrid_machines(spec, p, h, derived);
  set_hybrid_battery(spec, p, h, derived);
  h.engine_start_fuel_g = hs.engine_start_fuel_g.value_or(kStartFuel_g_per_l * p.engine.capacity_cc / 1000.0);
  if (hs.min_engine_on_s) h.min_engine_on_s = *hs.min_engine_on_s;
  const bool engine_coupled = h.architecture == HybridArchitecture::parallel && turns_with_engine(h.position);
  if (!spec.vehicle.electric_load_w && !engine_coupled) {
    p.electrics.electric_load_w = kElectricDrivingLowVoltageLoad_w;
    derived.push_back(format("12 V load %.0f W (an electric car's: the engine's electrics run only while it does)",
                             kElectricDrivingLowVoltageLoad_w));
  }
  if (spec.charger.efficiency) h.charger.efficiency = *spec.charger.efficiency;
  if (spec.charger.power_kw) h.charger.power_kw = *spec.charger.power_kw;
  // The launch is electric or through a clutch: no torque converter (hybrid_step.cpp).
  p.drivetrain.torque_converter = false;
  p.drivetrain.converter_standstill_torque_nm = 0.0;
}

}  // namespace lab2road
