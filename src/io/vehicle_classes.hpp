// The generic model of each road-vehicle class a SUMO scenario has (delivery vans, buses, coaches, trucks,
// tractor-trailers, motorcycles, mopeds): a vehicle spec per class, calibrations/generic_<class>.vehicle.json,
// compiled in, so that `--on-missing generic` needs no file at run time. Sources: calibrations/README.md.
#pragma once

#include <string>

#include "vehicle_spec.hpp"

namespace lab2road {

// The spec of a class's generic vehicle, read from its compiled-in JSON. The car's is the generic
// passenger car (1.5 L gasoline, 1350 kg, manual 6), as before the other classes existed.
VehicleSpec generic_class_spec(VehicleCategory category);

// The file the spec was compiled from, relative to the checkout ("calibrations/generic_truck.vehicle.json");
// empty for the car, which is built in code.
std::string generic_class_source(VehicleCategory category);

}  // namespace lab2road
