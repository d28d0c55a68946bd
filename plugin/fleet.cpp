#include "fleet.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "generic_calibration.hpp"
#include "io/input_error.hpp"
#include "io/vehicle_json.hpp"
#include "xml_input.hpp"

namespace lab2road {

namespace {

std::filesystem::path resolve(const std::filesystem::path& base_file, const std::string& value) {
  const std::filesystem::path path(value);
  return (path.is_absolute() ? path : base_file.parent_path() / path).lexically_normal();
}

std::string param_value(const pugi::xml_node& element) {
  for (const pugi::xml_node param : element.children("param")) {
    if (std::string(param.attribute("key").value()) == kVehicleParamKey) return param.attribute("value").value();
  }
  return "";
}

// The generic cars by vClass: what is known of a typical one.
VehicleSpec generic_spec(const std::string& vclass) {
  VehicleSpec spec;
  spec.id = "generic_" + vclass;
  spec.fuel = FuelType::gasoline;
  spec.engine.capacity_cc = 1498;
  spec.engine.rated_power_kw = 96;
  spec.transmission.type = TransmissionType::manual;
  spec.transmission.gears = 6;
  spec.vehicle.mass_kg = 1350;
  spec.vehicle.tyre = "205/55 R16";
  return spec;
}

// SUMO's built-in vTypes (1.15), which a scenario's vehicles get without a type of their own.
constexpr const char* kSumoDefaultTypes[] = {"DEFAULT_VEHTYPE",  "DEFAULT_PEDTYPE",  "DEFAULT_BIKETYPE",
                                             "DEFAULT_TAXITYPE", "DEFAULT_RAILTYPE", "DEFAULT_CONTAINERTYPE"};

// "a, b, c" (at most 20 names, then "…").
std::string list_of(const std::set<std::string>& names) {
  std::string text;
  std::size_t count = 0;
  for (const std::string& name : names) {
    if (count++ == 20) return text + ", ...";
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

bool is_passenger_class(const std::string& vclass) {
  return vclass.empty() || vclass == "passenger" || vclass == "private" || vclass == "taxi" || vclass == "evehicle" ||
         vclass == "custom1" || vclass == "custom2";
}

}  // namespace

// The route and additional files of a sumocfg, as our reader finds them (sumo_config.hpp).
static std::vector<std::filesystem::path> type_files_of(const std::filesystem::path& sumocfg) {
  return fleet_type_files(read_scenario_files(sumocfg));
}

static bool readable_xml(const std::filesystem::path& file) {
  pugi::xml_document doc;
  return static_cast<bool>(load_xml_file(doc, file));
}

Fleet::Fleet(const std::filesystem::path& sumocfg, const std::filesystem::path& fleet_file, OnMissingModel on_missing,
             const Effects& effects, const RoadLoadOverride& road_load)
    : Fleet(sumocfg.string(), type_files_of(sumocfg), readable_xml(sumocfg), fleet_file, on_missing, effects,
            road_load) {}

Fleet::Fleet(const std::string& scenario, const std::vector<std::filesystem::path>& files, bool types_known,
             const std::filesystem::path& fleet_file, OnMissingModel on_missing, const Effects& effects,
             const RoadLoadOverride& road_load)
    : sumocfg_(scenario), on_missing_(on_missing), effects_(effects), road_load_(road_load) {
  // The scenario's types: a mapping may only name these (known only when the sumocfg could be read).
  std::set<std::string> scenario_types(std::begin(kSumoDefaultTypes), std::end(kSumoDefaultTypes));
  std::set<std::string> distribution_ids;
  for (const auto& file : files) {
    pugi::xml_document doc;
    if (!load_xml_file(doc, file)) continue;  // SUMO itself reports unreadable inputs
    for (const pugi::xpath_node found : doc.select_nodes("//vType|//vTypeDistribution")) {
      scenario_types.insert(found.node().attribute("id").value());
    }
    for (const pugi::xpath_node found : doc.select_nodes("//vTypeDistribution")) {
      distribution_ids.insert(found.node().attribute("id").value());
    }
    // A distribution of vTypes defined elsewhere: <vTypeDistribution id="d" vTypes="a b c"/>.
    for (const pugi::xpath_node found : doc.select_nodes("//vTypeDistribution[@vTypes]")) {
      std::string list = found.node().attribute("vTypes").value();
      std::replace(list.begin(), list.end(), ',', ' ');  // SUMO splits the list at spaces and commas
      std::istringstream members(list);
      for (std::string member; members >> member;) {
        distributions_[found.node().attribute("id").value()].push_back(member);
      }
    }
    for (const pugi::xpath_node found : doc.select_nodes("//vType")) {
      const pugi::xml_node vtype = found.node();
      const std::string value = param_value(vtype);
      if (!value.empty()) vtype_files_[vtype.attribute("id").value()] = resolve(file, value).string();
      const pugi::xml_node parent = vtype.parent();
      if (std::string(parent.name()) == "vTypeDistribution") {
        distributions_[parent.attribute("id").value()].push_back(vtype.attribute("id").value());
      }
    }
    for (const char* tag : {"vehicle", "trip", "flow"}) {
      for (const pugi::xml_node vehicle : doc.document_element().children(tag)) {
        const std::string value = param_value(vehicle);
        if (!value.empty()) vehicle_files_[vehicle.attribute("id").value()] = resolve(file, value).string();
      }
    }
  }
  if (!fleet_file.empty()) {
    std::ifstream in(fleet_file);
    if (!in) throw InputError(fleet_file.string(), "", "cannot open the fleet mapping file");
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#' || (line_number == 1 && line.rfind("vtype,", 0) == 0)) continue;
      const auto comma = line.find(',');
      if (comma == std::string::npos || comma == 0 || comma + 1 == line.size()) {
        throw InputError(fleet_file.string(), "line " + std::to_string(line_number),
                         "expected VTYPE,MODEL_FILE[,SHARE] (a vType or vTypeDistribution id, a model file, and the "
                         "share of that vType's vehicles it gets)");
      }
      std::string rest = line.substr(comma + 1);
      double share = 1.0;
      bool has_share = false;
      if (const auto second = rest.find(','); second != std::string::npos) {
        const std::string text = rest.substr(second + 1);
        char* end = nullptr;
        share = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(share > 0.0 && share <= 1.0)) {
          throw InputError(fleet_file.string(), "line " + std::to_string(line_number),
                           "share '" + text + "': expected a share between 0 and 1");
        }
        rest = rest.substr(0, second);
        has_share = true;
      }
      const std::string file = resolve(fleet_file, rest).string();
      const std::string id = line.substr(0, comma);
      if (types_known && !scenario_types.count(id)) {
        throw InputError(fleet_file.string(), "line " + std::to_string(line_number),
                         "vType '" + id + "' is not in the scenario " + sumocfg_ +
                             "; expected one of its vTypes or vTypeDistributions: " + list_of(scenario_types));
      }
      std::vector<std::string> ids{id};
      if (const auto members = distributions_.find(id); members != distributions_.end()) {
        ids.insert(ids.end(), members->second.begin(), members->second.end());
      } else if (distribution_ids.count(id)) {
        // Its vehicles carry a member's type id: a mapping that reaches none of them has no effect.
        throw InputError(fleet_file.string(), "line " + std::to_string(line_number),
                         "vTypeDistribution '" + id + "' has no member vTypes lab2road can read; map its vTypes");
      }
      for (const std::string& target : ids) {
        if (has_share) {
          shared_files_[target].push_back({file, share});
        } else if (target == id) {
          mapped_files_[target] = file;
        } else {
          mapped_files_.try_emplace(target, file);
        }
      }
    }
    for (const auto& [vtype, models] : shared_files_) {
      double total = 0.0;
      for (const auto& [file, share] : models) total += share;
      if (std::abs(total - 1.0) > 1e-6) {
        throw InputError(fleet_file.string(), "vType '" + vtype + "'",
                         "the shares of its models add up to " + std::to_string(total) + "; expected 1");
      }
    }
  }
}

void Fleet::load_all_named() {
  for (const auto* files : {&vtype_files_, &vehicle_files_, &mapped_files_}) {
    for (const auto& [id, file] : *files) load(file);
  }
  for (const auto& [vtype, models] : shared_files_) {
    for (const auto& [file, share] : models) load(file);
  }
}

const VehicleParams& Fleet::load(const std::string& file) {
  auto& slot = models_[file];
  if (!slot) {
    VehicleParams params = load_vehicle(file).params;
    params.effects = combined(params.effects, effects_);
    apply_road_load_override(params.road_load, road_load_);
    slot = std::make_unique<VehicleParams>(std::move(params));
  }
  return *slot;
}

const VehicleParams& Fleet::generic_for(const std::string& vclass) {
  const std::string key = "generic:" + vclass;
  auto& slot = models_[key];
  if (!slot) {
    VehicleParams params = generic_calibration(generic_spec(vclass)).params;
    params.effects = effects_;
    apply_road_load_override(params.road_load, road_load_);
    slot = std::make_unique<VehicleParams>(std::move(params));
  }
  return *slot;
}

FleetModel Fleet::model_for(const std::string& vehicle_id, const std::string& vtype, const std::string& vclass) {
  if (const auto it = vehicle_files_.find(vehicle_id); it != vehicle_files_.end())
    return {&load(it->second), it->second};
  // A flow's vehicles are FLOW.N.
  if (const auto dot = vehicle_id.rfind('.'); dot != std::string::npos) {
    if (const auto it = vehicle_files_.find(vehicle_id.substr(0, dot)); it != vehicle_files_.end()) {
      return {&load(it->second), it->second};
    }
  }
  // Shares: each vehicle of the vType draws its model by a hash of its id, the same in every run.
  if (const auto it = shared_files_.find(vtype); it != shared_files_.end()) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a
    for (const unsigned char c : vehicle_id) hash = (hash ^ c) * 0x100000001b3ULL;
    // FNV's high bits barely move with the last character (FLOW.1, FLOW.2, ...): mixed (splitmix64).
    hash ^= hash >> 30;
    hash *= 0xbf58476d1ce4e5b9ULL;
    hash ^= hash >> 27;
    hash *= 0x94d049bb133111ebULL;
    hash ^= hash >> 31;
    const double u = static_cast<double>(hash >> 11) / 9007199254740992.0;  // [0, 1)
    double cumulative = 0.0;
    for (const auto& [file, share] : it->second) {
      cumulative += share;
      if (u < cumulative) return {&load(file), file};
    }
    return {&load(it->second.back().first), it->second.back().first};
  }
  // The run's --fleet mapping before the scenario's vType params: a what-if (a fleet renewal)
  // replaces the scenario's cars without editing it. A vehicle's own param still wins.
  for (const auto* files : {&mapped_files_, &vtype_files_}) {
    if (const auto it = files->find(vtype); it != files->end()) return {&load(it->second), it->second};
  }
  if (on_missing_ == OnMissingModel::generic && is_passenger_class(vclass)) {
    ++generic_vehicles_;
    return {&generic_for("passenger"), "generic:passenger"};
  }
  throw InputError(sumocfg_, "vType '" + vtype + "'",
                   "vehicle '" + vehicle_id + "' of vType '" + vtype + "' (vClass " + vclass +
                       ") has no model: give the vType <param key=\"lab2road.vehicle\" value=\"FILE\"/>, map it "
                       "in --fleet, or use --on-missing generic" +
                       (is_passenger_class(vclass) ? "" : " (generic models exist for passenger cars only)"));
}

}  // namespace lab2road
