#include "calibration.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>

#include "calibration/context.hpp"
#include "calibration/residuals.hpp"
#include "generic_calibration.hpp"
#include "io/text_format.hpp"
#include "signal_quality.hpp"
#include "units.hpp"

namespace lab2road {

using namespace calibration;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// OBD against dyno or PEMS: delays of a few seconds are common; more is a different problem.
constexpr double kGearMinSpeed_mps = 5.0 / 3.6;
constexpr double kGearClusterTolerance = 0.04;  // a sample belongs to a gear within ±4 % of its ratio
constexpr double kGearMinSeparation = 0.12;     // neighbouring gear ratios differ by more than 12 % (9-speeds: ~15 %)
constexpr double kGearMinShare = 0.02;          // a gear holds at least 2 % of the moving samples
constexpr std::size_t kGearMinSamples = 15;
constexpr double kShiftMaxGap_s = 3.0;  // unknown gear between two known ones: a shift
constexpr double kStandstillMin_s = 5.0;
constexpr double kEngineOff_rpm = 100.0;
constexpr double kWarmIdleCoolant_c = 70.0;  // idle is read on a warm engine (cold idle is raised)
constexpr std::size_t kMinIdleSamples = 20;
constexpr double kSystemVoltage_v = 14.0;  // the regulated on-board voltage with the alternator running
constexpr double kMinWarmUp_c = 15.0;      // a coolant rise that shows the engine's heat capacity
constexpr std::size_t kMinFuelSamples = 60;
// Physical bounds of the Willans line's efficiency a and friction l (bar), and the cold exponent.
constexpr double kWillansLower[2] = {0.25, -6.0}, kWillansUpper[2] = {0.7, -0.8};
constexpr double kColdExponentBounds[2] = {0.5, 12.0};
constexpr double kColdScaleBounds[2] = {0.05, 20.0};
constexpr double kColdShapeExponents[] = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
constexpr double kColdShapeStretch_s = 30.0;  // the warm-up's course is compared over stretches this long
constexpr double kColdShapeMinGain = 0.01;
// Analyser + transport time constants (s) tried when a delay is told from a lag: none to a slow bench.
constexpr double kAnalyserLagsTried_s[] = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0};
constexpr double kSmoothingWindow_s = 5.0;  // the trace smoothing is told on CO2 over windows this long
// The converter's stall speed tried, as factors on the generic; a factor must lower the engine-speed
// error at launch by this share to replace the generic.
constexpr double kConverterStallFactors[] = {0.5, 0.6, 0.7, 0.85, 1.15, 1.3};
constexpr double kConverterMinGain = 0.01;
// The warm engine: coolant within this of the Willans line's target (the warm-up's long tail above
// 70 °C belongs to the cold penalty); its part and the warm-up's are each met in CO2, in this many turns.
constexpr double kWarmWithin_c = 5.0;
constexpr int kSplitTotalRounds = 4;

double rpm_per_mps_per_ratio(const VehicleParams& params) {
  return params.drivetrain.final_drive_ratio * kRpmPerRadps / params.dynamic_radius_m;
}

bool has(const std::vector<double>& signal) { return !signal.empty(); }

}  // namespace

void apply_calibration(const CalibratedValues& values, VehicleParams& params) {
  if (values.willans) params.willans = *values.willans;
  if (values.idle_speed_rpm) params.engine.idle_speed_rpm = *values.idle_speed_rpm;
  if (values.gears && !values.gears->ratios.empty()) {
    GearboxParams& gearbox = params.gearbox;
    const GearStrategy& gears = *values.gears;
    gearbox.gear_count = static_cast<int>(std::min<std::size_t>(gears.ratios.size(), kMaxGears));
    for (int g = 0; g < gearbox.gear_count; ++g) {
      const auto i = static_cast<std::size_t>(g);
      gearbox.ratios[i] = gears.ratios[i];
      gearbox.upshift_speed_mps[i] = i < gears.upshift_speed_mps.size() ? gears.upshift_speed_mps[i] : 1e9;
      gearbox.downshift_speed_mps[i] = i < gears.downshift_speed_mps.size() ? gears.downshift_speed_mps[i] : 0.0;
    }
    if (gears.manual_min_drive_share) {
      gearbox.shift_by_speed_table = false;
      gearbox.manual_min_drive_share = *gears.manual_min_drive_share;
    } else {
      gearbox.shift_by_speed_table = true;
      gearbox.shift_load_gain = gears.shift_load_gain;
    }
  }
  if (values.thermal) params.thermal = *values.thermal;
  if (values.electric_load_w) params.electrics.electric_load_w = *values.electric_load_w;
  if (values.fuel_cut_delay_s) params.engine.fuel_cut_delay_s = *values.fuel_cut_delay_s;
  if (values.trace_acceleration_smoothing) params.trace_acceleration_smoothing = *values.trace_acceleration_smoothing;
  if (values.converter_stall_speed_rpm) params.drivetrain.converter_stall_speed_rpm = *values.converter_stall_speed_rpm;
  if (values.converter_standstill_torque_nm)
    params.drivetrain.converter_standstill_torque_nm = *values.converter_standstill_torque_nm;
  if (values.start_stop) {
    params.electrics.start_stop = values.start_stop->enabled;
    if (values.start_stop->enabled) {
      params.electrics.start_stop_activation_s = values.start_stop->activation_s;
      params.electrics.start_stop_min_coolant_c = values.start_stop->min_coolant_c;
    }
  }
}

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
    // Histogram of log ratios (bins of 1 %), smoothed; its peaks are the gears.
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
      if (centres.size() == static_cast<std::size_t>(kMaxGears)) break;
    }
    // Refine each centre to the median of its samples.
    for (double& centre : centres) {
      std::vector<double> members;
      for (const double lr : log_ratio) {
        if (std::isfinite(lr) && std::abs(lr - centre) < kGearClusterTolerance) members.push_back(lr);
      }
      centre = median(members);
    }
  }
  std::sort(centres.rbegin(), centres.rend());  // 1st gear has the highest ratio
  if (known_ratios.empty() && !centres.empty()) {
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
  for (const double c : centres) result.ratios.push_back(std::exp(c));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(log_ratio[i])) continue;
    for (std::size_t g = 0; g < centres.size(); ++g) {
      if (std::abs(log_ratio[i] - centres[g]) < kGearClusterTolerance) result.gear[i] = static_cast<int>(g) + 1;
    }
  }
  return result;
}

namespace {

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

class Calibrator {
 public:
  Calibrator(const VehicleParams& generic, std::span<const MeasuredTrip> trips, const CalibrationOptions& options)
      : generic_(generic), params_(generic), options_(options) {
    stage("signals and time shifts");
    for (const MeasuredTrip& m : trips) prepared_.push_back(prepare(m));
  }

  CalibrationResult run() {
    stage("idle speed and gears");
    fit_idle_speed();
    fit_gears();
    fit_converter_stall();
    stage("electrics and start-stop");
    fit_electrics();
    fit_start_stop();
    // Coolant and fuel depend on each other: the warm-up follows the fuel burnt, the cold-start fuel
    // the coolant. Fitted twice, in turn; the second round's records replace the first's.
    for (int round = 0; round < 2; ++round) {
      const std::size_t fitted = result_.fitted.size(), not_fitted = result_.not_fitted.size();
      stage(round == 0 ? "thermal model and Willans line, round 1 of 2"
                       : "thermal model and Willans line, round 2 of 2");
      fit_thermal();
      fit_willans();
      if (round == 0) {
        result_.fitted.resize(fitted);
        result_.not_fitted.resize(not_fitted);
      }
    }
    stage("trace smoothing, converter drag and fuel cut-off delay");
    fit_trace_smoothing();
    fit_converter_drag();
    fit_fuel_cut_delay();
    if (result_.fitted.empty() || only_time_shifts()) {
      std::string reasons;
      for (const NotFitted& nf : result_.not_fitted) reasons += "\n  " + nf.component + ": " + nf.reason;
      throw CalibrationRefused("nothing could be fitted from the data:" + reasons);
    }
    stage("fit quality");
    compute_quality();
    result_.params = params_;
    return std::move(result_);
  }

 private:
  void stage(std::string_view name) const {
    if (options_.on_stage) options_.on_stage(name);
  }

  bool only_time_shifts() const {
    return std::all_of(result_.fitted.begin(), result_.fitted.end(),
                       [](const FitRecord& r) { return r.component == "time_shift"; });
  }

  // One reason per component: the first, most specific one (a frozen sensor before "no usable signal").
  void refuse(const std::string& component, const std::string& reason) {
    const bool known = std::any_of(result_.not_fitted.begin(), result_.not_fitted.end(),
                                   [&](const NotFitted& n) { return n.component == component; });
    if (!known) result_.not_fitted.push_back({component, reason});
  }

