// Idle speed, gears (the ratios, identified or measured) and the shift strategy, from the engine speed.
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
#include "calibration/hybrid_trace.hpp"
#include "io/text_format.hpp"
#include "signal_quality.hpp"
#include "units.hpp"

namespace lab2road::calibration {

namespace {

// Slower, the engine speed per vehicle speed is a launch (clutch slip), not a gear.
constexpr double kGearMinSpeed_mps = 5.0 / 3.6;
constexpr double kGearClusterTolerance = 0.04;  // a sample belongs to a gear within ±4 % of its ratio
constexpr double kGearMinSeparation = 0.12;     // neighbouring gear ratios differ by more than 12 % (9-speeds: ~15 %)
constexpr double kGearMinShare = 0.02;          // a gear holds at least 2 % of the moving samples
constexpr std::size_t kGearMinSamples = 15;
constexpr double kShiftMaxGap_s = 3.0;  // unknown gear between two known ones: a shift
constexpr std::size_t kMinIdleSamples = 20;

// Shift speeds from an identified gear sequence: the median vehicle speed at each kind of shift.
struct ShiftObservations {
  std::vector<std::vector<double>> up, down;  // per gear shifted from
};

void collect_shifts(const Trip& trip, const std::vector<int>& gear, std::size_t gear_count, ShiftObservations& obs) {
  obs.up.resize(gear_count);
  obs.down.resize(gear_count);
  int last_gear = 0;
  double last_time = -1e9, last_speed_kmh = 0.0;
  for (std::size_t i = 0; i < gear.size(); ++i) {
    if (gear[i] == 0) continue;
    if (last_gear != 0 && gear[i] != last_gear && trip.time_s[i] - last_time <= kShiftMaxGap_s) {
      // The shift happened between the old gear's last sample and the new one's first: the midpoint.
      // The new gear's first sample alone comes a second or more late, and the speeds out too high.
      const double v = kmh_to_mps(0.5 * (trip.speed_kmh[i] + last_speed_kmh));
      auto& list = gear[i] > last_gear ? obs.up : obs.down;
      list[static_cast<std::size_t>(last_gear - 1)].push_back(v);
    }
    last_gear = gear[i];
    last_time = trip.time_s[i];
    last_speed_kmh = trip.speed_kmh[i];
  }
}

// A hybrid's simulated engine speed per sample where its engine runs; where the model stopped it, the
// speed the gear it chose would turn it at (at least idle): the measured engine may run where the
// model's does not, and a 0 there would score the gears by the energy management's starts (on the
// CO2MPAS hybrid demo it chose upshifts at idle, the engine at 1000 rpm where it measured 1600).
std::vector<double> hybrid_gear_speeds_rpm(const VehicleParams& params, const Trip& trip, const TripResult& sim) {
  std::vector<double> rpm(trip.size(), kNaN);
  const std::vector<std::size_t> at = step_samples(trip, sim);
  const double rpm_per_mps = rpm_per_mps_per_ratio(params);
  for (std::size_t j = 0; j < sim.history.size(); ++j) {
    const StepOutput& out = sim.history[j].output;
    const int gear = out.gear;
    if (out.engine_on) {
      rpm[at[j]] = out.engine_speed_rpm;
    } else if (gear > 0 && gear <= params.gearbox.gear_count) {
      const double ratio = params.gearbox.ratios[static_cast<std::size_t>(gear - 1)];
      rpm[at[j]] = std::max(params.engine.idle_speed_rpm, sim.history[j].input.speed_mps * rpm_per_mps * ratio);
    }
  }
  return rpm;
}

// Engine-speed MAE over the calibration trips with a gear strategy in place of the current one.
double engine_speed_mae(const Context& ctx, const GearStrategy& strategy) {
  VehicleParams params = ctx.params;
  CalibratedValues only_gears;
  only_gears.gears = strategy;
  apply_calibration(only_gears, params);
  double sum = 0.0;
  std::size_t n = 0;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.engine_speed_usable) continue;
    const TripResult sim = simulate(params, p.trip, ctx.options.simulation, true);
    SimulatedSignals s = simulated_per_sample(p.trip, sim);
    if (is_hybrid(params.powertrain)) s.engine_speed_rpm = hybrid_gear_speeds_rpm(params, p.trip, sim);
    for (std::size_t i = 0; i < p.trip.size(); ++i) {
      // Moving samples: the standstill is idle or start-stop, not the gear strategy.
      if (p.trip.speed_kmh[i] <= 0.0 || !std::isfinite(s.engine_speed_rpm[i]) ||
          !std::isfinite(p.trip.engine_speed_rpm[i]))
        continue;
      sum += std::abs(s.engine_speed_rpm[i] - p.trip.engine_speed_rpm[i]);
      ++n;
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

void fit_idle_speed(Context& ctx) {
  std::vector<double> idle;
  std::size_t trips = 0;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.engine_speed_usable) continue;
    ++trips;
    const Trip& t = p.trip;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double rpm = t.engine_speed_rpm[i];
      if (t.speed_kmh[i] > 0.0 || !std::isfinite(rpm) || rpm < kEngineOff_rpm) continue;
      if (has(t.coolant_temp_c) && !(t.coolant_temp_c[i] >= kWarmIdleCoolant_c)) continue;
      idle.push_back(rpm);
    }
  }
  if (trips == 0) {
    ctx.refuse("idle_speed", "no usable engine_speed_rpm signal");
    return;
  }
  if (idle.size() < kMinIdleSamples) {
    ctx.refuse("idle_speed", format("only %zu samples at standstill with the engine running%s; expected at least %zu",
                                    idle.size(), " and warm (coolant >= 70 °C)", kMinIdleSamples));
    return;
  }
  const double rpm = median(idle);
  ctx.result.values.idle_speed_rpm = rpm;
  ctx.params.engine.idle_speed_rpm = rpm;
  ctx.result.fitted.push_back({"idle_speed", "engine.idle_speed_rpm",
                               format("engine_speed_rpm at standstill, warm (%zu samples)", idle.size()),
                               format("%.0f rpm (generic %.0f)", rpm, ctx.generic.engine.idle_speed_rpm)});
}

