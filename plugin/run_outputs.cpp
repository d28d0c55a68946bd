#include "run_outputs.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/output_text.hpp"

namespace lab2road {

namespace {

// Enough digits that sums read back agree to 1e-12.
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", value);
  return text;
}

double gkm(const Totals& totals) { return totals.distance_km > 0.0 ? totals.co2_g / totals.distance_km : 0.0; }
double sumo_gkm(const Totals& totals) { return totals.distance_km > 0.0 ? totals.sumo_co2_g / totals.distance_km : 0.0; }

std::string meandata_edge(const std::string& id, const Totals& e) {
  return "        <edge id=\"" + xml_attribute(id) + "\" sampledSeconds=\"" + number(e.vehicle_s) + "\" CO2_abs=\"" +
         number(e.co2_g * 1000.0) + "\" fuel_abs=\"" + number(e.fuel_g * 1000.0) + "\" co2_g=\"" + number(e.co2_g) +
         "\" co2_gkm=\"" + number(gkm(e)) + "\" distance_km=\"" + number(e.distance_km) + "\"/>\n";
}

const char* status_text(const TripRecord& trip) { return trip.status == TripStatus::arrived ? "arrived" : "running_at_end"; }

}  // namespace

void prepare_run_outputs(const std::filesystem::path& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir)) {
    throw std::runtime_error(out_dir.string() + ": cannot create the output directory" +
                             (error ? ": " + error.message() : std::string(" (a file is in the way)")));
  }
  std::filesystem::remove(out_dir / "summary.json", error);
  if (error)
    throw std::runtime_error((out_dir / "summary.json").string() +
                             ": cannot remove the old summary: " + error.message());
  remove_stale_temporaries(out_dir);
}

nlohmann::json environment_json(const RunEnvironment& environment) {
  nlohmann::json road_load = nullptr;
  if (const auto& c = environment.road_load_override.coefficients) {
    road_load = {{"f0_n", c->f0_n}, {"f1_n_per_kmh", c->f1_n_per_kmh}, {"f2_n_per_kmh2", c->f2_n_per_kmh2}};
  }
  const auto& mass = environment.road_load_override.mass_kg;
  return {{"interval_s", environment.interval_s},
          {"mass_kg_override", mass ? nlohmann::json(*mass) : nlohmann::json(nullptr)},
          {"road_load_override", road_load},
          {"ambient_c", environment.ambient_c},
          {"altitude_offset_m", environment.altitude_offset_m},
          {"start_coolant_c", environment.departure_coolant_c()},
          {"effects", environment.effect_assignments},
          {"fleet", environment.fleet_file.string()},
          {"on_missing", environment.on_missing == OnMissingModel::generic ? "generic" : "error"}};
}

std::string edges_csv::header() {
  std::string text;
  for (const char* column : kColumns) {
    if (!text.empty()) text += ',';
    text += column;
  }
  return text;
}

