// Input files: one place for the error when a file cannot be opened or is absurdly large for its
// kind, which names the file as every input error does. JSON and bags files are read whole (the JSON
// library parses a document); a trip is streamed line by line (LineReader).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <string>
#include <string_view>

namespace lab2road {

// The largest file of each kind read whole (docs/reliability.md, "Resource limits"): far above any
// real file, low enough that a wrong file (a video, /dev/zero) fails at once instead of filling memory.
inline constexpr std::uintmax_t kMaxTripFileBytes = std::uintmax_t{2} << 30;   // 2 GiB: ~60 M rows at 1 Hz
inline constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{64} << 20;  // vehicle, model, study: kB each
inline constexpr std::uintmax_t kMaxBagsFileBytes = std::uintmax_t{1} << 20;   // a few phases

// The limit for a KIND of file: "trip file" kMaxTripFileBytes, "bags file" kMaxBagsFileBytes, any
// other (the JSON files) kMaxJsonFileBytes.
std::uintmax_t max_input_file_bytes(std::string_view kind);

// The file's bytes. Throws InputError "PATH: cannot open the KIND" (KIND e.g. "trip file"), or
// "PATH: over N MiB, the limit of a KIND" when it is larger than max_input_file_bytes(KIND).
std::string read_input_file(const std::filesystem::path& path, std::string_view kind);

// PATH opened for reading, with read_input_file's checks before any byte is read: the same "cannot
// open" error, and a regular file over the limit of its KIND refused from its size. A pipe or device
// has no size: the reader counts what it reads (LineReader does).
std::ifstream open_input_file(const std::filesystem::path& path, std::string_view kind);

// Throws "PATH: larger than N MiB, the limit of a KIND (is it the right file?)".
[[noreturn]] void fail_input_too_large(const std::string& source, std::string_view kind);

// Lines of a text stream, one at a time, so a file is never held whole. A line is at most
// kMaxLineBytes (a CSV row is under 1 kB; a longer one is not text, e.g. /dev/zero, and would
// otherwise be read into memory until it ends), the stream at most the limit of its KIND; beyond
// either, an InputError naming SOURCE (and the line).
class LineReader {
 public:
  static constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

  LineReader(std::istream& in, std::string source, std::string_view kind);

  // The next line without its '\n' (a '\r' before it stays: the CSV cell rules drop it); false at
  // the end of the stream.
  bool next(std::string& line);
  // The number of the line next() returned last, from 1.
  std::size_t line_number() const { return line_number_; }

 private:
  std::streambuf* buffer_;
  std::string source_;
  std::string kind_;
  std::uintmax_t max_bytes_;
  std::uintmax_t bytes_read_ = 0;
  std::size_t line_number_ = 0;
};

}  // namespace lab2road
