#include "io/vehicle_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "enum_names.hpp"
#include "hybrid_drive.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/json_text.hpp"
#include "io/model_json.hpp"
#include "io/range.hpp"
#include "io/vehicle_classes.hpp"
#include "wheels.hpp"

namespace lab2road {

namespace {

using nlohmann::json;

// A key's physical range, and a likely unit mistake said when the value is outside it.
struct KeyRange {
  Range range;
  const char* hint;
};

// Plausible ranges: a value outside is most often a unit mistake (litres for cm³, m/s for km/h).
const KeyRange kCapacity{{50, 10000, "cm³"}, "a value below 50 looks like litres: give cm³, e.g. 1598"};
const KeyRange kPower{{5, 1500, "kW"}, "give kW (1 hp = 0.7457 kW)"};
const KeyRange kEngineSpeed{{1000, 12000, "rpm"}, ""};
const KeyRange kIdleSpeed{{300, 1500, "rpm"}, ""};
const KeyRange kTorque{{10, 2500, "N·m"}, ""};
const KeyRange kStroke{{30, 200, "mm"}, "give mm"};
const KeyRange kMass{{300, 6000, "kg"}, "give kg"};
// A gearbox's ratios: a car's 1st gear is 2.5 to 6 (the Camry's 8-speed 5.52), its top 0.5 to 1; a final
// drive 2 to 6 (EPA 2022 test cars: axle ratios 1.56 to 6.48). Beyond, the numbers are not a car's gearbox.
const KeyRange kRatio{{0.3, 7, "-"}, ""};
const KeyRange kFinalDrive{{1, 8, "-"}, ""};
// Top over 1st gear: a 10-speed automatic spreads about 10.
constexpr double kMaxRatioSpread = 12.0;
const KeyRange kRadius{{150, 600, "mm"}, "give the dynamic radius in mm"};
const KeyRange kMaxSpeed{{40, 450, "km/h"}, "give km/h"};
const KeyRange kF0{{0, 2000, "N"}, ""};
const KeyRange kF1{{-10, 10, "N/(km/h)"}, ""};
const KeyRange kF2{{0, 0.3, "N/(km/h)²"}, "a value above 0.3 looks like N/(m/s)²: divide by 12.96"};
const KeyRange kCd{{0.1, 1.5, "-"}, ""};
const KeyRange kArea{{0.5, 10, "m²"}, ""};
const KeyRange kNv{{3, 300, "rpm/(km/h)"}, "an EPA n/v is in rpm/mph: divide by 1.609"};
const KeyRange kAlternator{{0.1, 10, "kW"}, ""};
const KeyRange kBatteryAh{{5, 500, "Ah"}, ""};
const KeyRange kBatteryV{{6, 60, "V"}, ""};
const KeyRange kAuxiliaryPower{{0, 60, "kW"}, "give kW at the crankshaft"};
const KeyRange kElectricLoad{{20, 10000, "W"}, "give W"};

// The ranges that depend on what kind of vehicle a spec describes ("category"): the car's above;
// a bus's or truck's (EU: up to 40 t, 44 t in combined transport; engines to 16 L, 3500 N·m; 12-speed
// gearboxes spreading about 17, 1st gear to 17); a two-wheeler's (a 50 cm³ moped of 2 kW and 3 N·m,
// idling near 2000 rpm, 100 kg).
struct CategoryRanges {
  KeyRange capacity, power, idle, torque, mass, f0, f2, ratio, battery_ah;
  double max_ratio_spread;
};

const CategoryRanges kCarRanges{kCapacity, kPower, kIdleSpeed, kTorque,    kMass,
                                kF0,       kF2,    kRatio,     kBatteryAh, kMaxRatioSpread};
const CategoryRanges kHeavyRanges{{{1000, 16500, "cm³"}, "give cm³, e.g. 12800"},
                                  kPower,
                                  kIdleSpeed,
                                  {{100, 3600, "N·m"}, ""},
                                  {{2500, 60000, "kg"}, "give kg"},
                                  {{0, 8000, "N"}, ""},
                                  {{0, 0.6, "N/(km/h)²"}, "a value above 0.6 looks like N/(m/s)²: divide by 12.96"},
                                  {{0.3, 18, "-"}, ""},
                                  kBatteryAh,
                                  20.0};
const CategoryRanges kTwoWheelerRanges{{{40, 2500, "cm³"}, "a value below 40 looks like litres: give cm³, e.g. 471"},
                                       {{1, 250, "kW"}, "give kW (1 hp = 0.7457 kW)"},
                                       {{600, 2500, "rpm"}, ""},
                                       {{2, 250, "N·m"}, ""},
                                       {{60, 600, "kg"}, "give kg"},
                                       {{0, 300, "N"}, ""},
                                       kF2,
                                       {{0.3, 7, "-"}, ""},
                                       {{2, 100, "Ah"}, ""},
                                       kMaxRatioSpread};

const CategoryRanges& ranges_for(VehicleCategory category) {
  switch (category) {
    case VehicleCategory::bus:
    case VehicleCategory::coach:
    case VehicleCategory::truck:
    case VehicleCategory::trailer:
      return kHeavyRanges;
    case VehicleCategory::motorcycle:
    case VehicleCategory::moped:
      return kTwoWheelerRanges;
    case VehicleCategory::passenger:
    case VehicleCategory::delivery:
      break;
  }
  return kCarRanges;
}

class SpecReader {
 public:
  explicit SpecReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_, "key '" + key + "'", what);
  }