namespace {

// Ratios from all trips together: their engine speed and speed, one after the other.
Trip joined_engine_speed_trips(const Context& ctx) {
  Trip all;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.engine_speed_usable) continue;
    const double offset = all.time_s.empty() ? 0.0 : all.time_s.back() + 1000.0;
    for (std::size_t i = 0; i < p.trip.size(); ++i) {
      all.time_s.push_back(p.trip.time_s[i] + offset);
      all.speed_kmh.push_back(p.trip.speed_kmh[i]);
      all.engine_speed_rpm.push_back(p.trip.engine_speed_rpm[i]);
    }
  }
  return all;
}

// A measured gear is the gear: its ratio is the median engine speed per speed in it (where engine
// speed is measured too), else the spec's or generic ratio. Empty, refused, when the signal reaches
// gears the model cannot be given.
std::optional<GearIdentification> ratios_of_measured_gears(Context& ctx, double k) {
  int top = 0;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.gear_usable) continue;
    for (const double g : p.trip.gear) {
      if (std::isfinite(g)) top = std::max(top, static_cast<int>(std::lround(g)));
    }
  }
  if (top > kMaxCalibratedGears || (!ctx.any_engine_speed() && top > ctx.params.gearbox.gear_count)) {
    ctx.refuse("gears", format("the gear signal reaches gear %d; the model has %d gears and no engine speed to tell "
                               "the ratios of the others",
                               top, ctx.params.gearbox.gear_count));
    return std::nullopt;
  }
  GearIdentification found;
  for (int g = 1; g <= top; ++g) {
    std::vector<double> log_ratios;
    for (const PreparedTrip& p : ctx.prepared) {
      if (!p.gear_usable || !p.engine_speed_usable) continue;
      for (std::size_t i = 0; i < p.trip.size(); ++i) {
        const double v_mps = kmh_to_mps(p.trip.speed_kmh[i]), rpm = p.trip.engine_speed_rpm[i];
        if (std::lround(p.trip.gear[i]) != g || v_mps < kGearMinSpeed_mps ||
            !(rpm > 1.05 * ctx.params.engine.idle_speed_rpm))
          continue;
        log_ratios.push_back(std::log(rpm / (v_mps * k)));
      }
    }
    found.ratios.push_back(log_ratios.size() >= kGearMinSamples
                               ? std::exp(median(log_ratios))
                               : ctx.params.gearbox.ratios[static_cast<std::size_t>(g - 1)]);
  }
  return found;
}

