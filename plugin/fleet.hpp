// Which model each simulated vehicle gets. In order: the vehicle's own, or its vType's,
// <param key="lab2road.vehicle" value="FILE"/> (FILE relative to the XML file that names it); else a
// fleet mapping file (vType or vTypeDistribution id → FILE, relative to the mapping file); else, with
// on_missing = generic, a generic model for the vClass; else an error naming the vType.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "effects.hpp"
#include "sumo_config.hpp"
#include "vehicle_model.hpp"

namespace lab2road {

enum class OnMissingModel { error, generic };

inline constexpr const char* kVehicleParamKey = "lab2road.vehicle";

struct FleetModel {
  const VehicleParams* params;
  std::string file;  // the model file, or "generic:<vClass>"
};

class Fleet {
 public:
  // Reads the sumocfg's route and additional files for lab2road.vehicle params; `fleet_file` may be empty.
  // `road_load` replaces every model's mass and road load where set.
  Fleet(const std::filesystem::path& sumocfg, const std::filesystem::path& fleet_file, OnMissingModel on_missing,
        const Effects& effects, const RoadLoadOverride& road_load = {});
  // The same from the route and additional files SUMO loaded (as SUMO reports them: every form of
  // configuration and command line), `scenario` naming the scenario in errors; `types_known`: a
  // mapping may name only the types these files define.
  Fleet(const std::string& scenario, const std::vector<std::filesystem::path>& type_files, bool types_known,
        const std::filesystem::path& fleet_file, OnMissingModel on_missing, const Effects& effects,
        const RoadLoadOverride& road_load = {});

  // The model of a vehicle; throws InputError naming the scenario and the vType when it has none.
  FleetModel model_for(const std::string& vehicle_id, const std::string& vtype, const std::string& vclass);

  std::size_t generic_vehicle_count() const { return generic_vehicles_; }
  // Every model file named anywhere, loaded eagerly so that bad files fail before the run.
  void load_all_named();

 private:
  const VehicleParams& load(const std::string& file);
  const VehicleParams& generic_for(const std::string& vclass);

  std::map<std::string, std::string> vtype_files_;    // vType id → model file (absolute)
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