  bool usable(const Trip& trip, const char* name, const std::vector<double>& values, const char* component) {
    if (values.empty()) return false;
    const SignalLimits limits = default_signal_limits(name);
    const SignalQuality quality = assess_signal(trip, name, values, limits);
    if (const auto reason = unusable_reason(quality, limits)) {
      refuse(component, trip_name(trip) + ": " + *reason);
      return false;
    }
    return true;
  }

  PreparedTrip prepare(const MeasuredTrip& measured) {
    PreparedTrip p{&measured, measured.trip, {}, false, false, false, false};
    Trip& trip = p.trip;
    if (const auto reason = too_short_reason(trip, options_.min_trip_duration_s, options_.min_trip_distance_km)) {
      throw CalibrationRefused(trip.source + ": " + *reason);
    }
    p.engine_speed_usable = usable(trip, "engine_speed_rpm", trip.engine_speed_rpm, "gears");
    p.gear_usable = usable(trip, "gear", trip.gear, "gears");
    p.coolant_usable = usable(trip, "coolant_temp_c", trip.coolant_temp_c, "thermal");
    p.currents_usable = has(trip.alternator_current_a) || has(trip.battery_current_a);
    if (has(trip.alternator_current_a)) {
      p.currents_usable &= usable(trip, "alternator_current_a", trip.alternator_current_a, "electrics");
    }
    if (has(trip.battery_current_a)) {
      p.currents_usable &= usable(trip, "battery_current_a", trip.battery_current_a, "electrics");
    }
    const std::string co2_column = measured_co2_source(trip);
    std::vector<double> co2 = measured_co2_gps(trip, generic_.fuel_constants);
    if (!co2.empty() && std::none_of(co2.begin(), co2.end(), [](double v) { return v > 0.0; })) {
      // A car that moves burns fuel: a rate never above zero is a broken or unconnected signal, and a
      // model fitted around it would say so nowhere.
      throw CalibrationRefused(trip.source + ": column '" + co2_column +
                               "' is never above 0; expected a measured fuel or CO2 rate (or leave the column out)");
    }
    if (!co2.empty()) p.co2_usable = usable(trip, co2_column.c_str(), co2, "willans");

    // Time shifts against the generic model's simulation of the same speed trace.
    if (p.engine_speed_usable || p.co2_usable) {
      const TripResult sim = simulate(generic_, trip, options_.simulation, true);
      const SimulatedSignals simulated = simulated_per_sample(trip, sim);
      if (p.engine_speed_usable) {
        // Against the generic model's engine speed: its gears may differ, its rises and falls with the
        // speed trace line up all the same.
        shift_signal(trip, trip.engine_speed_rpm, simulated.engine_speed_rpm, "engine_speed_rpm");
      }
      if (p.co2_usable) co2 = shift_signal(trip, co2, simulated.co2_gps, co2_column);
    }
    if (p.co2_usable) p.co2_gps = std::move(co2);
    return p;
  }

  std::vector<double>& shift_signal(const Trip& trip, std::vector<double>& values, const std::vector<double>& reference,
                                    const std::string& name) {
    const TimeShift shift = estimate_time_shift(trip.time_s, reference, values, options_.max_time_shift_s);
    result_.time_shifts.push_back({trip_name(trip), name, shift.shift_s, shift.correlation});
    if (shift.shift_s != 0.0) {
      values = shifted_signal(trip.time_s, values, shift.shift_s);
      result_.fitted.push_back({"time_shift", name, name + " of " + trip_name(trip),
                                format("%+.0f s (correlation %.2f)", shift.shift_s, shift.correlation)});
    }
    return values;
  }

  void fit_idle_speed() {
    std::vector<double> idle;
    std::size_t trips = 0;
    for (const PreparedTrip& p : prepared_) {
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
      refuse("idle_speed", "no usable engine_speed_rpm signal");
      return;
    }
    if (idle.size() < kMinIdleSamples) {
      refuse("idle_speed", format("only %zu samples at standstill with the engine running%s; expected at least %zu",
                                  idle.size(), " and warm (coolant >= 70 °C)", kMinIdleSamples));
      return;
    }
    const double rpm = median(idle);
    result_.values.idle_speed_rpm = rpm;
    params_.engine.idle_speed_rpm = rpm;
    result_.fitted.push_back({"idle_speed", "engine.idle_speed_rpm",
                              format("engine_speed_rpm at standstill, warm (%zu samples)", idle.size()),
                              format("%.0f rpm (generic %.0f)", rpm, generic_.engine.idle_speed_rpm)});
  }

