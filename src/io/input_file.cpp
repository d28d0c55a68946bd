#include "io/input_file.hpp"

#include <fstream>
#include <system_error>

#include "io/input_error.hpp"

namespace lab2road {

namespace {

std::string mib_text(std::uintmax_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

[[noreturn]] void fail_too_large(const std::filesystem::path& path, std::string_view kind, std::uintmax_t limit) {
  throw InputError(
      path.string(), "",
      "larger than " + mib_text(limit) + ", the limit of a " + std::string(kind) + " (is it the right file?)");
}

}  // namespace

std::uintmax_t max_input_file_bytes(std::string_view kind) {
  if (kind == "trip file") return kMaxTripFileBytes;
  if (kind == "bags file") return kMaxBagsFileBytes;
  return kMaxJsonFileBytes;
}

std::string read_input_file(const std::filesystem::path& path, std::string_view kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the " + std::string(kind));
  const std::uintmax_t limit = max_input_file_bytes(kind);
  // A regular file's size is known before reading: read it into one buffer of that size (no second
  // copy). A pipe or device has none: read in chunks, up to the limit.
  std::error_code error;
  const bool regular = std::filesystem::is_regular_file(path, error);
  const std::uintmax_t size = regular ? std::filesystem::file_size(path, error) : 0;
  if (regular && !error && size > limit) fail_too_large(path, kind, limit);
  std::string text;
  if (regular && !error) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  constexpr std::size_t kChunk = 1 << 16;  // the rest: a file that grew, or not a regular file
  for (std::string chunk(kChunk, '\0'); in;) {
    in.read(chunk.data(), static_cast<std::streamsize>(kChunk));
    text.append(chunk, 0, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) fail_too_large(path, kind, limit);
  }
  return text;
}

}  // namespace lab2road
