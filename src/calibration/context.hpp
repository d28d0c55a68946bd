// What the calibration's fits share (src/calibration/*.cpp): a measured trip prepared for them, the
// simulation they compare with, and small helpers. Internal to the calibration.
#pragma once

#include <string>
#include <vector>

#include "calibration.hpp"

namespace lab2road::calibration {

struct PreparedTrip {
  const MeasuredTrip* source;
  Trip trip;                    // measured signals shifted into line with the speed
  std::vector<double> co2_gps;  // measured CO2 rate (aligned), empty if none
  bool co2_usable = false;
  bool engine_speed_usable = false;
  bool gear_usable = false;
  bool coolant_usable = false;
  bool currents_usable = false;
};

// The model on a trip from its start temperature, with the per-step history or without.
TripResult simulate(const VehicleParams& params, const Trip& trip, const SimulationOptions& options, bool history);

std::string trip_name(const Trip& trip);

// The middle value (the upper one of an even count); NaN for none.
double median(std::vector<double> values);

}  // namespace lab2road::calibration
