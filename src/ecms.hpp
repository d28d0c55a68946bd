// The hybrid's energy management: the equivalent-consumption minimisation strategy (ECMS, Paganelli
// et al. 2002; Onori, Serrao and Rizzoni 2016, ch. 5). Each step, of the ways to meet the demand
// (engine off, the engine alone, the motor assisting it or the engine charging the battery), the one
// with the least equivalent fuel power is chosen: P_fuel + s·p(SOC)·P_cells, where P_cells is the
// power out of the drive battery's cells (negative charging) and s, the equivalence factor, prices
// electric energy in fuel energy (about 2.5–3: the engine and the electric path that refill it).
// The penalty p(SOC) = 1 − k·((SOC − SOC_target)/half_window)³ makes electricity cheap when the
// battery is full and dear when it is empty, so the charge is sustained around the target. A start
// of the engine costs its start fuel, spread over the shortest time the engine then runs.
#pragma once

namespace lab2road {

struct EcmsParams {
  double equivalence_factor = 2.6;  // s: fuel energy per electric energy at the cells (fraction ≥ 0)
  double target_soc = 0.6;          // the charge it sustains (fraction of the pack's capacity)
  double half_window = 0.2;         // the SOC distance at which the penalty's term reaches k
  double penalty_gain = 1.0;        // k
};

// s·p(SOC), held at or above 0 (a full battery is free to use, never worth wasting).
double equivalence_at_soc(const EcmsParams& ecms, double soc);

// The equivalent fuel power (W) of a way to meet the demand: fuel power plus the cells' power priced
// at the SOC's equivalence.
inline double equivalent_fuel_w(double fuel_w, double cells_w, double equivalence) {
  return fuel_w + equivalence * cells_w;
}

}  // namespace lab2road
