#include "generic_hybrid.hpp"

#include <gtest/gtest.h>

#include "generic_calibration.hpp"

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

}  // namespace
}  // namespace lab2road
