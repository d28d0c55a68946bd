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

}  // namespace
}  // namespace lab2road