  const json& section(const json& root, const char* name, bool required) {
    static const json empty = json::object();
    if (!root.contains(name)) {
      if (required) fail(name, "missing; expected an object");
      return empty;
    }
    const json& value = root.at(name);
    if (!value.is_object()) fail(name, "expected an object, got " + describe(value));
    return value;
  }

  std::optional<double> number(const json& obj, const std::string& prefix, const char* key, const KeyRange& key_range,
                               bool required = false) {
    const Range& range = key_range.range;
    const std::string full = prefix + key;
    if (!obj.contains(key) || obj.at(key).is_null()) {
      if (required) fail(full, std::string("missing; expected a number in ") + range.unit);
      return std::nullopt;
    }
    const json& value = obj.at(key);
    if (!value.is_number()) fail(full, std::string("expected a number in ") + range.unit + ", got " + describe(value));
    const double number = value.get<double>();
    if (!std::isfinite(number)) fail(full, "expected a finite number");
    if (number < range.min || number > range.max) {
      std::ostringstream what;
      what << "expected " << range.unit << " between " << range.min << " and " << range.max << ", got " << number;
      if (*key_range.hint) what << " (" << key_range.hint << ")";
      fail(full, what.str());
    }
    return number;
  }

  std::optional<int> integer(const json& obj, const std::string& prefix, const char* key, int min, int max) {
    const std::string full = prefix + key;
    if (!obj.contains(key) || obj.at(key).is_null()) return std::nullopt;
    const json& value = obj.at(key);
    if (!value.is_number_integer() && !value.is_number_unsigned())
      fail(full, "expected an integer, got " + describe(value));
    // An unsigned beyond long long's range would wrap to a negative number: said as written.
    const bool huge = value.is_number_unsigned() && value.get<unsigned long long>() > static_cast<unsigned>(max);
    const long long number = huge ? max + 1LL : value.get<long long>();
    if (number < min || number > max) {
      fail(full, "expected an integer between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
                     value.dump());
    }
    return static_cast<int>(number);
  }

  std::optional<bool> boolean(const json& obj, const std::string& prefix, const char* key) {
    if (!obj.contains(key) || obj.at(key).is_null()) return std::nullopt;
    if (!obj.at(key).is_boolean()) fail(prefix + key, "expected true or false, got " + describe(obj.at(key)));
    return obj.at(key).get<bool>();
  }

  std::optional<std::string> string(const json& obj, const std::string& prefix, const char* key,
                                    bool required = false) {
    if (!obj.contains(key) || obj.at(key).is_null()) {
      if (required) fail(prefix + key, "missing; expected a string");
      return std::nullopt;
    }
    if (!obj.at(key).is_string()) fail(prefix + key, "expected a string, got " + describe(obj.at(key)));
    return obj.at(key).get<std::string>();
  }

  template <std::size_t N>
  std::string choice(const json& obj, const std::string& prefix, const char* key,
                     const std::array<const char*, N>& allowed, bool required) {
    const auto value = string(obj, prefix, key, required);
    if (!value) return "";
    for (const char* option : allowed) {
      if (*value == option) return *value;
    }
    fail(prefix + key, "unknown value '" + *value + "'; expected one of: " + names_list(allowed));
  }

