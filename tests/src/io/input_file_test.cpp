#include "io/input_file.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"

namespace lab2road {
namespace {

namespace fs = std::filesystem;

TEST(InputFile, ReadsTheWholeFileByteForByte) {
  const fs::path path = fs::temp_directory_path() / ("lab2road_input_file_" + std::to_string(::getpid()) + ".csv");
  const std::string content = "time_s,speed_kmh\r\n0,0\n1,2.5\n";
  std::ofstream(path, std::ios::binary) << content;
  EXPECT_EQ(read_input_file(path, "trip file"), content);
  fs::remove(path);
}

TEST(InputFile, AMissingFileIsAnInputErrorNamingItAndItsKind) {
  const fs::path path = fs::temp_directory_path() / "lab2road_no_such_dir" / "car.vehicle.json";
  try {
    read_input_file(path, "vehicle file");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), path.string() + ": cannot open the vehicle file");
  }
}

TEST(InputFile, AJsonFileOverTheLimitIsRefusedBeforeItIsRead) {
  // A sparse file: its size is over the limit, its bytes are never allocated nor read.
  const fs::path path = fs::temp_directory_path() / ("lab2road_input_file_big_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path, std::ios::binary) << "{";
  fs::resize_file(path, kMaxJsonFileBytes + 1);
  try {
    read_input_file(path, "vehicle file");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": larger than 64 MiB, the limit of a vehicle file (is it the right file?)");
  }
  fs::resize_file(path, kMaxJsonFileBytes);  // at the limit: read
  EXPECT_EQ(read_input_file(path, "study file").size(), kMaxJsonFileBytes);
  fs::remove(path);
}

TEST(InputFile, ADeviceWithoutASizeIsReadOnlyUpToTheLimit) {
  // /dev/zero never ends: without the limit this would fill the memory.
  try {
    read_input_file("/dev/zero", "bags file");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/dev/zero: larger than 1 MiB, the limit of a bags file (is it the right file?)");
  }
}

TEST(InputFile, EachKindHasItsLimit) {
  EXPECT_EQ(max_input_file_bytes("trip file"), kMaxTripFileBytes);
  EXPECT_EQ(max_input_file_bytes("bags file"), kMaxBagsFileBytes);
  EXPECT_EQ(max_input_file_bytes("vehicle file"), kMaxJsonFileBytes);
  EXPECT_GE(kMaxTripFileBytes, std::uintmax_t{1} << 30);  // 10 million rows of a full trip fit
}

std::vector<std::string> lines_of(const std::string& text) {
  std::istringstream in(text);
  LineReader reader(in, "t.csv", "trip file");
  std::vector<std::string> lines;
  for (std::string line; reader.next(line);) lines.push_back(line);
  return lines;
}

TEST(LineReader, GivesEachLineOnceAndALastLineWithoutItsBreak) {
  EXPECT_EQ(lines_of("a\nb\r\n\nc"), (std::vector<std::string>{"a", "b\r", "", "c"}));
  EXPECT_EQ(lines_of("a\n"), (std::vector<std::string>{"a"}));
  EXPECT_TRUE(lines_of("").empty());
}

TEST(LineReader, CountsTheLines) {
  std::istringstream in("x\n\ny\n");
  LineReader reader(in, "t.csv", "trip file");
  std::string line;
  ASSERT_TRUE(reader.next(line));
  EXPECT_EQ(reader.line_number(), 1u);
  ASSERT_TRUE(reader.next(line));
  ASSERT_TRUE(reader.next(line));
  EXPECT_EQ(line, "y");
  EXPECT_EQ(reader.line_number(), 3u);
  EXPECT_FALSE(reader.next(line));
}

TEST(LineReader, ALineWithoutABreakIsNotTextAndStopsAtTheLimit) {
  // /dev/zero has no line break: without the line limit it would be read into memory for ever.
  std::ifstream in = open_input_file("/dev/zero", "trip file");
  LineReader reader(in, "/dev/zero", "trip file");
  std::string line;
  try {
    reader.next(line);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "/dev/zero: line 1: longer than 1 MiB without a line break; expected a text file");
  }
  EXPECT_LE(line.capacity(), 4 * LineReader::kMaxLineBytes);
}

TEST(LineReader, AStreamOverItsKindsLimitIsRefused) {
  // 1 MiB + 2 lines of "1\n": the limit of a bags file (1 MiB) is passed in the last line.
  std::string text;
  for (std::size_t i = 0; i < kMaxBagsFileBytes / 2 + 1; ++i) text += "1\n";
  std::istringstream in(text);
  LineReader reader(in, "pipe", "bags file");
  std::string line;
  std::size_t lines = 0;
  try {
    while (reader.next(line)) ++lines;
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "pipe: larger than 1 MiB, the limit of a bags file (is it the right file?)");
  }
  EXPECT_EQ(lines, kMaxBagsFileBytes / 2);  // every line within the limit was given
}

TEST(OpenInputFile, RefusesARegularFileOverTheLimitFromItsSize) {
  const fs::path path = fs::temp_directory_path() / ("lab2road_open_input_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path, std::ios::binary) << "x";
  fs::resize_file(path, kMaxBagsFileBytes + 1);  // sparse: nothing is written nor read
  EXPECT_THROW(open_input_file(path, "bags file"), InputError);
  fs::resize_file(path, kMaxBagsFileBytes);
  EXPECT_NO_THROW(open_input_file(path, "bags file"));
  fs::remove(path);
  EXPECT_THROW(open_input_file(path, "bags file"), InputError);  // gone: cannot open
}

}  // namespace
}  // namespace lab2road
