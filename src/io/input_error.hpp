// The one error type for bad input: it names the file, the line or key, and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace lab2road {

class InputError : public std::runtime_error {
 public:
  // "FILE: WHERE: WHAT" (WHERE may be empty: "FILE: WHAT").
  InputError(const std::string& file, const std::string& where, const std::string& what)
      : std::runtime_error(file + ": " + (where.empty() ? "" : where + ": ") + what) {}
};

}  // namespace lab2road
