// The generic electric powertrain: a battery-electric car's drive battery, motor, electronics and
// charger from what its spec gives (the sections "battery", "motor", "charger"), with generic values
// for the rest. The efficiencies were chosen on the EPA 2022 electric test cars (docs/validation.md).
#pragma once

#include <string>
#include <vector>

#include "vehicle_model.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

// Sets params.electric_drive (and the 12 V consumers' load) for an electric spec; the mass, road load
// and wheels must be set already. Each value a default supplied adds a line to derived.
void set_electric_drive(const VehicleSpec& spec, VehicleParams& params, std::vector<std::string>& derived);

}  // namespace lab2road