  void note_unknown_keys(const json& obj, const std::string& prefix, std::initializer_list<const char*> known) {
    for (const auto& item : obj.items()) {
      const std::string& key = item.key();  // not a structured binding: clang 14 cannot capture one
      if (std::none_of(known.begin(), known.end(), [&key](const char* k) { return key == k; })) {
        warnings.push_back(source_ + ": key '" + prefix + key + "' is not part of the vehicle format; ignored");
      }
    }
  }

  static std::string describe(const json& value) { return describe_json(value); }

  std::vector<std::string> warnings;

 private:
  std::string source_;
};

// A negative f1 is real (a fifth of the EPA 2022 test cars), but the road load it gives must stay a
// resistance: F0 + F1·v + F2·v² > 0 from standstill to kRoadLoadCheckSpeed_kmh.
constexpr double kRoadLoadCheckSpeed_kmh = 300.0;

void check_road_load_positive(const SpecReader& reader, double f0, double f1, double f2) {
  // The minimum of the parabola within [0, the check speed].
  const double at_kmh = f2 > 0.0 ? std::clamp(-f1 / (2.0 * f2), 0.0, kRoadLoadCheckSpeed_kmh)
                                 : (f1 < 0.0 ? kRoadLoadCheckSpeed_kmh : 0.0);
  const double force_n = f0 + f1 * at_kmh + f2 * at_kmh * at_kmh;
  if (force_n > 0.0) return;
  std::ostringstream what;
  what << "the road load F0 + F1·v + F2·v² is " << force_n << " N at " << at_kmh
       << " km/h; expected a resistance above 0 N from 0 to " << kRoadLoadCheckSpeed_kmh << " km/h";
  reader.fail("vehicle.f1_n_per_kmh", what.str());
}

void parse_engine(SpecReader& reader, const json& root, const CategoryRanges& ranges, EngineSpec& spec_engine) {
  const json& engine = reader.section(root, "engine", true);
  const std::string e = "engine.";
  spec_engine.capacity_cc = *reader.number(engine, e, "capacity_cc", ranges.capacity, true);
  spec_engine.rated_power_kw = *reader.number(engine, e, "rated_power_kw", ranges.power, true);
  spec_engine.rated_speed_rpm = reader.number(engine, e, "rated_speed_rpm", kEngineSpeed);
  spec_engine.peak_torque_nm = reader.number(engine, e, "peak_torque_nm", ranges.torque);
  spec_engine.idle_speed_rpm = reader.number(engine, e, "idle_speed_rpm", ranges.idle);
  spec_engine.stroke_mm = reader.number(engine, e, "stroke_mm", kStroke);
  spec_engine.cylinders = reader.integer(engine, e, "cylinders", 1, 16);
  spec_engine.turbo = reader.boolean(engine, e, "turbo");
  if (spec_engine.rated_speed_rpm && spec_engine.idle_speed_rpm &&
      *spec_engine.idle_speed_rpm >= *spec_engine.rated_speed_rpm) {
    reader.fail("engine.idle_speed_rpm", "expected an idle speed below the rated speed");
  }
  reader.note_unknown_keys(engine, e,
                           {"capacity_cc", "rated_power_kw", "rated_speed_rpm", "peak_torque_nm", "idle_speed_rpm",
                            "stroke_mm", "cylinders", "turbo"});
}

