#include "sumo_config.hpp"

#include <cstring>
#include <sstream>

#include "xml_input.hpp"

namespace lab2road {

namespace {

// SUMO 1.15's names for the three options (OptionsCont synonyms).
bool names_option(const char* element, const char* key) {
  static const char* const kNet[] = {"net-file", "net", "n"};
  static const char* const kRoutes[] = {"route-files", "routes", "r"};
  static const char* const kAdditional[] = {"additional-files", "additional", "a"};
  const auto any = [element](const auto& names) {
    for (const char* name : names)
      if (std::strcmp(element, name) == 0) return true;
    return false;
  };
  if (std::strcmp(key, "net-file") == 0) return any(kNet);
  if (std::strcmp(key, "route-files") == 0) return any(kRoutes);
  if (std::strcmp(key, "additional-files") == 0) return any(kAdditional);
  return std::strcmp(element, key) == 0;
}

// The option's value as SUMO's OptionsLoader takes it from any element below the root: the `value`
// or `v` attribute, else the element's text; a later setting of the same option wins.
void find_option(const pugi::xml_node& parent, const char* key, std::string& value) {
  for (const pugi::xml_node node : parent.children()) {
    if (node.type() != pugi::node_element) continue;
    if (names_option(node.name(), key)) {
      if (const auto attribute = node.attribute("value")) {
        value = attribute.value();
      } else if (const auto v = node.attribute("v")) {
        value = v.value();
      } else if (const std::string text = node.text().get(); !text.empty()) {
        value = text;
      }
    }
    find_option(node, key, value);
  }
}

}  // namespace

std::vector<std::filesystem::path> split_file_list(const std::string& value, const std::filesystem::path& base_dir) {
  std::vector<std::filesystem::path> files;
  std::istringstream list(value);
  for (std::string item; std::getline(list, item, ',');) {
    const std::size_t begin = item.find_first_not_of(" \t\r\n");
    if (begin == std::string::npos) continue;
    const std::size_t end = item.find_last_not_of(" \t\r\n");
    const std::filesystem::path path(item.substr(begin, end + 1 - begin));
    files.push_back((path.is_absolute() ? path : base_dir / path).lexically_normal());
  }
  return files;
}

std::vector<std::filesystem::path> sumocfg_inputs(const std::filesystem::path& sumocfg, const char* key) {
  pugi::xml_document doc;
  if (!load_xml_file(doc, sumocfg)) return {};  // SUMO reports a malformed configuration itself
  std::string value;
  find_option(doc.document_element(), key, value);
  return split_file_list(value, sumocfg.parent_path());
}

ScenarioFiles read_scenario_files(const std::filesystem::path& sumocfg) {
  return {sumocfg_inputs(sumocfg, "net-file"), sumocfg_inputs(sumocfg, "route-files"),
          sumocfg_inputs(sumocfg, "additional-files")};
}

}  // namespace lab2road

namespace lab2road {

std::vector<std::filesystem::path> fleet_type_files(const ScenarioFiles& files) {
  std::vector<std::filesystem::path> all;
  for (const auto* list : {&files.additional_files, &files.route_files}) {
    for (const auto& file : *list) all.push_back(std::filesystem::absolute(file).lexically_normal());
  }
  return all;
}

}  // namespace lab2road