// The spec says how many gears there are; gears the trips never show (1st on a motorway trip)
// continue the lowest steps geometrically, as the generic ratios do. Returns how many were added.
std::size_t extrapolate_to_spec_gear_count(std::vector<double>& ratios, int spec_gear_count) {
  std::size_t extrapolated = 0;
  while (spec_gear_count > 0 && ratios.size() < static_cast<std::size_t>(spec_gear_count) && ratios.size() >= 2) {
    const double step = ratios[0] / ratios[1];
    ratios.insert(ratios.begin(), ratios[0] * step);
    ++extrapolated;
  }
  return extrapolated;
}

// The speed table from the observed shifts: each trip's gear sequence (measured, or identified on
// the ratios), the median speed of each kind of shift, generic speeds scaled alike where a shift was
// never seen, made usable (upshifts rising, downshifts below them).
struct ObservedTable {
  GearStrategy strategy;
  std::size_t identified = 0, shifts = 0, filled = 0;  // samples in gear, shifts seen, speeds from the rule
};
// Every trip's shifts, from its measured gear or the gear identified on the ratios; counts the samples in gear.
ShiftObservations observe_shifts(const Context& ctx, const std::vector<double>& ratios, double k,
                                 std::size_t& identified) {
  ShiftObservations obs;
  for (const PreparedTrip& p : ctx.prepared) {
    if (!p.engine_speed_usable && !p.gear_usable) continue;
    GearIdentification seq;
    if (p.gear_usable) {
      for (const double g : p.trip.gear) seq.gear.push_back(std::isfinite(g) ? static_cast<int>(std::lround(g)) : 0);
    } else {
      seq = identify_gears(p.trip, k, ctx.params.engine.idle_speed_rpm, ratios);
    }
    for (const int g : seq.gear) identified += g > 0;
    collect_shifts(p.trip, seq.gear, ratios.size(), obs);
  }
  return obs;
}

// Generic shift speeds for these ratios, for shifts the trips never made.
GearboxParams generic_shift_box(const Context& ctx, const std::vector<double>& ratios, double k) {
  GearboxParams box = ctx.params.gearbox;
  box.gear_count = static_cast<int>(ratios.size());
  for (std::size_t g = 0; g < ratios.size(); ++g) box.ratios[g] = ratios[g];
  const EngineParams& engine = ctx.params.engine;
  set_generic_shift_speeds(box, k, engine.idle_speed_rpm + 0.15 * (engine.rated_speed_rpm - engine.idle_speed_rpm),
                           engine.idle_speed_rpm * 1.1);
  return box;
}

// A usable strategy: upshift speeds rise with the gear, and each downshift lies below the upshift
// into that gear (hysteresis), else the gearbox would hunt.
void make_usable(GearStrategy& strategy) {
  const std::size_t gears = strategy.ratios.size();
  for (std::size_t g = 1; g + 1 < gears; ++g) {
    strategy.upshift_speed_mps[g] = std::max(strategy.upshift_speed_mps[g], 1.05 * strategy.upshift_speed_mps[g - 1]);
  }
  for (std::size_t g = 1; g < gears; ++g) {
    strategy.downshift_speed_mps[g] =
        std::min(strategy.downshift_speed_mps[g], 0.9 * strategy.upshift_speed_mps[g - 1]);
  }
}