// The gear ratios, 1st to top: decreasing, in the category's range and spread, as many as 'gears'.
void parse_gear_ratios(SpecReader& reader, const json& ratios, const CategoryRanges& ranges, VehicleSpec& spec) {
  const std::string t = "transmission.";
  if (!ratios.is_array() || ratios.empty()) reader.fail(t + "ratios", "expected a list of gear ratios, 1st to top");
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    const json& ratio = ratios[i];
    if (!ratio.is_number() || !ranges.ratio.range.contains(ratio.get<double>())) {
      reader.fail(t + "ratios[" + std::to_string(i) + "]",
                  "expected a gear ratio between " + number_text(ranges.ratio.range.min) + " and " +
                      number_text(ranges.ratio.range.max) + ", got " + SpecReader::describe(ratio));
    }
    if (i > 0 && ratio.get<double>() >= ratios[i - 1].get<double>()) {
      reader.fail(t + "ratios[" + std::to_string(i) + "]", "expected ratios decreasing from 1st to top gear");
    }
    spec.transmission.ratios.push_back(ratio.get<double>());
  }
  if (spec.transmission.ratios.front() / spec.transmission.ratios.back() > ranges.max_ratio_spread) {
    reader.fail(t + "ratios", "1st gear " + number_text(spec.transmission.ratios.front()) + " over top gear " +
                                  number_text(spec.transmission.ratios.back()) + " spreads more than " +
                                  number_text(ranges.max_ratio_spread) + " times; expected a " +
                                  std::string(to_string(spec.category)) + "'s gearbox");
  }
  if (spec.transmission.ratios.size() > static_cast<std::size_t>(kMaxGears)) {
    reader.fail(t + "ratios", "expected at most " + std::to_string(kMaxGears) + " gears");
  }
  if (spec.transmission.gears && *spec.transmission.gears != static_cast<int>(spec.transmission.ratios.size())) {
    reader.fail(t + "ratios", "has " + std::to_string(spec.transmission.ratios.size()) + " ratios but 'gears' is " +
                                  std::to_string(*spec.transmission.gears));
  }
}

void parse_transmission(SpecReader& reader, const json& root, const CategoryRanges& ranges, VehicleSpec& spec) {
  const json& transmission = reader.section(root, "transmission", true);
  const std::string t = "transmission.";
  const std::string type =
      reader.choice(transmission, t, "type", std::array{"manual", "automatic", "dct", "cvt"}, true);
  spec.transmission.type = type == "automatic" ? TransmissionType::automatic
                           : type == "dct"     ? TransmissionType::dct
                           : type == "cvt"     ? TransmissionType::cvt
                                               : TransmissionType::manual;
  spec.transmission.gears = reader.integer(transmission, t, "gears", 1, kMaxGears);
  if (transmission.contains("ratios")) parse_gear_ratios(reader, transmission.at("ratios"), ranges, spec);
  spec.transmission.final_drive = reader.number(transmission, t, "final_drive", kFinalDrive);
  spec.transmission.torque_converter = reader.boolean(transmission, t, "torque_converter");
  reader.note_unknown_keys(transmission, t, {"type", "gears", "ratios", "final_drive", "torque_converter"});
}

// The spec's "powertrain": the one place its names are read (the hybrid kinds will join here).
Powertrain read_powertrain(SpecReader& reader, const json& root) {
  const std::string name = reader.choice(root, "", "powertrain", kPowertrainNames, false);
  return name.empty() ? Powertrain::conventional : *powertrain_from_name(name);
}

// An electric spec burns no fuel: a combustion engine, gearbox or fuel in it could not take effect,
// so each is an error (its motor, battery and charger have their own sections). The parameters keep
// its class's generic engine as a stand-in that the electric step does not use.
void use_electric_stand_in(const SpecReader& reader, const json& root, VehicleSpec& spec) {
  for (const char* key : {"fuel", "engine", "transmission"}) {
    if (root.contains(key)) {
      reader.fail(key,
                  "not expected with \"powertrain\": \"electric\" (an electric drive has no engine, "
                  "gearbox or fuel: its sections are \"motor\", \"battery\" and \"charger\"); remove it");
    }
  }
  const VehicleSpec stand_in = generic_class_spec(spec.category);
  spec.fuel = stand_in.fuel;
  spec.engine = stand_in.engine;
  spec.transmission = stand_in.transmission;
}

// The ranges of the electric sections: from a city car's 15 kWh to a truck's 1000 kWh; 48 V to
// 1000 V packs; a moped's 1 kW motor to a truck's 1000 kW; single reductions of 3 to 20 (the EPA
// 2022 electric cars: 4.35 to 12.6).
const KeyRange kBatteryKwh{{1, 1500, "kWh"}, "give kWh (a value above 1500 looks like Wh)"};
const KeyRange kPackVoltage{{24, 1200, "V"}, ""};
const KeyRange kPackResistance{{0.001, 2, "Ω"}, "give ohms (a value above 2 looks like milliohms)"};
const KeyRange kBatteryPower{{1, 2000, "kW"}, ""};
const KeyRange kMotorPower{{1, 1500, "kW"}, "give kW (1 hp = 0.7457 kW)"};
const KeyRange kMotorTorque{{5, 20000, "N·m"}, ""};
const KeyRange kMotorSpeed{{1000, 30000, "rpm"}, ""};
const KeyRange kReduction{{1, 25, "-"}, ""};
const KeyRange kChargerEfficiency{{0.5, 1.0, "fraction"}, "a value above 1 looks like percent: give 0.88"};
const KeyRange kChargerPower{{1, 400, "kW"}, ""};

