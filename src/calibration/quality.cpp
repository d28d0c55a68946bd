// Fit quality: the calibrated model's error per signal and trip, beside the generic model's.
#include "calibration/fits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "calibration/context.hpp"
#include "io/text_format.hpp"
#include "signal_quality.hpp"
#include "units.hpp"

namespace lab2road::calibration {

namespace {}  // namespace

void compute_quality(Context& ctx) {
  for (const PreparedTrip& p : ctx.prepared) {
    const std::string name = trip_name(p.trip);
    const TripResult calibrated = simulate(ctx.params, p.trip, ctx.options.simulation, true);
    const TripResult generic = simulate(ctx.generic, p.trip, ctx.options.simulation, true);
    const SimulatedSignals c = simulated_per_sample(p.trip, calibrated), g = simulated_per_sample(p.trip, generic);
    const auto add = [&](const char* signal, const char* unit, const std::vector<double>& cal,
                         const std::vector<double>& gen, const std::vector<double>& measured) {
      const auto cal_mae = mean_absolute_error(cal, measured), gen_mae = mean_absolute_error(gen, measured);
      if (cal_mae && gen_mae) ctx.result.quality.push_back({name, signal, unit, *cal_mae, *gen_mae});
    };
    if (p.co2_usable) add("co2_gps", "g/s", c.co2_gps, g.co2_gps, p.co2_gps);
    if (p.engine_speed_usable)
      add("engine_speed_rpm", "rpm", c.engine_speed_rpm, g.engine_speed_rpm, p.trip.engine_speed_rpm);
    if (p.coolant_usable) add("coolant_temp_c", "°C", c.coolant_c, g.coolant_c, p.trip.coolant_temp_c);
    if (!p.source->bags.empty()) {
      ValidationOptions vo;
      vo.simulation = ctx.options.simulation;
      const TripValidation vc = validate_trip(ctx.params, *p.source, vo),
                           vg = validate_trip(ctx.generic, *p.source, vo);
      double cal = 0.0, gen = 0.0;
      for (std::size_t b = 0; b < vc.bags.size(); ++b) {
        cal += std::abs(vc.bags[b].simulated_gkm - vc.bags[b].measured_gkm);
        gen += std::abs(vg.bags[b].simulated_gkm - vg.bags[b].measured_gkm);
      }
      const double n = static_cast<double>(std::max<std::size_t>(1, vc.bags.size()));
      ctx.result.quality.push_back({name, "co2_bags_gkm", "g/km", cal / n, gen / n});
    }
  }
}

}  // namespace lab2road::calibration
