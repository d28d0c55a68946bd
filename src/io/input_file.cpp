#include "io/input_file.hpp"

#include <fstream>
#include <sstream>

#include "io/input_error.hpp"

namespace lab2road {

std::string read_input_file(const std::filesystem::path& path, std::string_view kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the " + std::string(kind));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace lab2road
