// Which model each simulated vehicle gets. In order: the vehicle's own, or its vType's,
// <param key="lab2road.vehicle" value="FILE"/> (FILE relative to the XML file that names it); else a
// fleet mapping file (vType or vTypeDistribution id → FILE, relative to the mapping file); else by its
// class (docs/sumo.md, "Vehicle classes"): an electric vehicle the generic electric model of its class
// (wall energy, no tailpipe CO2), a bicycle, a
// pedestrian or a train is left out and counted, and a road vehicle gets, with on_missing = generic,
// the generic model of its class, with on_missing = sumo SUMO's model of its emission class; else an
// error naming the vType.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "effects.hpp"
#include "sumo_config.hpp"
#include "vehicle_model.hpp"
#include "vehicle_spec.hpp"

namespace lab2road {

enum class OnMissingModel { error, generic, sumo };

inline constexpr const char* kVehicleParamKey = "lab2road.vehicle";

// How a vehicle is accounted.
enum class Treatment {
  modelled,  // our model's CO2
  electric,  // an electric model: electricity, no tailpipe CO2
  sumo,      // SUMO's model of its emission class (the controller reads the CO2 per step)
  excluded,  // not a motor road vehicle: left out of the accounting, counted
};

// What a vehicle's vClass and emission class say it is.
struct VehicleClass {
  Treatment treatment = Treatment::modelled;  // modelled (a road vehicle), electric or excluded
  std::optional<VehicleCategory> category;    // the road class; none: the vType does not say
};
// vClass first; `ignoring`, `custom1`, `custom2` (and an unknown one) from the emission class.
VehicleClass classify_vehicle(const std::string& vclass, const std::string& emission_class);
// SUMO's electric emission models (Energy, MMPEVEM, Zero) and HBEFA's zero class.
bool is_electric_emission_class(const std::string& emission_class);
// A road class from an emission class name (HBEFA, PHEMlight): PC/P_ car, LDV/LCV van, HDV/HGV/RT
// truck, TT tractor-trailer, Bus/UBus, Coach, MC motorcycle, MOP moped; none when it says none.
std::optional<VehicleCategory> category_of_emission_class(const std::string& emission_class);

struct FleetModel {
  const VehicleParams* params;  // null when excluded; for sumo, the class's generic (its engine state
                                // only: CO2 and fuel come from SUMO)
  std::string file;             // the model file, "generic:<class>", "generic:electric_<class>[:<kWh>kWh]",
                                // "sumo:<emission class>" or "excluded"
  std::string vehicle_class;    // what the vehicle is counted as: a class name (kCategoryNames), electric_<class>,
                                // or, excluded, its vClass
  Treatment treatment = Treatment::modelled;
};

class Fleet {
 public:
  // Reads the sumocfg's route and additional files for lab2road.vehicle params; `fleet_file` may be empty.
  // `road_load` replaces every model's mass and road load where set; a car's, so a model of another
  // class is an error.
  Fleet(const std::filesystem::path& sumocfg, const std::filesystem::path& fleet_file, OnMissingModel on_missing,
        const Effects& effects, const RoadLoadOverride& road_load = {});
  // The same from the route and additional files SUMO loaded (as SUMO reports them: every form of
  // configuration and command line), `scenario` naming the scenario in errors; `types_known`: a
  // mapping may name only the types these files define.
  Fleet(const std::string& scenario, const std::vector<std::filesystem::path>& type_files, bool types_known,
        const std::filesystem::path& fleet_file, OnMissingModel on_missing, const Effects& effects,
        const RoadLoadOverride& road_load = {});

  // The model of a vehicle; throws InputError naming the scenario and the vType when it has none.
  // `emission_class` is SUMO's for the vType (empty: unknown, e.g. a replay).
  FleetModel model_for(const std::string& vehicle_id, const std::string& vtype, const std::string& vclass,
                       const std::string& emission_class = "");

  // The vType's lab2road.vehicle param as SUMO loaded it (`VehicleType::getParameter`, asked once per
  // vType when its first vehicle departs), so that every form SUMO reads counts: SUMO's value wins
  // over our reading of the files, which stays for what must be known before SUMO starts (a bad
  // model file fails at once) and for replay, where no SUMO runs. The value our reading found for
  // the vType keeps its resolution against the file that holds it; another is resolved against
  // `base_dir` (the configuration's folder). Empty: SUMO's vType has no such param.
  void set_sumo_vtype_param(const std::string& vtype, const std::string& value, const std::filesystem::path& base_dir);
  bool has_sumo_vtype_param(const std::string& vtype) const { return sumo_vtypes_.count(vtype) > 0; }

  std::size_t generic_vehicle_count() const { return generic_vehicles_; }
  // Every model file named anywhere, loaded eagerly so that bad files fail before the run.
  void load_all_named();

 private:
  // What the scenario's files define: a mapping may name only these (when `known`).
  struct ScenarioTypes {
    std::set<std::string> ids, distribution_ids;
    bool known = false;
  };
  // A route or additional file's vTypes, distributions and model params.
  void read_type_file(const std::filesystem::path& file, ScenarioTypes& types);
  // The mapping file: VTYPE,MODEL_FILE[,SHARE] lines, the shares of a vType adding up to 1.
  void read_mapping_file(const std::filesystem::path& fleet_file, const ScenarioTypes& types);
  // One line's vType (a distribution: and its members) to its model file, or to a share of it.
  void add_mapping(const std::string& id, const std::string& file, std::optional<double> share,
                   const ScenarioTypes& types, const std::filesystem::path& fleet_file, int line_number);
  const VehicleParams& load(const std::string& file);
  void apply_car_override(VehicleParams& params, const std::string& model) const;
  const VehicleParams& generic_for(VehicleCategory category);
  // The class's generic vehicle with an electric powertrain (docs/sumo.md, "Vehicle classes"); the
  // battery's usable capacity SUMO's vType gives, when it gives one.
  const VehicleParams& generic_electric_for(VehicleCategory category, std::optional<double> capacity_kwh,
                                            std::string& key);
  FleetModel by_class(const std::string& vehicle_id, const std::string& vtype, const std::string& vclass,
                      const std::string& emission_class);

  std::map<std::string, std::string> vtype_files_;    // vType id → model file (absolute)
  std::map<std::string, std::string> vtype_values_;   // vType id → its param as written in the file
  std::map<std::string, double> vtype_battery_kwh_;   // vType id → SUMO's battery device capacity
  std::set<std::string> sumo_vtypes_;                 // the vTypes whose param SUMO has given
  std::map<std::string, std::string> vehicle_files_;  // vehicle or flow id → model file
  std::map<std::string, std::string> mapped_files_;   // from the fleet mapping file
  std::map<std::string, std::vector<std::pair<std::string, double>>> shared_files_;  // vType → (model, share)
  std::map<std::string, std::vector<std::string>> distributions_;  // vTypeDistribution → member vTypes
  std::map<std::string, std::unique_ptr<VehicleParams>> models_;
  std::string sumocfg_;
  OnMissingModel on_missing_;
  Effects effects_;
  RoadLoadOverride road_load_;
  std::size_t generic_vehicles_ = 0;
};

}  // namespace lab2road
