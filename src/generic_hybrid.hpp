// The generic hybrid: a hybrid's or plug-in hybrid's drive battery, motor, generator and energy
// management from what its spec gives (the sections "battery", "motor", "hybrid", "charger"), with
// generic values for the rest (docs/formats.md lists each with its source).
#pragma once

#include <string>
#include <vector>

#include "vehicle_model.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

// Sets params.hybrid for a hybrid spec; the mass, road load, wheels, engine and drivetrain must be set
// already. Each value a default supplied adds a line to derived.
void set_hybrid_drive(const VehicleSpec& spec, VehicleParams& params, std::vector<std::string>& derived);

}  // namespace lab2road