void parse_battery(SpecReader& reader, const json& root, BatterySpec& battery) {
  const json& section = reader.section(root, "battery", false);
  const std::string b = "battery.";
  battery.capacity_kwh = reader.number(section, b, "capacity_kwh", kBatteryKwh);
  if (const std::string name = reader.choice(section, b, "chemistry", kBatteryChemistryNames, false); !name.empty())
    battery.chemistry = *chemistry_from_name(name);
  battery.voltage_v = reader.number(section, b, "voltage_v", kPackVoltage);
  battery.resistance_ohm = reader.number(section, b, "resistance_ohm", kPackResistance);
  battery.max_discharge_kw = reader.number(section, b, "max_discharge_kw", kBatteryPower);
  battery.max_charge_kw = reader.number(section, b, "max_charge_kw", kBatteryPower);
  reader.note_unknown_keys(
      section, b, {"capacity_kwh", "chemistry", "voltage_v", "resistance_ohm", "max_discharge_kw", "max_charge_kw"});
}

void parse_motor_and_charger(SpecReader& reader, const json& root, VehicleSpec& spec) {
  const json& motor = reader.section(root, "motor", false);
  const std::string m = "motor.";
  spec.motor.rated_power_kw = reader.number(motor, m, "rated_power_kw", kMotorPower);
  spec.motor.peak_torque_nm = reader.number(motor, m, "peak_torque_nm", kMotorTorque);
  spec.motor.max_speed_rpm = reader.number(motor, m, "max_speed_rpm", kMotorSpeed);
  spec.motor.reduction_ratio = reader.number(motor, m, "reduction_ratio", kReduction);
  spec.motor.motor_count = reader.integer(motor, m, "motor_count", 1, 4);
  if (spec.motor.motor_count && spec.powertrain != Powertrain::electric)
    reader.fail("motor.motor_count",
                "expected only with \"powertrain\": \"electric\" (a hybrid's machines are set by its "
                "architecture); remove it");
  reader.note_unknown_keys(motor, m,
                           {"rated_power_kw", "peak_torque_nm", "max_speed_rpm", "reduction_ratio", "motor_count"});
  const json& charger = reader.section(root, "charger", false);
  const std::string c = "charger.";
  spec.charger.efficiency = reader.number(charger, c, "efficiency", kChargerEfficiency);
  spec.charger.power_kw = reader.number(charger, c, "power_kw", kChargerPower);
  reader.note_unknown_keys(charger, c, {"efficiency", "power_kw"});
}

// An electric car's cabin climate: how its heater makes heat (cabin_climate.hpp).
void parse_climate(SpecReader& reader, const json& root, VehicleSpec& spec) {
  const json& climate = reader.section(root, "climate", false);
  if (const std::string name = reader.choice(climate, "climate.", "heating", kCabinHeatingNames, false); !name.empty())
    spec.climate.heating = *cabin_heating_from_name(name);
  reader.note_unknown_keys(climate, "climate.", {"heating"});
}

// The ranges of a hybrid's own keys: motor gears from a belt's 1 to an axle's 25; MG1 of 1 to 500 kW;
// equivalence factors of 0.5 to 10 (the literature's 2–4); a restart's fuel up to 10 g.
const KeyRange kMotorRatio{{0.5, 25, "-"}, ""};
const KeyRange kGeneratorPower{{1, 500, "kW"}, "give kW (1 hp = 0.7457 kW)"};
const KeyRange kEquivalence{{0.5, 10, "-"}, ""};
const KeyRange kSoc{{0, 1, "fraction"}, "a value above 1 looks like percent: give 0.6"};
const KeyRange kStartFuel{{0, 10, "g"}, ""};
const KeyRange kEngineOn{{0, 120, "s"}, ""};

