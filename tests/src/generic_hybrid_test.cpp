#include "generic_hybrid.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "charge_balance.hpp"
#include "generic_calibration.hpp"
#include "high_load.hpp"
#include "io/vehicle_json.hpp"
#include "test_vehicles.hpp"

namespace lab2road {
namespace {

VehicleSpec hybrid_spec(Powertrain powertrain, TransmissionType type) {
  VehicleSpec spec;
  spec.id = "generic_hybrid_car";
  spec.powertrain = powertrain;
  spec.engine.capacity_cc = 1798;
  spec.engine.rated_power_kw = 72;
  spec.transmission.type = type;
  spec.vehicle.test_mass_kg = 1600;
  return spec;
}

// Without a word: a CVT is the power split, a stepped gearbox a P2; the pack and motor scale with the
// mass, a plug-in's larger, its window wider and its start full; the window holds the target.
TEST(GenericHybrid, DefaultsByArchitectureAndKind) {
  const VehicleParams split = generic_calibration(hybrid_spec(Powertrain::hybrid, TransmissionType::cvt)).params;
  EXPECT_EQ(split.hybrid.architecture, HybridArchitecture::power_split);
  const VehicleParams p2 = generic_calibration(hybrid_spec(Powertrain::hybrid, TransmissionType::dct)).params;
  EXPECT_EQ(p2.hybrid.architecture, HybridArchitecture::parallel);
  EXPECT_EQ(p2.hybrid.position, MotorPosition::p2);
  const VehicleParams plug = generic_calibration(hybrid_spec(Powertrain::plugin_hybrid, TransmissionType::cvt)).params;
  EXPECT_TRUE(plug.hybrid.plug_in);
  EXPECT_GT(plug.hybrid.battery.capacity_kwh, 4.0 * split.hybrid.battery.capacity_kwh);
  EXPECT_GT(plug.hybrid.battery.max_soc - plug.hybrid.battery.min_soc,
            split.hybrid.battery.max_soc - split.hybrid.battery.min_soc);
  EXPECT_DOUBLE_EQ(plug.hybrid.initial_soc, plug.hybrid.battery.max_soc);
  for (const VehicleParams* p : {&split, &p2, &plug}) {
    EXPECT_GT(p->hybrid.ecms.target_soc, p->hybrid.battery.min_soc);
    EXPECT_LT(p->hybrid.ecms.target_soc, p->hybrid.battery.max_soc);
    EXPECT_FALSE(p->drivetrain.torque_converter);
    EXPECT_GT(p->hybrid.engine_start_fuel_g, 0.0);
  }
}

TEST(GenericHybrid, SpecValuesTakeEffect) {
  VehicleSpec spec = hybrid_spec(Powertrain::hybrid, TransmissionType::dct);
  spec.battery.capacity_kwh = 1.56;
  spec.battery.resistance_ohm = 0.25;
  spec.motor.rated_power_kw = 32;
  spec.hybrid.motor_position = MotorPosition::p4;
  spec.hybrid.equivalence_factor = 3.1;
  spec.hybrid.target_soc = 0.55;
  const VehicleParams p = generic_calibration(spec).params;
  EXPECT_DOUBLE_EQ(p.hybrid.battery.capacity_kwh, 1.56);
  EXPECT_DOUBLE_EQ(p.hybrid.battery.resistance_ohm, 0.25);
  EXPECT_DOUBLE_EQ(p.hybrid.motor.rated_power_kw, 32.0);
  EXPECT_EQ(p.hybrid.position, MotorPosition::p4);
  EXPECT_DOUBLE_EQ(p.hybrid.ecms.equivalence_factor, 3.1);
  EXPECT_DOUBLE_EQ(p.hybrid.ecms.target_soc, 0.55);
}

// An EPA 2022 row as scripts/bench-epa writes it: `powertrain` and `hybrid` as given (empty: a
// conventional car), every electric value generic.
VehicleParams epa_row(const std::string& engine_transmission_vehicle, const std::string& powertrain,
                      const std::string& hybrid) {
  const std::string kind = powertrain.empty() ? "" : R"("powertrain": ")" + powertrain + R"(", )";
  const std::string json = R"({"id": "epa_row", )" + kind + R"("fuel": "gasoline", )" + engine_transmission_vehicle +
                           (hybrid.empty() ? "" : ", " + hybrid) + "}";
  return generic_calibration(parse_vehicle_spec(json, "epa_row.json").spec).params;
}

double ftp75_gkm(const VehicleParams& p, double* end_soc = nullptr) {
  const TestProcedure procedure = test::cycle("ftp75");
  const ProcedureResult result = simulate_procedure(p, procedure, {});
  if (end_soc) *end_soc = result.end_soc;
  return p.powertrain == Powertrain::conventional ? result.co2_gkm
                                                  : charge_balance(p, procedure, {}, result).corrected_co2_gkm;
}

// The Prius Prime (EPA 2022, 17-ZW2H) started at its charge-sustaining level, as the list tests it:
// it sustains the charge above its window's floor (before 2026-12-18 the penalty let it run down to
// the floor, 0.20 -> 0.154, and drive on with a battery that could give nothing: +16 % over its
// full-hybrid twin, +35 % over the measured 70.5 g/km), and its balanced CO2 is its full-hybrid
// twin's within 8 % (the same engine and e-CVT; only the pack and motor differ).
TEST(GenericHybrid, PluginSustainsItsChargeLikeItsFullHybridTwin) {
  const std::string prime = R"("engine": {"capacity_cc": 1798, "rated_power_kw": 71.59, "cylinders": 4},
      "transmission": {"type": "cvt", "final_drive": 3.22, "torque_converter": false},
      "vehicle": {"test_mass_kg": 1644.3, "f0_n": 83.698, "f1_n_per_kmh": 1.06936, "f2_n_per_kmh2": 0.02147,
                  "driven_axles": "front", "n_v_ratio_rpm_per_kmh": 12.365})";
  const VehicleParams plug = epa_row(prime, "plugin_hybrid", R"("hybrid": {"initial_soc": 0.2})");
  double end_soc = 0.0;
  const double plug_gkm = ftp75_gkm(plug, &end_soc);
  EXPECT_GT(end_soc, plug.hybrid.battery.min_soc + 0.01);
  const double twin_gkm = ftp75_gkm(epa_row(prime, "hybrid", ""));
  EXPECT_NEAR(plug_gkm / twin_gkm, 1.0, 0.08) << plug_gkm << " against " << twin_gkm;
}

// The BMW 330e (EPA 2022, AK22515): a plug-in on a torque-converter automatic is engine-coupled (P1)
// without a word, and its balanced FTP-75 lies between its conventional twin's and 0.75 of it (it
// measures 177.3 g/km, its conventional twin's model 179); as a P2 it came out at 0.67 of it, 32 %
// below the measurement (docs/validation.md). A hybrid never burns more than its twin: it recuperates
// and stops its engine at rest.
TEST(GenericHybrid, PluginOnAConverterAutomaticStaysNearItsConventionalTwin) {
  const std::string bmw = R"("engine": {"capacity_cc": 2000, "rated_power_kw": 134.97, "cylinders": 4},
      "transmission": {"type": "automatic", "gears": 8, "final_drive": 3.23%s},
      "vehicle": {"test_mass_kg": 2041.2, "f0_n": 261.555, "f1_n_per_kmh": -0.61914, "f2_n_per_kmh2": 0.04036,
                  "driven_axles": "awd", "n_v_ratio_rpm_per_kmh": 17.895})";
  auto with = [&](const std::string& converter) {
    std::string s = bmw;
    return s.replace(s.find("%s"), 2, converter);
  };
  const VehicleParams plug =
      epa_row(with(R"(, "torque_converter": false)"), "plugin_hybrid", R"("hybrid": {"initial_soc": 0.2})");
  EXPECT_EQ(plug.hybrid.position, MotorPosition::p1);
  const double plug_gkm = ftp75_gkm(plug);
  const double conventional_gkm = ftp75_gkm(epa_row(with(""), "", ""));
  EXPECT_LT(plug_gkm, conventional_gkm);
  EXPECT_GT(plug_gkm, 0.75 * conventional_gkm) << plug_gkm << " against " << conventional_gkm;
}

