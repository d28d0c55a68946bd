#include "io/input_file.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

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

}  // namespace
}  // namespace lab2road
