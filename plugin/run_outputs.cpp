#include "run_outputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "enum_names.hpp"
#include "io/atomic_file.hpp"
#include "io/output_text.hpp"
#include "io/text_format.hpp"

namespace lab2road {

namespace {

// Enough digits that sums read back agree to 1e-12.
std::string number(double value) { return format("%.15g", value); }

double gkm(const Totals& totals) { return totals.distance_km > 0.0 ? totals.co2_g / totals.distance_km : 0.0; }
double sumo_gkm(const Totals& totals) {
  return totals.distance_km > 0.0 ? totals.sumo_co2_g / totals.distance_km : 0.0;
}

// One edge of SUMO's emission meandata (meandata_file.xsd), as SUMO's own emission edgeData computes
// it: CO2_abs and fuel_abs in mg; with the edge's length, CO2_normed/fuel_normed in g/km/h (per km of
// edge and hour of interval) and CO2_perVeh/fuel_perVeh in mg per vehicle over the whole edge.
// `fuel_g`, `electricity_wh` NaN: none (SUMO's model when compared gives CO2 only).
std::string meandata_edge(const std::string& id, const Totals& e, double co2_g, double fuel_g, double electricity_wh,
                          double period_s, double length_m) {
  const double distance_m = e.distance_km * 1000.0;
  std::string xml = "        <edge id=\"" + xml_attribute(id) + "\" sampledSeconds=\"" + number(e.vehicle_s) + "\"";
  if (e.vehicle_s > 0.0) xml += " speed=\"" + number(distance_m / e.vehicle_s) + "\"";
  if (length_m > 0.0 && distance_m > 0.0) xml += " traveltime=\"" + number(length_m * e.vehicle_s / distance_m) + "\"";
  const auto pollutant = [&](const char* name, double value_g) {
    if (std::isnan(value_g)) return;
    const double mg = value_g * 1000.0;
    xml += std::string(" ") + name + "_abs=\"" + number(mg) + "\"";
    if (length_m > 0.0 && period_s > 0.0)
      xml += std::string(" ") + name + "_normed=\"" + number(mg * 3600.0 / (period_s * length_m)) + "\"";
    if (length_m > 0.0 && distance_m > 0.0)
      xml += std::string(" ") + name + "_perVeh=\"" + number(mg * length_m / distance_m) + "\"";
  };
  pollutant("CO2", co2_g);
  pollutant("fuel", fuel_g);
  // SUMO's electricity_* are in Wh (not mg) and non-negative in its schema: an edge where recuperation
  // gave back more than was drawn has its signed value in edges.csv only.
  if (!std::isnan(electricity_wh) && electricity_wh >= 0.0) {
    xml += " electricity_abs=\"" + number(electricity_wh) + "\"";
    if (length_m > 0.0 && period_s > 0.0)
      xml += " electricity_normed=\"" + number(electricity_wh * 3600.0 / (period_s * length_m)) + "\"";
    if (length_m > 0.0 && distance_m > 0.0)
      xml += " electricity_perVeh=\"" + number(electricity_wh * length_m / distance_m) + "\"";
  }
  return xml + "/>\n";
}

// A meandata file per interval, or (total) one interval over the whole run; ours, or SUMO's model's CO2.
std::string meandata_document(const Accounting& accounting, const EdgeLengthFunction& edge_length_m, bool total,
                              bool sumo) {
  const double interval_s = accounting.interval_s();
  const std::string id = std::string(sumo ? "sumo" : "lab2road") + (total ? "_total" : "");
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- lab2road per-edge " +
      std::string(sumo ? "CO2 of SUMO's own model (compare-sumo)" : "CO2, fuel and electricity") +
      " as SUMO's emission meandata (meandata_file.xsd):\n"
      "     *_abs in mg, *_normed in g/km/h, *_perVeh in mg per vehicle over the edge (electricity_*: Wh at\n"
      "     the wall, Wh/km/h, Wh; left out where negative), sampledSeconds in vehicle-seconds, speed in m/s,\n"
      "     traveltime in s. Per edge co2_g, distance_km, co2_gkm, electricity_wh: edges.csv. -->\n"
      "<meandata>\n";
  const auto length_of = [&](std::size_t edge) {
    return edge_length_m ? edge_length_m(accounting.edge_ids()[edge]) : 0.0;
  };
  const auto edge_line = [&](std::size_t edge, const Totals& e, double period_s) {
    return meandata_edge(accounting.edge_ids()[edge], e, sumo ? e.sumo_co2_g : e.co2_g, sumo ? std::nan("") : e.fuel_g,
                         sumo ? std::nan("") : e.electricity_wh, period_s, length_of(edge));
  };
  const std::size_t intervals = accounting.interval_count(), edges = accounting.edge_ids().size();
  if (total) {
    const double period_s = static_cast<double>(intervals) * interval_s;
    xml += "    <interval begin=\"0\" end=\"" + number(period_s) + "\" id=\"" + id + "\">\n";
    for (std::size_t edge = 0; edge < edges; ++edge) {
      Totals sum;
      for (std::size_t interval = 0; interval < intervals; ++interval) sum.add(accounting.edge(interval, edge));
      if (sum.vehicle_s > 0.0) xml += edge_line(edge, sum, period_s);
    }
    return xml + "    </interval>\n</meandata>\n";
  }
  for (std::size_t interval = 0; interval < intervals; ++interval) {
    xml += "    <interval begin=\"" + number(static_cast<double>(interval) * interval_s) + "\" end=\"" +
           number(static_cast<double>(interval + 1) * interval_s) + "\" id=\"" + id + "\">\n";
    for (std::size_t edge = 0; edge < edges; ++edge) {
      const Totals& e = accounting.edge(interval, edge);
      if (e.vehicle_s > 0.0) xml += edge_line(edge, e, interval_s);
    }
    xml += "    </interval>\n";
  }
  return xml + "</meandata>\n";
}

// A sumo-gui settings file (-g view.xml) that colours the edges by CO2_normed of edgedata_total.xml
// (g of CO2 per km of road and hour) with a colour legend: green at 0, yellow at the median edge, red
// at the 95th percentile (2 significant digits). Empty without edge lengths (no CO2_normed then).
// laneEdgeMode 33 is "by edgeData (numerical, streetwise)" in SUMO 1.15's list of edge colourings.
std::string gui_settings(const Accounting& accounting, const EdgeLengthFunction& edge_length_m) {
  if (!edge_length_m) return "";
  const double period_s = static_cast<double>(accounting.interval_count()) * accounting.interval_s();
  std::vector<double> normed;
  for (std::size_t edge = 0; edge < accounting.edge_ids().size(); ++edge) {
    Totals sum;
    for (std::size_t interval = 0; interval < accounting.interval_count(); ++interval)
      sum.add(accounting.edge(interval, edge));
    const double length_m = edge_length_m(accounting.edge_ids()[edge]);
    if (sum.vehicle_s > 0.0 && length_m > 0.0 && period_s > 0.0)
      normed.push_back(sum.co2_g * 1000.0 * 3600.0 / (period_s * length_m));
  }
  if (normed.empty()) return "";
  std::sort(normed.begin(), normed.end());
  const auto quantile = [&](double q) {
    const double value = normed[static_cast<std::size_t>(q * static_cast<double>(normed.size() - 1))];
    return std::strtod(format("%.2g", value).c_str(), nullptr);
  };
  const double middle = quantile(0.5);
  const double high = std::max(quantile(0.95), middle * 1.01 + 1e-9);
  // No double hyphen inside an XML comment: the option names are spelled out without theirs.
  return "<!-- lab2road: open with sumo-gui, options n NET, edgedata-files edgedata_total.xml, g view.xml;\n"
         "     edges coloured by CO2_normed (g CO2 per km of road and hour over the run). -->\n"
         "<viewsettings>\n"
         "    <scheme name=\"lab2road CO2\">\n"
         "        <edges laneEdgeMode=\"33\" edgeData=\"CO2_normed\" widthExaggeration=\"2.00\">\n"
         "            <colorScheme name=\"by edgeData (numerical, streetwise)\" interpolated=\"1\">\n"
         "                <entry color=\"0,170,0\" threshold=\"0\"/>\n"
         "                <entry color=\"255,200,0\" threshold=\"" +
         number(middle) +
         "\"/>\n"
         "                <entry color=\"200,0,0\" threshold=\"" +
         number(high) +
         "\"/>\n"
         "            </colorScheme>\n"
         "        </edges>\n"
         "        <legend showSizeLegend=\"1\" showColorLegend=\"1\"/>\n"
         "    </scheme>\n"
         "</viewsettings>\n";
}

// SUMO 1.15's vehicle colourings, by index (vehicleMode): 32 is "by param (numerical)", whose key
// sumo-gui reads from the `vehicleParam` attribute of <edges> (as it saves its own settings).
constexpr int kVehicleModeByParamNumerical = 32;
constexpr std::array<const char*, 7> kVehicleBinColours{"0,170,0",   "110,200,0", "200,220,0", "255,200,0",
                                                        "255,140,0", "240,70,0",  "200,0,0"};

const char* status_text(const TripRecord& trip) {
  return trip.status == TripStatus::arrived ? "arrived" : "running_at_end";
}

struct ClassTotals {
  std::size_t vehicles = 0;
  Totals totals;
};

// Ordered by class name: outputs are reproducible.
std::map<std::string, ClassTotals> totals_by_class(const Accounting& accounting) {
  std::map<std::string, ClassTotals> classes;
  for (const TripRecord& trip : accounting.trips()) {
    ClassTotals& c = classes[trip.vehicle_class];
    ++c.vehicles;
    c.totals.add(trip.totals);
  }
  return classes;
}

const char* on_missing_text(OnMissingModel on_missing) {
  switch (on_missing) {
    case OnMissingModel::generic:
      return "generic";
    case OnMissingModel::sumo:
      return "sumo";
    case OnMissingModel::error:
      break;
  }
  return "error";
}

}  // namespace

int vehicle_co2_colours::bin(double co2_gps) {
  return static_cast<int>(std::upper_bound(kBinEdges_gps.begin(), kBinEdges_gps.end(), co2_gps) -
                          kBinEdges_gps.begin());
}

std::string vehicle_co2_colours::gui_settings() {
  std::string entries = format("                <entry color=\"%s\" threshold=\"0\"/>\n", kVehicleBinColours[0]);
  for (std::size_t k = 0; k < kBinEdges_gps.size(); ++k) {
    entries +=
        format("                <entry color=\"%s\" threshold=\"%g\"/>\n", kVehicleBinColours[k + 1], kBinEdges_gps[k]);
  }
  // No double hyphen inside an XML comment: the option is named without its dashes.
  return format(
      "<!-- lab2road gui: vehicles coloured by their CO2 rate (vehicle parameter %s, g/s), legend on.\n"
      "     sumo-gui loads it as its gui-settings-file. -->\n"
      "<viewsettings>\n"
      "    <scheme name=\"lab2road vehicle CO2\">\n"
      "        <edges vehicleParam=\"%s\"/>\n"
      "        <vehicles vehicleMode=\"%d\">\n"
      "            <colorScheme name=\"by param (numerical)\" interpolated=\"0\">\n"
      "%s"
      "            </colorScheme>\n"
      "        </vehicles>\n"
      "        <legend showSizeLegend=\"1\" showColorLegend=\"0\" showVehicleColorLegend=\"1\"/>\n"
      "    </scheme>\n"
      "</viewsettings>\n",
      kParameter, kParameter, kVehicleModeByParamNumerical, entries);
}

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
          {"ac", enum_name(kAcModeNames, environment.air_conditioning)},
          {"humidity_pct", 100.0 * environment.relative_humidity},
          {"altitude_offset_m", environment.altitude_offset_m},
          {"start_coolant_c", environment.departure_coolant_c()},
          {"effects", environment.effect_assignments},
          {"fleet", environment.fleet_file.string()},
          {"on_missing", on_missing_text(environment.on_missing)},
          {"grid_co2_g_per_kwh", environment.grid_co2_g_per_kwh}};
}