ObservedTable observed_shift_table(const Context& ctx, const std::vector<double>& ratios, double k) {
  const std::size_t gears = ratios.size();
  ObservedTable table;
  const ShiftObservations obs = observe_shifts(ctx, ratios, k, table.identified);
  const GearboxParams generic_box = generic_shift_box(ctx, ratios, k);
  GearStrategy& strategy = table.strategy;
  strategy.ratios = ratios;
  strategy.upshift_speed_mps.assign(gears, 1e9);
  strategy.downshift_speed_mps.assign(gears, 0.0);
  std::vector<double> up_scale, down_scale;
  for (std::size_t g = 0; g < gears; ++g) {
    table.shifts += obs.up[g].size() + obs.down[g].size();
    if (g + 1 < gears && obs.up[g].size() >= 2) {
      strategy.upshift_speed_mps[g] = median(obs.up[g]);
      up_scale.push_back(strategy.upshift_speed_mps[g] / generic_box.upshift_speed_mps[g]);
    }
    if (g > 0 && obs.down[g].size() >= 2) {
      strategy.downshift_speed_mps[g] = median(obs.down[g]);
      down_scale.push_back(strategy.downshift_speed_mps[g] / generic_box.downshift_speed_mps[g]);
    }
  }
  // Speeds never seen: the generic ones, scaled as the seen ones are to theirs.
  const double up_fill = up_scale.empty() ? 1.0 : median(up_scale);
  const double down_fill = down_scale.empty() ? 1.0 : median(down_scale);
  for (std::size_t g = 0; g < gears; ++g) {
    if (g + 1 < gears && obs.up[g].size() < 2) {
      strategy.upshift_speed_mps[g] = generic_box.upshift_speed_mps[g] * up_fill;
      ++table.filled;
    }
    if (g > 0 && obs.down[g].size() < 2) {
      strategy.downshift_speed_mps[g] = generic_box.downshift_speed_mps[g] * down_fill;
      ++table.filled;
    }
  }
  make_usable(strategy);
  return table;
}

// The gearbox's rule with its one parameter fitted on the engine speed: the minimum drive speed of a
// manual, the upshift speed (with the load gain) of an automatic. MAE 1e18 without engine speed.
struct RuleFit {
  GearStrategy strategy;
  double mae = 1e18;
  std::string how;
};
RuleFit best_shift_rule(const Context& ctx, const GearStrategy& table, double k) {
  const std::size_t gears = table.ratios.size();
  const EngineParams& engine = ctx.params.engine;
  const bool manual = ctx.params.gearbox.type == TransmissionType::manual;
  RuleFit best{table, 1e18, ""};
  for (int step = 0; step <= 45 && ctx.any_engine_speed(); ++step) {
    const double share = 0.02 + 0.01 * step;  // of the range from idle to rated speed
    GearStrategy candidate = table;
    if (manual) {
      candidate.manual_min_drive_share = share;
    } else {
      GearboxParams box = ctx.params.gearbox;
      set_generic_shift_speeds(box, k, engine.idle_speed_rpm + share * (engine.rated_speed_rpm - engine.idle_speed_rpm),
                               engine.idle_speed_rpm * 1.1);
      candidate.upshift_speed_mps.assign(box.upshift_speed_mps.begin(), box.upshift_speed_mps.begin() + long(gears));
      candidate.downshift_speed_mps.assign(box.downshift_speed_mps.begin(),
                                           box.downshift_speed_mps.begin() + long(gears));
      candidate.shift_load_gain = ctx.generic.gearbox.shift_load_gain;
    }
    const double mae = engine_speed_mae(ctx, candidate);
    if (mae < best.mae - 1e-9) {
      best.mae = mae;
      best.strategy = candidate;
      best.how =
          manual ? format("the manual rule with the minimum drive speed at idle + %.2f of the range to rated", share)
                 : format("upshift at idle + %.2f of the range to rated speed, with the load gain", share);
    }
  }
  return best;
}

