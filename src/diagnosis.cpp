#include "diagnosis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "charge_balance.hpp"
#include "diagnosis/evidence.hpp"
#include "diagnosis/locate.hpp"
#include "diagnosis/trips.hpp"
#include "effects.hpp"
#include "io/input_error.hpp"
#include "io/text_format.hpp"
#include "units.hpp"

namespace lab2road {

namespace {

using diagnosis::kNaN;
using diagnosis::moving_mean;
using diagnosis::PreparedRoadTrip;
using diagnosis::Simulated;

constexpr int kGoldenIterations = 20;

constexpr int kFolds = 5;
constexpr double kKjPerWh = 3.6;
constexpr double kFoldMinute_s = 60.0;
// A plug-in's trip beyond this share of its fuel's energy from the battery is charge-depleting (the
// charge correction's other start charges: charge_balance's with_start_charge_side).
constexpr double kChargeDepletingShare = 0.1;

// A rate corrected for the battery's charge change (J1711 / GTR 15): CO2 − K_CO2·(energy out, Wh/s),
// K_CO2 negative; NaN where the battery is not measured.
std::vector<double> corrected_for_charge(const std::vector<double>& co2_gps, const std::vector<double>& battery_kw,
                                         double k_co2_g_per_wh) {
  std::vector<double> out(co2_gps.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = co2_gps[i] - k_co2_g_per_wh * battery_kw[i] / kKjPerWh;
  return out;
}

// A plug-in hybrid is diagnosed charge-sustaining: its simulation starts at its energy management's
// target, where a charge-sustaining trip keeps it, not charged.
VehicleParams charge_sustaining(const VehicleParams& base) {
  VehicleParams params = base;
  if (params.powertrain == Powertrain::plugin_hybrid) params.hybrid.initial_soc = params.hybrid.ecms.target_soc;
  return params;
}

// Which samples a residual sum covers: all (fold < 0), the training minutes of a fold, or its
// held-out minutes. Minute m of a trip belongs to fold m mod kFolds.
struct Samples {
  int fold = -1;
  bool held_out = false;
  bool includes(int unit) const { return fold < 0 || ((unit % kFolds) == fold) == held_out; }
};

class Diagnoser {
 public:
  Diagnoser(const VehicleParams& base, std::span<const MeasuredTrip> trips, const DiagnosisOptions& options)
      : base_(charge_sustaining(base)),
        options_(options),
        electric_(base.powertrain == Powertrain::electric),
        hybrid_(is_hybrid(base.powertrain)) {
    for (const MeasuredTrip& m : trips) {
      const std::vector<double> co2 = measured_rate(m);
      if (co2.empty() && !m.bags.empty()) {
        trips_.push_back(prepare_bags(m));
        refuse_zero_base(trips_.back());
        continue;
      }
      if (co2.empty()) continue;
      trips_.push_back(prepare_per_second(m, co2));
      refuse_zero_base(trips_.back());
    }
    if (trips_.empty() && electric_) {
      throw std::invalid_argument(
          "no road trip measures drive_battery_voltage_v and drive_battery_current_a: an electric car's gap is in its "
          "battery energy, and there is none to diagnose");
    }
    if (trips_.empty()) {
      throw std::invalid_argument(
          "no road trip measures co2_gps, fuel_gps, fuel_ccps or bags: there is no gap to diagnose");
    }
  }

  DiagnosisResult run() {
    DiagnosisResult result;
    if (electric_) result.quantity = {"drive battery energy", "kW", "kJ", "Wh/km"};
    if (hybrid_) result.quantity = {"charge-corrected CO2", "g/s", "g", "g/km"};
    stage("the base model's residuals");
    std::vector<Simulated> before;
    for (const PreparedRoadTrip& p : trips_) before.push_back(simulate(base_, p));
    result.before_mae_pct = mean_abs_error_pct(before);
    locate(result, before);

    // The base model's residuals over every selection of samples, once: each candidate's search and
    // scoring compares against them.
    base_sse_all_ = sse(base_, Samples{});
    for (int fold = 0; fold < kFolds; ++fold) {
      base_sse_training_[static_cast<std::size_t>(fold)] = sse(base_, Samples{fold, false});
      base_sse_held_out_[static_cast<std::size_t>(fold)] = sse(base_, Samples{fold, true});
    }
    std::vector<const EffectInfo*> offered;
    for (const EffectInfo& info : effect_catalogue()) {
      if (is_candidate(info.name, base_.powertrain)) offered.push_back(&info);
    }
    for (const EffectInfo* info : offered) {
      stage("effect " + std::string(info->name) + " (" + std::to_string(result.candidates.size() + 1) + " of " +
            std::to_string(offered.size()) + ")");
      result.candidates.push_back(score_candidate(*info));
    }
    std::stable_sort(result.candidates.begin(), result.candidates.end(),
                     [](const CandidateEffect& a, const CandidateEffect& b) { return a.cv_score < b.cv_score; });

    const diagnosis::Verdict verdict = name_the_best(result);
    stage("the model with the effect");
    std::vector<Simulated> after;
    for (const PreparedRoadTrip& p : trips_) after.push_back(simulate(result.model, p));
    result.after_mae_pct = mean_abs_error_pct(after);
    fill_trips(result, before, after);
    result.evidence = diagnosis::evidence_text(result, options_, verdict);
    return result;
  }

 private:
  // One effect's strength on all trips, and its score by K-fold over interleaved minutes of every trip:
  // each fold holds some of every condition (the mountain, the cold starts), the held-out minutes are
  // scored with a strength fitted without them.
  CandidateEffect score_candidate(const EffectInfo& info) const {
    CandidateEffect candidate;
    candidate.effect = std::string(info.name);
    candidate.unit = std::string(info.unit);
    candidate.strength = fit_strength(info, Samples{});
    double held_out = 0.0, base_held_out = 0.0;
    for (int fold = 0; fold < kFolds; ++fold) {
      const double s = fit_strength(info, Samples{fold, false});
      candidate.fold_strengths.push_back(s);
      held_out += sse(with_effect(info, s), Samples{fold, true});
      base_held_out += base_sse(Samples{fold, true});
    }
    candidate.cv_score = base_held_out > 0.0 ? held_out / base_held_out : 1.0;
    candidate.explained_share = 1.0 - candidate.cv_score;
    return candidate;
  }

  // The best candidate is named when it explains enough of a large enough gap and does not end at its
  // range's bound; result.model is the base model with it, or the base model.
  diagnosis::Verdict name_the_best(DiagnosisResult& result) const {
    const CandidateEffect& best = result.candidates.front();
    const EffectInfo* info = find_effect(best.effect);
    const StrengthRange range = strength_range(best.effect);
    diagnosis::Verdict verdict;
    verdict.at_bound = std::abs(best.strength - range.lower) < 1e-3 * (range.upper - range.lower) ||
                       std::abs(best.strength - range.upper) < 1e-3 * (range.upper - range.lower);
    verdict.significant = best.explained_share >= options_.min_explained_share &&
                          result.before_mae_pct >= options_.min_gap_pct && !verdict.at_bound;
    verdict.bags_only =
        std::all_of(trips_.begin(), trips_.end(), [](const PreparedRoadTrip& p) { return !p.bags.empty(); });
    result.model = base_;
    if (verdict.significant) {
      result.effect = best.effect;
      result.strength = best.strength;
      result.unit = best.unit;
      result.model = with_effect(*info, best.strength);
    }
    return verdict;
  }

  // Over operating conditions and in time (diagnosis/locate).
  void locate(DiagnosisResult& result, const std::vector<Simulated>& before) const {
    std::vector<TripDiagnosis> signals(trips_.size());
    for (std::size_t j = 0; j < trips_.size(); ++j) {
      signals[j].speed_kmh = trips_[j].trip->speed_kmh;
      diagnosis::per_sample_inputs(before[j], *trips_[j].trip, rated_power_kw(), electric_, signals[j]);
    }
    result.conditions = diagnosis::locate_in_conditions(trips_, before, signals, electric_);
    result.windows = diagnosis::locate_in_time(trips_, before, options_.window_s);
  }

  // A trip's gap is a percentage of its measured g/km: with no CO2 or no distance measured there is
  // no base to take it of (it would read inf % or nan %), so the trip is refused up front.
  void refuse_zero_base(const PreparedRoadTrip& p) const {
    if (p.measured_g > 0.0 && p.distance_km > 0.0 && std::isfinite(p.measured_g / p.distance_km)) return;
    throw InputError(p.trip->source, "",
                     electric_ ? format("measures %.3g kJ out of the drive battery over %.3g km: a gap in percent of "
                                        "that is not a number; leave the trip out (or check its "
                                        "drive_battery_voltage_v and drive_battery_current_a columns)",
                                        p.measured_g, p.distance_km)
                               : format("measures %.3g g of CO2 over %.3g km: a gap in percent of that is not a "
                                        "number; leave the trip out (or check its fuel or CO2 column)",
                                        p.measured_g, p.distance_km));
  }

  // The measured rate the residual compares: CO2 (g/s), or an electric car's drive battery power at
  // its terminals (kW). Bags are CO2: an electric car's trip needs its battery measured per sample, and
  // so does a hybrid's (its CO2 is compared with its charge change, prepare_per_second).
  std::vector<double> measured_rate(const MeasuredTrip& m) const {
    if (hybrid_) return measured_hybrid_co2_gps(m);
    if (!electric_) return measured_co2_gps(m.trip, base_.fuel_constants);
    if (measured_drive_battery_kw(m.trip).empty() && !m.bags.empty()) {
      throw InputError(m.trip.source, "",
                       "bags measure CO2, and an electric car has none; expected the columns drive_battery_voltage_v "
                       "and drive_battery_current_a");
    }
    return measured_drive_battery_kw(m.trip);
  }

  std::vector<double> measured_hybrid_co2_gps(const MeasuredTrip& m) const {
    if (measured_drive_battery_kw(m.trip).empty()) {
      throw InputError(m.trip.source, "",
                       "a hybrid's fuel is compared with its drive battery's charge change, and this trip does not "
                       "measure it; expected the columns drive_battery_voltage_v and drive_battery_current_a");
    }
    std::vector<double> co2 = measured_co2_gps(m.trip, base_.fuel_constants);
    if (co2.empty()) {
      throw InputError(m.trip.source, "",
                       m.bags.empty() ? "a hybrid's trip needs its fuel per second; expected co2_gps, fuel_gps or "
                                        "fuel_ccps"
                                      : "bags do not say when a hybrid's battery charged or drained; a hybrid's trip "
                                        "needs co2_gps, fuel_gps or fuel_ccps per second");
    }
    return co2;
  }

  double rated_power_kw() const {
    return electric_ ? base_.electric_drive.machine.rated_power_kw : base_.engine.rated_power_kw;
  }

  void stage(const std::string& name) const {
    if (options_.on_stage) options_.on_stage(name);
  }

  Simulated simulate(const VehicleParams& params, const PreparedRoadTrip& p) const {
    SimulationOptions sim = options_.simulation;
    sim.record_history = true;
    // A measured coolant drives the cold penalty: a factor on the cold extra (cold_start) then follows
    // the warm-up the trip had, not the model's, which a winter cold start outlasts (docs/diagnosis.md).
    sim.coolant_from_trip = true;
    VehicleState state = initial_state(params, start_coolant_c(*p.trip, sim));
    Simulated out;
    out.result = simulate_trip(params, state, *p.trip, sim);
    out.signals = simulated_per_sample(*p.trip, out.result);
    if (electric_ || hybrid_) out.battery_kw = diagnosis::simulated_battery_terminal_kw(*p.trip, out.result);
    // An electric car's compared rate is its drive battery's terminal power, in the slot of the CO2's; a
    // hybrid's is its CO2 corrected for the charge change (raw until the trip's slope is known).
    if (electric_) out.signals.co2_gps = out.battery_kw;
    if (hybrid_) out.signals.co2_gps = corrected_for_charge(out.signals.co2_gps, out.battery_kw, p.k_co2_g_per_wh);
    out.smooth = moving_mean(p.trip->time_s, out.signals.co2_gps, options_.smoothing_s);
    return out;
  }

  VehicleParams with_effect(const EffectInfo& info, double strength) const {
    VehicleParams params = base_;
    params.effects.*(info.strength) += strength;
    return params;
  }

  // A trip measured per second: the measured rate after its time shift (found on the raw CO2, which
  // the analyser delays; the battery's current is not), and for a hybrid corrected for the charge change.
  PreparedRoadTrip prepare_per_second(const MeasuredTrip& m, const std::vector<double>& rate) const {
    PreparedRoadTrip p{&m.trip, {}, {}, {}, {}, {}, 0.0, 0.0, 0.0};
    const Simulated sim = simulate(base_, p);
    const TimeShift shift = estimate_time_shift(m.trip.time_s, sim.signals.co2_gps, rate, options_.max_time_shift_s);
    p.co2_time_shift_s = shift.shift_s;
    p.measured_gps = shifted_signal(m.trip.time_s, rate, shift.shift_s);
    std::vector<double> unshifted = rate;  // the total from it: a delay moves grams, it does not add any
    if (hybrid_) {
      p.k_co2_g_per_wh = charge_correction_g_per_wh(p);
      const std::vector<double> battery_kw = measured_drive_battery_kw(m.trip);
      p.measured_battery_wh =
          integrate_trip(m.trip, battery_kw, m.trip.time_s.front(), m.trip.time_s.back()).co2_g / kKjPerWh;
      p.measured_gps = corrected_for_charge(p.measured_gps, battery_kw, p.k_co2_g_per_wh);
      unshifted = corrected_for_charge(unshifted, battery_kw, p.k_co2_g_per_wh);
      refuse_charge_depleting(p, m, rate);
    }
    p.measured_smooth = moving_mean(m.trip.time_s, p.measured_gps, options_.smoothing_s);
    const TripIntegral total = integrate_trip(m.trip, unshifted, m.trip.time_s.front(), m.trip.time_s.back());
    p.measured_g = total.co2_g;
    p.distance_km = total.distance_km;
    return p;
  }

  // SAE J1711 / UN GTR 15's K_CO2 on this trip (charge_balance): the base model driven over it from
  // three start charges, the least-squares line of its CO2 against its battery's energy out. The same
  // slope corrects the measured and every simulated rate: it is the car's, not a candidate's.
  double charge_correction_g_per_wh(const PreparedRoadTrip& p) const {
    std::array<double, 3> x{}, y{};
    for (std::size_t i = 0; i < 3; ++i) {
      const Simulated s = simulate(with_start_charge_side(base_, static_cast<int>(i) - 1), p);
      const Trip& t = *p.trip;
      x[i] = integrate_trip(t, s.battery_kw, t.time_s.front(), t.time_s.back()).co2_g / kKjPerWh;
      y[i] = s.result.co2_g;
    }
    const ChargeLine line = charge_line(x, y);
    if (!(line.x_spread > 1e-6)) {
      throw InputError(p.trip->source, "",
                       "the base model's CO2 does not change with its start charge on this trip, so its charge change "
                       "cannot be corrected (J1711's line has no slope); check the hybrid's battery parameters");
    }
    return line.slope;
  }

  // A plug-in hybrid is diagnosed charge-sustaining (charge_sustaining()): a trip that drew on its
  // battery beyond a tenth of its fuel's energy was charge-depleting, which the line cannot correct.
  void refuse_charge_depleting(const PreparedRoadTrip& p, const MeasuredTrip& m, const std::vector<double>& co2) const {
    if (!base_.hybrid.plug_in) return;
    const double fuel_g = integrate_trip(m.trip, co2, m.trip.time_s.front(), m.trip.time_s.back()).co2_g /
                          base_.fuel_constants.co2_g_per_fuel_g;
    const double fuel_wh = fuel_g * base_.fuel_constants.lower_heating_value_kj_per_kg / 3600.0;
    if (!(p.measured_battery_wh > kChargeDepletingShare * fuel_wh)) return;
    throw InputError(m.trip.source, "",
                     format("draws %.0f Wh from the drive battery against %.0f Wh of fuel: a charge-depleting trip; a "
                            "plug-in hybrid is diagnosed on charge-sustaining trips only",
                            p.measured_battery_wh, fuel_wh));
  }

  PreparedRoadTrip prepare_bags(const MeasuredTrip& m) const {
    PreparedRoadTrip p{&m.trip, m.bags, {}, {}, {}, {}, 0.0, 0.0, 0.0};
    const Trip& trip = m.trip;
    for (const Bag& bag : m.bags) {
      const double km = integrate_trip(trip, {}, bag.start_s, bag.end_s).distance_km;
      p.bag_distance_km.push_back(km);
      p.bag_measured_g.push_back(bag.co2_gkm * km);
      p.measured_g += bag.co2_gkm * km;
      p.distance_km += km;
    }
    // Per sample, the phase's mean measured rate: what the bags say of the trip's course.
    p.measured_gps.assign(trip.size(), kNaN);
    for (std::size_t b = 0; b < m.bags.size(); ++b) {
      for (std::size_t i = 0; i < trip.size(); ++i) {
        if (trip.time_s[i] >= m.bags[b].start_s && trip.time_s[i] < m.bags[b].end_s) {
          p.measured_gps[i] = p.bag_measured_g[b] / (m.bags[b].end_s - m.bags[b].start_s);
        }
      }
    }
    p.measured_smooth = p.measured_gps;
    return p;
  }

  double base_sse(const Samples& samples) const {
    if (samples.fold < 0) return base_sse_all_;
    const auto fold = static_cast<std::size_t>(samples.fold);
    return samples.held_out ? base_sse_held_out_[fold] : base_sse_training_[fold];
  }

  double sse(const VehicleParams& params, const Samples& samples) const {
    double sum = 0.0;
    for (const PreparedRoadTrip& p : trips_) {
      const Simulated s = simulate(params, p);
      if (!p.bags.empty()) {
        // Each phase's mean-rate error, counted once per sample of the phase: the same units and
        // weight as a per-second residual over that phase. A phase is its own unit of a fold.
        for (std::size_t b = 0; b < p.bags.size(); ++b) {
          if (!samples.includes(static_cast<int>(b))) continue;
          const double duration_s = p.bags[b].end_s - p.bags[b].start_s;
          const double rate_error =
              (integrate_trip(*p.trip, s.signals.co2_gps, p.bags[b].start_s, p.bags[b].end_s).co2_g -
               p.bag_measured_g[b]) /
              duration_s;
          sum += duration_s * rate_error * rate_error;
        }
        continue;
      }
      const double t0 = p.trip->time_s.front();
      for (std::size_t i = 0; i < s.smooth.size(); ++i) {
        if (!samples.includes(static_cast<int>((p.trip->time_s[i] - t0) / kFoldMinute_s))) continue;
        const double r = s.smooth[i] - p.measured_smooth[i];
        if (std::isfinite(r)) sum += r * r;
      }
    }
    return sum;
  }

  // A coarse scan of the effect's range (the residual need not have one valley: an electric load
  // beyond the alternator's power drains the battery), then a golden-section search around the best
  // point. No derivative needed. An effect that changes nothing on these trips (altitude on flat
  // roads) gets strength 0.
  double fit_strength(const EffectInfo& info, const Samples& which) const {
    const StrengthRange range = strength_range(info.name);
    constexpr int kScan = 16;
    const double step = (range.upper - range.lower) / kScan;
    const double at_zero = base_sse(which);
    double best_s = 0.0, best_f = at_zero, spread = 0.0;
    for (int k = 0; k <= kScan; ++k) {
      const double s = range.lower + step * k;
      const double f = sse(with_effect(info, s), which);
      spread = std::max(spread, std::abs(f - at_zero));
      if (f < best_f) best_f = f, best_s = s;
    }
    if (spread <= 1e-9 * std::max(1.0, at_zero)) return 0.0;
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = std::max(range.lower, best_s - step), b = std::min(range.upper, best_s + step);
    double c = b - ratio * (b - a), d = a + ratio * (b - a);
    double fc = sse(with_effect(info, c), which), fd = sse(with_effect(info, d), which);
    for (int k = 0; k < kGoldenIterations; ++k) {
      if (fc < fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - ratio * (b - a);
        fc = sse(with_effect(info, c), which);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + ratio * (b - a);
        fd = sse(with_effect(info, d), which);
      }
    }
    const double found = 0.5 * (a + b);
    return sse(with_effect(info, found), which) <= best_f ? found : best_s;
  }

  // Over the bags' phases where the trip is measured by bags, else over the trip. An electric car's
  // energy from its terminal power (kW·s = kJ) over the measured trip's distance, in Wh/km.
  double simulated_gkm(const Simulated& s, const PreparedRoadTrip& p) const {
    if (electric_ || hybrid_) {
      const Trip& t = *p.trip;
      return integrate_trip(t, s.signals.co2_gps, t.time_s.front(), t.time_s.back()).co2_g / p.distance_km /
             (electric_ ? kKjPerWh : 1.0);
    }
    if (p.bags.empty()) return s.result.co2_g / s.result.distance_km;
    double g = 0.0;
    for (const Bag& bag : p.bags) g += integrate_trip(*p.trip, s.signals.co2_gps, bag.start_s, bag.end_s).co2_g;
    return g / p.distance_km;
  }

  double measured_gkm(const PreparedRoadTrip& p) const {
    return p.measured_g / p.distance_km / (electric_ ? kKjPerWh : 1.0);
  }

  double error_pct(const Simulated& s, const PreparedRoadTrip& p) const {
    return 100.0 * (simulated_gkm(s, p) / measured_gkm(p) - 1.0);
  }

  double mean_abs_error_pct(const std::vector<Simulated>& sims) const {
    double sum = 0.0;
    for (std::size_t j = 0; j < sims.size(); ++j) sum += std::abs(error_pct(sims[j], trips_[j]));
    return sum / static_cast<double>(sims.size());
  }

  void fill_trips(DiagnosisResult& result, const std::vector<Simulated>& before,
                  const std::vector<Simulated>& after) const {
    for (std::size_t j = 0; j < trips_.size(); ++j) {
      const PreparedRoadTrip& p = trips_[j];
      const Trip& trip = *p.trip;
      TripDiagnosis t;
      t.file = trip.source;
      t.distance_km = p.distance_km;
      t.measured_gkm = measured_gkm(p);
      t.before_gkm = simulated_gkm(before[j], p);
      t.after_gkm = simulated_gkm(after[j], p);
      t.before_error_pct = error_pct(before[j], p);
      t.after_error_pct = error_pct(after[j], p);
      t.co2_time_shift_s = p.co2_time_shift_s;
      t.k_co2_g_per_wh = p.k_co2_g_per_wh;
      t.measured_battery_wh = p.measured_battery_wh;
      t.time_s = trip.time_s;
      t.speed_kmh = trip.speed_kmh;
      diagnosis::per_sample_inputs(before[j], trip, rated_power_kw(), electric_, t);
      t.measured_gps = p.measured_smooth;
      t.before_gps = before[j].smooth;
      t.after_gps = after[j].smooth;
      result.trips.push_back(std::move(t));
    }
  }

  VehicleParams base_;
  DiagnosisOptions options_;
  bool electric_;  // compares the drive battery's energy, not CO2
  bool hybrid_;    // compares the CO2 corrected for the drive battery's charge change
  std::vector<PreparedRoadTrip> trips_;
  double base_sse_all_ = 0.0;
  std::array<double, kFolds> base_sse_training_{}, base_sse_held_out_{};
};

}  // namespace

StrengthRange strength_range(std::string_view effect) {
  // Wide enough for any plausible cause, narrow enough that the end of the range means "not this".
  if (effect == "payload_mass") return {-600.0, 1200.0};
  if (effect == "rolling_resistance") return {-0.8, 2.0};
  if (effect == "aero_drag") return {-0.8, 2.0};
  if (effect == "auxiliary_load_ambient") return {-0.1, 0.5};
  if (effect == "auxiliary_load_constant") return {-0.5, 5.0};
  if (effect == "altitude_engine") return {-0.2, 0.5};
  if (effect == "cold_start") return {-0.9, 6.0};
  // The engine type's shape at -0.9 to 19 times, on top of the model's own extra (high_load_fuel_multiplier).
  if (effect == "high_load") return {-0.9, 19.0};
  // The cold's effects on the cells from a tenth to 5 times (the derated limits reach zero before);
  // the cabin's heating from a tenth (a heat pump where a heater was assumed) to 5 times.
  if (effect == "battery_cold") return {-0.9, 4.0};
  if (effect == "cabin_heating") return {-0.9, 4.0};
  throw std::invalid_argument("unknown effect '" + std::string(effect) + "'; expected one of " + effect_names());
}

std::string driving_signal(std::string_view effect, bool electric) {
  if (effect == "payload_mass") return "accel_mps2";
  if (effect == "rolling_resistance" || effect == "aero_drag") return "speed_kmh";
  if (effect == "auxiliary_load_ambient" || effect == "cabin_heating") return "ambient_c";
  if (effect == "altitude_engine") return "altitude_m";
  if (effect == "cold_start") return "coolant_c";
  if (effect == "battery_cold") return "battery_c";
  return electric ? "motor_load" : "engine_load";
}

bool is_candidate(std::string_view effect, Powertrain powertrain) {
  const EffectInfo* info = find_effect(effect);
  if (info == nullptr) return false;
  // A hybrid is offered no high_load, battery_cold or cabin_heating: its step has none of them
  // (docs/diagnosis.md, Hybrids); the scopes are in effects.cpp.
  return effect_acts_on(*info, powertrain);  // effects.hpp, EffectScope
}

DiagnosisResult diagnose(const VehicleParams& base, std::span<const MeasuredTrip> road_trips,
                         const DiagnosisOptions& options) {
  if (road_trips.empty()) throw std::invalid_argument("no road trips to diagnose");
  return Diagnoser(base, road_trips, options).run();
}

}  // namespace lab2road
