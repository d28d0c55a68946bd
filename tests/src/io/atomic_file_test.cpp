#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <sys/resource.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <csignal>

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

TEST_F(AtomicFile, TheTemporaryIsHiddenAndNamedForItsProcess) {
  const fs::path temporary = atomic_temporary_path(dir_ / "edges.csv", 1234);
  EXPECT_EQ(temporary.parent_path(), dir_);
  EXPECT_EQ(temporary.filename().string(), ".edges.csv.lab2road-tmp.1234");
}

TEST_F(AtomicFile, ADirectoryIsAnErrorAndIsLeftAlone) {
  fs::create_directories(dir_ / "a_dir");
  try {
    write_file_atomically(dir_ / "a_dir", "x");
    FAIL() << "expected a std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("a_dir"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_directory(dir_ / "a_dir"));
}

TEST_F(AtomicFile, ADeviceIsWrittenInPlaceNotReplaced) {
  // /dev/null takes everything; /dev/full says "no space" on every write.
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  write_file_atomically("/dev/null", "into the void\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  try {
    write_file_atomically("/dev/full", "x");
    FAIL() << "a write to /dev/full must fail";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/full"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("space"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "the device node must stay";
}

TEST_F(AtomicFile, ALinkIsKeptAndItsFileReplaced) {
  write_file_atomically(dir_ / "real.txt", "old");
  fs::create_symlink("real.txt", dir_ / "link.txt");
  write_file_atomically(dir_ / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.txt"));
  EXPECT_EQ(read(dir_ / "real.txt"), "new");
  EXPECT_EQ(entries(), 2u);
}

TEST_F(AtomicFile, AFileSizeLimitFailsAndKeepsThePreviousVersion) {
  // RLIMIT_FSIZE gives a full disk without root: the write past the limit fails with EFBIG.
  write_file_atomically(dir_ / "big.txt", "previous");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomically(dir_ / "big.txt", std::string(5000, 'x'));
    } catch (const std::runtime_error& error) {
      _exit(std::string(error.what()).find("big.txt") != std::string::npos ? 3 : 4);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << "the write must fail with an error naming the file";
  EXPECT_EQ(read(dir_ / "big.txt"), "previous");
  EXPECT_EQ(entries(), 1u) << "no temporary file left";
}

TEST_F(AtomicFile, StaleTemporariesOfDeadProcessesAreRemoved) {
  // A process that has exited: its PID is free (reuse within the test is unlikely but possible,
  // which would keep the file: the assertion below then fails rather than passes wrongly).
  const pid_t dead = fork();
  ASSERT_GE(dead, 0);
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale = atomic_temporary_path(dir_ / "summary.json", dead);
  const fs::path live = atomic_temporary_path(dir_ / "edges.csv", static_cast<long>(::getppid()));
  std::ofstream(stale) << "half";
  std::ofstream(live) << "being written";
  std::ofstream(dir_ / ".hidden.lab2road-tmp.notapid") << "not ours";
  EXPECT_EQ(remove_stale_temporaries(dir_), 1u);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live)) << "a live process's temporary is kept";
  EXPECT_TRUE(fs::exists(dir_ / ".hidden.lab2road-tmp.notapid"));
}

}  // namespace
}  // namespace lab2road
