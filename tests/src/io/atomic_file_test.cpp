#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace lab2road {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("lab2road_atomic_" + std::to_string(static_cast<long>(::getpid())) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::size_t entries() const {
    std::size_t count = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++count;
    return count;
  }

  fs::path dir_;
};

TEST_F(AtomicFile, WritesTheContent) {
  const fs::path target = dir_ / "result.csv";
  write_file_atomically(target, "a,b\n1,2\n");
  EXPECT_EQ(read(target), "a,b\n1,2\n");
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  const fs::path target = dir_ / "result.csv";
  write_file_atomically(target, "a long first version of the file\n");
  write_file_atomically(target, "short\n");
  EXPECT_EQ(read(target), "short\n");
}

TEST_F(AtomicFile, LeavesNoTemporaryFiles) {
  write_file_atomically(dir_ / "one.txt", "1");
  write_file_atomically(dir_ / "one.txt", "2");
  write_file_atomically(dir_ / "two.txt", "3");
  EXPECT_EQ(entries(), 2u);
  EXPECT_TRUE(fs::exists(dir_ / "one.txt"));
  EXPECT_TRUE(fs::exists(dir_ / "two.txt"));
}

TEST_F(AtomicFile, KeepsBinaryContentAndEmptyFiles) {
  const std::string binary("a\0b\r\n\xff", 6);
  write_file_atomically(dir_ / "binary.dat", binary);
  EXPECT_EQ(read(dir_ / "binary.dat"), binary);
  write_file_atomically(dir_ / "empty.txt", "");
  EXPECT_TRUE(fs::exists(dir_ / "empty.txt"));
  EXPECT_EQ(fs::file_size(dir_ / "empty.txt"), 0u);
}

TEST_F(AtomicFile, ThrowsNamingThePathForAMissingDirectory) {
  const fs::path target = dir_ / "no_such_dir" / "result.csv";
  try {
    write_file_atomically(target, "x");
    FAIL() << "expected a std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, FailedReplaceKeepsThePreviousFile) {
  // A directory in the way of the target: the rename fails, nothing half-written remains.
  const fs::path target = dir_ / "occupied";
  fs::create_directories(target / "inside");
  EXPECT_THROW(write_file_atomically(target, "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(entries(), 1u) << "no temporary file left beside the target";
}

}  // namespace
}  // namespace lab2road
