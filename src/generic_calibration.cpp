#include "generic_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "environment.hpp"
#include "generic_electric.hpp"
#include "generic_hybrid.hpp"
#include "io/text_format.hpp"
#include "units.hpp"
#include "wheels.hpp"

namespace lab2road {

namespace {

// A 12 V lead-acid battery near its balance charge takes about a quarter of an ampere per Ah at the
// alternator's regulated 14 V (docs/model.md, "Electrics"): recuperation is bounded by it.
constexpr double kChargeAcceptance_a_per_ah = 0.25, kChargingVoltage_v = 14.0;

// Constants chosen on the EPA 2022 test-car table (even rows; the odd rows score them), together
// with the gasoline Willans factors in fuel.cpp: docs/validation.md.
constexpr double kBaseElectricLoad_w = 590.0;    // consumers and engine electrics (fuel pump, ignition, ECU, fan)
constexpr double kCvtHotEfficiency = 0.93;       // belt or chain, pump and converter
constexpr double kUpshiftSpeedShare = 0.126;     // automatic upshift at idle + share·(rated − idle)
constexpr double kDctUpshiftSpeedShare = 0.172;  // DCTs hold gears longer
// Automatic and DCT: a gear is kicked down from (and not shifted up into) when the demand exceeds
// this share of its full load at its engine speed while the driver asks at least
// kKickdownAccelPower_m2ps3 of acceleration × speed: above the hardest second of FTP-75 (19.1), HWFET
// (14.6), SC03 and the WLTC class 3 (20.9), so the lab cycles keep their gears; US06 asks up to 43.
// The load share chosen on the even EPA US06 rows (docs/validation.md, "US06").
constexpr double kKickdownLoadShare = 0.2;
constexpr double kKickdownAccelPower_m2ps3 = 23.0;
constexpr double kConverterCreepTorque_nm_per_l = 6.0;  // drag at rest in Drive: ~1 kW for 2.5 L at idle
constexpr double kReferenceSpecificPower_kw_per_l = 75.0;
constexpr double kReferenceCapacity_cc = 2000.0;
constexpr double kFrictionSpecificPowerExponent = 0.138;
constexpr double kFrictionCapacityExponent = -0.0545;
constexpr double kConversionSpecificPowerExponent = 0.0337;
constexpr double kManualMinDriveShare = 0.21;       // manual gears from idle + share·(rated − idle); WLTP: 0.125
constexpr double kConverterLockupSpeed_mps = 8.16;  // ≈ 29 km/h
constexpr double kTurboSpecificPower_kw_per_l = 75.0;
// Downsized turbo gasoline engines reach their peak torque at about 1500 rpm (VW 1.4 TSI 1500–3500,
// Ford 1.0 EcoBoost 1400–4500, BMW B48 1350–4600); diesels' curve already starts high.
constexpr double kTurboGasolinePlateauFrom_rpm = 1500.0;

double default_rated_speed_rpm(FuelType fuel, bool turbo) {
  if (fuel == FuelType::diesel) return 4000.0;
  return turbo ? 5500.0 : 6000.0;
}

int default_cylinders(double capacity_cc) {
  if (capacity_cc <= 1300.0) return 3;
  if (capacity_cc <= 2700.0) return 4;
  if (capacity_cc <= 4000.0) return 6;
  return 8;
}

int default_gear_count(TransmissionType type) {
  switch (type) {
    case TransmissionType::automatic:
      return 8;
    case TransmissionType::dct:
      return 7;
    case TransmissionType::cvt:
      return 2;
    case TransmissionType::manual:
      break;
  }
  return 6;
}

// Stroke from the cylinder volume and a typical stroke/bore ratio (V = π/4·b²·s, b = s/r).
double default_stroke_mm(double capacity_cc, int cylinders, bool diesel) {
  const double stroke_to_bore = diesel ? 1.15 : 1.05;
  const double cylinder_cm3 = capacity_cc / cylinders;
  return 10.0 * std::cbrt(4.0 * cylinder_cm3 * stroke_to_bore * stroke_to_bore / std::numbers::pi);
}

// Top speed where 90 % of rated power meets the road load (flat, reference air).
double estimated_max_speed_kmh(const RoadLoadParams& road, double rated_power_kw) {
  double speed_kmh = 100.0;
  for (; speed_kmh < 400.0; speed_kmh += 1.0) {
    const double force_n = road.f0_n + road.f1_n_per_kmh * speed_kmh + road.f2_n_per_kmh2 * speed_kmh * speed_kmh;
    if (force_n * speed_kmh / kKmhPerMps > 0.9 * rated_power_kw * 1000.0) break;
  }
  return speed_kmh;
}

}  // namespace

double wltp_test_mass_kg(double running_order_mass_kg, double max_mass_kg) {
  constexpr double kOptionalEquipment_kg = 25.0;
  constexpr double kPayloadShare = 0.15;
  return running_order_mass_kg + kOptionalEquipment_kg +
         kPayloadShare * std::max(0.0, max_mass_kg - running_order_mass_kg - kOptionalEquipment_kg);
}

namespace {

using Derived = std::vector<std::string>;  // the lines GenericCalibration::derived collects

void set_masses(const BodySpec& body, VehicleParams& p, Derived& derived) {
  if (body.test_mass_kg) {
    p.road_load.mass_kg = *body.test_mass_kg;
  } else {
    const double max_mass_kg = body.max_mass_kg.value_or(1.3 * *body.mass_kg);
    p.road_load.mass_kg = wltp_test_mass_kg(*body.mass_kg, max_mass_kg);
    derived.push_back(format("test mass %.0f kg from the mass in running order (WLTP rule)", p.road_load.mass_kg));
  }
  // Without it, the inverse of the WLTP rule with the default maximum mass (1.3 × running order):
  // test = m + 25 + 0.15·(0.3·m − 25) = 1.045·m + 21.25.
  p.running_order_mass_kg = body.mass_kg.value_or((p.road_load.mass_kg - 21.25) / 1.045);
}

void set_road_load(const BodySpec& body, VehicleParams& p, Derived& derived) {
  if (body.road_load) {
    p.road_load.f0_n = body.road_load->f0_n;
    p.road_load.f1_n_per_kmh = body.road_load->f1_n_per_kmh;
    p.road_load.f2_n_per_kmh2 = body.road_load->f2_n_per_kmh2;
    return;
  }
  RoadLoadCoefficients coefficients{};
  if (body.cd || body.frontal_area_m2 || body.body) {
    constexpr double kGenericRollingResistance_kg_per_t = 8.4;  // C1 tyre, label class C
    const double cd = body.cd.value_or(generic_drag_coefficient(body.body.value_or("")));
    const double area_m2 = body.frontal_area_m2.value_or(generic_frontal_area_m2(p.road_load.mass_kg));
    coefficients = generic_road_load(p.road_load.mass_kg, kGenericRollingResistance_kg_per_t, cd, area_m2);
    derived.push_back(format("road load from mass, RRC 8.4 kg/t and aerodynamics (Cd %.2f)", cd));
  } else {
    coefficients = road_load_from_mass(p.road_load.mass_kg);
    derived.push_back("road load from test mass alone (regression)");
  }
  p.road_load.f0_n = coefficients.f0_n;
  p.road_load.f1_n_per_kmh = coefficients.f1_n_per_kmh;
  p.road_load.f2_n_per_kmh2 = coefficients.f2_n_per_kmh2;
}

void set_wheels(const BodySpec& body, VehicleParams& p, Derived& derived) {
  if (body.dynamic_radius_mm) {
    p.dynamic_radius_m = *body.dynamic_radius_mm / 1000.0;
  } else if (const auto tyre = body.tyre ? parse_tyre_code(*body.tyre) : std::nullopt) {
    p.dynamic_radius_m = dynamic_radius_m(*tyre);
  } else {
    p.dynamic_radius_m = kGenericDynamicRadius_m;
    derived.push_back(format("dynamic wheel radius %.3f m (generic)", p.dynamic_radius_m));
  }
}

// The engine's speeds, torque and full-load curve; returns whether it is turbocharged.
bool set_engine(const VehicleSpec& spec, VehicleParams& p, Derived& derived) {
  const bool diesel = spec.fuel == FuelType::diesel;
  const EngineSpec& es = spec.engine;
  EngineParams& engine = p.engine;
  engine.capacity_cc = es.capacity_cc;
  engine.rated_power_kw = es.rated_power_kw;
  const bool turbo =
      es.turbo.value_or(diesel || es.rated_power_kw / (es.capacity_cc / 1000.0) > kTurboSpecificPower_kw_per_l);
  if (!es.turbo)
    derived.push_back(turbo ? "turbocharged (from specific power)" : "naturally aspirated (from specific power)");
  engine.cylinders = es.cylinders.value_or(default_cylinders(es.capacity_cc));
  if (!es.cylinders) derived.push_back(format("%.0f cylinders (from capacity)", static_cast<double>(engine.cylinders)));
  engine.rated_speed_rpm = es.rated_speed_rpm.value_or(default_rated_speed_rpm(spec.fuel, turbo));
  if (!es.rated_speed_rpm) derived.push_back(format("rated speed %.0f rpm (generic)", engine.rated_speed_rpm));
  engine.idle_speed_rpm = es.idle_speed_rpm.value_or(diesel ? 800.0 : 750.0);
  if (!es.idle_speed_rpm) derived.push_back(format("idle speed %.0f rpm (generic)", engine.idle_speed_rpm));
  engine.stroke_mm = es.stroke_mm.value_or(default_stroke_mm(es.capacity_cc, engine.cylinders, diesel));
  if (!es.stroke_mm) derived.push_back(format("stroke %.1f mm (typical stroke/bore)", engine.stroke_mm));
  const double rated_torque_nm = es.rated_power_kw * 1000.0 / rpm_to_radps(engine.rated_speed_rpm);
  engine.max_torque_nm = es.peak_torque_nm.value_or(rated_torque_nm * (diesel ? 1.1 : 1.25));
  if (!es.peak_torque_nm) derived.push_back(format("maximum torque %.0f N·m (from rated power)", engine.max_torque_nm));
  engine.full_load_power_fraction = default_full_load_curve(diesel);
  if (turbo && !diesel && es.peak_torque_nm) {
    engine.full_load_power_fraction =
        with_torque_plateau(engine.full_load_power_fraction, engine.idle_speed_rpm, engine.rated_speed_rpm,
                            engine.rated_power_kw, engine.max_torque_nm, kTurboGasolinePlateauFrom_rpm);
  }
  engine.max_gear_speed_rpm = speed_at_power_fraction_above_rated_rpm(engine, 0.95);
  engine.inertia_kgm2 = generic_engine_inertia_kgm2(es.capacity_cc, diesel);
  engine.auxiliary_torque_nm = generic_auxiliary_torque_nm(es.capacity_cc);
  engine.auxiliary_power_kw = spec.vehicle.auxiliary_power_kw.value_or(kGenericAuxiliaryPower_kw);
  return turbo;
}

void set_willans_and_thermal(const VehicleSpec& spec, bool turbo, VehicleParams& p) {
  const bool diesel = spec.fuel == FuelType::diesel;
  const EngineSpec& es = spec.engine;
  p.willans = default_willans(spec.fuel, turbo);
  p.high_load_shape = default_high_load(spec.fuel, turbo);
  // A hybrid's step has no high-load extra (hybrid_step.cpp): its line stays the one fitted without.
  if (!is_hybrid(spec.powertrain)) {
    p.high_load = generic_high_load(spec.fuel, turbo);
    p.willans.a *= generic_high_load_conversion_factor(spec.fuel, turbo);
  }
  if (!diesel) {
    // Gasoline engines of high specific power run with more friction and convert a little better;
    // large ones have less friction per displacement (cylinder deactivation, long strokes).
    const double specific_power_ratio =
        es.rated_power_kw / (es.capacity_cc / 1000.0) / kReferenceSpecificPower_kw_per_l;
    const double friction_factor = std::pow(specific_power_ratio, kFrictionSpecificPowerExponent) *
                                   std::pow(es.capacity_cc / kReferenceCapacity_cc, kFrictionCapacityExponent);
    p.willans.l *= friction_factor;
    p.willans.l2 *= friction_factor;
    p.willans.a *= std::pow(specific_power_ratio, kConversionSpecificPowerExponent);
  }
  p.thermal = generic_thermal(es.rated_power_kw, diesel);
  p.willans.target_coolant_c = p.thermal.thermostat_c;
}

// Gearbox type, losses, clutch or converter; the gear ratios come after.
void set_drivetrain(const VehicleSpec& spec, VehicleParams& p) {
  const TransmissionSpec& ts = spec.transmission;
  GearboxParams& gearbox = p.gearbox;
  DrivetrainParams& drivetrain = p.drivetrain;
  gearbox.type = ts.type;
  gearbox.manual_min_drive_share = kManualMinDriveShare;
  const bool cvt = ts.type == TransmissionType::cvt;
  drivetrain.torque_converter = ts.torque_converter.value_or(ts.type == TransmissionType::automatic || cvt);
  drivetrain.final_drive_efficiency = spec.vehicle.driven_axles == DrivenAxles::awd ? 0.98 : 1.0;
  set_generic_gearbox_losses(drivetrain, p.engine.max_torque_nm, drivetrain.torque_converter);
  if (cvt) {
    // Belt or chain losses on top of the converter's: CVTs run at about 93 % when hot.
    drivetrain.hot.efficiency = kCvtHotEfficiency;
    drivetrain.cold.efficiency = 0.91;
  }
  drivetrain.converter_lockup_speed_mps = kConverterLockupSpeed_mps;
  if (drivetrain.torque_converter) {
    drivetrain.converter_standstill_torque_nm = kConverterCreepTorque_nm_per_l * spec.engine.capacity_cc / 1000.0;
  }
  drivetrain.clutch_launch_speed_rpm =
      p.engine.idle_speed_rpm + 0.08 * (p.engine.rated_speed_rpm - p.engine.idle_speed_rpm);
}

// Overall top-gear ratio: from n/v, from the given ratios, or from the maximum speed.
double top_overall_ratio(const VehicleSpec& spec, const VehicleParams& p, Derived& derived) {
  const TransmissionSpec& ts = spec.transmission;
  const BodySpec& body = spec.vehicle;
  const double rpm_per_mps_per_overall_ratio = kRpmPerRadps / p.dynamic_radius_m;
  if (body.n_v_ratio_rpm_per_kmh) return *body.n_v_ratio_rpm_per_kmh * kKmhPerMps / rpm_per_mps_per_overall_ratio;
  if (!ts.ratios.empty() && ts.final_drive && ts.type != TransmissionType::cvt) {
    return ts.ratios.back() * *ts.final_drive;
  }
  const double max_speed_kmh =
      body.max_speed_kmh.value_or(estimated_max_speed_kmh(p.road_load, spec.engine.rated_power_kw));
  // At top speed, diesels in top gear run a little past rated speed, gasoline cars well below it.
  const double rated_share = spec.fuel == FuelType::diesel ? 1.15 : 0.8;
  derived.push_back(format("top gear from the maximum speed (%.0f km/h)", max_speed_kmh));
  return rated_share * p.engine.rated_speed_rpm / (max_speed_kmh / kKmhPerMps) / rpm_per_mps_per_overall_ratio;
}

// The gear count, the final drive and the ratios: given, or from the top gear.
void set_gear_ratios(const VehicleSpec& spec, VehicleParams& p, Derived& derived) {
  const TransmissionSpec& ts = spec.transmission;
  GearboxParams& gearbox = p.gearbox;
  DrivetrainParams& drivetrain = p.drivetrain;
  const bool cvt = ts.type == TransmissionType::cvt;
  gearbox.gear_count =
      cvt ? 2 : ts.gears.value_or(ts.ratios.empty() ? default_gear_count(ts.type) : static_cast<int>(ts.ratios.size()));
  if (!cvt && !ts.gears && ts.ratios.empty())
    derived.push_back(format("%.0f gears (generic)", static_cast<double>(gearbox.gear_count)));
  const double top_ratio_overall = top_overall_ratio(spec, p, derived);
  if (!ts.ratios.empty() && !cvt) {
    drivetrain.final_drive_ratio = ts.final_drive.value_or(top_ratio_overall / ts.ratios.back());
    if (!ts.final_drive) derived.push_back(format("final drive %.2f (from n/v)", drivetrain.final_drive_ratio));
    std::copy(ts.ratios.begin(), ts.ratios.end(), gearbox.ratios.begin());
    return;
  }
  drivetrain.final_drive_ratio = ts.final_drive.value_or(3.5);
  if (!ts.final_drive) derived.push_back("final drive 3.5 (generic)");
  const double top_ratio = top_ratio_overall / drivetrain.final_drive_ratio;
  if (cvt) {
    constexpr double kCvtRatioSpread = 6.0;
    gearbox.ratios[0] = top_ratio * kCvtRatioSpread;
    gearbox.ratios[1] = top_ratio;
  } else {
    const auto ratios = generic_gear_ratios(gearbox.gear_count, top_ratio);
    std::copy(ratios.begin(), ratios.end(), gearbox.ratios.begin());
    derived.push_back("gear ratios (generic progression)");
  }
}

// Automatic and DCT shift speeds, or the CVT's engine speed line.
void set_shift_strategy(const VehicleSpec& spec, VehicleParams& p) {
  const TransmissionType type = spec.transmission.type;
  const EngineParams& engine = p.engine;
  GearboxParams& gearbox = p.gearbox;
  const double rpm_per_mps_per_ratio = p.drivetrain.final_drive_ratio * (kRpmPerRadps / p.dynamic_radius_m);
  const double speed_range_rpm = engine.rated_speed_rpm - engine.idle_speed_rpm;
  if (type == TransmissionType::automatic || type == TransmissionType::dct) {
    set_generic_shift_speeds(
        gearbox, rpm_per_mps_per_ratio,
        engine.idle_speed_rpm +
            (type == TransmissionType::dct ? kDctUpshiftSpeedShare : kUpshiftSpeedShare) * speed_range_rpm,
        engine.idle_speed_rpm + 0.04 * speed_range_rpm);
    gearbox.kickdown_load_share = kKickdownLoadShare;
    gearbox.kickdown_accel_power_m2ps3 = kKickdownAccelPower_m2ps3;
  }
  if (type == TransmissionType::cvt) {
    gearbox.cvt_base_speed_rpm = engine.idle_speed_rpm + 0.08 * speed_range_rpm;
    gearbox.cvt_speed_per_kw_rpm = (engine.rated_speed_rpm - gearbox.cvt_base_speed_rpm) / spec.engine.rated_power_kw;
  }
}

// Electrics and start-stop (paper, Table 7: loads and battery scale with engine capacity).
void set_electrics(const VehicleSpec& spec, VehicleParams& p) {
  const BodySpec& body = spec.vehicle;
  ElectricsParams& electrics = p.electrics;
  const double capacity_l = spec.engine.capacity_cc / 1000.0;
  electrics.electric_load_w = body.electric_load_w.value_or(kBaseElectricLoad_w + 60.0 * capacity_l);
  electrics.alternator_max_power_w = 1000.0 * body.alternator_nominal_power_kw.value_or(1.0 + 0.4 * capacity_l);
  const double battery_ah = body.battery_capacity_ah.value_or(40.0 + 15.0 * capacity_l);
  electrics.battery_capacity_wh = battery_ah * body.battery_voltage_v.value_or(12.0);
  electrics.charge_acceptance_w = kChargeAcceptance_a_per_ah * battery_ah * kChargingVoltage_v;
  electrics.start_stop = body.start_stop.value_or(false);
  electrics.start_stop_min_coolant_c = p.thermal.thermostat_c - 5.0;
}

}  // namespace

// The components in the order their defaults depend on each other (mass → road load; engine → gears).
GenericCalibration generic_calibration(const VehicleSpec& spec) {
  GenericCalibration result;
  VehicleParams& p = result.params;
  p.id = spec.id;
  p.category = spec.category;
  p.powertrain = spec.powertrain;
  p.fuel = spec.fuel;
  p.fuel_constants = fuel_properties(spec.fuel);
  set_masses(spec.vehicle, p, result.derived);
  set_road_load(spec.vehicle, p, result.derived);
  set_wheels(spec.vehicle, p, result.derived);
  // An electric car's stand-in engine and gearbox are not its own: what their defaults supplied is
  // not said.
  Derived stand_in_derived;
  Derived& engine_derived = spec.powertrain == Powertrain::electric ? stand_in_derived : result.derived;
  const bool turbo = set_engine(spec, p, engine_derived);
  set_willans_and_thermal(spec, turbo, p);
  set_drivetrain(spec, p);
  set_gear_ratios(spec, p, engine_derived);
  set_shift_strategy(spec, p);
  set_electrics(spec, p);
  if (spec.powertrain == Powertrain::electric) set_electric_drive(spec, p, result.derived);
  if (is_hybrid(spec.powertrain)) set_hybrid_drive(spec, p, result.derived);
  return result;
}

}  // namespace lab2road