  void fit_gears() {
    if (params_.gearbox.type == TransmissionType::cvt) {
      refuse("gears", "a CVT has no gears to identify");
      return;
    }
    const double k = rpm_per_mps_per_ratio(params_);
    std::vector<double> known;
    if (options_.trust_spec_ratios) {
      known.assign(params_.gearbox.ratios.begin(), params_.gearbox.ratios.begin() + params_.gearbox.gear_count);
    }
    // Ratios from all trips together, then each trip's gear sequence.
    Trip all;
    for (const PreparedTrip& p : prepared_) {
      if (!p.engine_speed_usable) continue;
      const double offset = all.time_s.empty() ? 0.0 : all.time_s.back() + 1000.0;
      for (std::size_t i = 0; i < p.trip.size(); ++i) {
        all.time_s.push_back(p.trip.time_s[i] + offset);
        all.speed_kmh.push_back(p.trip.speed_kmh[i]);
        all.engine_speed_rpm.push_back(p.trip.engine_speed_rpm[i]);
      }
    }
    const bool measured_gear =
        std::any_of(prepared_.begin(), prepared_.end(), [](const PreparedTrip& p) { return p.gear_usable; });
    if (all.time_s.empty() && !measured_gear) {
      refuse("gears", "no usable engine_speed_rpm or gear signal");
      return;
    }
    // A measured gear is the gear: its ratio is the median engine speed per speed in it (where engine
    // speed is measured too), else the spec's or generic ratio.
    GearIdentification found;
    if (measured_gear) {
      int top = 0;
      for (const PreparedTrip& p : prepared_) {
        if (!p.gear_usable) continue;
        for (const double g : p.trip.gear) {
          if (std::isfinite(g)) top = std::max(top, static_cast<int>(std::lround(g)));
        }
      }
      if (top > kMaxGears || (!any_engine_speed() && top > params_.gearbox.gear_count)) {
        refuse("gears", format("the gear signal reaches gear %d; the model has %d gears and no engine speed to tell "
                               "the ratios of the others",
                               top, params_.gearbox.gear_count));
        return;
      }
      for (int g = 1; g <= top; ++g) {
        std::vector<double> log_ratios;
        for (const PreparedTrip& p : prepared_) {
          if (!p.gear_usable || !p.engine_speed_usable) continue;
          for (std::size_t i = 0; i < p.trip.size(); ++i) {
            const double v_mps = kmh_to_mps(p.trip.speed_kmh[i]), rpm = p.trip.engine_speed_rpm[i];
            if (std::lround(p.trip.gear[i]) != g || v_mps < kGearMinSpeed_mps ||
                !(rpm > 1.05 * params_.engine.idle_speed_rpm))
              continue;
            log_ratios.push_back(std::log(rpm / (v_mps * k)));
          }
        }
        found.ratios.push_back(log_ratios.size() >= kGearMinSamples
                                   ? std::exp(median(log_ratios))
                                   : params_.gearbox.ratios[static_cast<std::size_t>(g - 1)]);
      }
    } else {
      found = identify_gears(all, k, params_.engine.idle_speed_rpm, known);
    }
    if (found.ratios.size() < 2) {
      refuse("gears", format("the ratio of engine speed to vehicle speed shows %zu gear(s); expected at least 2",
                             found.ratios.size()));
      return;
    }
    GearIdentification completed = found;
    std::size_t extrapolated = 0;
    // The spec says how many gears there are; gears the trips never show (1st on a motorway trip)
    // continue the lowest steps geometrically, as the generic ratios do, and the record says so.
    while (options_.spec_gear_count > 0 &&
           completed.ratios.size() < static_cast<std::size_t>(options_.spec_gear_count) &&
           completed.ratios.size() >= 2) {
      const double step = completed.ratios[0] / completed.ratios[1];
      completed.ratios.insert(completed.ratios.begin(), completed.ratios[0] * step);
      ++extrapolated;
    }
    const std::size_t gears = completed.ratios.size();
    ShiftObservations obs;
    std::size_t identified = 0;
    for (const PreparedTrip& p : prepared_) {
      if (!p.engine_speed_usable && !p.gear_usable) continue;
      GearIdentification seq;
      if (p.gear_usable) {
        for (const double g : p.trip.gear) seq.gear.push_back(std::isfinite(g) ? static_cast<int>(std::lround(g)) : 0);
      } else {
        seq = identify_gears(p.trip, k, params_.engine.idle_speed_rpm, completed.ratios);
      }
      for (const int g : seq.gear) identified += g > 0;
      collect_shifts(p.trip, seq.gear, gears, obs);
    }
    // Generic shift speeds for these ratios, for shifts the trips never made.
    GearboxParams generic_box = params_.gearbox;
    generic_box.gear_count = static_cast<int>(gears);
    for (std::size_t g = 0; g < gears; ++g) generic_box.ratios[g] = completed.ratios[g];
    const EngineParams& engine = params_.engine;
    set_generic_shift_speeds(generic_box, k,
                             engine.idle_speed_rpm + 0.15 * (engine.rated_speed_rpm - engine.idle_speed_rpm),
                             engine.idle_speed_rpm * 1.1);
    GearStrategy strategy;
    strategy.ratios = completed.ratios;
    strategy.upshift_speed_mps.assign(gears, 1e9);
    strategy.downshift_speed_mps.assign(gears, 0.0);
    std::vector<double> up_scale, down_scale;
    std::size_t shifts = 0;
    for (std::size_t g = 0; g < gears; ++g) {
      shifts += obs.up[g].size() + obs.down[g].size();
      if (g + 1 < gears && obs.up[g].size() >= 2) {
        strategy.upshift_speed_mps[g] = median(obs.up[g]);
        up_scale.push_back(strategy.upshift_speed_mps[g] / generic_box.upshift_speed_mps[g]);
      }
      if (g > 0 && obs.down[g].size() >= 2) {
        strategy.downshift_speed_mps[g] = median(obs.down[g]);
        down_scale.push_back(strategy.downshift_speed_mps[g] / generic_box.downshift_speed_mps[g]);
      }
    }
    const double up_fill = up_scale.empty() ? 1.0 : median(up_scale);
    const double down_fill = down_scale.empty() ? 1.0 : median(down_scale);
    std::size_t filled = 0;
    for (std::size_t g = 0; g < gears; ++g) {
      if (g + 1 < gears && obs.up[g].size() < 2) {
        strategy.upshift_speed_mps[g] = generic_box.upshift_speed_mps[g] * up_fill;
        ++filled;
      }
      if (g > 0 && obs.down[g].size() < 2) {
        strategy.downshift_speed_mps[g] = generic_box.downshift_speed_mps[g] * down_fill;
        ++filled;
      }
    }
    // A usable strategy: upshift speeds rise with the gear, and each downshift lies below the upshift
    // into that gear (hysteresis), else the gearbox would hunt.
    for (std::size_t g = 1; g + 1 < gears; ++g) {
      strategy.upshift_speed_mps[g] = std::max(strategy.upshift_speed_mps[g], 1.05 * strategy.upshift_speed_mps[g - 1]);
    }
    for (std::size_t g = 1; g < gears; ++g) {
      strategy.downshift_speed_mps[g] =
          std::min(strategy.downshift_speed_mps[g], 0.9 * strategy.upshift_speed_mps[g - 1]);
    }
    // The observed shift speeds hold the load the car was driven with (no load gain). A rule may
    // still reproduce the engine speed better, above all in steady driving, where nobody shifts:
    // try the gearbox's rule with a fitted parameter and keep the better.
    // The rule has one parameter, the table two per gear: the rule is kept unless the table is
    // clearly better (by more than 10 %), as it carries over better to driving the trip did not show.
    const double table_mae = engine_speed_mae(strategy);
    GearStrategy best_rule = strategy;
    double rule_mae = 1e18;
    std::string rule_how;
    // Without engine speed (a gear signal alone) there is nothing to compare the rule with: the table.
    for (int step = 0; step <= 45 && any_engine_speed(); ++step) {
      const double share = 0.02 + 0.01 * step;  // of the range from idle to rated speed
      GearStrategy candidate = strategy;
      if (params_.gearbox.type == TransmissionType::manual) {
        candidate.manual_min_drive_share = share;
      } else {
        GearboxParams box = params_.gearbox;
        set_generic_shift_speeds(box, k,
                                 engine.idle_speed_rpm + share * (engine.rated_speed_rpm - engine.idle_speed_rpm),
                                 engine.idle_speed_rpm * 1.1);
        candidate.upshift_speed_mps.assign(box.upshift_speed_mps.begin(), box.upshift_speed_mps.begin() + long(gears));
        candidate.downshift_speed_mps.assign(box.downshift_speed_mps.begin(),
                                             box.downshift_speed_mps.begin() + long(gears));
        candidate.shift_load_gain = generic_.gearbox.shift_load_gain;
      }
      const double mae = engine_speed_mae(candidate);
      if (mae < rule_mae - 1e-9) {
        rule_mae = mae;
        best_rule = candidate;
        rule_how =
            params_.gearbox.type == TransmissionType::manual
                ? format("the manual rule with the minimum drive speed at idle + %.2f of the range to rated", share)
                : format("upshift at idle + %.2f of the range to rated speed, with the load gain", share);
      }
    }
    const bool rule = rule_mae <= 1.1 * table_mae;
    const GearStrategy& best = rule ? best_rule : strategy;
    const double best_mae = rule ? rule_mae : table_mae;
    const std::string how =
        rule ? rule_how
             : format("speed table from the observed shifts (%zu shift speeds from the generic rule, never observed)",
                      filled);
    std::string ratios;
    for (const double r : best.ratios) ratios += format("%s%.3f", ratios.empty() ? "" : ", ", r);
    result_.values.gears = best;
    CalibratedValues only_gears;
    only_gears.gears = best;
    apply_calibration(only_gears, params_);
    result_.fitted.push_back(
        {"gears", "gearbox ratios and shift strategy",
         format("%s (%zu samples in gear, %zu shifts)",
                measured_gear ? "the measured gear" : "engine_speed_rpm / speed", identified, shifts),
         format("%zu gears: %s%s; %s%s", best.ratios.size(), ratios.c_str(),
                extrapolated > 0 ? format(" (the lowest %zu not in the data: extrapolated to the "
                                          "spec's gear count)",
                                          extrapolated)
                                       .c_str()
                                 : "",
                how.c_str(),
                any_engine_speed() ? format(": engine speed MAE %.0f rpm moving (speed table %.0f, rule %.0f)",
                                            best_mae, table_mae, rule_mae)
                                         .c_str()
                                   : " (no engine speed: ratios from the spec or generic)")});
  }

  bool any_engine_speed() const {
    return std::any_of(prepared_.begin(), prepared_.end(), [](const PreparedTrip& p) { return p.engine_speed_usable; });
  }

