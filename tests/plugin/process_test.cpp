// plugin/process.cpp: programs start from an argument vector, never through a shell.
#include "process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lab2road {
namespace {

std::filesystem::path marker(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("lab2road_process_test_" + std::to_string(getpid()) + "_" + name);
}

// Every way a shell would read a word as more than one, or as code.
std::vector<std::string> hostile_words(const std::filesystem::path& touched) {
  const std::string t = touched.string();
  return {"x'; touch " + t + "; '",
          "$(touch " + t + ")",
          "`touch " + t + "`",
          "a b  c",
          "-n",
          "--help",
          "line one\nline two",
          "\"quoted\" & | > " + t,
          ""};
}

TEST(Process, EveryWordArrivesAsOneArgumentAndNothingIsExecuted) {
  const auto touched = marker("touched");
  std::filesystem::remove(touched);
  const std::vector<std::string> words = hostile_words(touched);
  std::vector<std::string> command{"printf", "[%s]"};  // looked up on PATH
  command.insert(command.end(), words.begin(), words.end());
  const ProcessResult result = run_program(command);
  ASSERT_TRUE(result.succeeded()) << result.describe();
  std::string expected;
  for (const std::string& word : words) expected += "[" + word + "]";
  EXPECT_EQ(result.output, expected);
  EXPECT_FALSE(std::filesystem::exists(touched));
}

TEST(Process, TheExitStatusAndTheLastLineAreReported) {
  const ProcessResult result = run_program({"/bin/sh", "-c", "echo first; echo 'the reason' >&2; exit 3"});
  EXPECT_TRUE(result.started);
  EXPECT_FALSE(result.succeeded());
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(result.output, "first\nthe reason\n");  // standard output and error, in order
  EXPECT_EQ(result.describe(), "exit status 3: the reason");
}

TEST(Process, AProgramThatDoesNotExistIsNamed) {
  const ProcessResult result = run_program({"lab2road-no-such-program", "x"});
  EXPECT_FALSE(result.started);
  EXPECT_NE(result.describe().find("lab2road-no-such-program"), std::string::npos) << result.describe();
  EXPECT_FALSE(run_program({}).started);
}

TEST(Process, ASignalIsReportedAsOne) {
  const ProcessResult result = run_program({"/bin/sh", "-c", "kill -KILL $$"});
  EXPECT_EQ(result.signal, SIGKILL);
  EXPECT_EQ(result.exit_code, -1);
  EXPECT_NE(result.describe().find("signal 9"), std::string::npos) << result.describe();
}

TEST(Process, CapturedOutputIsBounded) {
  const ProcessResult result = run_program({"head", "-c", "1000000", "/dev/zero"});
  ASSERT_TRUE(result.succeeded()) << result.describe();
  EXPECT_EQ(result.output.size(), kMaxCapturedOutputBytes);
}

TEST(Process, AStartedProgramWritesItsOutputToTheLog) {
  const auto log = marker("log");
  const pid_t pid = start_program({"/bin/sh", "-c", "echo out; echo err >&2; exit 4"}, log);
  const ProcessResult result = wait_for_program(pid);
  EXPECT_EQ(result.exit_code, 4);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "out\nerr\n");
  std::filesystem::remove(log);
  EXPECT_THROW(start_program({"lab2road-no-such-program"}, log), std::system_error);
}

TEST(Process, TheCommandTextReadsBackAsTheSameWords) {
  // What a message shows is what a person can paste into a shell: the shell gives back the same words.
  const auto touched = marker("pasted");
  std::filesystem::remove(touched);
  const std::vector<std::string> words = hostile_words(touched);
  const ProcessResult result = run_program({"/bin/sh", "-c", "printf '[%s]' " + command_text(words)});
  ASSERT_TRUE(result.succeeded()) << result.describe();
  std::string expected;
  for (const std::string& word : words) expected += "[" + word + "]";
  EXPECT_EQ(result.output, expected);
  EXPECT_FALSE(std::filesystem::exists(touched));
  EXPECT_EQ(command_text({"python3", "/a/b.py", "x=1,y"}), "python3 /a/b.py x=1,y");
}

}  // namespace
}  // namespace lab2road