// The ratios: from a measured gear, else identified on the engine speed (against the spec's ratios
// when trusted). Empty, refused, when the data show fewer than two gears.
std::optional<GearIdentification> find_ratios(Context& ctx, double k, bool& measured_gear) {
  std::vector<double> known;
  if (ctx.options.trust_spec_ratios) {
    known.assign(ctx.params.gearbox.ratios.begin(), ctx.params.gearbox.ratios.begin() + ctx.params.gearbox.gear_count);
  }
  const Trip all = joined_engine_speed_trips(ctx);
  measured_gear =
      std::any_of(ctx.prepared.begin(), ctx.prepared.end(), [](const PreparedTrip& p) { return p.gear_usable; });
  if (all.time_s.empty() && !measured_gear) {
    ctx.refuse("gears", "no usable engine_speed_rpm or gear signal");
    return std::nullopt;
  }
  std::optional<GearIdentification> found = measured_gear
                                                ? ratios_of_measured_gears(ctx, k)
                                                : identify_gears(all, k, ctx.params.engine.idle_speed_rpm, known);
  if (found && found->ratios.size() < 2) {
    ctx.refuse("gears", format("the ratio of engine speed to vehicle speed shows %zu gear(s); expected at least 2",
                               found->ratios.size()));
    return std::nullopt;
  }
  return found;
}

}  // namespace

void fit_gears(Context& ctx) {
  if (ctx.params.gearbox.type == TransmissionType::cvt) {
    ctx.refuse("gears", "a CVT has no gears to identify");
    return;
  }
  const double k = rpm_per_mps_per_ratio(ctx.params);
  bool measured_gear = false;
  const std::optional<GearIdentification> found = find_ratios(ctx, k, measured_gear);
  if (!found) return;
  std::vector<double> ratios = found->ratios;
  const std::size_t extrapolated = extrapolate_to_spec_gear_count(ratios, ctx.options.spec_gear_count);
  const ObservedTable table = observed_shift_table(ctx, ratios, k);
  // The observed shift speeds hold the load the car was driven with (no load gain). A rule may
  // still reproduce the engine speed better, above all in steady driving, where nobody shifts:
  // try the gearbox's rule with a fitted parameter and keep the better.
  // The rule has one parameter, the table two per gear: the rule is kept unless the table is
  // clearly better (by more than 10 %), as it carries over better to driving the trip did not show.
  // Without engine speed (a gear signal alone) there is nothing to compare the rule with: the table.
  const double table_mae = engine_speed_mae(ctx, table.strategy);
  const RuleFit rule_fit = best_shift_rule(ctx, table.strategy, k);
  const bool rule = rule_fit.mae <= 1.1 * table_mae;
  const GearStrategy& best = rule ? rule_fit.strategy : table.strategy;
  const double best_mae = rule ? rule_fit.mae : table_mae;
  const std::string how =
      rule ? rule_fit.how
           : format("speed table from the observed shifts (%zu shift speeds from the generic rule, never observed)",
                    table.filled);
  std::string ratio_text;
  for (const double r : best.ratios) ratio_text += format("%s%.3f", ratio_text.empty() ? "" : ", ", r);
  ctx.result.values.gears = best;
  CalibratedValues only_gears;
  only_gears.gears = best;
  apply_calibration(only_gears, ctx.params);
  ctx.result.fitted.push_back(
      {"gears", "gearbox ratios and shift strategy",
       format("%s (%zu samples in gear, %zu shifts)", measured_gear ? "the measured gear" : "engine_speed_rpm / speed",
              table.identified, table.shifts),
       format("%zu gears: %s%s; %s%s", best.ratios.size(), ratio_text.c_str(),
              extrapolated > 0
                  ? format(" (the lowest %zu not in the data: extrapolated to the spec's gear count)", extrapolated)
                        .c_str()
                  : "",
              how.c_str(),
              ctx.any_engine_speed() ? format(": engine speed MAE %.0f rpm moving (speed table %.0f, rule %.0f)",
                                              best_mae, table_mae, rule_fit.mae)
                                           .c_str()
                                     : " (no engine speed: ratios from the spec or generic)")});
}