// A hybrid's section "hybrid": each key checked, and the ones its architecture cannot use refused.
void parse_hybrid(SpecReader& reader, const json& root, HybridSpec& hybrid) {
  const json& section = reader.section(root, "hybrid", false);
  const std::string h = "hybrid.";
  if (const std::string a = reader.choice(section, h, "architecture", kHybridArchitectureNames, false); !a.empty())
    hybrid.architecture = architecture_from_name(a);
  if (const std::string m = reader.choice(section, h, "motor_position", kMotorPositionNames, false); !m.empty())
    hybrid.motor_position = motor_position_from_name(m);
  hybrid.motor_ratio = reader.number(section, h, "motor_ratio", kMotorRatio);
  hybrid.generator_power_kw = reader.number(section, h, "generator_power_kw", kGeneratorPower);
  hybrid.equivalence_factor = reader.number(section, h, "equivalence_factor", kEquivalence);
  hybrid.target_soc = reader.number(section, h, "target_soc", kSoc);
  hybrid.min_soc = reader.number(section, h, "min_soc", kSoc);
  hybrid.max_soc = reader.number(section, h, "max_soc", kSoc);
  hybrid.initial_soc = reader.number(section, h, "initial_soc", kSoc);
  hybrid.engine_start_fuel_g = reader.number(section, h, "engine_start_fuel_g", kStartFuel);
  hybrid.min_engine_on_s = reader.number(section, h, "min_engine_on_s", kEngineOn);
  reader.note_unknown_keys(
      section, h,
      {"architecture", "motor_position", "motor_ratio", "generator_power_kw", "equivalence_factor", "target_soc",
       "min_soc", "max_soc", "initial_soc", "engine_start_fuel_g", "min_engine_on_s"});
  const bool split = hybrid.architecture == HybridArchitecture::power_split;
  if (split && hybrid.motor_position)
    reader.fail("hybrid.motor_position",
                "not expected with \"architecture\": \"power_split\" (its motor drives "
                "the planetary's ring); remove it or give \"architecture\": \"parallel\"");
  if (!split && hybrid.generator_power_kw)
    reader.fail("hybrid.generator_power_kw",
                "expected only with \"architecture\": \"power_split\" (a parallel "
                "hybrid has no generator beside its motor); remove it");
  const double low = hybrid.min_soc.value_or(0.0), high = hybrid.max_soc.value_or(1.0);
  if (low >= high) reader.fail("hybrid.min_soc", "expected below hybrid.max_soc");
  for (const auto& [key, value] : {std::pair{"target_soc", hybrid.target_soc}, {"initial_soc", hybrid.initial_soc}}) {
    if (value && (*value < low || *value > high))
      reader.fail(h + key, "expected within the window hybrid.min_soc .. hybrid.max_soc");
  }
}

// The vehicle keys of a 12 V system charged by an alternator could not take effect with a drive
// battery (its DC/DC charges the 12 V side).
void refuse_alternator_keys(SpecReader& reader, const json& root, std::string_view powertrain) {
  if (!root.contains("vehicle") || !root.at("vehicle").is_object()) return;
  for (const char* key : {"alternator_nominal_power_kw", "battery_capacity_ah", "battery_voltage_v", "start_stop"}) {
    if (root.at("vehicle").contains(key))
      reader.fail(std::string("vehicle.") + key,
                  "not expected with \"powertrain\": \"" + std::string(powertrain) +
                      "\" (no alternator or engine start-stop: the drive battery is the section \"battery\"); "
                      "remove it");
  }
}

// The electric sections: each only in a spec it can take effect in ("battery" and "motor" with a
// drive battery, "charger" with a plug, "hybrid" in a hybrid).
void parse_electric_sections(SpecReader& reader, const json& root, VehicleSpec& spec) {
  const bool electric = spec.powertrain == Powertrain::electric;
  const bool hybrid = is_hybrid(spec.powertrain);
  const bool plug = electric || spec.powertrain == Powertrain::plugin_hybrid;
  const std::string name(to_string(spec.powertrain));
  for (const char* key : {"battery", "motor"}) {
    if (root.contains(key) && !electric && !hybrid)
      reader.fail(key,
                  "expected only with \"powertrain\": \"electric\", \"hybrid\" or \"plugin_hybrid\" (a combustion "
                  "car has no drive battery or traction motor); remove it");
  }
  if (root.contains("climate") && !electric)
    reader.fail("climate",
                "expected only with \"powertrain\": \"electric\" (a car with an engine heats its cabin from "
                "the coolant); remove it");
  if (root.contains("charger") && !plug)
    reader.fail("charger", "not expected with \"powertrain\": \"" + name +
                               "\" (only an electric car or a plug-in hybrid is charged at the wall); remove it");
  if (root.contains("hybrid") && !hybrid)
    reader.fail("hybrid", "expected only with \"powertrain\": \"hybrid\" or \"plugin_hybrid\"; remove it");
  if (!electric && !hybrid) return;
  refuse_alternator_keys(reader, root, name);
  parse_battery(reader, root, spec.battery);
  parse_motor_and_charger(reader, root, spec);
  parse_climate(reader, root, spec);
  if (hybrid) parse_hybrid(reader, root, spec.hybrid);
  if (hybrid && spec.transmission.torque_converter.value_or(false))
    reader.fail("transmission.torque_converter",
                "not expected in a hybrid (its launch is electric or through a clutch); remove it");
}