// The Atkinson factor goes with the engine, not only the architecture: a power split's V6 (the Lexus
// LC 500h's 3.5 l) keeps the conventional conversion, its four-cylinder has Toyota's 40 %; a P2's
// low-specific-power engine (Hyundai's Kappa 1.6, 48 kW/l) has it, a turbo's (82 kW/l) not. The
// conventional line is refitted beside its high-load extra, which a hybrid has not (high_load.hpp).
TEST(GenericHybrid, AtkinsonFactorOnlyForFourCylinderOrLowSpecificPowerEngines) {
  auto conversion = [](Powertrain powertrain, TransmissionType type, double cc, double kw, int cylinders, bool turbo) {
    VehicleSpec spec = hybrid_spec(powertrain, type);
    spec.engine.capacity_cc = cc;
    spec.engine.rated_power_kw = kw;
    spec.engine.cylinders = cylinders;
    spec.engine.turbo = turbo;
    const double a = generic_calibration(spec).params.willans.a;
    return is_hybrid(powertrain) ? a : a / generic_high_load_conversion_factor(FuelType::gasoline, turbo);
  };
  const auto hybrid = Powertrain::hybrid, conventional = Powertrain::conventional;
  const auto cvt = TransmissionType::cvt, dct = TransmissionType::dct;
  EXPECT_DOUBLE_EQ(conversion(hybrid, cvt, 3456, 120, 6, false), conversion(conventional, cvt, 3456, 120, 6, false));
  EXPECT_GT(conversion(hybrid, cvt, 2487, 120, 4, false), 1.05 * conversion(conventional, cvt, 2487, 120, 4, false));
  EXPECT_GT(conversion(hybrid, dct, 1580, 77, 4, false), 1.05 * conversion(conventional, dct, 1580, 77, 4, false));
  EXPECT_DOUBLE_EQ(conversion(hybrid, dct, 1598, 132, 4, true), conversion(conventional, dct, 1598, 132, 4, true));
}

