// Generic data calibration (the paper's GDC): a complete vehicle model from a public specification,
// with CO2MPAS-style defaults for everything the specification does not give.
#pragma once

#include <string>
#include <vector>

#include "vehicle_model.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

struct GenericCalibration {
  VehicleParams params;
  std::vector<std::string> derived;  // one line per value the defaults supplied, for reports
};

GenericCalibration generic_calibration(const VehicleSpec& spec);

// The WLTP test mass from the mass in running order: + 25 kg optional equipment and 15 % of the
// remaining payload up to the maximum laden mass.
double wltp_test_mass_kg(double running_order_mass_kg, double max_mass_kg);

}  // namespace lab2road