// F0, F1 and F2 together or none; together, a resistance at every speed.
std::optional<RoadLoadSpec> parse_road_load(SpecReader& reader, const json& vehicle, const CategoryRanges& ranges) {
  const std::string v = "vehicle.";
  const auto f0 = reader.number(vehicle, v, "f0_n", ranges.f0);
  const auto f1 = reader.number(vehicle, v, "f1_n_per_kmh", kF1);
  const auto f2 = reader.number(vehicle, v, "f2_n_per_kmh2", ranges.f2);
  if (f0 && f1 && f2) {
    check_road_load_positive(reader, *f0, *f1, *f2);
    return RoadLoadSpec{*f0, *f1, *f2};
  }
  if (f0 || f1 || f2) {
    reader.fail(!f0   ? "vehicle.f0_n"
                : !f1 ? "vehicle.f1_n_per_kmh"
                      : "vehicle.f2_n_per_kmh2",
                "missing; the road load needs all of f0_n, f1_n_per_kmh and f2_n_per_kmh2, or none");
  }
  return std::nullopt;
}

void parse_body(SpecReader& reader, const json& root, const CategoryRanges& ranges, VehicleSpec& spec) {
  const json& vehicle = reader.section(root, "vehicle", true);
  const std::string v = "vehicle.";
  BodySpec& body = spec.vehicle;
  body.mass_kg = reader.number(vehicle, v, "mass_kg", ranges.mass);
  body.test_mass_kg = reader.number(vehicle, v, "test_mass_kg", ranges.mass);
  if (!body.mass_kg && !body.test_mass_kg) {
    reader.fail("vehicle.mass_kg", "missing; expected vehicle.mass_kg or vehicle.test_mass_kg in kg");
  }
  body.max_mass_kg = reader.number(vehicle, v, "max_mass_kg", ranges.mass);
  if (const std::string axles = reader.choice(vehicle, v, "driven_axles", std::array{"front", "rear", "awd"}, false);
      !axles.empty()) {
    body.driven_axles = axles == "awd" ? DrivenAxles::awd : axles == "rear" ? DrivenAxles::rear : DrivenAxles::front;
  }
  body.tyre = reader.string(vehicle, v, "tyre");
  if (body.tyre && !parse_tyre_code(*body.tyre)) {
    reader.fail("vehicle.tyre", "'" + *body.tyre + "' is not a tyre code; expected WIDTH/ASPECT RRIM, e.g. 225/40 R18");
  }
  body.body = reader.string(vehicle, v, "body");
  body.dynamic_radius_mm = reader.number(vehicle, v, "dynamic_radius_mm", kRadius);
  body.start_stop = reader.boolean(vehicle, v, "start_stop");
  body.max_speed_kmh = reader.number(vehicle, v, "max_speed_kmh", kMaxSpeed);
  body.road_load = parse_road_load(reader, vehicle, ranges);
  body.cd = reader.number(vehicle, v, "cd", kCd);
  body.frontal_area_m2 = reader.number(vehicle, v, "frontal_area_m2", kArea);
  body.n_v_ratio_rpm_per_kmh = reader.number(vehicle, v, "n_v_ratio_rpm_per_kmh", kNv);
  body.alternator_nominal_power_kw = reader.number(vehicle, v, "alternator_nominal_power_kw", kAlternator);
  body.battery_capacity_ah = reader.number(vehicle, v, "battery_capacity_ah", ranges.battery_ah);
  body.battery_voltage_v = reader.number(vehicle, v, "battery_voltage_v", kBatteryV);
  body.auxiliary_power_kw = reader.number(vehicle, v, "auxiliary_power_kw", kAuxiliaryPower);
  body.electric_load_w = reader.number(vehicle, v, "electric_load_w", kElectricLoad);
  reader.note_unknown_keys(vehicle, v,
                           {"mass_kg",
                            "test_mass_kg",
                            "max_mass_kg",
                            "driven_axles",
                            "tyre",
                            "body",
                            "dynamic_radius_mm",
                            "start_stop",
                            "max_speed_kmh",
                            "f0_n",
                            "f1_n_per_kmh",
                            "f2_n_per_kmh2",
                            "cd",
                            "frontal_area_m2",
                            "n_v_ratio_rpm_per_kmh",
                            "alternator_nominal_power_kw",
                            "battery_capacity_ah",
                            "battery_voltage_v",
                            "auxiliary_power_kw",
                            "electric_load_w"});
  if (body.mass_kg && body.test_mass_kg && *body.test_mass_kg < *body.mass_kg - 100.0) {
    reader.fail("vehicle.test_mass_kg", "expected the test mass at or above the mass in running order");
  }
}

}  // namespace

