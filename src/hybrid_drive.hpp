// A hybrid's electric half and its energy management's parameters: the drive battery, the traction
// motor (at a P0–P4 position in a parallel hybrid; MG2 in a power split), the generator (MG1, power
// split only), their inverters and the DC/DC converter, the ECMS, the engine's start cost and, for a
// plug-in, the charger. The engine, gearbox and fuel are the vehicle's own (VehicleParams); the step
// that puts them together is hybrid_step.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "battery.hpp"
#include "charger.hpp"
#include "ecms.hpp"
#include "electric_machine.hpp"
#include "enum_names.hpp"
#include "motor_position.hpp"
#include "power_electronics.hpp"
#include "power_split.hpp"

namespace lab2road {

// parallel: engine and motor on one driveline through the car's gearbox (motor at P0–P4);
// power_split: the planetary e-CVT (power_split.hpp), no gearbox.
enum class HybridArchitecture { parallel, power_split };

inline constexpr std::array<const char*, 2> kHybridArchitectureNames{"parallel", "power_split"};

inline std::string_view to_string(HybridArchitecture architecture) {
  return enum_name(kHybridArchitectureNames, architecture);
}

inline std::optional<HybridArchitecture> architecture_from_name(std::string_view name) {
  return enum_from_name<HybridArchitecture>(kHybridArchitectureNames, name);
}

struct HybridParams {
  HybridArchitecture architecture = HybridArchitecture::power_split;
  MotorPosition position = MotorPosition::p2;  // parallel only
  bool plug_in = false;                        // charge-depleting first, then charge-sustaining
  BatteryParams battery;                       // capacity: the pack's whole; min_soc..max_soc its window
  ElectricMachineParams motor;                 // the traction motor (MG2 in a power split)
  ElectricMachineParams generator;             // MG1, power split only
  PowerElectronicsParams electronics;          // one inverter per machine; the DC/DC for the 12 V side
  ChargerParams charger;                       // plug-in only
  PowerSplitParams split;
  double motor_ratio = 1.0;  // motor speed over its shaft's (motor_position.hpp; power split: over the ring's)
  double motor_gear_efficiency = 0.97;  // fraction, its belt or gear, each way (1 for a motor on the shaft itself)
  EcmsParams ecms;
  double engine_start_fuel_g = 0.3;   // a warm restart's fuel, beyond the running engine's
  double min_engine_on_s = 5.0;       // once started the engine runs at least this long while driving
  double regen_fade_speed_mps = 2.0;  // below it recuperation fades to nothing at rest
  // A parallel hybrid with its motor at P0–P2 whose strategy shifts the engine's load point: while it
  // runs, the engine holds this load (bar of brake mean effective pressure, its auxiliaries included)
  // and the motor takes the rest of its power into the battery or gives the shortfall, within its
  // torque and the battery's limits; the ECMS then chooses only whether the engine runs. 0 (the
  // default): the ECMS chooses the motor's torque among fixed levels. Fitted only
  // (calibration/hybrid_load.cpp): the CO2MPAS hybrid demo holds 6–7 bar (docs/validation.md).
  double engine_load_bmep_bar = 0.0;
  // A running engine is not stopped while the car moves until this time since the trip's start (s):
  // after a cold start a hybrid holds its engine on to light off the catalyst. 0 (the default): the
  // ECMS may stop it after min_engine_on_s. Fitted only (calibration/hybrid_load.cpp).
  double warmup_engine_on_until_s = 0.0;
  // Until this time since the trip's start (s) a running engine holds warmup_load_bmep_bar instead of
  // engine_load_bmep_bar (where that is set): the CO2MPAS hybrid demo, from its first start at 15 s to
  // 36 s, runs its engine near no load while the motor drives (the battery gives 8–16 kW), heating the
  // catalyst, and charges at its held load only after. 0 (the default): no such phase. Fitted only
  // (calibration/hybrid_load.cpp).
  double warmup_load_until_s = 0.0;
  double warmup_load_bmep_bar = 0.0;
  // Power split: the engine runs on its operating line, n = idle + (rated − idle)·P/(line_load·P_rated),
  // so that at each power it turns slowly, at a high load, where a Willans engine is most efficient.
  double operating_line_load = 0.8;  // fraction of the engine's rated power at its rated speed
  double initial_soc = 0.6;          // a trip's start (a plug-in: charged)
};

// One step's powers (W). Signs: positive is delivered toward the wheels; losses are positive. They
// close: fuel + cells = wheel + friction brake + transmission + engine losses + engine auxiliaries +
// machines' + inverters' losses + consumers + DC/DC loss + battery loss − unmet (hybrid_step_test).
struct HybridFlow {
  double fuel_w = 0.0;               // the fuel's lower heating value times its rate (start fuel included)
  double engine_brake_w = 0.0;       // at the crank, the engine's own auxiliaries included (negative: dragged)
  double engine_auxiliary_w = 0.0;   // the engine's mechanical auxiliaries
  double engine_loss_w = 0.0;        // fuel − brake
  double wheel_w = 0.0;              // at the wheels, as asked
  double friction_brake_w = 0.0;     // braking the machines did not take
  double transmission_loss_w = 0.0;  // gearbox, final drive, the motor's gear, the converter or clutch
  double machine_shaft_w = 0.0;      // the machines' shafts together (negative generating)
  double machine_loss_w = 0.0;
  double inverter_loss_w = 0.0;
  double auxiliary_w = 0.0;  // the consumers on the drive battery (12 V through the DC/DC, A/C compressor)
  double dcdc_loss_w = 0.0;
  double unmet_w = 0.0;  // demand beyond the engine's full load and the battery's power (power-limited)
  BatteryFlow battery;
  bool engine_on = false;
  bool engine_started = false;
  double engine_speed_rpm = 0.0;
  double motor_speed_rpm = 0.0, motor_shaft_w = 0.0;
  int gear = 0;
};

}  // namespace lab2road
