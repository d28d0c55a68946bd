// Electrics (the consumer load, from the currents) and start-stop (from the engine-off periods).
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

namespace {

constexpr double kStandstillMin_s = 5.0;
constexpr double kSystemVoltage_v = 14.0;  // the regulated on-board voltage with the alternator running

}  // namespace

void fit_electrics(Context& ctx) {
  std::vector<double> load_a;
  std::string used;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.currents_usable) continue;
    const Trip& t = p.trip;
    const bool alternator = has(t.alternator_current_a), battery = has(t.battery_current_a);
    used = alternator && battery ? "alternator_current_a and battery_current_a"
           : alternator          ? "alternator_current_a"
                                 : "battery_current_a";
    for (std::size_t i = 0; i < t.size(); ++i) {
      // Trip convention: charging negative. The consumers take what the alternator gives and the
      // battery does not take (I_battery − I_alternator).
      const double alt = alternator ? t.alternator_current_a[i] : 0.0;
      const double bat = battery ? t.battery_current_a[i] : 0.0;
      if (std::isfinite(alt) && std::isfinite(bat)) load_a.push_back(bat - alt);
    }
  }
  if (load_a.empty()) {
    ctx.refuse("electrics", "no alternator_current_a or battery_current_a measured");
    return;
  }
  const double mean_a = std::accumulate(load_a.begin(), load_a.end(), 0.0) / static_cast<double>(load_a.size());
  const double load_w = mean_a * kSystemVoltage_v;
  if (load_w <= 0.0 || load_w > 5000.0) {
    ctx.refuse("electrics", format("the currents give a consumer load of %.0f W; expected 0 to 5000 W (charging "
                                   "negative, as the trip format says: is a sign flipped?)",
                                   load_w));
    return;
  }
  ctx.result.values.electric_load_w = load_w;
  ctx.params.electrics.electric_load_w = load_w;
  ctx.result.fitted.push_back(
      {"electrics", "electrics.electric_load_w", used + format(" (%zu samples)", load_a.size()),
       format("%.0f W at %.0f V (generic %.0f W)", load_w, kSystemVoltage_v, ctx.generic.electrics.electric_load_w)});
}

namespace {

// The standstills of the trips with engine speed, longer than kStandstillMin_s after the engine first
// ran: how many, in how many the engine stopped, the first stop's time and the lowest coolant at one,
// and those where it kept running, which bound the activation time and coolant from below.
struct Standstills {
  bool any_engine_speed = false;
  std::size_t count = 0, engine_off = 0;
  double first_off_s = 1e18, min_coolant_c = 1e18;
  std::vector<std::pair<double, double>> running;  // (time since start, coolant)
};

void add_standstills(const Trip& t, Standstills& st) {
  bool ran = false;
  std::size_t i = 0;
  while (i < t.size()) {
    if (t.engine_speed_rpm[i] > kEngineOff_rpm) ran = true;
    if (t.speed_kmh[i] > 0.0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    bool off = false;
    double off_time = 0.0, off_coolant = kNaN;
    while (j < t.size() && t.speed_kmh[j] <= 0.0) {
      if (ran && t.engine_speed_rpm[j] < kEngineOff_rpm && !off) {
        off = true;
        off_time = t.time_s[j] - t.time_s.front();
        off_coolant = has(t.coolant_temp_c) ? t.coolant_temp_c[j] : kNaN;
      }
      if (t.engine_speed_rpm[j] > kEngineOff_rpm) ran = true;
      ++j;
    }
    if (ran && j < t.size() && t.time_s[j - 1] - t.time_s[i] >= kStandstillMin_s) {
      ++st.count;
      if (off) {
        ++st.engine_off;
        st.first_off_s = std::min(st.first_off_s, off_time);
        if (std::isfinite(off_coolant)) st.min_coolant_c = std::min(st.min_coolant_c, off_coolant);
      } else {
        st.running.push_back({t.time_s[i] - t.time_s.front(), has(t.coolant_temp_c) ? t.coolant_temp_c[i] : kNaN});
      }
    }
    i = j;
  }
}

// The first stop's time and coolant are upper bounds of the thresholds; they are the thresholds
// only when the engine ran at an earlier standstill (a cooler one) that they explain. Otherwise
// the generic value stands where it is lower. `bounds` says which are only bounded.
StartStopFit start_stop_thresholds(const Standstills& st, const ElectricsParams& g, std::string& bounds) {
  StartStopFit fit;
  fit.enabled = true;
  // A running standstill below the coolant bound is explained by the coolant, not by the time.
  const auto explained_by_coolant = [&](const std::pair<double, double>& r) {
    return st.min_coolant_c < 1e17 && std::isfinite(r.second) && r.second < st.min_coolant_c;
  };
  const bool coolant_seen = std::any_of(st.running.begin(), st.running.end(), explained_by_coolant);
  const bool time_seen = std::any_of(st.running.begin(), st.running.end(), [&](const auto& r) {
    return r.first < st.first_off_s && !explained_by_coolant(r);
  });
  fit.activation_s = time_seen ? st.first_off_s : std::min(st.first_off_s, g.start_stop_activation_s);
  fit.min_coolant_c = coolant_seen ? st.min_coolant_c : std::min(st.min_coolant_c, g.start_stop_min_coolant_c);
  if (!time_seen) bounds += "; activation time only bounded by the first stop (generic where lower)";
  if (!coolant_seen) bounds += "; coolant threshold only bounded (generic where lower)";
  return fit;
}

}  // namespace

void fit_start_stop(Context& ctx) {
  Standstills st;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.engine_speed_usable) continue;
    st.any_engine_speed = true;
    add_standstills(p.trip, st);
  }
  if (!st.any_engine_speed) {
    ctx.refuse("start_stop", "no usable engine_speed_rpm signal");
    return;
  }
  StartStopFit fit;
  std::string bounds;
  if (st.engine_off > 0) {
    fit = start_stop_thresholds(st, ctx.generic.electrics, bounds);
  } else if (st.count < 3) {
    ctx.refuse("start_stop", format("%zu standstills of %.0f s or more with the engine running; expected at least 3 to "
                                    "tell whether the engine stops",
                                    st.count, kStandstillMin_s));
    return;
  }
  ctx.result.values.start_stop = fit;
  CalibratedValues only_start_stop;
  only_start_stop.start_stop = fit;
  apply_calibration(only_start_stop, ctx.params);
  ctx.result.fitted.push_back({"start_stop", "electrics.start_stop, start_stop_activation_s, start_stop_min_coolant_c",
                               format("engine_speed_rpm below %.0f rpm at standstill (%zu of %zu standstills)",
                                      kEngineOff_rpm, st.engine_off, st.count),
                               fit.enabled ? format("on: from %.0f s after start, coolant from %.1f °C%s",
                                                    fit.activation_s, fit.min_coolant_c, bounds.c_str())
                                           : std::string("off: the engine never stopped")});
}

}  // namespace lab2road::calibration