  // Engine-speed MAE over the calibration trips with a gear strategy in place of the current one.
  double engine_speed_mae(const GearStrategy& strategy) const {
    VehicleParams params = params_;
    CalibratedValues only_gears;
    only_gears.gears = strategy;
    apply_calibration(only_gears, params);
    double sum = 0.0;
    std::size_t n = 0;
    for (const PreparedTrip& p : prepared_) {
      if (!p.engine_speed_usable) continue;
      const SimulatedSignals s = simulated_per_sample(p.trip, simulate(params, p.trip, options_.simulation, true));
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

  // A torque converter's slip below lock-up, from the engine speed while the car accelerates there: the
  // stall speed (docs/model.md) of the generic converter scaled, whichever factor reproduces the measured
  // engine speed best, kept at the generic unless 1 % better. CO2MPAS, too, identifies its converter on
  // the engine speed.
  void fit_converter_stall() {
    if (!params_.drivetrain.torque_converter) return;  // a clutch: nothing to fit
    if (!any_engine_speed()) {
      refuse("converter", "no usable engine_speed_rpm signal: the converter's slip needs the engine speed");
      return;
    }
    const double generic_rpm = params_.drivetrain.converter_stall_speed_rpm;
    std::size_t samples = 0;
    const auto launch_rpm_mae = [&] {
      double sum = 0.0;
      samples = 0;
      for (const PreparedTrip& p : prepared_) {
        if (!p.engine_speed_usable) continue;
        const Trip& t = p.trip;
        const SimulatedSignals s = simulated_per_sample(t, simulate(params_, t, options_.simulation, true));
        for (std::size_t i = 0; i + 1 < t.size(); ++i) {
          const bool open_and_pulling = t.speed_kmh[i] > 0.0 &&
                                        kmh_to_mps(t.speed_kmh[i]) < params_.drivetrain.converter_lockup_speed_mps &&
                                        t.speed_kmh[i + 1] > t.speed_kmh[i];
          if (!open_and_pulling || !std::isfinite(t.engine_speed_rpm[i]) || !std::isfinite(s.engine_speed_rpm[i]))
            continue;
          sum += std::abs(s.engine_speed_rpm[i] - t.engine_speed_rpm[i]);
          ++samples;
        }
      }
      return samples > 0 ? sum / static_cast<double>(samples) : 0.0;
    };
    const double generic_mae = launch_rpm_mae();
    if (samples < kMinFuelSamples) {
      refuse("converter", format("%zu samples accelerating below the converter's lock-up with the engine speed "
                                 "measured; expected at least %zu",
                                 samples, kMinFuelSamples));
      return;
    }
    double best_rpm = generic_rpm, best_mae = generic_mae;
    for (const double factor : kConverterStallFactors) {
      params_.drivetrain.converter_stall_speed_rpm = factor * generic_rpm;
      const double mae = launch_rpm_mae();
      if (mae < best_mae) {
        best_mae = mae;
        best_rpm = factor * generic_rpm;
      }
    }
    if (best_mae > (1.0 - kConverterMinGain) * generic_mae) best_rpm = generic_rpm, best_mae = generic_mae;
    params_.drivetrain.converter_stall_speed_rpm = best_rpm;
    result_.values.converter_stall_speed_rpm = best_rpm;
    result_.fitted.push_back({"converter", "drivetrain.converter_stall_speed_rpm",
                              format("engine_speed_rpm accelerating below lock-up (%zu samples)", samples),
                              format("%.0f rpm (generic %.0f); engine speed MAE there %.0f rpm, %.0f at the generic",
                                     best_rpm, generic_rpm, best_mae, generic_mae)});
  }

  void fit_electrics() {
    std::vector<double> load_a;
    std::string used;
    for (const PreparedTrip& p : prepared_) {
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
      refuse("electrics", "no alternator_current_a or battery_current_a measured");
      return;
    }
    const double mean_a = std::accumulate(load_a.begin(), load_a.end(), 0.0) / static_cast<double>(load_a.size());
    const double load_w = mean_a * kSystemVoltage_v;
    if (load_w <= 0.0 || load_w > 5000.0) {
      refuse("electrics", format("the currents give a consumer load of %.0f W; expected 0 to 5000 W (charging "
                                 "negative, as the trip format says: is a sign flipped?)",
                                 load_w));
      return;
    }
    result_.values.electric_load_w = load_w;
    params_.electrics.electric_load_w = load_w;
    result_.fitted.push_back(
        {"electrics", "electrics.electric_load_w", used + format(" (%zu samples)", load_a.size()),
         format("%.0f W at %.0f V (generic %.0f W)", load_w, kSystemVoltage_v, generic_.electrics.electric_load_w)});
  }

  void fit_start_stop() {
    std::size_t standstills = 0, engine_off = 0;
    double first_off_s = 1e18, min_coolant_c = 1e18;
    // Standstills with the engine running: they bound the activation time and coolant from below.
    std::vector<std::pair<double, double>> running;  // (time since start, coolant)
    bool any = false;
    for (const PreparedTrip& p : prepared_) {
      if (!p.engine_speed_usable) continue;
      any = true;
      const Trip& t = p.trip;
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
          ++standstills;
          if (off) {
            ++engine_off;
            first_off_s = std::min(first_off_s, off_time);
            if (std::isfinite(off_coolant)) min_coolant_c = std::min(min_coolant_c, off_coolant);
          } else {
            running.push_back({t.time_s[i] - t.time_s.front(), has(t.coolant_temp_c) ? t.coolant_temp_c[i] : kNaN});
          }
        }
        i = j;
      }
    }
    if (!any) {
      refuse("start_stop", "no usable engine_speed_rpm signal");
      return;
    }
    StartStopFit fit;
    std::string bounds;
    if (engine_off > 0) {
      fit.enabled = true;
      // The first stop's time and coolant are upper bounds of the thresholds; they are the thresholds
      // only when the engine ran at an earlier standstill (a cooler one) that they explain. Otherwise
      // the generic value stands where it is lower.
      // A running standstill below the coolant bound is explained by the coolant, not by the time.
      const auto explained_by_coolant = [&](const std::pair<double, double>& r) {
        return min_coolant_c < 1e17 && std::isfinite(r.second) && r.second < min_coolant_c;
      };
      const bool coolant_seen = std::any_of(running.begin(), running.end(), explained_by_coolant);
      const bool time_seen = std::any_of(running.begin(), running.end(), [&](const auto& r) {
        return r.first < first_off_s && !explained_by_coolant(r);
      });
      const ElectricsParams& g = generic_.electrics;
      fit.activation_s = time_seen ? first_off_s : std::min(first_off_s, g.start_stop_activation_s);
      fit.min_coolant_c = coolant_seen ? min_coolant_c : std::min(min_coolant_c, g.start_stop_min_coolant_c);
      if (!time_seen) bounds += "; activation time only bounded by the first stop (generic where lower)";
      if (!coolant_seen) bounds += "; coolant threshold only bounded (generic where lower)";
    } else if (standstills < 3) {
      refuse("start_stop", format("%zu standstills of %.0f s or more with the engine running; expected at least 3 to "
                                  "tell whether the engine stops",
                                  standstills, kStandstillMin_s));
      return;
    }
    result_.values.start_stop = fit;
    CalibratedValues only_start_stop;
    only_start_stop.start_stop = fit;
    apply_calibration(only_start_stop, params_);
    result_.fitted.push_back({"start_stop", "electrics.start_stop, start_stop_activation_s, start_stop_min_coolant_c",
                              format("engine_speed_rpm below %.0f rpm at standstill (%zu of %zu standstills)",
                                     kEngineOff_rpm, engine_off, standstills),
                              fit.enabled ? format("on: from %.0f s after start, coolant from %.1f °C%s",
                                                   fit.activation_s, fit.min_coolant_c, bounds.c_str())
                                          : std::string("off: the engine never stopped")});
  }

