// A hybrid's 12 V consumers from its DC/DC converter's current (hybrid_electrics.hpp).
#include "calibration/hybrid_electrics.hpp"

#include <cmath>
#include <string>

#include "calibration/context.hpp"
#include "calibration/fits.hpp"
#include "io/text_format.hpp"

namespace lab2road::calibration {

namespace {

// The DC/DC's regulated output, as an alternator's: the on-board voltage with the 12 V battery charged.
constexpr double kSystemVoltage_v = 14.0;
// A consumer load beyond this is a sign or a unit gone wrong, as the conventional fit says.
constexpr double kMaxLoad_w = 5000.0;

}  // namespace

LowVoltageCurrents low_voltage_currents(const std::vector<const Trip*>& trips) {
  LowVoltageCurrents c;
  double dcdc_sum_a = 0.0, battery_sum_a = 0.0;
  for (const Trip* t : trips) {
    if (t->dcdc_current_a.size() != t->size()) continue;
    const bool battery = t->battery_current_a.size() == t->size();
    for (std::size_t i = 0; i < t->size(); ++i) {
      const double dcdc_a = t->dcdc_current_a[i], battery_a = battery ? t->battery_current_a[i] : 0.0;
      if (!std::isfinite(dcdc_a) || !std::isfinite(battery_a)) continue;
      dcdc_sum_a += dcdc_a;
      battery_sum_a += battery_a;
      ++c.samples;
    }
  }
  if (c.samples > 0) {
    c.dcdc_mean_a = dcdc_sum_a / static_cast<double>(c.samples);
    c.battery_mean_a = battery_sum_a / static_cast<double>(c.samples);
  }
  return c;
}

// The 12 V side's balance over the test: what the service battery gained is charge stored, not a
// consumer, so it is taken off the converter's current (on the CO2MPAS demo 3.35 A of its 30.7 A).
void fit_hybrid_electrics(Context& ctx) {
  std::vector<const Trip*> trips;
  for (const PreparedTrip& p : ctx.prepared) trips.push_back(&p.trip);
  const LowVoltageCurrents c = low_voltage_currents(trips);
  const double generic_w = ctx.generic.electrics.electric_load_w;
  if (c.samples == 0) {
    ctx.refuse("electrics", format("no dcdc_current_a (CO2MPAS: dcdc_converter_currents_A) measured: a hybrid's "
                                   "12 V consumers hang on its DC/DC converter; the generic %.0f W is kept",
                                   generic_w));
    return;
  }
  const double load_w = c.load_mean_a() * kSystemVoltage_v;
  if (!(load_w > 0.0 && load_w <= kMaxLoad_w)) {
    ctx.refuse("electrics", format("dcdc_current_a and battery_current_a give a 12 V load of %.0f W; expected 0 to "
                                   "%.0f W (the converter delivering negative, as the trip format's alternator: is "
                                   "a sign flipped?); the generic %.0f W is kept",
                                   load_w, kMaxLoad_w, generic_w));
    return;
  }
  ctx.result.values.electric_load_w = load_w;
  ctx.params.electrics.electric_load_w = load_w;
  ctx.result.fitted.push_back(
      {"electrics", "electrics.electric_load_w",
       format("dcdc_current_a and battery_current_a (%zu samples)", c.samples),
       format("%.0f W at %.0f V: the DC/DC's %.1f A less the service battery's charging %.1f A (generic %.0f W)",
              load_w, kSystemVoltage_v, -c.dcdc_mean_a, -c.battery_mean_a, generic_w)});
}

}  // namespace lab2road::calibration
