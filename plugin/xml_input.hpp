// XML inputs read the way SUMO reads them: plain or gzip-compressed (SUMO opens `*.xml.gz` and any
// gzip stream), whatever the file name says.
#pragma once

#include <filesystem>
#include <pugixml.hpp>

namespace lab2road {

// Loads `file` (plain or gzip) into `doc`; the result says why it failed (file_not_found when it
// cannot be opened or decompressed). Never throws for a bad file: the caller names it in its error.
pugi::xml_parse_result load_xml_file(pugi::xml_document& doc, const std::filesystem::path& file);

}  // namespace lab2road
