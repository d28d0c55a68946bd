// A hybrid's (and a plug-in hybrid's) step: the wheels' demand met by the engine and the electric
// machines as the ECMS chooses (ecms.hpp), through a parallel driveline with its motor at P0–P4
// (motor_position.hpp) or a power-split e-CVT (power_split.hpp). Driving, the candidates are the
// engine off (where the motor's position allows it), the engine alone, the engine with the motor
// assisting, and the engine charging the battery; each is checked against the engine's full load,
// the machines' torque and speed limits and the battery's power, and the feasible one of least
// equivalent fuel power is taken. Braking, the machine recuperates what its torque and the battery's
// charge power allow, fading out at walking pace; the friction brakes take the rest. At a standstill
// the engine is off and the battery feeds the consumers. The flows close exactly (HybridFlow).
#pragma once

#include "hybrid_drive.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

// Advances a hybrid's state by dt_s, writes its outputs and returns the step's flows.
HybridFlow hybrid_step(const VehicleParams& params, VehicleState& state, const StepInput& input, double dt_s,
                       StepOutput& out);

}  // namespace lab2road
