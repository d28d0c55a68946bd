// The diagnosis's shared parts: a road trip prepared for the residual, a model's simulation of it,
// and the moving mean both are compared through. Internal to src/diagnosis*.cpp.
#pragma once

#include <limits>
#include <vector>

#include "diagnosis.hpp"
#include "io/bags_csv.hpp"
#include "simulation.hpp"
#include "validation.hpp"

namespace lab2road::diagnosis {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PreparedRoadTrip {
  const Trip* trip;
  std::vector<Bag> bags;  // a lab test without per-second CO2: its phases are the residual
  std::vector<double> bag_distance_km, bag_measured_g;
  std::vector<double> measured_gps;  // aligned, per sample
  std::vector<double> measured_smooth;
  double co2_time_shift_s = 0.0;
  double measured_g = 0.0, distance_km = 0.0;
  // A hybrid's: the CO2 per Wh out of the drive battery's terminals on this trip (negative: a trip that
  // drew on the battery burnt less), the slope the compared rates are corrected along (charge_balance's
  // K_CO2), and the measured trip's net energy out of the battery.
  double k_co2_g_per_wh = 0.0;
  double measured_battery_wh = 0.0;
};

struct Simulated {
  TripResult result;
  SimulatedSignals signals;        // signals.co2_gps: the compared rate (a hybrid's corrected, an electric car's kW)
  std::vector<double> battery_kw;  // an electrified car's drive battery at its terminals, per sample
  std::vector<double> smooth;
};

// Centred moving mean over `window_s`, skipping unmeasured samples (NaN where none is measured).
std::vector<double> moving_mean(const std::vector<double>& time_s, const std::vector<double>& values, double window_s);

// The step inputs and outputs at each trip sample (the step starting there): the signals the residual
// is binned against. The powertrain's load is a share of `rated_power_kw`; its temperature and load
// are the coolant's and the engine's, for an electric car (`electric`) the cells' and the motor's.
void per_sample_inputs(const Simulated& s, const Trip& trip, double rated_power_kw, bool electric, TripDiagnosis& t);

// The simulated drive battery's terminal power per trip sample (kW, the mean of the steps in it): what
// a measured voltage times current is compared with.
std::vector<double> simulated_battery_terminal_kw(const Trip& trip, const TripResult& simulation);

}  // namespace lab2road::diagnosis