std::vector<std::string> class_summary_lines(const Accounting& accounting) {
  std::vector<std::string> lines;
  for (const auto& [name, c] : totals_by_class(accounting)) {
    std::string line = format("  %s: %zu vehicles, %.1f km, %.1f kg CO2 (%.0f g/km)", name, c.vehicles,
                              c.totals.distance_km, c.totals.co2_g / 1000.0, gkm(c.totals));
    if (c.totals.electricity_wh != 0.0) line += format(", %.1f kWh at the wall", c.totals.electricity_wh / 1000.0);
    lines.push_back(std::move(line));
  }
  for (const auto& [vclass, count] : accounting.excluded()) {
    lines.push_back(format("  %s: %zu left out (not a motor road vehicle)", vclass, count));
  }
  return lines;
}

std::string edges_csv::header() {
  std::string text;
  for (const char* column : kColumns) {
    if (!text.empty()) text += ',';
    text += column;
  }
  return text;
}

namespace {

// SUMO's CO2 beside ours, when compared: two more columns.
struct SumoColumns {
  bool shown;
  std::string header() const { return shown ? ",sumo_co2_g,sumo_co2_gkm" : ""; }
  std::string cells(const Totals& t) const {
    std::string cells;
    if (shown) cells.append(",").append(number(t.sumo_co2_g)).append(",").append(number(sumo_gkm(t)));
    return cells;
  }
};

// The electric vehicles' energy and its grid CO2, last in every table.
struct ElectricColumns {
  double grid_co2_g_per_kwh;
  static std::string header() {
    std::string header(",");
    header.append(edges_csv::kElectricity_wh).append(",").append(edges_csv::kElectricityCo2_g);
    return header;
  }
  double co2_g(const Totals& t) const { return grid_co2_g_per_kwh * t.electricity_wh / 1000.0; }
  std::string cells(const Totals& t) const {
    std::string cells(",");  // appended: g++ 12 warns falsely on "," + std::string (-Wrestrict)
    cells.append(number(t.electricity_wh)).append(",").append(number(co2_g(t)));
    return cells;
  }
};

struct TableTexts {
  std::string edges, network;
  Totals total;  // over every interval
};

// edges.csv (one row per edge and interval with vehicles on it) and network.csv (one per interval).
TableTexts edge_and_network_tables(const Accounting& accounting, const SumoColumns& sumo,
                                   const ElectricColumns& electric) {
  const double interval_s = accounting.interval_s();
  std::ostringstream edges, network;
  edges << edges_csv::header() << sumo.header() << electric.header() << "\n";
  network << "interval_begin_s,interval_end_s,co2_g,fuel_g,distance_km,vehicle_s,co2_gkm" << sumo.header()
          << electric.header() << "\n";
  TableTexts tables;
  for (std::size_t interval = 0; interval < accounting.interval_count(); ++interval) {
    const std::string begin = number(static_cast<double>(interval) * interval_s);
    const std::string end = number(static_cast<double>(interval + 1) * interval_s);
    const Totals& net = accounting.network(interval);
    network << begin << ',' << end << ',' << number(net.co2_g) << ',' << number(net.fuel_g) << ','
            << number(net.distance_km) << ',' << number(net.vehicle_s) << ',' << number(gkm(net)) << sumo.cells(net)
            << electric.cells(net) << '\n';
    tables.total.add(net);
    for (std::size_t edge = 0; edge < accounting.edge_ids().size(); ++edge) {
      const Totals& e = accounting.edge(interval, edge);
      if (e.vehicle_s <= 0.0) continue;
      const std::string& id = accounting.edge_ids()[edge];
      edges << begin << ',' << end << ',' << csv_field(id) << ',' << number(e.co2_g) << ',' << number(e.fuel_g) << ','
            << number(e.distance_km) << ',' << number(e.vehicle_s) << ',' << number(gkm(e)) << sumo.cells(e)
            << electric.cells(e) << '\n';
    }
  }
  tables.edges = edges.str();
  tables.network = network.str();
  return tables;
}

struct TripCounts {
  std::size_t arrived = 0, running = 0, teleports = 0;
};

// vehicles.csv: one row per trip.
std::string vehicles_table(const Accounting& accounting, const SumoColumns& sumo, const ElectricColumns& electric,
                           TripCounts& counts) {
  std::ostringstream vehicles;
  vehicles << "vehicle,vtype,model,depart_s,arrival_s,distance_km,co2_g,co2_gkm,fuel_g,cold_co2_share,status,"
              "teleports,vclass,class"
           << sumo.header() << electric.header() << "\n";
  for (const TripRecord& trip : accounting.trips()) {
    const Totals& t = trip.totals;
    // vclass and class last: a reader by column number keeps working.
    vehicles << csv_field(trip.vehicle_id) << ',' << csv_field(trip.vtype) << ',' << csv_field(trip.model_file) << ','
             << number(trip.depart_s) << ',' << (trip.status == TripStatus::arrived ? number(trip.arrival_s) : "")
             << ',' << number(t.distance_km) << ',' << number(t.co2_g) << ',' << number(gkm(t)) << ','
             << number(t.fuel_g) << ',' << number(t.co2_g > 0.0 ? trip.cold_co2_g / t.co2_g : 0.0) << ','
             << status_text(trip) << ',' << trip.teleports << ',' << csv_field(trip.vclass) << ','
             << csv_field(trip.vehicle_class) << sumo.cells(t) << electric.cells(t) << '\n';
    (trip.status == TripStatus::arrived ? counts.arrived : counts.running) += 1;
    counts.teleports += static_cast<std::size_t>(trip.teleports);
  }
  return vehicles.str();
}

// summary.json's totals, counts and classes.
void summarise_totals(nlohmann::json& summary, const Accounting& accounting, const Totals& total,
                      const TripCounts& counts, bool with_sumo_co2, const ElectricColumns& electric) {
  summary["totals"] = {{"co2_g", total.co2_g},
                       {"fuel_g", total.fuel_g},
                       {"distance_km", total.distance_km},
                       {"vehicle_s", total.vehicle_s},
                       {"co2_gkm", gkm(total)},
                       {"electricity_wh", total.electricity_wh},
                       {"electricity_co2_g", electric.co2_g(total)}};
  if (with_sumo_co2) {
    summary["totals"]["sumo_co2_g"] = total.sumo_co2_g;
    summary["totals"]["sumo_co2_gkm"] = sumo_gkm(total);
  }
  summary["counts"]["vehicles"] = accounting.trips().size();
  summary["counts"]["arrived"] = counts.arrived;
  summary["counts"]["running_at_end"] = counts.running;
  summary["counts"]["teleports"] = counts.teleports;
  summary["counts"]["edges"] = accounting.edge_ids().size();
  // Per class: what the vehicles.csv rows of that class add up to; then the vehicles left out.
  summary["classes"] = nlohmann::json::object();
  for (const auto& [name, c] : totals_by_class(accounting)) {
    summary["classes"][name] = {{"vehicles", c.vehicles},
                                {"distance_km", c.totals.distance_km},
                                {"co2_g", c.totals.co2_g},
                                {"co2_gkm", gkm(c.totals)},
                                {"electricity_wh", c.totals.electricity_wh},
                                {"electricity_co2_g", electric.co2_g(c.totals)}};
  }
  std::size_t excluded = 0;
  summary["counts"]["excluded"] = nlohmann::json::object();
  for (const auto& [vclass, count] : accounting.excluded()) {
    summary["counts"]["excluded"][vclass] = count;
    excluded += count;
  }
  summary["counts"]["excluded_total"] = excluded;
}

}  // namespace

