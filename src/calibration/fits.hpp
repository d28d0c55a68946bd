// The calibration's fits, one file each under src/calibration/, in the order calibrate() runs them
// (src/calibration.cpp). Each reads the context's prepared trips and the model fitted so far, fits its
// component or refuses it with the reason, and records what it did. Internal to the calibration.
#pragma once

#include "calibration/context.hpp"

namespace lab2road::calibration {

// prepare.cpp: a trip's usable signals, and the time shifts of engine speed and CO2.
PreparedTrip prepare(Context& ctx, const MeasuredTrip& measured);
// gears.cpp: the warm idle speed; the gear ratios and the shift strategy.
void fit_idle_speed(Context& ctx);
void fit_gears(Context& ctx);
// converter.cpp: a torque converter's stall speed, from the engine speed at launch.
void fit_converter_stall(Context& ctx);
// electrics.cpp: the consumers' load, from the currents; start-stop, from the engine-off periods.
void fit_electrics(Context& ctx);
void fit_start_stop(Context& ctx);
// thermal.cpp: thermostat, heat capacity and block loss, from the coolant trace.
void fit_thermal(Context& ctx);
// willans.cpp: the Willans line and the cold-start penalty, from the fuel or CO2 measured.
void fit_willans(Context& ctx);
// high_load.cpp: a factor on the generic high-load extra, where the data reach high load.
void fit_high_load(Context& ctx);
// co2_choices.cpp: what only the CO2 rate can choose, the Willans line refitted for each candidate.
void fit_trace_smoothing(Context& ctx);
void fit_converter_drag(Context& ctx);
void fit_fuel_cut_delay(Context& ctx);
// A hybrid's fits (calibrate_hybrid in src/calibration.cpp), in this order: hybrid_battery.cpp, the
// drive battery's resistance and open-circuit voltage; hybrid_electrics.cpp, the 12 V consumers from the
// DC/DC's current; hybrid_motor.cpp, the motor's loss scale;
// hybrid_load.cpp, the engine's held load (a parallel P0–P2 car), its warm-up hold and its light load
// after the first start;
// hybrid_ecms.cpp, the ECMS's equivalence factor, target SOC and penalty gain; hybrid_fuel.cpp, the Willans line
// on the bags. Each throws InputError when a trip lacks the drive battery's current or voltage.
void fit_hybrid_battery(Context& ctx);
void fit_hybrid_electrics(Context& ctx);
void fit_hybrid_motor(Context& ctx);
void fit_hybrid_load(Context& ctx);
void fit_hybrid_warmup(Context& ctx);
void fit_hybrid_warmup_load(Context& ctx);
void fit_hybrid_ecms(Context& ctx);
void fit_hybrid_fuel(Context& ctx);
// quality.cpp: the calibrated and the generic model's error per signal and trip.
void compute_quality(Context& ctx);

}  // namespace lab2road::calibration
