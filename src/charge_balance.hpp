// A hybrid's test result corrected for its battery's charge change, as the test procedures do. SAE
// J1711 (2010) and UN GTR 15 (WLTP, Annex 8 Appendix 2) run a charge-sustaining test and take its
// net energy change of the drive battery (NEC, here the cells' energy out, ΔE); within 1 % of the
// fuel's energy the raw CO2 stands; beyond, it is corrected along the car's own line of CO2 against
// ΔE, found from tests that end at different charges: M_CO2,corrected = M_CO2 − K_CO2·ΔE/d, K_CO2
// the line's slope (g per Wh of cells' energy, negative: a trip that drew on the battery burnt
// less). The model finds K_CO2 as the procedure does, from the same test started at other charges.
#pragma once

#include <array>

#include "io/cycles.hpp"
#include "simulation.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

// The procedures' threshold for the NEC: 1 % of the fuel's energy (J1711 §3.8; GTR 15's criterion).
inline constexpr double kNetEnergyChangeThreshold = 0.01;

struct ChargeBalance {
  double start_soc = 0.0, end_soc = 0.0;  // fractions
  double cells_wh = 0.0;                  // ΔE: out of the cells over the test (negative: charged)
  double cells_wh_per_km = 0.0;           // weighted as the CO2 is (the FTP-75's bags)
  double fuel_energy_wh = 0.0;
  double net_energy_change = 0.0;  // |ΔE| / fuel energy (fraction)
  bool correction_required = false;
  double k_co2_g_per_wh = 0.0;  // the slope of g/km over Wh/km of the runs
  double raw_co2_gkm = 0.0, corrected_co2_gkm = 0.0;
};

// The model from another start charge: `side` (−1, 0, +1) tenths of the window from its own, inside the
// window. The line is drawn through the three.
VehicleParams with_start_charge_side(const VehicleParams& params, int side);

// The least-squares line of y over x through three runs: its slope (0 where the x do not spread) and
// the x's spread Σ(x − x̄)², which says whether the slope means anything.
struct ChargeLine {
  double slope = 0.0, x_spread = 0.0;
};
ChargeLine charge_line(const std::array<double, 3>& x, const std::array<double, 3>& y);

// The balance of a hybrid's result (its runs at three start charges, the result's own among them).
ChargeBalance charge_balance(const VehicleParams& params, const TestProcedure& procedure,
                             const SimulationOptions& options, const ProcedureResult& result);

}  // namespace lab2road