  void fit_thermal() {
    std::size_t residuals = 0;
    double rise_c = 0.0;
    std::vector<double> warm;
    for (const PreparedTrip& p : prepared_) {
      if (!p.coolant_usable) continue;
      const auto& c = p.trip.coolant_temp_c;
      double lo = 1e9, hi = -1e9;
      for (const double v : c) {
        if (!std::isfinite(v)) continue;
        ++residuals;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      rise_c = std::max(rise_c, hi - lo);
      for (const double v : c) {
        if (std::isfinite(v) && hi >= kWarmIdleCoolant_c && v >= hi - 5.0) warm.push_back(v);
      }
    }
    if (residuals == 0) {
      refuse("thermal", "no usable coolant_temp_c trace (a start temperature alone is not a trace)");
      return;
    }
    ThermalParams thermal = params_.thermal;
    std::string what;
    if (warm.size() >= 60) {
      thermal.thermostat_c = median(warm);
      what = format("thermostat %.1f °C from %zu warm samples", thermal.thermostat_c, warm.size());
    }
    params_.thermal = thermal;
    params_.willans.target_coolant_c = thermal.thermostat_c;
    if (rise_c < kMinWarmUp_c) {
      if (what.empty()) {
        refuse("thermal",
               format("the coolant varies by %.1f °C and never reaches a warm plateau; expected a warm-up of "
                      "at least %.0f °C or a warm engine",
                      rise_c, kMinWarmUp_c));
        return;
      }
      refuse("thermal.warm_up", format("the coolant rises by only %.1f °C: the heat capacity needs a warm-up "
                                       "of at least %.0f °C",
                                       rise_c, kMinWarmUp_c));
    } else {
      // Coolant alone shows the warm-up rate, heat share / heat capacity, not the two apart: the share
      // stays generic and the capacity carries the rate; the block loss shapes the curve.
      double x[2] = {1.0, thermal.block_loss_w_per_k};
      ceres::Problem problem;
      std::vector<const Trip*> coolant_trips;
      for (const PreparedTrip& p : prepared_) {
        if (p.coolant_usable) coolant_trips.push_back(&p.trip);
      }
      problem.AddResidualBlock(CoolantResidual::Create(params_, generic_.thermal.heat_capacity_j_per_k,
                                                       std::move(coolant_trips), options_.simulation),
                               new ceres::HuberLoss(2.0), x);
      const double lower[2] = {0.2, 0.0}, upper[2] = {5.0, 80.0};
      for (int i = 0; i < 2; ++i) {
        problem.SetParameterLowerBound(x, i, lower[i]);
        problem.SetParameterUpperBound(x, i, upper[i]);
      }
      solve(problem, 50);
      thermal.heat_capacity_j_per_k = generic_.thermal.heat_capacity_j_per_k * x[0];
      thermal.block_loss_w_per_k = x[1];
      what += format("%sheat capacity %.0f kJ/K (%.2f × generic, at heat share %.2f), block loss %.1f W/K",
                     what.empty() ? "" : "; ", thermal.heat_capacity_j_per_k / 1000.0, x[0],
                     thermal.heat_to_coolant_share, x[1]);
      // A value at its bound is the data pushing beyond physics (or another component's error): said.
      const char* names[2] = {"heat capacity", "block loss"};
      for (int i = 0; i < 2; ++i) {
        if (std::abs(x[i] - lower[i]) < 1e-6 * (1.0 + std::abs(lower[i])) ||
            std::abs(x[i] - upper[i]) < 1e-6 * (1.0 + upper[i])) {
          what += format(" (%s at its bound)", names[i]);
        }
      }
    }
    params_.thermal = thermal;
    result_.values.thermal = thermal;
    result_.fitted.push_back({"thermal", "thermal.thermostat_c, heat_capacity_j_per_k, block_loss_w_per_k",
                              format("coolant_temp_c (%zu samples)", residuals), what});
  }

  static void solve(ceres::Problem& problem, int iterations) {
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = iterations;
    solver.num_threads = 1;  // deterministic
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (std::getenv("LAB2ROAD_DEBUG_CERES")) std::fprintf(stderr, "%s\n", summary.BriefReport().c_str());
  }

  // The measured CO2 (g) of a trip's steps, split by the coolant the simulation has at each step's start:
  // the warm engine's, within kWarmWithin_c of the Willans line's target, and the warm-up's.
  struct WarmthSplit {
    double warm_g = 0.0, warm_up_g = 0.0;
  };
  // Per trip, from one simulation with the current model: its fuelled steps, for the Willans fit, and
  // the measured CO2 of all its steps split by warmth (empty without a per-second rate).
  struct FuelSteps {
    std::vector<FuelSample> fuelled;
    WarmthSplit measured;
  };
  FuelSteps fuel_steps(const PreparedTrip& p, const TripResult& sim) const {
    const Trip& t = p.trip;
    FuelSteps steps;
    const double co2_per_fuel = params_.fuel_constants.co2_g_per_fuel_g;
    std::size_t k = 0;
    for (std::size_t s = 0; s < sim.history.size(); ++s) {
      const StepRecord& r = sim.history[s];
      while (k + 1 < t.size() && r.time_s >= t.time_s[k + 1] - 1e-9) ++k;
      const double next_s = s + 1 < sim.history.size() ? sim.history[s + 1].time_s : t.time_s.back();
      // The coolant at the step's start, as the step uses it.
      const double coolant_c = s == 0 ? sim.start_coolant_c : sim.history[s - 1].output.coolant_c;
      if (p.co2_usable && std::isfinite(p.co2_gps[k])) {
        (warm(coolant_c) ? steps.measured.warm_g : steps.measured.warm_up_g) += p.co2_gps[k] * (next_s - r.time_s);
      }
      if (!r.output.engine_on || r.output.fuel_cut) continue;
      FuelSample f;
      f.speed_rpm = r.output.engine_speed_rpm;
      f.bmep_bar = bmep_bar(std::max(0.0, r.output.engine_power_kw), f.speed_rpm, params_.engine.capacity_cc);
      f.cm_mps = mean_piston_speed_mps(params_.engine.stroke_mm, f.speed_rpm);
      f.coolant_c = coolant_c;
      f.tn = std::min(1.0, celsius_to_kelvin(coolant_c) / celsius_to_kelvin(params_.willans.target_coolant_c));
      f.duration_s = next_s - r.time_s;
      f.measured_fuel_gps = p.co2_usable ? p.co2_gps[k] / co2_per_fuel : kNaN;
      for (std::size_t b = 0; b < p.source->bags.size(); ++b) {
        if (r.time_s >= p.source->bags[b].start_s && r.time_s < p.source->bags[b].end_s) f.bag = static_cast<int>(b);
      }
      steps.fuelled.push_back(f);
    }
    return steps;
  }
  bool warm(double coolant_c) const { return coolant_c >= params_.willans.target_coolant_c - kWarmWithin_c; }

  void fit_willans() {
    bool per_second = false, bags = false;
    for (const PreparedTrip& p : prepared_) {
      per_second |= p.co2_usable;
      bags |= !p.source->bags.empty();
    }
    if (!per_second && !bags) {
      bool any_signal = false;
      for (const PreparedTrip& p : prepared_) any_signal |= !measured_co2_source(p.trip).empty();
      if (!any_signal) refuse("willans", "no co2_gps, fuel_gps, fuel_ccps or bag values measured");
      return;
    }
    WillansParams w = params_.willans;
    const bool extended = options_.extended_willans_shape;
    if (!extended) w.b = w.c = w.a2 = 0.0;
    double line[2] = {w.a, w.l}, shape[4] = {w.b, w.c, w.a2, w.l2}, cold[2] = {w.cold_exponent, w.cold_scale};
    const double capacity = params_.engine.capacity_cc, lhv = params_.fuel_constants.lower_heating_value_kj_per_kg;
    const double co2_per_fuel = params_.fuel_constants.co2_g_per_fuel_g;
    std::size_t hot_samples = 0, cold_samples = 0, bag_count = 0;
    std::string stages;

    // Two passes: the coolant the model simulates depends on the fuel it burns.
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<FuelSample> hot, cold_part, warm_samples, warm_up_samples;
      std::vector<BagResidual> bag_residuals, trip_totals;
      WarmthSplit measured_split;
      for (const PreparedTrip& p : prepared_) {
        const FuelSteps steps = fuel_steps(p, simulate(params_, p.trip, options_.simulation, true));
        const std::vector<FuelSample>& samples = steps.fuelled;
        if (p.co2_usable) {
          measured_split.warm_g += steps.measured.warm_g;
          measured_split.warm_up_g += steps.measured.warm_up_g;
          for (const FuelSample& f : samples) {
            if (!std::isfinite(f.measured_fuel_gps)) continue;
            (f.coolant_c < kColdEngineCoolant_c ? cold_part : hot).push_back(f);
            (warm(f.coolant_c) ? warm_samples : warm_up_samples).push_back(f);
          }
          // The trip's total as one more residual: per-second noise and delays must not bias the g/km.
          BagResidual total{{}, 0.0, 0.0, co2_per_fuel, capacity, lhv};
          for (const FuelSample& f : samples) {
            if (!std::isfinite(f.measured_fuel_gps)) continue;
            total.samples.push_back(f);
          }
          const TripIntegral whole = integrate_trip(p.trip, p.co2_gps, p.trip.time_s.front(), p.trip.time_s.back());
          const double measured_g = whole.co2_g;
          total.distance_km = whole.distance_km;
          if (total.distance_km > 0.0 && measured_g > 0.0) {
            total.measured_gkm = measured_g / total.distance_km;
            total.weight = std::sqrt(static_cast<double>(total.samples.size()));
            trip_totals.push_back(std::move(total));
          }
        } else {
          for (std::size_t b = 0; b < p.source->bags.size(); ++b) {
            const Bag& bag = p.source->bags[b];
            BagResidual residual{{}, 0.0, bag.co2_gkm, co2_per_fuel, capacity, lhv};
            for (const FuelSample& f : samples) {
              if (f.bag == static_cast<int>(b)) residual.samples.push_back(f);
            }
            residual.distance_km = integrate_trip(p.trip, {}, bag.start_s, bag.end_s).distance_km;
            if (residual.distance_km > 0.0) bag_residuals.push_back(std::move(residual));
          }
        }
      }
      hot_samples = hot.size();
      cold_samples = cold_part.size();
      bag_count = bag_residuals.size();
      if (pass == 0 && bag_residuals.empty() && hot.size() < kMinFuelSamples) {
        refuse("willans",
               format("%zu fuelled samples with a warm engine; expected at least %zu to fit the Willans line",
                      hot.size(), kMinFuelSamples));
        return;
      }
      // Friction (l) is seen at idle and light load; a trip with little of either (a motorway run)
      // trades it against the efficiency a, so it is held near the generic value unless the data insist.
      const auto add_friction_prior = [&](ceres::Problem& problem) {
        problem.AddResidualBlock(
            PriorResidual::Create<kLineSize>(1, generic_.willans.l, 0.4 * std::abs(generic_.willans.l)), nullptr, line);
      };
      const auto add_priors = [&](ceres::Problem& problem, bool shape_free) {
        add_friction_prior(problem);
        // Within physics: b, c, a2, l2 shape the line and stay near CO2MPAS's values unless the data insist.
        if (!shape_free) return;
        const double sigmas[4] = {std::max(0.005, 0.5 * std::abs(w.b)), std::max(0.0005, 0.5 * std::abs(w.c)),
                                  std::max(0.001, 0.5 * std::abs(w.a2)), std::max(0.001, 0.5 * std::abs(w.l2))};
        const double targets[4] = {generic_.willans.b, generic_.willans.c, generic_.willans.a2, generic_.willans.l2};
        for (int i = extended ? 0 : kWillansL2; i < 4; ++i) {
          problem.AddResidualBlock(PriorResidual::Create<kShapeSize>(i, targets[i], sigmas[i]), nullptr, shape);
        }
        // Classic line: of the shape, only the friction's rise with piston speed is fitted.
        if (!extended) problem.SetManifold(shape, new ceres::SubsetManifold(4, {0, 1, 2}));
      };
      const auto bounds = [&](ceres::Problem& problem) {
        const double* line_lo = kWillansLower;
        const double* line_hi = kWillansUpper;
        const double shape_lo[4] = {-0.05, -0.01, -0.03, -0.05}, shape_hi[4] = {0.1, 0.005, 0.0, 0.0};
        for (int i = 0; i < 2; ++i) {
          problem.SetParameterLowerBound(line, i, line_lo[i]);
          problem.SetParameterUpperBound(line, i, line_hi[i]);
        }
        for (int i = 0; i < 4; ++i) {
          if (!problem.HasParameterBlock(shape)) break;
          problem.SetParameterLowerBound(shape, i, shape_lo[i]);
          problem.SetParameterUpperBound(shape, i, shape_hi[i]);
        }
        if (problem.HasParameterBlock(cold)) {
          problem.SetParameterLowerBound(cold, 0, kColdExponentBounds[0]);
          problem.SetParameterUpperBound(cold, 0, kColdExponentBounds[1]);
          // Rates and bags fit the exponent; the scale is told on the warm-up's course (below).
          if (!problem.IsParameterBlockConstant(cold)) problem.SetManifold(cold, new ceres::SubsetManifold(2, {1}));
        }
      };
      const auto add_totals = [&](ceres::Problem& problem) {
        for (const BagResidual& t : trip_totals) {
          problem.AddResidualBlock(BagResidual::Create(t), nullptr, line, shape, cold);
        }
      };
      const auto add_rates = [&](ceres::Problem& problem, const std::vector<FuelSample>& samples) {
        for (const FuelSample& f : samples) {
          // Noise of a per-second fuel measurement: a floor plus a share of the rate.
          const double noise = 0.02 + 0.05 * std::abs(f.measured_fuel_gps);
          problem.AddResidualBlock(FuelRateResidual::Create(f, capacity, lhv, noise), new ceres::HuberLoss(2.0), line,
                                   shape, cold);
        }
      };
      if (!bag_residuals.empty() && hot.empty() && cold_part.empty()) {
        // Bags: a handful of values. a and l with 2+ bags, the cold exponent with 3+ and a cold part.
        ceres::Problem problem;
        for (BagResidual& b : bag_residuals) {
          problem.AddResidualBlock(BagResidual::Create(b), nullptr, line, shape, cold);
        }
        problem.SetParameterBlockConstant(shape);
        bool cold_in_bags = false;
        for (const BagResidual& b : bag_residuals) {
          for (const FuelSample& f : b.samples) cold_in_bags |= f.tn < 0.97;
        }
        if (bag_residuals.size() < 3 || !cold_in_bags) problem.SetParameterBlockConstant(cold);
        if (bag_residuals.size() < 2) {
          problem.SetManifold(line, new ceres::SubsetManifold(2, {1}));
        }
        bounds(problem);
        solve(problem, 100);
        if (pass == 1) {
          stages =
              format("bags (%zu phases): a%s%s; %s (%zu values cannot tell them)", bag_count,
                     bag_count >= 2 ? ", l" : "", bag_count >= 3 && cold_in_bags ? ", cold exponent" : "",
                     extended ? "b, c, a2, l2 held" : "b, c, a2 held at 0 (classic Willans line), l2 held", bag_count);
          if (bag_count < 2) refuse("willans.l", "one bag value fits only the efficiency a");
          if (bag_count < 3 || !cold_in_bags)
            refuse("willans.cold_exponent", "the bags show no cold part to fit it on");
        }
      } else {
        // Per-second: hot part (a, b, c, a2, l, l2), then the cold part (the exponent), then all.
        {
          ceres::Problem problem;
          add_rates(problem, hot);
          if (cold_part.size() < kMinFuelSamples) add_totals(problem);
          problem.SetParameterBlockConstant(cold);
          add_priors(problem, true);
          bounds(problem);
          solve(problem, 100);
        }
        const bool cold_fit = cold_part.size() >= kMinFuelSamples;
        if (cold_fit) {
          {
            ceres::Problem problem;
            add_rates(problem, cold_part);
            problem.SetParameterBlockConstant(line);
            problem.SetParameterBlockConstant(shape);
            bounds(problem);
            solve(problem, 100);
          }
          ceres::Problem problem;
          add_rates(problem, hot);
          add_rates(problem, cold_part);
          add_totals(problem);
          add_priors(problem, true);
          bounds(problem);
          solve(problem, 100);
        }
        if (pass == 1) {
          stages = format(extended ? "hot part (%zu samples): a, b, c, a2, l, l2"
                                   : "hot part (%zu samples): a, l, l2 (classic Willans line: b, c, a2 held at 0)",
                          hot_samples);
          if (cold_fit) {
            stages += format("; cold part (%zu samples): cold exponent; then all together", cold_samples);
          } else {
            refuse("willans.cold_exponent", format("%zu fuelled samples with a cold engine (coolant below %.0f °C); "
                                                   "expected at least %zu",
                                                   cold_samples, kColdEngineCoolant_c, kMinFuelSamples));
          }
        }
      }
      // The trips' totals exactly: the least-squares fit can stall short of them (the robust
      // per-second residuals, a parameter at its bound), and the g/km is what a calibration is for.
      // The efficiency a scales the fuel of every step alike, the cold exponent only the warm-up's.
      // With a warm-up and a warm engine both measured, each part's CO2 is met on its own: a warm
      // part matched by a, the warm-up by the exponent. One total met by a alone moved the warm engine's
      // light-load error into the cold penalty (the generator's lab test: hot WLTC +0.5 / +0.9 %, the
      // cold extra 25–35 % short). Both solved by the secant method, in turn.
      const auto predicted_g = [&](const std::vector<FuelSample>& part, double a, double exponent, double scale) {
        const double trial_line[2] = {a, line[1]};
        const double trial_cold[2] = {exponent, scale};
        double grams = 0.0;
        for (const FuelSample& f : part) {
          grams +=
              willans_fuel_gps(trial_line, shape, trial_cold, f, capacity, lhv) *
              f.duration_s * co2_per_fuel;
        }
        return grams;
      };
      const auto secant = [](auto error, double x, double lo, double hi) {
        double x0 = x, x1 = x * 1.01, e0 = error(x0), e1 = error(x1);
        for (int k = 0; k < 20 && std::abs(e1) > 1e-6 && e1 != e0; ++k) {
          const double next = std::clamp(x1 - e1 * (x1 - x0) / (e1 - e0), lo, hi);
          x0 = x1, e0 = e1, x1 = next, e1 = error(x1);
        }
        return std::abs(e1) < std::abs(error(x)) ? x1 : x;
      };
      const bool split_totals = cold_part.size() >= kMinFuelSamples && warm_samples.size() >= kMinFuelSamples &&
                                warm_up_samples.size() >= kMinFuelSamples && measured_split.warm_g > 0.0 &&
                                measured_split.warm_up_g > 0.0;
      const auto warm_error = [&](double a) {
        return predicted_g(warm_samples, a, cold[0], cold[1]) / measured_split.warm_g - 1.0;
      };
      const auto warm_up_error = [&](double exponent, double scale) {
        return predicted_g(warm_up_samples, line[0], exponent, scale) / measured_split.warm_up_g - 1.0;
      };
      // The warm part met by a, the warm-up by the exponent (CO2MPAS's form, k = 1) or, with the
      // exponent held, by the scale.
      const auto meet_split_totals = [&](bool by_scale) {
        for (int round = 0; round < kSplitTotalRounds; ++round) {
          line[0] = secant(warm_error, line[0], kWillansLower[0], kWillansUpper[0]);
          if (by_scale) {
            cold[1] = secant([&](double k) { return warm_up_error(cold[0], k); }, cold[1], kColdScaleBounds[0],
                             kColdScaleBounds[1]);
          } else {
            cold[0] = secant([&](double t) { return warm_up_error(t, cold[1]); }, cold[0], kColdExponentBounds[0],
                             kColdExponentBounds[1]);
          }
        }
      };
      // How the warm-up's CO2 runs over its 30-s stretches of fuelled driving, for a cold penalty
      // (exponent, scale): the sum of squared errors in grams.
      const auto warm_up_course_sse = [&](double exponent, double scale) {
        const double trial_cold[2] = {exponent, scale};
        double sse = 0.0, model_g = 0.0, measured_g = 0.0, stretch_s = 0.0;
        for (const FuelSample& f : warm_up_samples) {
          model_g += willans_fuel_gps(line, shape, trial_cold, f, capacity, lhv) *
                     f.duration_s;
          measured_g += f.measured_fuel_gps * f.duration_s;
          stretch_s += f.duration_s;
          if (stretch_s >= kColdShapeStretch_s) {
            sse += (model_g - measured_g) * (model_g - measured_g);
            model_g = measured_g = stretch_s = 0.0;
          }
        }
        return sse;
      };
      if (split_totals) {
        cold[1] = 1.0;
        meet_split_totals(false);
        // The cold penalty's shape. With k = 1 the exponent that meets the warm-up's CO2 also fixes how
        // the penalty fades; a trip that starts colder or warms slower than the lab's meets that shape
        // (the generator's diesel: 1.3 times its penalty in a road trip's first two minutes at 8 °C,
        // 0.5–0.7 times it above 50 °C). Each exponent of kColdShapeExponents with the scale that meets the
        // warm-up's CO2 is scored on the warm-up's course; CO2MPAS's form is kept unless one is 1 %
        // better.
        double best_exponent = cold[0], best_scale = 1.0;
        const double co2mpas_sse = warm_up_course_sse(cold[0], 1.0);
        double best_sse = co2mpas_sse;
        for (const double exponent : kColdShapeExponents) {
          const double scale = secant([&](double k) { return warm_up_error(exponent, k); }, 1.0, kColdScaleBounds[0],
                                      kColdScaleBounds[1]);
          if (std::abs(warm_up_error(exponent, scale)) > 1e-3) continue;  // the scale's bounds cannot meet it
          const double sse = warm_up_course_sse(exponent, scale);
          if (sse < best_sse) best_sse = sse, best_exponent = exponent, best_scale = scale;
        }
        const bool shaped = best_sse <= (1.0 - kColdShapeMinGain) * co2mpas_sse;
        if (shaped) {
          cold[0] = best_exponent, cold[1] = best_scale;
          meet_split_totals(true);
        }
        if (pass == 1) {
          stages += format(
              "; warm part and warm-up met apart; the cold penalty's shape on the warm-up's 30-s "
              "stretches: %s (squared error %.3g g², %.3g with k = 1)",
              shaped ? "exponent and scale" : "CO2MPAS's k = 1", shaped ? best_sse : co2mpas_sse, co2mpas_sse);
        }
      } else if (!trip_totals.empty()) {
        double measured = 0.0;
        std::vector<FuelSample> all;
        for (const BagResidual& t : trip_totals) {
          all.insert(all.end(), t.samples.begin(), t.samples.end());
          measured += t.measured_gkm * t.distance_km;
        }
        line[0] = secant([&](double a) { return predicted_g(all, a, cold[0], cold[1]) / measured - 1.0; }, line[0],
                         kWillansLower[0], kWillansUpper[0]);
      }
      w.a = line[0];
      w.l = line[1];
      w.b = shape[0];
      w.c = shape[1];
      w.a2 = shape[2];
      w.l2 = shape[3];
      w.cold_exponent = cold[0];
      w.cold_scale = cold[1];
      params_.willans = w;
    }
    result_.values.willans = w;
    std::string sources;
    for (const PreparedTrip& p : prepared_) {
      const std::string column = p.co2_usable ? measured_co2_source(p.trip) : (!p.source->bags.empty() ? "bags" : "");
      if (!column.empty()) sources += (sources.empty() ? "" : ", ") + column + " of " + trip_name(p.trip);
    }
    std::string at_bounds;
    const auto check = [&](const char* name, double value, double lo, double hi) {
      if (std::abs(value - lo) < 1e-6 * (1.0 + std::abs(lo)) || std::abs(value - hi) < 1e-6 * (1.0 + std::abs(hi))) {
        at_bounds += format("%s%s", at_bounds.empty() ? "; at its bound: " : ", ", name);
      }
    };
    check("a", w.a, kWillansLower[0], kWillansUpper[0]);
    check("l", w.l, kWillansLower[1], kWillansUpper[1]);
    check("cold exponent", w.cold_exponent, kColdExponentBounds[0], kColdExponentBounds[1]);
    check("cold scale", w.cold_scale, kColdScaleBounds[0], kColdScaleBounds[1]);
    result_.fitted.push_back({"willans", "willans.a, b, c, a2, l, l2, cold_exponent, cold_scale",
                              sources + "; " + stages,
                              format("a %.4f, b %.5f, c %.6f, a2 %.5f, l %.3f, l2 %.5f, t %.2f, k %.2f%s", w.a, w.b,
                                     w.c, w.a2, w.l, w.l2, w.cold_exponent, w.cold_scale, at_bounds.c_str())});
  }

