// A hybrid's 12 V consumers (ElectricsParams::electric_load_w) from its measured DC/DC converter: the
// consumers take what the converter gives the 12 V side and the service battery does not take. A direct
// estimate, the currents' mean, as the conventional car's alternator fit (electrics.cpp). Internal to
// the calibration.
#pragma once

#include <cstddef>
#include <vector>

#include "trip.hpp"

namespace lab2road::calibration {

// The 12 V side's currents over the samples where they are measured, the trip format's signs (the
// DC/DC delivering negative, the service battery charging negative): means in A.
struct LowVoltageCurrents {
  std::size_t samples = 0;
  double dcdc_mean_a = 0.0;     // < 0: the converter delivers
  double battery_mean_a = 0.0;  // < 0: the service battery is charged on the whole
  // The consumers' mean: battery − DC/DC (what the converter gives less what the battery keeps).
  double load_mean_a() const { return battery_mean_a - dcdc_mean_a; }
};

// The trips' samples with dcdc_current_a finite (the service battery's current where it is measured,
// else 0: all the converter gives is consumed). No sample: samples == 0.
LowVoltageCurrents low_voltage_currents(const std::vector<const Trip*>& trips);

}  // namespace lab2road::calibration