VehicleSpecFile parse_vehicle_spec(const std::string& text, const std::string& source) {
  const json root = parse_json_text(text, source);
  SpecReader reader(source);
  if (!root.is_object()) throw InputError(source, "", "expected a JSON object at the top level");
  VehicleSpecFile file;
  VehicleSpec& spec = file.spec;

  spec.id = *reader.string(root, "", "id", true);
  if (spec.id.empty()) reader.fail("id", "expected a non-empty string");
  const std::string category = reader.choice(root, "", "category", kCategoryNames, false);
  if (!category.empty()) spec.category = *category_from_name(category);
  const CategoryRanges& ranges = ranges_for(spec.category);
  reader.note_unknown_keys(root, "",
                           {"id", "category", "powertrain", "fuel", "engine", "transmission", "vehicle", "battery",
                            "motor", "charger", "climate", "hybrid", "provenance", "reference", "notes", "$schema"});
  spec.powertrain = read_powertrain(reader, root);
  if (spec.powertrain == Powertrain::electric) {
    use_electric_stand_in(reader, root, spec);
  } else {
    spec.fuel = reader.choice(root, "", "fuel", std::array{"gasoline", "diesel"}, true) == "diesel"
                    ? FuelType::diesel
                    : FuelType::gasoline;
    parse_engine(reader, root, ranges, spec.engine);
    parse_transmission(reader, root, ranges, spec);
  }
  parse_electric_sections(reader, root, spec);
  parse_body(reader, root, ranges, spec);
  file.warnings = std::move(reader.warnings);
  return file;
}

VehicleSpecFile read_vehicle_spec(const std::filesystem::path& path) {
  return parse_vehicle_spec(read_input_file(path, "vehicle file"), path.string());
}

LoadedVehicle load_vehicle(const std::filesystem::path& path) {
  const std::string text = read_input_file(path, "vehicle file");
  // A calibrated model (*.model.json): its spec's generic model with the fitted values applied.
  const std::string source = path.string();
  const json document = parse_json_text(text, source);
  if (is_model_document(document)) {
    if (!document.contains("spec") || !document.at("spec").is_object()) {
      throw InputError(source, "key 'spec'", "missing; a model file holds the vehicle spec it was calibrated from");
    }
    if (!document.contains("fitted")) throw InputError(source, "key 'fitted'", "missing; expected the fitted values");
    VehicleSpecFile spec = parse_vehicle_spec(document.at("spec").dump(), source + " (spec)");
    GenericCalibration calibration = generic_calibration(spec.spec);
    apply_calibration(parse_calibrated_values(document.at("fitted"), source), calibration.params);
    if (document.contains("effects")) calibration.params.effects = parse_effects(document.at("effects"), source);
    std::vector<std::string> derived = fitted_summary(document);
    derived.insert(derived.end(), calibration.derived.begin(), calibration.derived.end());
    return {std::move(calibration.params), std::move(derived), std::move(spec.warnings)};
  }
  VehicleSpecFile file = parse_vehicle_spec(text, path.string());
  GenericCalibration calibration = generic_calibration(file.spec);
  return {std::move(calibration.params), std::move(calibration.derived), std::move(file.warnings)};
}

}  // namespace lab2road