  bool any_co2_rate() const {
    return std::any_of(prepared_.begin(), prepared_.end(), [](const PreparedTrip& p) { return p.co2_usable; });
  }

  // The model's CO2 rate against the measured, mean absolute error, seen through the first-order lag
  // that fits best: an analyser's lag smears a fuel cut-off over seconds, as a delay would, but keeps
  // the mass; a delay (or a smoothing) wins only by what the measurement really holds.
  double lagged_co2_rate_mae() const {
    std::vector<SimulatedSignals> simulated;
    for (const PreparedTrip& p : prepared_) {
      simulated.push_back(p.co2_usable
                              ? simulated_per_sample(p.trip, simulate(params_, p.trip, options_.simulation, true))
                              : SimulatedSignals{});
    }
    double best = std::numeric_limits<double>::infinity();
    for (const double lag_s : kAnalyserLagsTried_s) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t t = 0; t < prepared_.size(); ++t) {
        const PreparedTrip& p = prepared_[t];
        if (!p.co2_usable) continue;
        const std::vector<double> lagged = first_order_lag(p.trip.time_s, simulated[t].co2_gps, lag_s);
        for (std::size_t i = 0; i < p.trip.size(); ++i) {
          if (!std::isfinite(lagged[i]) || !std::isfinite(p.co2_gps[i])) continue;
          sum += std::abs(lagged[i] - p.co2_gps[i]);
          ++n;
        }
      }
      if (n > 0) best = std::min(best, sum / static_cast<double>(n));
    }
    return std::isfinite(best) ? best : 0.0;
  }

  // The model's CO2 against the measured in consecutive windows of `window_s`, mean absolute error of
  // the windows' grams per second: the analyser's lag and a time shift move CO2 within a window, not
  // between windows, so what differs is how much the model burns over each stretch of driving.
  double window_co2_mae(double window_s) const {
    double sum = 0.0;
    std::size_t n = 0;
    for (const PreparedTrip& p : prepared_) {
      if (!p.co2_usable) continue;
      const SimulatedSignals simulated =
          simulated_per_sample(p.trip, simulate(params_, p.trip, options_.simulation, true));
      double model_g = 0.0, measured_g = 0.0, start_s = p.trip.time_s.front();
      for (std::size_t i = 0; i + 1 < p.trip.size(); ++i) {
        const double dt_s = p.trip.time_s[i + 1] - p.trip.time_s[i];
        if (std::isfinite(simulated.co2_gps[i]) && std::isfinite(p.co2_gps[i])) {
          model_g += simulated.co2_gps[i] * dt_s;
          measured_g += p.co2_gps[i] * dt_s;
        }
        if (p.trip.time_s[i + 1] - start_s >= window_s) {
          sum += std::abs(model_g - measured_g) / (p.trip.time_s[i + 1] - start_s);
          ++n;
          model_g = measured_g = 0.0;
          start_s = p.trip.time_s[i + 1];
        }
      }
    }
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
  }

  struct RateChoice {
    double value = 0.0, mae = std::numeric_limits<double>::infinity(), first_mae = 0.0;
  };
  // Of the candidate values of one parameter (set by `apply`), the one whose refitted Willans line
  // reproduces the measured CO2 best by `error`; the first (the default) unless another is better by
  // `min_gain` of its error. The Willans line is then fitted for it, its record replacing the one before.
  template <class Apply, class Error>
  RateChoice choose_by_co2(std::initializer_list<double> candidates, Apply apply, Error error, double min_gain = 0.0) {
    const std::size_t fitted = result_.fitted.size(), not_fitted = result_.not_fitted.size();
    const WillansParams start = params_.willans;
    RateChoice choice;
    for (const double value : candidates) {
      apply(value);
      params_.willans = start;
      fit_willans();
      result_.fitted.resize(fitted);
      result_.not_fitted.resize(not_fitted);
      const double mae = error();
      if (value == *candidates.begin()) choice.first_mae = mae;
      if (mae < choice.mae - 1e-9) {
        choice.mae = mae;
        choice.value = value;
      }
    }
    if (choice.mae > (1.0 - min_gain) * choice.first_mae) {
      choice.value = *candidates.begin();
      choice.mae = choice.first_mae;
    }
    apply(choice.value);
    params_.willans = start;
    std::erase_if(result_.fitted, [](const FitRecord& r) { return r.component == "willans"; });
    std::erase_if(result_.not_fitted, [](const NotFitted& r) { return r.component.rfind("willans", 0) == 0; });
    fit_willans();
    return choice;
  }

  // How the car's power follows the 1 Hz speed trace: each second's own acceleration, or smoothed
  // over the neighbouring seconds (vehicle_model.hpp), whichever reproduces the measured CO2 of 5-s
  // windows best. A dyno's measured speed is followed second by second; a trace with jitter, or a
  // speed signal of its own, may be followed smoothly. Per second, the analyser's lag after a time
  // shift smears like a smoothing would (on data made without one, it chose one): over 5 s it moves
  // nothing. Bags cannot tell it.
  void fit_trace_smoothing() {
    if (!result_.values.willans || !any_co2_rate()) {
      refuse("speed_trace", "no per-second co2_gps, fuel_gps or fuel_ccps: the smoothing needs the rate");
      return;
    }
    const RateChoice choice = choose_by_co2(
        {0.0, 0.5, 1.0}, [this](double smoothing) { params_.trace_acceleration_smoothing = smoothing; },
        [this] { return window_co2_mae(kSmoothingWindow_s); });
    result_.values.trace_acceleration_smoothing = choice.value;
    result_.fitted.push_back(
        {"speed_trace", "trace_acceleration_smoothing", "the measured CO2 rate",
         format("%.1f (0: each second's own acceleration; CO2 of 5-s windows, MAE %.4f g/s, %.4f g/s at 0)",
                choice.value, choice.mae, choice.first_mae)});
  }

  // A torque converter's drag at rest (the car standing in Drive), from the CO2 of 5-s windows with the
  // Willans line refitted: the generic drag, shares of it, or none (a neutral-idle control), kept at the
  // generic unless 1 % better. Only with the engine speed measured: then the idle speed is the car's
  // own, and the standstills' fuel tells the drag. Without it (the Camry's tests), the drag absorbed
  // the idle's share of the friction and took the car's HWFET prediction from +1.5 to +3.5 %.
  void fit_converter_drag() {
    if (!params_.drivetrain.torque_converter) return;  // a clutch: nothing drags at rest
    if (!result_.values.willans || !any_co2_rate()) {
      refuse("converter.drag", "no per-second co2_gps, fuel_gps or fuel_ccps: the drag at rest needs the rate");
      return;
    }
    if (!any_engine_speed()) {
      refuse("converter.drag",
             "no usable engine_speed_rpm signal: the drag at rest is told from the standstills' fuel only where "
             "the idle speed is measured");
      return;
    }
    const double generic_nm = params_.drivetrain.converter_standstill_torque_nm;
    // Shares of the generic drag; 0 is a neutral-idle control, which decouples the converter while the
    // car stands with the brake on.
    const RateChoice choice = choose_by_co2(
        {1.0, 0.75, 0.5, 0.25, 0.0},
        [this, generic_nm](double share) { params_.drivetrain.converter_standstill_torque_nm = share * generic_nm; },
        [this] { return window_co2_mae(kSmoothingWindow_s); }, kConverterMinGain);
    const double drag_nm = choice.value * generic_nm;
    result_.values.converter_standstill_torque_nm = drag_nm;
    result_.fitted.push_back(
        {"converter", "drivetrain.converter_standstill_torque_nm", "the measured CO2 rate",
         format("%.1f N·m at rest (generic %.1f; CO2 of 5-s windows, MAE %.4f g/s, %.4f g/s at the generic)", drag_nm,
                generic_nm, choice.mae, choice.first_mae)});
  }

  // The overrun fuel cut-off's delay, from per-second CO2 or fuel: the delay (0 to 3 s) whose
  // refitted Willans line reproduces the measured rate best. Bags cannot tell it.
  void fit_fuel_cut_delay() {
    if (!result_.values.willans || !any_co2_rate()) {
      refuse("fuel_cut", "no per-second co2_gps, fuel_gps or fuel_ccps: the cut-off delay needs the rate");
      return;
    }
    const RateChoice choice = choose_by_co2(
        {0.0, 1.0, 2.0, 3.0}, [this](double delay_s) { params_.engine.fuel_cut_delay_s = delay_s; },
        [this] { return lagged_co2_rate_mae(); });
    result_.values.fuel_cut_delay_s = choice.value;
    result_.fitted.push_back(
        {"fuel_cut", "engine.fuel_cut_delay_s", "the measured CO2 rate on overrun",
         format("%.0f s of overrun before the cut (CO2 rate MAE %.3f g/s; %.3f g/s without a delay)", choice.value,
                choice.mae, choice.first_mae)});
  }

  void compute_quality() {
    for (const PreparedTrip& p : prepared_) {
      const std::string name = trip_name(p.trip);
      const TripResult calibrated = simulate(params_, p.trip, options_.simulation, true);
      const TripResult generic = simulate(generic_, p.trip, options_.simulation, true);
      const SimulatedSignals c = simulated_per_sample(p.trip, calibrated), g = simulated_per_sample(p.trip, generic);
      const auto add = [&](const char* signal, const char* unit, const std::vector<double>& cal,
                           const std::vector<double>& gen, const std::vector<double>& measured) {
        const auto cal_mae = mean_absolute_error(cal, measured), gen_mae = mean_absolute_error(gen, measured);
        if (cal_mae && gen_mae) result_.quality.push_back({name, signal, unit, *cal_mae, *gen_mae});
      };
      if (p.co2_usable) add("co2_gps", "g/s", c.co2_gps, g.co2_gps, p.co2_gps);
      if (p.engine_speed_usable)
        add("engine_speed_rpm", "rpm", c.engine_speed_rpm, g.engine_speed_rpm, p.trip.engine_speed_rpm);
      if (p.coolant_usable) add("coolant_temp_c", "°C", c.coolant_c, g.coolant_c, p.trip.coolant_temp_c);
      if (!p.source->bags.empty()) {
        ValidationOptions vo;
        vo.simulation = options_.simulation;
        const TripValidation vc = validate_trip(params_, *p.source, vo), vg = validate_trip(generic_, *p.source, vo);
        double cal = 0.0, gen = 0.0;
        for (std::size_t b = 0; b < vc.bags.size(); ++b) {
          cal += std::abs(vc.bags[b].simulated_gkm - vc.bags[b].measured_gkm);
          gen += std::abs(vg.bags[b].simulated_gkm - vg.bags[b].measured_gkm);
        }
        const double n = static_cast<double>(std::max<std::size_t>(1, vc.bags.size()));
        result_.quality.push_back({name, "co2_bags_gkm", "g/km", cal / n, gen / n});
      }
    }
  }

  const VehicleParams& generic_;
  VehicleParams params_;
  CalibrationOptions options_;
  std::vector<PreparedTrip> prepared_;
  CalibrationResult result_;
};

}  // namespace

CalibrationResult calibrate(const VehicleParams& generic, std::span<const MeasuredTrip> trips,
                            const CalibrationOptions& options) {
  if (trips.empty()) throw CalibrationRefused("no trips to calibrate on");
  return Calibrator(generic, trips, options).run();
}

CalibrationResult calibrate_spec(const VehicleSpec& spec, std::span<const MeasuredTrip> trips,
                                 CalibrationOptions options) {
  options.trust_spec_ratios = !spec.transmission.ratios.empty();
  options.spec_gear_count = spec.transmission.gears.value_or(0);
  return calibrate(generic_calibration(spec).params, trips, options);
}

}  // namespace lab2road
