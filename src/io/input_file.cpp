#include "io/input_file.hpp"

#include <fstream>
#include <optional>
#include <system_error>
#include <utility>

#include "io/input_error.hpp"

namespace lab2road {

namespace {

std::string mib_text(std::uintmax_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// The size of a regular file; none for a pipe, a device or a file that cannot be stat'ed.
std::optional<std::uintmax_t> regular_file_size(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return std::nullopt;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return std::nullopt;
  return size;
}

}  // namespace

std::uintmax_t max_input_file_bytes(std::string_view kind) {
  if (kind == "trip file") return kMaxTripFileBytes;
  if (kind == "bags file") return kMaxBagsFileBytes;
  return kMaxJsonFileBytes;
}

void fail_input_too_large(const std::string& source, std::string_view kind) {
  throw InputError(source, "",
                   "larger than " + mib_text(max_input_file_bytes(kind)) + ", the limit of a " + std::string(kind) +
                       " (is it the right file?)");
}

std::ifstream open_input_file(const std::filesystem::path& path, std::string_view kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the " + std::string(kind));
  if (regular_file_size(path).value_or(0) > max_input_file_bytes(kind)) fail_input_too_large(path.string(), kind);
  return in;
}

LineReader::LineReader(std::istream& in, std::string source, std::string_view kind)
    : buffer_(in.rdbuf()), source_(std::move(source)), kind_(kind), max_bytes_(max_input_file_bytes(kind)) {}

bool LineReader::next(std::string& line) {
  line.clear();
  if (buffer_ == nullptr) return false;
  using traits = std::streambuf::traits_type;
  for (int c = buffer_->sbumpc(); c != traits::eof(); c = buffer_->sbumpc()) {
    if (++bytes_read_ > max_bytes_) fail_input_too_large(source_, kind_);
    if (c == '\n') {
      ++line_number_;
      return true;
    }
    line.push_back(traits::to_char_type(c));
    if (line.size() > kMaxLineBytes) {
      throw InputError(source_, "line " + std::to_string(line_number_ + 1),
                       "longer than " + mib_text(kMaxLineBytes) + " without a line break; expected a text file");
    }
  }
  buffer_ = nullptr;  // the end: a last line without '\n' still counts
  if (line.empty()) return false;
  ++line_number_;
  return true;
}

std::string read_input_file(const std::filesystem::path& path, std::string_view kind) {
  std::ifstream in = open_input_file(path, kind);  // the open and the size checks
  const std::uintmax_t limit = max_input_file_bytes(kind);
  // A regular file's size is known before reading: read it into one buffer of that size (no second
  // copy). A pipe or device has none: read in chunks, up to the limit.
  std::string text;
  if (const auto size = regular_file_size(path)) {
    text.resize(static_cast<std::size_t>(*size));
    in.read(text.data(), static_cast<std::streamsize>(*size));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  constexpr std::size_t kChunk = 1 << 16;  // the rest: a file that grew, or not a regular file
  for (std::string chunk(kChunk, '\0'); in;) {
    in.read(chunk.data(), static_cast<std::streamsize>(kChunk));
    text.append(chunk, 0, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) fail_input_too_large(path.string(), kind);
  }
  return text;
}

}  // namespace lab2road