namespace {

// The gears' log ratios where the histogram of the moving samples' log ratios (bins of 1 %, smoothed)
// peaks, each refined to the median of its samples.
std::vector<double> histogram_gear_centres(const std::vector<double>& log_ratio, std::size_t moving) {
  std::vector<double> centres;
  constexpr double kBin = 0.01, kLow = -1.5, kHigh = 2.0;
  const auto bins = static_cast<std::size_t>((kHigh - kLow) / kBin);
  std::vector<double> counts(bins, 0.0), smooth(bins, 0.0);
  for (const double lr : log_ratio) {
    if (!std::isfinite(lr) || lr < kLow || lr >= kHigh) continue;
    counts[static_cast<std::size_t>((lr - kLow) / kBin)] += 1.0;
  }
  for (std::size_t b = 0; b < bins; ++b) {
    for (int d = -3; d <= 3; ++d) {
      const auto j = static_cast<std::ptrdiff_t>(b) + d;
      if (j >= 0 && j < static_cast<std::ptrdiff_t>(bins))
        smooth[b] += (4.0 - std::abs(d)) * counts[static_cast<std::size_t>(j)];
    }
  }
  const double min_count = std::max<double>(kGearMinSamples, kGearMinShare * static_cast<double>(moving));
  std::vector<std::pair<double, double>> peaks;  // (height, log ratio)
  for (std::size_t b = 1; b + 1 < bins; ++b) {
    if (smooth[b] >= smooth[b - 1] && smooth[b] > smooth[b + 1])
      peaks.push_back({smooth[b], kLow + (double(b) + 0.5) * kBin});
  }
  std::sort(peaks.rbegin(), peaks.rend());
  const auto bin_of = [&](double lr) { return static_cast<std::size_t>((lr - kLow) / kBin); };
  for (const auto& peak : peaks) {
    const double height = peak.first, centre = peak.second;  // not a structured binding: clang 14 cannot capture one
    const bool separate = std::all_of(centres.begin(), centres.end(),
                                      [&](double c) { return std::abs(c - centre) > kGearMinSeparation; });
    if (!separate) continue;
    // A gear is a peak of its own: the valley to each higher neighbouring peak falls below half its
    // height. Shoulders (slip at launch, the engine speed moving during a shift) do not.
    bool prominent = true;
    for (const double c : centres) {
      const std::size_t from = std::min(bin_of(c), bin_of(centre)), to = std::max(bin_of(c), bin_of(centre));
      const double valley = *std::min_element(smooth.begin() + static_cast<std::ptrdiff_t>(from),
                                              smooth.begin() + static_cast<std::ptrdiff_t>(to) + 1);
      const bool nearest = std::none_of(centres.begin(), centres.end(), [&](double other) {
        return other != c && (other - c) * (other - centre) < 0.0;  // another accepted peak lies between
      });
      if (nearest && valley > 0.5 * height) prominent = false;
    }
    if (!prominent) continue;
    std::size_t support = 0;
    for (const double lr : log_ratio) support += std::isfinite(lr) && std::abs(lr - centre) < kGearClusterTolerance;
    if (static_cast<double>(support) >= min_count) centres.push_back(centre);
    if (centres.size() == static_cast<std::size_t>(kMaxCalibratedGears)) break;
  }
  // Refine each centre to the median of its samples.
  for (double& centre : centres) {
    std::vector<double> members;
    for (const double lr : log_ratio) {
      if (std::isfinite(lr) && std::abs(lr - centre) < kGearClusterTolerance) members.push_back(lr);
    }
    centre = median(members);
  }
  return centres;
}

// Adds 1st gear, in front, where the launches show it and the histogram did not.
void add_first_gear_from_launches(const Trip& trip, const std::vector<double>& log_ratio,
                                  std::vector<double>& centres) {
  const std::size_t n = trip.size();
  // Every drive-off is in 1st gear, but a motorway trip spends too little time in it to make a
  // peak: the ratio just after drive-offs adds 1st gear where it is missing.
  std::vector<double> launch;
  for (std::size_t i = 1; i < n; ++i) {
    if (!(trip.speed_kmh[i - 1] <= 0.0 && trip.speed_kmh[i] > 0.0)) continue;
    for (std::size_t j = i; j < n && trip.time_s[j] - trip.time_s[i] <= 6.0; ++j) {
      if (trip.speed_kmh[j] >= 8.0 && trip.speed_kmh[j] <= 20.0 && std::isfinite(log_ratio[j]))
        launch.push_back(log_ratio[j]);
    }
  }
  // A slipping clutch spreads the ratios seen (the engine runs ahead of the gearbox), a quick shift
  // adds 2nd gear: the locked 1st gear is where the launch samples crowd, within the cluster width.
  double first = kNaN;
  std::size_t best_support = 0;
  for (const double candidate : launch) {
    std::size_t support = 0;
    for (const double other : launch) support += std::abs(other - candidate) < kGearClusterTolerance / 2.0;
    if (support > best_support) {
      best_support = support;
      first = candidate;
    }
  }
  // Gear steps widen towards 1st: a launch cluster closer to the lowest gear found than that gear is
  // to the next is clutch slip, not a gear.
  const bool plausible_step = centres.size() < 2 || first - centres[0] >= 0.9 * (centres[0] - centres[1]);
  if (best_support >= 3 && first > centres.front() + kGearMinSeparation && plausible_step) {
    std::vector<double> members;
    for (const double other : launch) {
      if (std::abs(other - first) < kGearClusterTolerance / 2.0) members.push_back(other);
    }
    centres.insert(centres.begin(), median(members));
  }
}

}  // namespace

}  // namespace lab2road::calibration

