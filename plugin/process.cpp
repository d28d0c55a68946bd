#include "process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

extern char** environ;

namespace lab2road {

namespace {

// posix_spawn's attributes and file actions, released however the spawn ends.
class SpawnSetup {
 public:
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions_);
    posix_spawnattr_init(&attributes_);
    // The child starts with every signal at its default and none blocked, whatever this process set
    // up (the study's SIGINT handler, an ignored SIGPIPE).
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attributes_, &all);
    posix_spawnattr_setsigmask(&attributes_, &none);
    posix_spawnattr_setflags(&attributes_, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    posix_spawn_file_actions_addopen(&actions_, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions_);
    posix_spawnattr_destroy(&attributes_);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;

  // Standard output and error both to `fd`.
  void output_to(int fd) {
    posix_spawn_file_actions_adddup2(&actions_, fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions_, fd, STDERR_FILENO);
  }
  void output_to_file(const std::string& path) {
    posix_spawn_file_actions_addopen(&actions_, STDOUT_FILENO, path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions_, STDOUT_FILENO, STDERR_FILENO);
  }

  // The pid, or the errno of the failure (as a negative number).
  pid_t spawn(const std::vector<std::string>& argv) {
    if (argv.empty() || argv.front().empty()) return -EINVAL;
    std::vector<char*> words;
    words.reserve(argv.size() + 1);
    for (const std::string& word : argv) words.push_back(const_cast<char*>(word.c_str()));
    words.push_back(nullptr);
    pid_t pid = 0;
    const int error = posix_spawnp(&pid, words[0], &actions_, &attributes_, words.data(), environ);
    return error == 0 ? pid : -error;
  }

 private:
  posix_spawn_file_actions_t actions_;
  posix_spawnattr_t attributes_;
};

// Reads `fd` to its end, keeping the last kMaxCapturedOutputBytes.
std::string read_to_end(int fd) {
  std::string output;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(buffer, static_cast<std::size_t>(n));
    if (output.size() > 2 * kMaxCapturedOutputBytes) output.erase(0, output.size() - kMaxCapturedOutputBytes);
  }
  if (output.size() > kMaxCapturedOutputBytes) output.erase(0, output.size() - kMaxCapturedOutputBytes);
  return output;
}

std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const std::size_t newline = text.find_last_of('\n', end);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  return text.substr(begin, end + 1 - begin);
}

ProcessResult not_started(const std::vector<std::string>& argv, int error) {
  ProcessResult result;
  result.error = (argv.empty() ? std::string("an empty command") : argv.front()) + ": " + std::strerror(error);
  return result;
}

}  // namespace

std::string ProcessResult::describe() const {
  if (!started) return "could not start: " + error;
  const std::string line = last_line(output);
  std::string text = signal != 0 ? "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")"
                                 : "exit status " + std::to_string(exit_code);
  return line.empty() ? text : text + ": " + line;
}

ProcessResult process_result_from_status(int status) {
  ProcessResult result;
  result.started = true;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

ProcessResult wait_for_program(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno == EINTR) continue;
    ProcessResult result;
    result.started = true;
    result.error = std::string("waitpid: ") + std::strerror(errno);
    return result;
  }
  return process_result_from_status(status);
}

ProcessResult run_program(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return not_started(argv, errno);
  SpawnSetup setup;
  setup.output_to(pipe_fds[1]);
  const pid_t pid = setup.spawn(argv);
  close(pipe_fds[1]);
  if (pid < 0) {
    close(pipe_fds[0]);
    return not_started(argv, -pid);
  }
  std::string output = read_to_end(pipe_fds[0]);
  close(pipe_fds[0]);
  ProcessResult result = wait_for_program(pid);
  result.output = std::move(output);
  return result;
}

pid_t start_program(const std::vector<std::string>& argv, const std::filesystem::path& log_file) {
  SpawnSetup setup;
  setup.output_to_file(log_file.string());
  const pid_t pid = setup.spawn(argv);
  if (pid < 0) {
    throw std::system_error(-pid, std::generic_category(),
                            "cannot start " + (argv.empty() ? std::string("an empty command") : argv.front()));
  }
  return pid;
}

std::string command_text(const std::vector<std::string>& argv) {
  std::string text;
  for (const std::string& word : argv) {
    if (!text.empty()) text += ' ';
    const bool plain = !word.empty() && word.find_first_not_of(
                                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=/.,:@%") == std::string::npos;
    if (plain) {
      text += word;
      continue;
    }
    text += '\'';
    for (const char c : word) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
    text += '\'';
  }
  return text;
}

std::string last_log_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

std::string plot_python() { return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3"; }

}  // namespace lab2road
