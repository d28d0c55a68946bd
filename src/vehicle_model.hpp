// One vehicle's CO2 model: a typed parameter struct, a small state struct, and one narrow call that
// advances it by dt for (speed, acceleration, grade, altitude, ambient temperature). A batch form
// advances many vehicles at once for the SUMO coupling.
#pragma once

#include <limits>
#include <span>
#include <string>

#include "air_conditioning.hpp"
#include "drivetrain.hpp"
#include "effects.hpp"
#include "electric_drive.hpp"
#include "electrics.hpp"
#include "engine.hpp"
#include "fuel.hpp"
#include "gearbox.hpp"
#include "high_load.hpp"
#include "hybrid_drive.hpp"
#include "road_load.hpp"
#include "thermal.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

struct VehicleParams {
  std::string id;
  VehicleCategory category = VehicleCategory::passenger;  // the class of vehicle (its spec's)
  Powertrain powertrain = Powertrain::conventional;       // electric: step() drives electric_drive, burns no fuel
  FuelType fuel = FuelType::gasoline;
  FuelProperties fuel_constants = fuel_properties(FuelType::gasoline);
  RoadLoadParams road_load;
  double running_order_mass_kg = 0.0;  // mass in running order, for road trips and payload studies
  double dynamic_radius_m = 0.0;
  DrivetrainParams drivetrain;
  GearboxParams gearbox;
  EngineParams engine;
  WillansParams willans;
  // The extras the model adds: the generic model's (generic_high_load: knock and enrichment above half
  // load), or what a calibration fitted where its trips reach high load.
  HighLoadParams high_load;
  // The extras' shape by engine type (default_high_load), which a calibration scales where its trips reach
  // high load and the high_load effect takes on a model without an extra (docs/model.md, "High load").
  HighLoadParams high_load_shape;
  ThermalParams thermal;
  ElectricsParams electrics;  // electric: only the 12 V consumers' load (fed by the DC/DC)
  AirConditioningParams air_conditioning = generic_air_conditioning();
  // A battery-electric car's powertrain (used when powertrain is electric; the engine, gearbox and
  // fuel above are then a stand-in that step() does not use).
  ElectricDriveParams electric_drive;
  // A hybrid's electric half and energy management (used when powertrain is hybrid or plugin_hybrid,
  // with the engine, gearbox and fuel above; hybrid_step.hpp).
  HybridParams hybrid;
  Effects effects;
  // How a trip's 1 Hz speed trace drives the model (simulate_trip): 0, each interval's own acceleration
  // (exact for a speed linear between samples, as a dyno drives a cycle); 1, the mean of the central
  // differences at its two samples (CO2MPAS differentiates a trace so), which follows a trace's
  // second-to-second jitter less; in between, blended. Calibrated from per-second fuel; SUMO's own
  // steps are not smoothed.
  double trace_acceleration_smoothing = 0.0;
};

struct VehicleState {
  double coolant_c = 23.0;
  double start_coolant_c = 23.0;  // at the engine's start: how cold its oil began (the winter friction)
  double soc = 0.8;  // the 12 V battery's; an electric car's drive battery's (its 12 V one is kept by the DC/DC)
  GearState gear;
  // An electric car's drive battery cells (°C); NaN until the first step, which starts them at the
  // ambient (a pack soaked where the car stood).
  double battery_c = std::numeric_limits<double>::quiet_NaN();
  double time_since_start_s = 0.0;
  double lagged_load_fraction = 0.0;  // the load the engine has reached, for the transient extra (high_load)
  double overrun_s = 0.0;  // how long the engine has been on overrun (driven by the wheels), for the cut delay
  // The air density ratio is recomputed only when altitude or ambient temperature change.
  double cached_altitude_m = std::numeric_limits<double>::quiet_NaN();
  double cached_ambient_c = std::numeric_limits<double>::quiet_NaN();
  double air_density_ratio = 1.0;
  double tyre_rolling_ratio = 1.0;  // F0's factor for cold tyres, with the air density
  // The A/C's load likewise, when ambient, humidity or its mode change.
  double cached_ac_ambient_c = std::numeric_limits<double>::quiet_NaN();
  double cached_ac_humidity = std::numeric_limits<double>::quiet_NaN();
  AcMode cached_ac_mode = AcMode::off;
  AcLoad ac_load;
  // A hybrid's engine: running or not, and for how long (its shortest run, hybrid_step.hpp).
  bool hybrid_engine_on = false;
  double hybrid_engine_on_s = 0.0;
};

VehicleState initial_state(const VehicleParams& params, double start_coolant_c);

// A new start of the engine after a key-off soak: the coolant it reached, and a new start for
// start-stop, gears and the winter friction.
void restart_after_soak(VehicleState& state, double coolant_c);

struct StepInput {
  double speed_mps = 0.0;   // mean speed over the step
  double accel_mps2 = 0.0;  // acceleration over the step
  double grade_pct = 0.0;   // rise over run, percent
  double altitude_m = 0.0;
  double ambient_c = 23.0;
  double relative_humidity = kDefaultRelativeHumidity;  // 0..1, for the A/C's latent load
  AcMode air_conditioning = AcMode::off;                // off unless the run or procedure says (docs/model.md)
};

struct StepOutput {
  double co2_gps = 0.0;
  double fuel_gps = 0.0;
  double engine_speed_rpm = 0.0;
  double engine_power_kw = 0.0;  // at the crankshaft, including auxiliaries and alternator
  double wheel_power_kw = 0.0;
  double coolant_c = 0.0;  // at the end of the step
  double soc = 0.0;        // battery state of charge, 0..1, at the end of the step (electric: the drive battery's)
  int gear = 0;
  bool engine_on = false;
  bool fuel_cut = false;
  bool power_limited = false;         // the demand exceeded the full-load power and was capped
  double high_load_multiplier = 1.0;  // the high-load extra's factor on the Willans fuel (high_load.hpp)
  // Electric powertrain (zero otherwise): the drive battery's cells (what its state of charge counts;
  // negative charging), the same energy as the wall will give it back, and the motor's shaft.
  double battery_kw = 0.0;
  double battery_terminal_kw = 0.0;  // out of its terminals (battery_kw less the cells' I²R): what V·I measures
  double wall_kw = 0.0;
  double motor_kw = 0.0;
  double motor_speed_rpm = 0.0;
  // Electric: the cabin's heating and cooling and the battery's heater (electric, from the drive
  // battery; both within battery_kw), and the cells' temperature at the end of the step.
  double cabin_climate_kw = 0.0;
  double battery_heater_kw = 0.0;
  double battery_c = 0.0;
};

// The state's air density, tyre and A/C caches brought up to the input's ambient; the A/C's load.
const AcLoad& update_ambient_caches(const VehicleParams& params, VehicleState& state, const StepInput& input);

// Advances one vehicle by dt_s (0.1 s … 1 s and beyond: every rate is integrated over the step).
StepOutput step(const VehicleParams& params, VehicleState& state, const StepInput& input, double dt_s);

// Advances vehicles i = 0..n−1 by the same dt_s: params[i] (shared between vehicles of one model),
// states[i], inputs[i] → outputs[i]. All spans have the same length.
void step_batch(std::span<const VehicleParams* const> params, std::span<VehicleState> states,
                std::span<const StepInput> inputs, double dt_s, std::span<StepOutput> outputs);

}  // namespace lab2road