void write_run_outputs(const std::filesystem::path& out_dir, const Accounting& accounting, nlohmann::json summary,
                       const RunReport& report, std::size_t generic_model_vehicles, bool with_sumo_co2) {
  summary["simulated_s"] = report.simulated_s;
  summary["wall_s"] = report.wall_s;
  summary["vehicle_steps"] = report.vehicle_steps;
  summary["power_limited_s"] = report.power_limited_s;
  summary["counts"]["generic_model_vehicles"] = generic_model_vehicles;
  // SUMO's CO2 beside ours, when compared: two more columns or attributes.
  const std::string sumo_header = with_sumo_co2 ? ",sumo_co2_g,sumo_co2_gkm" : "";
  const auto sumo_cells = [with_sumo_co2](const Totals& t) {
    std::string cells;
    if (with_sumo_co2) cells.append(",").append(number(t.sumo_co2_g)).append(",").append(number(sumo_gkm(t)));
    return cells;
  };
  const auto edge_xml = [with_sumo_co2](const std::string& id, const Totals& t) {
    std::string xml = meandata_edge(id, t);
    if (with_sumo_co2) {
      xml.insert(xml.size() - 3, " sumo_CO2_abs=\"" + number(t.sumo_co2_g * 1000.0) + "\" sumo_co2_gkm=\"" +
                                     number(sumo_gkm(t)) + "\"");
    }
    return xml;
  };
  prepare_run_outputs(out_dir);
  const double interval_s = accounting.interval_s();
  std::ostringstream edges, network, edgedata, edgedata_total;
  std::vector<Totals> edge_totals(accounting.edge_ids().size());
  edges << edges_csv::header() << sumo_header << "\n";
  network << "interval_begin_s,interval_end_s,co2_g,fuel_g,distance_km,vehicle_s,co2_gkm" << sumo_header << "\n";
  const char* header =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- lab2road per-edge CO2: CO2_abs and fuel_abs in mg (as SUMO's emission meandata), co2_g in g,\n"
      "     co2_gkm in g per vehicle-km, distance_km, sampledSeconds in vehicle-seconds. -->\n"
      "<meandata>\n";
  edgedata << header;
  edgedata_total << header;
  Totals total;
  for (std::size_t interval = 0; interval < accounting.interval_count(); ++interval) {
    const std::string begin = number(static_cast<double>(interval) * interval_s);
    const std::string end = number(static_cast<double>(interval + 1) * interval_s);
    const Totals& net = accounting.network(interval);
    network << begin << ',' << end << ',' << number(net.co2_g) << ',' << number(net.fuel_g) << ','
            << number(net.distance_km) << ',' << number(net.vehicle_s) << ',' << number(gkm(net)) << sumo_cells(net)
            << '\n';
    total.add(net);
    edgedata << "    <interval begin=\"" << begin << "\" end=\"" << end << "\" id=\"lab2road\">\n";
    for (std::size_t edge = 0; edge < accounting.edge_ids().size(); ++edge) {
      const Totals& e = accounting.edge(interval, edge);
      if (e.vehicle_s <= 0.0) continue;
      const std::string& id = accounting.edge_ids()[edge];
      edges << begin << ',' << end << ',' << csv_field(id) << ',' << number(e.co2_g) << ',' << number(e.fuel_g) << ','
            << number(e.distance_km) << ',' << number(e.vehicle_s) << ',' << number(gkm(e)) << sumo_cells(e) << '\n';
      edgedata << edge_xml(id, e);
      edge_totals[edge].add(e);
    }
    edgedata << "    </interval>\n";
  }
  edgedata << "</meandata>\n";
  edgedata_total << "    <interval begin=\"0\" end=\"" << number(static_cast<double>(accounting.interval_count()) * interval_s)
                 << "\" id=\"lab2road_total\">\n";
  for (std::size_t edge = 0; edge < edge_totals.size(); ++edge) {
    if (edge_totals[edge].vehicle_s > 0.0) edgedata_total << edge_xml(accounting.edge_ids()[edge], edge_totals[edge]);
  }
  edgedata_total << "    </interval>\n</meandata>\n";

  std::ostringstream vehicles;
  vehicles << "vehicle,vtype,model,depart_s,arrival_s,distance_km,co2_g,co2_gkm,fuel_g,cold_co2_share,status,teleports"
           << sumo_header << "\n";
  std::size_t arrived = 0, running = 0, teleports = 0;
  for (const TripRecord& trip : accounting.trips()) {
    const Totals& t = trip.totals;
    vehicles << csv_field(trip.vehicle_id) << ',' << csv_field(trip.vtype) << ',' << csv_field(trip.model_file) << ','
             << number(trip.depart_s) << ',' << (trip.status == TripStatus::arrived ? number(trip.arrival_s) : "")
             << ',' << number(t.distance_km) << ',' << number(t.co2_g) << ',' << number(gkm(t)) << ','
             << number(t.fuel_g) << ',' << number(t.co2_g > 0.0 ? trip.cold_co2_g / t.co2_g : 0.0) << ','
             << status_text(trip) << ',' << trip.teleports << sumo_cells(t) << '\n';
    (trip.status == TripStatus::arrived ? arrived : running) += 1;
    teleports += static_cast<std::size_t>(trip.teleports);
  }

  summary["partial"] = report.partial;
  summary["partial_reason"] = report.partial ? nlohmann::json(report.partial_reason) : nlohmann::json(nullptr);
  summary["totals"] = {{"co2_g", total.co2_g},
                       {"fuel_g", total.fuel_g},
                       {"distance_km", total.distance_km},
                       {"vehicle_s", total.vehicle_s},
                       {"co2_gkm", gkm(total)}};
  if (with_sumo_co2) {
    summary["totals"]["sumo_co2_g"] = total.sumo_co2_g;
    summary["totals"]["sumo_co2_gkm"] = sumo_gkm(total);
  }
  summary["counts"]["vehicles"] = accounting.trips().size();
  summary["counts"]["arrived"] = arrived;
  summary["counts"]["running_at_end"] = running;
  summary["counts"]["teleports"] = teleports;
  summary["counts"]["edges"] = accounting.edge_ids().size();

  const std::pair<const char*, std::string> files[] = {{"edges.csv", edges.str()},
                                                       {"network.csv", network.str()},
                                                       {"vehicles.csv", vehicles.str()},
                                                       {"edgedata.xml", edgedata.str()},
                                                       {"edgedata_total.xml", edgedata_total.str()}};
  for (const auto& [name, content] : files) {
    write_file_atomically(out_dir / name, content);
    summary["files"][name] = content.size();
  }
  // Last: a complete summary.json says the other files are complete.
  write_file_atomically(out_dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace lab2road
