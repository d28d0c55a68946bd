#include "xml_input.hpp"

#include <zlib.h>

#include <string>

namespace lab2road {

pugi::xml_parse_result load_xml_file(pugi::xml_document& doc, const std::filesystem::path& file) {
  pugi::xml_parse_result failed;
  failed.status = pugi::status_file_not_found;
  // zlib reads a file that is not gzip as it is, so one path serves both.
  gzFile in = gzopen(file.c_str(), "rb");
  if (in == nullptr) return failed;
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int read = gzread(in, buffer, sizeof buffer);
    if (read < 0) {
      gzclose(in);
      failed.status = pugi::status_io_error;
      return failed;
    }
    if (read == 0) break;
    text.append(buffer, static_cast<std::size_t>(read));
  }
  gzclose(in);
  return doc.load_buffer(text.data(), text.size());
}

}  // namespace lab2road
