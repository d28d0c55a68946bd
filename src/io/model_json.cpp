#include "io/model_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "io/input_error.hpp"
#include "io/json_text.hpp"
#include "io/text_format.hpp"
#include "units.hpp"

namespace lab2road {

using nlohmann::json;

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return format("%016llx", static_cast<unsigned long long>(hash));
}

DataFileRecord describe_data_file(const std::string& role, const std::filesystem::path& path, std::size_t rows) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return {role, path.string(), fnv1a64_hex(text.str()), rows};
}

namespace {

json speeds_kmh(const std::vector<double>& speeds_mps) {
  json out = json::array();
  for (const double v : speeds_mps) out.push_back(v > 1e8 ? json(nullptr) : json(mps_to_kmh(v)));
  return out;
}

// A hybrid's fitted values, the ones fitted only (HybridFit's members are each optional).
json hybrid_fit_json(const HybridFit& fit) {
  json h = json::object();
  if (fit.equivalence_factor) h["equivalence_factor"] = *fit.equivalence_factor;
  if (fit.target_soc) h["target_soc"] = *fit.target_soc;
  if (fit.penalty_gain) h["penalty_gain"] = *fit.penalty_gain;
  if (fit.battery_resistance_ohm) h["battery_resistance_ohm"] = *fit.battery_resistance_ohm;
  if (fit.battery_nominal_voltage_v) h["battery_nominal_voltage_v"] = *fit.battery_nominal_voltage_v;
  if (fit.motor_loss_scale) h["motor_loss_scale"] = *fit.motor_loss_scale;
  if (fit.engine_load_bmep_bar) h["engine_load_bmep_bar"] = *fit.engine_load_bmep_bar;
  if (fit.warmup_engine_on_until_s) h["warmup_engine_on_until_s"] = *fit.warmup_engine_on_until_s;
  if (fit.warmup_load_until_s) h["warmup_load_until_s"] = *fit.warmup_load_until_s;
  if (fit.warmup_load_bmep_bar) h["warmup_load_bmep_bar"] = *fit.warmup_load_bmep_bar;
  return h;
}

json fitted_json(const CalibratedValues& v) {
  json fitted = json::object();
  if (v.willans) {
    const WillansParams& w = *v.willans;
    fitted["willans"] = {{"a", w.a},
                         {"b", w.b},
                         {"c", w.c},
                         {"a2", w.a2},
                         {"l", w.l},
                         {"l2", w.l2},
                         {"cold_exponent", w.cold_exponent},
                         {"cold_scale", w.cold_scale},
                         {"target_coolant_c", w.target_coolant_c}};
  }
  if (v.idle_speed_rpm) fitted["idle_speed_rpm"] = *v.idle_speed_rpm;
  if (v.gears) {
    fitted["gears"] = {{"ratios", v.gears->ratios},
                       {"upshift_speed_kmh", speeds_kmh(v.gears->upshift_speed_mps)},
                       {"downshift_speed_kmh", speeds_kmh(v.gears->downshift_speed_mps)},
                       {"shift_load_gain", v.gears->shift_load_gain}};
    if (v.gears->manual_min_drive_share) fitted["gears"]["manual_min_drive_share"] = *v.gears->manual_min_drive_share;
  }
  if (v.thermal) {
    const ThermalParams& t = *v.thermal;
    fitted["thermal"] = {{"heat_capacity_j_per_k", t.heat_capacity_j_per_k},
                         {"heat_to_coolant_share", t.heat_to_coolant_share},
                         {"block_loss_w_per_k", t.block_loss_w_per_k},
                         {"block_loss_w_per_k_per_mps", t.block_loss_w_per_k_per_mps},
                         {"radiator_w_per_k", t.radiator_w_per_k},
                         {"radiator_w_per_k_per_mps", t.radiator_w_per_k_per_mps},
                         {"thermostat_c", t.thermostat_c}};
  }
  if (v.electric_load_w) fitted["electric_load_w"] = *v.electric_load_w;
  if (v.fuel_cut_delay_s) fitted["fuel_cut_delay_s"] = *v.fuel_cut_delay_s;
  if (v.trace_acceleration_smoothing) fitted["trace_acceleration_smoothing"] = *v.trace_acceleration_smoothing;
  if (v.converter_stall_speed_rpm) fitted["converter_stall_speed_rpm"] = *v.converter_stall_speed_rpm;
  if (v.converter_standstill_torque_nm) fitted["converter_standstill_torque_nm"] = *v.converter_standstill_torque_nm;
  if (v.hybrid) fitted["hybrid"] = hybrid_fit_json(*v.hybrid);
  if (v.high_load) {
    const HighLoadParams& h = *v.high_load;
    fitted["high_load"] = {{"knock_max", h.knock_max},
                           {"knock_onset_load", h.knock_onset_load},
                           {"knock_speed_share", h.knock_speed_share},
                           {"enrichment_max", h.enrichment_max},
                           {"enrichment_onset_power", h.enrichment_onset_power},
                           {"transient_max", h.transient_max},
                           {"transient_onset_load", h.transient_onset_load},
                           {"turbo_lag_s", h.turbo_lag_s}};
  }
  if (v.start_stop) {
    fitted["start_stop"] = {{"enabled", v.start_stop->enabled},
                            {"activation_s", v.start_stop->activation_s},
                            {"min_coolant_c", v.start_stop->min_coolant_c}};
  }
  return fitted;
}

class FittedReader {
 public:
  explicit FittedReader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_, "key 'fitted." + key + "'", what);
  }
  double number(const json& obj, const std::string& prefix, const char* key, double min, double max) const {
    const std::string full = prefix + key;
    if (!obj.contains(key)) fail(full, "missing; expected a number");
    const json& value = obj.at(key);
    if (!value.is_number()) fail(full, "expected a number, got " + std::string(value.type_name()));
    const double x = value.get<double>();
    if (!std::isfinite(x) || x < min || x > max) {
      std::ostringstream what;
      what << "expected a number between " << min << " and " << max << ", got " << describe_json(value);
      fail(full, what.str());
    }
    return x;
  }
  const json& object(const json& obj, const char* key) const {
    const json& value = obj.at(key);
    if (!value.is_object()) fail(key, "expected an object");
    return value;
  }
  std::vector<double> speeds_mps(const json& obj, const std::string& prefix, const char* key, std::size_t size,
                                 double missing_mps) const {
    const std::string full = prefix + key;
    if (!obj.contains(key) || !obj.at(key).is_array() || obj.at(key).size() != size) {
      fail(full, "expected an array of " + std::to_string(size) + " speeds in km/h (null for none)");
    }
    std::vector<double> out;
    for (const json& v : obj.at(key)) {
      if (v.is_null())
        out.push_back(missing_mps);
      else if (v.is_number() && v.get<double>() >= 0.0 && v.get<double>() < 500.0)
        out.push_back(kmh_to_mps(v.get<double>()));
      else
        fail(full, "expected speeds in km/h between 0 and 500, or null, got " + describe_json(v));
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

std::string calibrated_model_json(const json& spec, const std::string& spec_file, const CalibrationResult& calibration,
                                  const std::vector<DataFileRecord>& data, const std::string& program_version) {
  json document;
  document["format"] = kModelFormat;
  document["program"] = "lab2road " + program_version;
  document["id"] = calibration.params.id;
  document["spec_file"] = spec_file;
  document["spec"] = spec;
  document["fitted"] = fitted_json(calibration.values);
  json fitted_from = json::array();
  for (const FitRecord& r : calibration.fitted) {
    fitted_from.push_back(
        {{"component", r.component}, {"parameters", r.parameters}, {"signals", r.signals}, {"values", r.detail}});
  }
  document["fitted_from"] = fitted_from;
  json not_fitted = json::array();
  for (const NotFitted& n : calibration.not_fitted)
    not_fitted.push_back({{"component", n.component}, {"reason", n.reason}});
  document["not_fitted"] = not_fitted;
  json files = json::array();
  for (const DataFileRecord& d : data)
    files.push_back({{"role", d.role}, {"file", d.file}, {"fnv1a64", d.fnv1a64}, {"rows", d.rows}});
  document["data"] = files;
  json shifts = json::array();
  for (const TripShift& s : calibration.time_shifts) {
    shifts.push_back({{"trip", s.trip}, {"signal", s.signal}, {"shift_s", s.shift_s}, {"correlation", s.correlation}});
  }
  document["time_shifts"] = shifts;
  json quality = json::array();
  for (const SignalFitQuality& q : calibration.quality) {
    quality.push_back({{"trip", q.trip},
                       {"signal", q.signal},
                       {"unit", q.unit},
                       {"mae", q.calibrated_mae},
                       {"generic_mae", q.generic_mae}});
  }
  document["quality"] = quality;
  return document.dump(2) + "\n";
}

json effects_json(const Effects& effects) {
  json out = json::object();
  for (const EffectInfo& info : effect_catalogue()) {
    if (effects.*(info.strength) != 0.0) out[std::string(info.name)] = effects.*(info.strength);
  }
  return out;
}

Effects parse_effects(const json& effects, const std::string& source) {
  if (!effects.is_object()) throw InputError(source, "key 'effects'", "expected an object of effect: strength");
  Effects out;
  for (const auto& [name, value] : effects.items()) {
    if (find_effect(name) == nullptr) {
      throw InputError(source, "key 'effects." + name + "'", "unknown effect; expected one of: " + effect_names());
    }
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      throw InputError(source, "key 'effects." + name + "'", "expected a number (the effect's strength)");
    }
    try {
      set_effect(out, name, value.get<double>());
    } catch (const std::invalid_argument& error) {  // the strength's range, said with the key
      throw InputError(source, "key 'effects." + name + "'", error.what());
    }
  }
  return out;
}

bool is_model_document(const json& document) {
  return document.is_object() && document.contains("format") && document.at("format").is_string() &&
         document.at("format").get<std::string>().rfind("lab2road.model", 0) == 0;
}

namespace {

void check_fitted_keys(const FittedReader& reader, const json& fitted) {
  // The keys fitted_json writes; the message lists them as "a, b, … or z".
  static constexpr std::array<std::string_view, 12> kKeys = {"willans",
                                                             "idle_speed_rpm",
                                                             "gears",
                                                             "thermal",
                                                             "electric_load_w",
                                                             "start_stop",
                                                             "fuel_cut_delay_s",
                                                             "trace_acceleration_smoothing",
                                                             "converter_stall_speed_rpm",
                                                             "converter_standstill_torque_nm",
                                                             "hybrid",
                                                             "high_load"};
  for (const auto& [key, value] : fitted.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      std::string expected = "unknown; expected ";
      for (std::size_t i = 0; i < kKeys.size(); ++i) {
        expected += i == 0 ? "" : (i + 1 == kKeys.size() ? " or " : ", ");
        expected += kKeys[i];
      }
      reader.fail(key, expected);
    }
  }
}

// A struct's numbers as keys of one object, each with its physical range, read in this order.
template <typename Params>
struct NumberKey {
  double Params::*member;
  const char* key;
  double min, max;
};

template <typename Params, std::size_t N>
Params read_numbers(const FittedReader& reader, const json& fitted, const char* object,
                    const std::array<NumberKey<Params>, N>& keys) {
  const json& o = reader.object(fitted, object);
  const std::string prefix = std::string(object) + ".";
  Params params;
  for (const NumberKey<Params>& k : keys) params.*(k.member) = reader.number(o, prefix, k.key, k.min, k.max);
  return params;
}

constexpr std::array<NumberKey<WillansParams>, 9> kWillansKeys{{
    {&WillansParams::a, "a", 0.05, 2.0},
    {&WillansParams::b, "b", -1.0, 1.0},
    {&WillansParams::c, "c", -0.1, 0.1},
    {&WillansParams::a2, "a2", -0.1, 0.0},
    {&WillansParams::l, "l", -10.0, 0.0},
    {&WillansParams::l2, "l2", -0.5, 0.0},
    {&WillansParams::cold_exponent, "cold_exponent", 0.0, 20.0},
    {&WillansParams::cold_scale, "cold_scale", 0.0, 50.0},
    {&WillansParams::target_coolant_c, "target_coolant_c", 40.0, 130.0},
}};

constexpr std::array<NumberKey<ThermalParams>, 7> kThermalKeys{{
    {&ThermalParams::heat_capacity_j_per_k, "heat_capacity_j_per_k", 1e3, 1e7},
    {&ThermalParams::heat_to_coolant_share, "heat_to_coolant_share", 0.0, 1.0},
    {&ThermalParams::block_loss_w_per_k, "block_loss_w_per_k", 0.0, 1e4},
    {&ThermalParams::block_loss_w_per_k_per_mps, "block_loss_w_per_k_per_mps", 0.0, 1e3},
    {&ThermalParams::radiator_w_per_k, "radiator_w_per_k", 0.0, 1e5},
    {&ThermalParams::radiator_w_per_k_per_mps, "radiator_w_per_k_per_mps", 0.0, 1e4},
    {&ThermalParams::thermostat_c, "thermostat_c", 40.0, 130.0},
}};

// The onsets stay below 1 (each ramp divides by 1 − onset); the maxima are fractions of the fuel.
constexpr std::array<NumberKey<HighLoadParams>, 8> kHighLoadKeys{{
    {&HighLoadParams::knock_max, "knock_max", 0.0, 1.0},
    {&HighLoadParams::knock_onset_load, "knock_onset_load", 0.0, 0.99},
    {&HighLoadParams::knock_speed_share, "knock_speed_share", 0.01, 2.0},
    {&HighLoadParams::enrichment_max, "enrichment_max", 0.0, 1.0},
    {&HighLoadParams::enrichment_onset_power, "enrichment_onset_power", 0.0, 0.99},
    {&HighLoadParams::transient_max, "transient_max", 0.0, 1.0},
    {&HighLoadParams::transient_onset_load, "transient_onset_load", 0.0, 0.99},
    {&HighLoadParams::turbo_lag_s, "turbo_lag_s", 0.01, 30.0},
}};

GearStrategy parse_gear_strategy(const FittedReader& reader, const json& fitted) {
  const json& g = reader.object(fitted, "gears");
  GearStrategy gears;
  if (!g.contains("ratios") || !g.at("ratios").is_array() || g.at("ratios").size() < 2 ||
      g.at("ratios").size() > static_cast<std::size_t>(kMaxGears)) {
    reader.fail("gears.ratios", "expected an array of 2 to " + std::to_string(kMaxGears) + " gear ratios");
  }
  for (const json& r : g.at("ratios")) {
    if (!r.is_number() || r.get<double>() <= 0.1 || r.get<double>() > 25.0) {
      reader.fail("gears.ratios", "expected ratios between 0.1 and 25, got " + describe_json(r));
    }
    gears.ratios.push_back(r.get<double>());
  }
  gears.upshift_speed_mps = reader.speeds_mps(g, "gears.", "upshift_speed_kmh", gears.ratios.size(), 1e9);
  gears.downshift_speed_mps = reader.speeds_mps(g, "gears.", "downshift_speed_kmh", gears.ratios.size(), 0.0);
  gears.shift_load_gain = reader.number(g, "gears.", "shift_load_gain", 0.0, 3.0);
  if (g.contains("manual_min_drive_share")) {
    gears.manual_min_drive_share = reader.number(g, "gears.", "manual_min_drive_share", 0.0, 1.0);
  }
  return gears;
}

StartStopFit parse_start_stop(const FittedReader& reader, const json& fitted) {
  const json& s = reader.object(fitted, "start_stop");
  StartStopFit fit;
  if (!s.contains("enabled") || !s.at("enabled").is_boolean())
    reader.fail("start_stop.enabled", "expected true or false");
  fit.enabled = s.at("enabled").get<bool>();
  fit.activation_s = reader.number(s, "start_stop.", "activation_s", 0.0, 1e5);
  fit.min_coolant_c = reader.number(s, "start_stop.", "min_coolant_c", -50.0, 130.0);
  return fit;
}

// Each key optional (a component the data could not support is in not_fitted instead), each in the
// spec's range for it (src/io/vehicle_json.cpp); a loss scale of 0.3 to 3.
HybridFit parse_hybrid_fit(const FittedReader& reader, const json& h) {
  HybridFit fit;
  const auto optional = [&](const char* key, double low, double high) -> std::optional<double> {
    if (!h.contains(key)) return std::nullopt;
    return reader.number(h, "hybrid.", key, low, high);
  };
  fit.equivalence_factor = optional("equivalence_factor", 0.5, 10.0);
  fit.target_soc = optional("target_soc", 0.0, 1.0);
  fit.penalty_gain = optional("penalty_gain", 0.01, 100.0);
  fit.battery_resistance_ohm = optional("battery_resistance_ohm", 0.001, 2.0);
  fit.battery_nominal_voltage_v = optional("battery_nominal_voltage_v", 24.0, 1200.0);
  fit.motor_loss_scale = optional("motor_loss_scale", 0.3, 3.0);
  fit.engine_load_bmep_bar = optional("engine_load_bmep_bar", 1.0, 20.0);
  fit.warmup_engine_on_until_s = optional("warmup_engine_on_until_s", 0.0, 3600.0);
  fit.warmup_load_until_s = optional("warmup_load_until_s", 0.0, 3600.0);
  fit.warmup_load_bmep_bar = optional("warmup_load_bmep_bar", 0.0, 20.0);
  return fit;
}

}  // namespace

