#include "charge_balance.hpp"

#include <algorithm>
#include <array>

namespace lab2road {

namespace {

// The other start charges the line is drawn through: a tenth of the window either side of the
// result's own, inside the window.
constexpr double kStartOffsetOfWindow = 0.1;

}  // namespace

VehicleParams with_start_charge_side(const VehicleParams& params, int side) {
  const HybridParams& h = params.hybrid;
  const double offset = kStartOffsetOfWindow * (h.battery.max_soc - h.battery.min_soc);
  VehicleParams shifted = params;
  shifted.hybrid.initial_soc =
      std::clamp(h.initial_soc + static_cast<double>(side) * offset, h.battery.min_soc, h.battery.max_soc);
  return shifted;
}

ChargeLine charge_line(const std::array<double, 3>& x, const std::array<double, 3>& y) {
  const double mean_x = (x[0] + x[1] + x[2]) / 3.0, mean_y = (y[0] + y[1] + y[2]) / 3.0;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < 3; ++i)
    sxy += (x[i] - mean_x) * (y[i] - mean_y), sxx += (x[i] - mean_x) * (x[i] - mean_x);
  return {sxx > 0.0 ? sxy / sxx : 0.0, sxx};
}

ChargeBalance charge_balance(const VehicleParams& params, const TestProcedure& procedure,
                             const SimulationOptions& options, const ProcedureResult& result) {
  ChargeBalance b;
  b.start_soc = result.start_soc;
  b.end_soc = result.end_soc;
  b.cells_wh = result.battery_wh;
  b.cells_wh_per_km = result.battery_wh_per_km;
  b.fuel_energy_wh = result.fuel_g * params.fuel_constants.lower_heating_value_kj_per_kg / 3600.0;  // J/g · g → Wh
  b.net_energy_change = b.fuel_energy_wh > 0.0 ? std::abs(b.cells_wh) / b.fuel_energy_wh : 0.0;
  b.correction_required = b.net_energy_change > kNetEnergyChangeThreshold;
  b.raw_co2_gkm = result.co2_gkm;
  // The least-squares line of g/km over Wh/km through the three runs.
  std::array<double, 3> x{b.cells_wh_per_km, 0.0, 0.0}, y{b.raw_co2_gkm, 0.0, 0.0};
  for (std::size_t i = 1; i < 3; ++i) {
    const ProcedureResult run = simulate_procedure(with_start_charge_side(params, i == 1 ? -1 : 1), procedure, options);
    x[i] = run.battery_wh_per_km;
    y[i] = run.co2_gkm;
  }
  b.k_co2_g_per_wh = charge_line(x, y).slope;
  b.corrected_co2_gkm = b.raw_co2_gkm - b.k_co2_g_per_wh * b.cells_wh_per_km;
  return b;
}

}  // namespace lab2road