namespace lab2road {

using namespace calibration;  // the constants and helpers of the gear fit

GearIdentification identify_gears(const Trip& trip, double k_rpm_per_mps, double idle_speed_rpm,
                                  std::span<const double> known_ratios) {
  GearIdentification result;
  const std::size_t n = trip.size();
  result.gear.assign(n, 0);
  if (trip.engine_speed_rpm.empty()) return result;
  std::vector<double> log_ratio(n, kNaN);
  std::size_t moving = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v_mps = kmh_to_mps(trip.speed_kmh[i]);
    const double rpm = trip.engine_speed_rpm[i];
    if (v_mps < kGearMinSpeed_mps || !std::isfinite(rpm) || rpm < 1.05 * idle_speed_rpm) continue;
    log_ratio[i] = std::log(rpm / (v_mps * k_rpm_per_mps));
    ++moving;
  }
  std::vector<double> centres;
  if (!known_ratios.empty()) {
    for (const double r : known_ratios) centres.push_back(std::log(r));
  } else if (moving > 0) {
    centres = histogram_gear_centres(log_ratio, moving);
  }
  std::sort(centres.rbegin(), centres.rend());  // 1st gear has the highest ratio
  if (known_ratios.empty() && !centres.empty()) add_first_gear_from_launches(trip, log_ratio, centres);
  for (const double c : centres) result.ratios.push_back(std::exp(c));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(log_ratio[i])) continue;
    for (std::size_t g = 0; g < centres.size(); ++g) {
      if (std::abs(log_ratio[i] - centres[g]) < kGearClusterTolerance) result.gear[i] = static_cast<int>(g) + 1;
    }
  }
  return result;
}

}  // namespace lab2road