void write_run_outputs(const std::filesystem::path& out_dir, const Accounting& accounting, nlohmann::json summary,
                       const RunReport& report, std::size_t generic_model_vehicles, bool with_sumo_co2,
                       double grid_co2_g_per_kwh, const EdgeLengthFunction& edge_length_m) {
  summary["simulated_s"] = report.simulated_s;
  summary["wall_s"] = report.wall_s;
  summary["vehicle_steps"] = report.vehicle_steps;
  summary["power_limited_s"] = report.power_limited_s;
  summary["counts"]["generic_model_vehicles"] = generic_model_vehicles;
  const SumoColumns sumo{with_sumo_co2};
  const ElectricColumns electric{grid_co2_g_per_kwh};
  prepare_run_outputs(out_dir);
  TableTexts tables = edge_and_network_tables(accounting, sumo, electric);
  TripCounts counts;
  std::string vehicles = vehicles_table(accounting, sumo, electric, counts);
  summary["partial"] = report.partial;
  summary["partial_reason"] = report.partial ? nlohmann::json(report.partial_reason) : nlohmann::json(nullptr);
  summarise_totals(summary, accounting, tables.total, counts, with_sumo_co2, electric);

  std::vector<std::pair<const char*, std::string>> files = {
      {"edges.csv", std::move(tables.edges)},
      {"network.csv", std::move(tables.network)},
      {"vehicles.csv", std::move(vehicles)},
      {"edgedata.xml", meandata_document(accounting, edge_length_m, false, false)},
      {"edgedata_total.xml", meandata_document(accounting, edge_length_m, true, false)}};
  if (std::string view = gui_settings(accounting, edge_length_m); !view.empty()) files.push_back({"view.xml", view});
  if (with_sumo_co2) {  // SUMO's figures in files of their own: the schema has no room beside ours
    files.push_back({"edgedata_sumo.xml", meandata_document(accounting, edge_length_m, false, true)});
    files.push_back({"edgedata_sumo_total.xml", meandata_document(accounting, edge_length_m, true, true)});
  }
  for (const auto& [name, content] : files) {
    write_file_atomically(out_dir / name, content);
    summary["files"][name] = content.size();
  }
  // Last: a complete summary.json says the other files are complete.
  write_file_atomically(out_dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace lab2road