CalibratedValues parse_calibrated_values(const json& fitted, const std::string& source) {
  const FittedReader reader(source);
  if (!fitted.is_object()) throw InputError(source, "key 'fitted'", "expected an object");
  CalibratedValues values;
  check_fitted_keys(reader, fitted);
  if (fitted.contains("willans")) values.willans = read_numbers(reader, fitted, "willans", kWillansKeys);
  if (fitted.contains("idle_speed_rpm"))
    values.idle_speed_rpm = reader.number(fitted, "", "idle_speed_rpm", 300.0, 1500.0);
  if (fitted.contains("gears")) values.gears = parse_gear_strategy(reader, fitted);
  if (fitted.contains("thermal")) values.thermal = read_numbers(reader, fitted, "thermal", kThermalKeys);
  if (fitted.contains("electric_load_w"))
    values.electric_load_w = reader.number(fitted, "", "electric_load_w", 0.0, 1e4);
  if (fitted.contains("fuel_cut_delay_s"))
    values.fuel_cut_delay_s = reader.number(fitted, "", "fuel_cut_delay_s", 0.0, 30.0);
  if (fitted.contains("trace_acceleration_smoothing"))
    values.trace_acceleration_smoothing = reader.number(fitted, "", "trace_acceleration_smoothing", 0.0, 1.0);
  if (fitted.contains("converter_stall_speed_rpm"))
    values.converter_stall_speed_rpm = reader.number(fitted, "", "converter_stall_speed_rpm", 300.0, 6000.0);
  if (fitted.contains("converter_standstill_torque_nm"))
    values.converter_standstill_torque_nm = reader.number(fitted, "", "converter_standstill_torque_nm", 0.0, 200.0);
  if (fitted.contains("start_stop")) values.start_stop = parse_start_stop(reader, fitted);
  if (fitted.contains("hybrid")) {
    // The ranges of the spec's own keys (src/io/vehicle_json.cpp); a loss scale of 0.3 to 3.
    const json& h = reader.object(fitted, "hybrid");
    values.hybrid = parse_hybrid_fit(reader, h);
  }
  if (fitted.contains("high_load")) values.high_load = read_numbers(reader, fitted, "high_load", kHighLoadKeys);
  return values;
}

std::vector<std::string> fitted_summary(const json& document) {
  std::vector<std::string> lines;
  if (!document.contains("fitted_from") || !document.at("fitted_from").is_array()) return lines;
  for (const json& r : document.at("fitted_from")) {
    if (!r.is_object()) continue;
    lines.push_back("calibrated " + r.value("component", std::string("?")) + ": " + r.value("values", std::string()) +
                    " (from " + r.value("signals", std::string()) + ")");
  }
  return lines;
}

}  // namespace lab2road
