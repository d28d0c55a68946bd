// A progress line on stderr for the long subcommands (calibrate, diagnose: minutes on 100 000 samples):
// each stage with the time since the start, so a slow run says what it is doing.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace lab2road::cli {

class StageProgress {
 public:
  explicit StageProgress(std::string command) : command_(std::move(command)) {}

  void operator()(std::string_view stage) const {
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "lab2road %s: %.1f s: %.*s\n", command_.c_str(), elapsed_s, static_cast<int>(stage.size()),
                 stage.data());
  }

 private:
  std::string command_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace lab2road::cli