// A hybrid carries no high-load extra (its step has none), a conventional car the generic one.
TEST(GenericHybrid, NoHighLoadExtraOnAHybrid) {
  const VehicleParams split = generic_calibration(hybrid_spec(Powertrain::hybrid, TransmissionType::cvt)).params;
  const VehicleParams conventional =
      generic_calibration(hybrid_spec(Powertrain::conventional, TransmissionType::cvt)).params;
  EXPECT_EQ(split.high_load.knock_max, 0.0);
  EXPECT_EQ(split.high_load.enrichment_max, 0.0);
  EXPECT_GT(conventional.high_load.knock_max, 0.0);
}

// A dual-clutch parallel hybrid with a performance engine (the Audi A7 55 TFSIe: 185 kW for 2268 kg)
// is engine-coupled without a word, as the converter automatics are; Hyundai's 132 kW for 2041 kg
// stays a P2 that drives electrically; a motor position the spec gives stands.
TEST(GenericHybrid, PerformanceEngineMakesAStepParallelHybridEngineCoupled) {
  auto position = [](double kw, double mass_kg, std::optional<MotorPosition> given) {
    VehicleSpec spec = hybrid_spec(Powertrain::plugin_hybrid, TransmissionType::dct);
    spec.engine.rated_power_kw = kw;
    spec.vehicle.test_mass_kg = mass_kg;
    spec.hybrid.motor_position = given;
    return generic_calibration(spec).params.hybrid.position;
  };
  EXPECT_EQ(position(185, 2268, std::nullopt), MotorPosition::p1);
  EXPECT_EQ(position(132, 2041, std::nullopt), MotorPosition::p2);
  EXPECT_EQ(position(185, 2268, MotorPosition::p2), MotorPosition::p2);
}

// The 12 V load of a hybrid that drives electrically is an electric car's, below a conventional car's
// (whose generic load holds the engine's electrics); an engine-coupled hybrid's (P1 on a converter
// automatic) keeps its conventional twin's; a load the spec gives stands.
TEST(GenericHybrid, LowVoltageLoadOfElectricDrivingHybridLeavesOutTheEngineElectrics) {
  auto load_w = [](Powertrain powertrain, TransmissionType type, std::optional<double> given_w) {
    VehicleSpec spec = hybrid_spec(powertrain, type);
    spec.vehicle.electric_load_w = given_w;
    return generic_calibration(spec).params.electrics.electric_load_w;
  };
  const auto cvt = TransmissionType::cvt, automatic = TransmissionType::automatic;
  const double conventional_w = load_w(Powertrain::conventional, cvt, std::nullopt);
  EXPECT_LT(load_w(Powertrain::hybrid, cvt, std::nullopt), conventional_w - 50.0);
  EXPECT_LT(load_w(Powertrain::hybrid, TransmissionType::dct, std::nullopt), conventional_w - 50.0);
  EXPECT_DOUBLE_EQ(load_w(Powertrain::hybrid, automatic, std::nullopt),
                   load_w(Powertrain::conventional, automatic, std::nullopt));
  EXPECT_DOUBLE_EQ(load_w(Powertrain::hybrid, cvt, 420.0), 420.0);
}

}  // namespace
}  // namespace lab2road
