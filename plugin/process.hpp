// The programs lab2road starts (the plot scripts, sumo-gui, a study's `lab2road run` processes) start
// from an argument vector with posix_spawn, never through a shell: a file name is one argument
// whatever it holds (quotes, `;`, `$( )`, spaces, newlines). Their output is captured by us, not
// redirected by a shell.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace lab2road {

// How a program ended.
struct ProcessResult {
  bool started = false;  // false: it could not be started (`error` says why)
  int exit_code = -1;    // its exit status when it exited, -1 otherwise
  int signal = 0;        // the signal that ended it, 0 when it exited
  std::string error;     // why it could not be started or waited for
  std::string output;    // what it wrote on stdout and stderr (the last kMaxCapturedOutputBytes)

  bool succeeded() const { return started && exit_code == 0; }
  // "exit status 2: <its last line of output>", "killed by signal 9", "could not start: ...".
  std::string describe() const;
};

// The tail of a program's output that is kept: enough for its error message, bounded in memory.
constexpr std::size_t kMaxCapturedOutputBytes = 64 * 1024;

// Runs `argv` (argv[0] is looked up on PATH when it has no '/'), with standard input from /dev/null,
// waits for it and captures its standard output and error.
ProcessResult run_program(const std::vector<std::string>& argv);

// Starts `argv` with standard input from /dev/null and its standard output and error into
// `log_file` (created or truncated); returns its pid, to be waited for by the caller.
// Throws std::system_error naming the program when it cannot be started.
pid_t start_program(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

// The ending of a child that waitpid() reported with `status`.
ProcessResult process_result_from_status(int status);

// Waits for a child started by start_program() (retrying on EINTR).
ProcessResult wait_for_program(pid_t pid);

// The argument vector for a message, each word quoted as a POSIX shell would need it: for a person
// to read or copy, never executed by us.
std::string command_text(const std::vector<std::string>& argv);

// The last non-empty line of a program's log file (empty when it has none): its error, as a rule.
std::string last_log_line(const std::filesystem::path& log);

// The Python that runs our plot scripts: Debian's /usr/bin/python3 has matplotlib
// (python3-matplotlib); another python3 on PATH may not.
std::string plot_python();

}  // namespace lab2road
