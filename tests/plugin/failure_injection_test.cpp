// Failure injection on the real executable and the real SUMO: a full disk, an unwritable folder,
// signals at random (seeded) moments, a run killed outright, SUMO failing mid-run. Each case checks
// that what is on disk is complete and valid, says whether it is partial, and that nothing
// half-written or temporary is left behind. docs/reliability.md describes the behaviour.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <thread>
#include <utility>

#include "cli_support.hpp"

namespace lab2road::test {
namespace {

namespace fs = std::filesystem;

const std::string kHill = source_path("tests/plugin/scenarios/hill_road/hill.sumocfg");
const std::string kTown = source_path("scenarios/hilly_town/hilly_town.sumocfg");
const std::string kBrokenAt300 = source_path("tests/plugin/scenarios/hill_road/broken_at_300.sumocfg");
const std::string kVehicle = source_path("calibrations/paper_vehicle_4.vehicle.json");

// Starts lab2road with ARGS, stdout and stderr into `log`; with a file-size limit (a full disk
// without root or mounts: writes past it fail with EFBIG) and in its own process group when asked.
pid_t spawn(const std::vector<std::string>& arguments, const fs::path& log, std::optional<rlim_t> file_size_limit = {},
            bool own_group = false) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (own_group) setpgid(0, 0);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(fd, STDOUT_FILENO);
  dup2(fd, STDERR_FILENO);
  if (file_size_limit) {
    signal(SIGXFSZ, SIG_IGN);  // the write fails with EFBIG instead of killing the process
    const rlimit limit{*file_size_limit, *file_size_limit};
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  std::vector<std::string> words{LAB2ROAD_BINARY};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(LAB2ROAD_BINARY, argv.data());
  _exit(127);
}

int wait_exit_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Every file below `dir` whose name marks it as a temporary of write_file_atomically.
std::vector<fs::path> temporaries(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code error;
  for (const auto& entry : fs::recursive_directory_iterator(dir, error)) {
    if (entry.path().filename().string().find("lab2road-tmp") != std::string::npos) found.push_back(entry.path());
  }
  return found;
}

// Each CSV row has the header's number of cells (a row cut short would not).
void expect_complete_rows(const fs::path& csv) {
  const auto rows = read_csv(csv);
  ASSERT_FALSE(rows.empty()) << csv;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), rows[0].size()) << csv << " row " << r;
  }
  const std::string text = read_file(csv);
  EXPECT_EQ(text.back(), '\n') << csv << ": the last row is complete";
}

double column_sum(const fs::path& csv, const std::string& column) {
  const auto rows = read_csv(csv);
  const auto at = std::find(rows[0].begin(), rows[0].end(), column) - rows[0].begin();
  double sum = 0.0;
  for (std::size_t r = 1; r < rows.size(); ++r) sum += std::stod(rows[r][static_cast<std::size_t>(at)]);
  return sum;
}

// The outputs of one run: valid, consistent with each other and marked partial or not.
void expect_valid_outputs(const fs::path& out, bool partial) {
  ASSERT_TRUE(fs::exists(out / "summary.json")) << out;
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["partial"].get<bool>(), partial) << summary.dump(2);
  if (partial) {
    EXPECT_FALSE(summary["partial_reason"].get<std::string>().empty());
  }
  for (const char* csv : {"edges.csv", "network.csv", "vehicles.csv"}) expect_complete_rows(out / csv);
  for (const auto& [name, size] : summary["files"].items()) {
    EXPECT_EQ(fs::file_size(out / name), size.get<std::uintmax_t>()) << name;
  }
  const double total_g = summary["totals"]["co2_g"].get<double>();
  for (const char* csv : {"edges.csv", "network.csv", "vehicles.csv"}) {
    EXPECT_NEAR(column_sum(out / csv, "co2_g"), total_g, 1e-9 * std::max(1.0, total_g)) << csv;
  }
  EXPECT_EQ(temporaries(out), std::vector<fs::path>{});
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = temp_path(name);
  fs::remove_all(dir);
  return dir;
}

TEST(FailureInjection, JsonOnAFullStdoutFails) {
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // In a subshell: run_cli_command adds its own redirection of stderr after the command.
  std::string command = "(";
  command += std::string(LAB2ROAD_BINARY) + " cycle --vehicle " + kVehicle + " --cycle wltc3b --json > /dev/full 2>";
  command += temp_path("stderr.txt").string() + ")";
  const CliRun r = run_cli_command(command);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(read_file(temp_path("stderr.txt")).find("standard output"), std::string::npos);
}

TEST(FailureInjection, ATimeseriesToADeviceIsWrittenInPlaceAndItsErrorSaid) {
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const CliRun full = run_cli("cycle --vehicle " + kVehicle + " --cycle wltc3b --timeseries /dev/full");
  EXPECT_EQ(full.status, 1) << full.out;
  EXPECT_NE(full.out.find("/dev/full"), std::string::npos) << full.out;
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "the device node is still a device";
  EXPECT_EQ(run_cli("cycle --vehicle " + kVehicle + " --cycle wltc3b --timeseries /dev/null").status, 0);
  const fs::path dir = fresh_dir("timeseries_dir");
  fs::create_directories(dir);
  const CliRun into_dir = run_cli("cycle --vehicle " + kVehicle + " --cycle wltc3b --timeseries " + dir.string());
  EXPECT_EQ(into_dir.status, 1) << into_dir.out;
  EXPECT_NE(into_dir.out.find("Is a directory"), std::string::npos) << into_dir.out;
}

TEST(FailureInjection, ADiskFullRerunLeavesNoSummaryToBeTakenAsComplete) {
  const fs::path out = fresh_dir("disk_full");
  ASSERT_EQ(run_cli("run " + kHill + " --out " + out.string() + " --quiet").status, 0);
  expect_valid_outputs(out, false);
  // The same run again, where no file may grow past 4 kB: edges.csv cannot be written.
  const fs::path log = temp_path("disk_full.log");
  const pid_t pid = spawn({"run", kHill, "--out", out.string(), "--quiet"}, log, rlim_t{4096});
  EXPECT_EQ(wait_exit_status(pid), 1) << read_file(log);
  EXPECT_NE(read_file(log).find("File too large"), std::string::npos) << read_file(log);
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "the old summary must not describe the new files";
  EXPECT_EQ(temporaries(out), std::vector<fs::path>{});
}

// The hill road with SUMO's own log switched on: SUMO creates the log as it starts, so whether the
// file exists tells whether SUMO was started, on a machine of any load. The network and routes stay
// where they are (the routes name their model by a path relative to themselves).
fs::path hill_logging_to(const fs::path& log) {
  const fs::path hill = fs::path(kHill).parent_path();
  return temp_file("hill_with_log.sumocfg", "<configuration><input><net-file value=\"" +
                                                (hill / "hill.net.xml").string() + "\"/><route-files value=\"" +
                                                (hill / "hill.rou.xml").string() +
                                                "\"/></input><report><no-step-log value=\"true\"/><log value=\"" +
                                                log.string() + "\"/></report></configuration>\n");
}

TEST(FailureInjection, AnUnwritableOutputFolderFailsBeforeSumoStarts) {
  // Root passes permission bits, so the folder is made impossible: it would be under a regular file.
  const fs::path file = temp_file("not_a_dir", "x");
  const fs::path log = temp_path("sumo_started.log");
  const std::string config = hill_logging_to(log).string();
  fs::remove(log);
  const CliRun r = run_cli("run " + config + " --out " + (file / "out").string() + " --quiet");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find((file / "out").string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(log)) << "the folder is checked before SUMO starts, not after it";
  // The probe can fail: the same run into a writable folder starts SUMO, which writes its log.
  const CliRun one_step = run_cli("run " + config + " --out " + fresh_dir("one_step").string() + " --end 1 --quiet");
  EXPECT_EQ(one_step.status, 0) << one_step.out;
  EXPECT_TRUE(fs::exists(log)) << "SUMO's log option did not take effect, so the probe proves nothing";
  if (geteuid() != 0) {
    const fs::path locked = fresh_dir("locked");
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    const CliRun denied = run_cli("run " + kHill + " --out " + (locked / "out").string() + " --quiet");
    EXPECT_EQ(denied.status, 1) << denied.out;
    EXPECT_NE(denied.out.find("ermission denied"), std::string::npos) << denied.out;
    fs::permissions(locked, fs::perms::owner_all);
  }
}

TEST(FailureInjection, SignalsAtRandomMomentsLeaveValidPartialOutputs) {
  std::mt19937 random(18);  // seeded: the same moments every time
  std::uniform_int_distribution<int> delay_ms(700, 2500);
  for (const int signal_number : {SIGINT, SIGTERM, SIGINT}) {
    const fs::path out = fresh_dir("signalled");
    const fs::path log = temp_path("signalled.log");
    const pid_t pid = spawn({"run", kTown, "--out", out.string(), "--quiet"}, log);
    const int wait_ms = delay_ms(random);
    std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
    kill(pid, signal_number);
    EXPECT_EQ(wait_exit_status(pid), 1) << "signal " << signal_number << " after " << wait_ms << " ms\n"
                                        << read_file(log);
    expect_valid_outputs(out, true);
    EXPECT_NE(read_file(log).find("interrupted"), std::string::npos) << read_file(log);
  }
}

TEST(FailureInjection, SumoFailingMidRunGivesPartialOutputs) {
  // broken_at_300: the hill's traffic and a vehicle departing at 300 s on an edge that does not
  // exist; SUMO reads routes ahead as it goes and fails when it reaches that one.
  const fs::path out = fresh_dir("sumo_failing");
  const CliRun r = run_cli("run " + kBrokenAt300 + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("SUMO failed"), std::string::npos) << r.out;
  expect_valid_outputs(out, true);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_GT(summary["totals"]["co2_g"].get<double>(), 0.0) << "the traffic before the failure is accounted";
  EXPECT_GT(summary["simulated_s"].get<double>(), 200.0) << "SUMO read the broken vehicle only late";
  EXPECT_LT(summary["simulated_s"].get<double>(), 300.0);
}

TEST(FailureInjection, StaleTemporariesOfAKilledWriterAreRemovedByTheNextRun) {
  const fs::path out = fresh_dir("stale");
  fs::create_directories(out);
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path stale = out / (std::string(".summary.json.lab2road-tmp.") + std::to_string(dead));
  std::ofstream(stale) << "{\"partial\": fal";
  ASSERT_EQ(run_cli("run " + kHill + " --out " + out.string() + " --quiet").status, 0);
  EXPECT_FALSE(fs::exists(stale));
  expect_valid_outputs(out, false);
}

// A small study: 1 variant and the baseline × 3 seeds of the hill road, 6 runs (a few seconds).
fs::path small_study() {
  return temp_file("failure_study.json", R"({"scenario": ")" + kHill + R"(", "seeds": [1, 2, 3],
      "variants": [{"name": "heavy", "effects": {"payload_mass": 300}}]})");
}

// comparison.csv of the small study run without interruption (once per test process).
const std::string& uninterrupted_comparison() {
  static const std::string csv = [] {
    const fs::path dir = fresh_dir("study_uninterrupted");
    const CliRun r = run_cli(std::string("study ") + small_study().string() + " --out " + dir.string() + " --jobs 2");
    EXPECT_EQ(r.status, 0) << r.out;
    return read_file(dir / "comparison.csv");
  }();
  return csv;
}

// The processes whose parent is `parent` (from /proc).
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> children;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = read_file(entry.path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    fields >> state >> ppid;
    if (ppid == parent) children.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return children;
}

// Each run directory of a stopped study: complete, partial-and-valid, or without a summary.
void expect_every_run_valid_or_absent(const fs::path& dir) {
  for (const auto& variant : fs::directory_iterator(dir)) {
    if (!variant.is_directory()) continue;
    for (const auto& run : fs::directory_iterator(variant.path())) {
      if (!fs::exists(run.path() / "summary.json")) continue;
      const auto summary = nlohmann::json::parse(read_file(run.path() / "summary.json"));
      expect_valid_outputs(run.path(), summary["partial"].get<bool>());
    }
  }
  EXPECT_EQ(temporaries(dir), std::vector<fs::path>{});
}

TEST(FailureInjection, AnInterruptedStudyResumesToTheUninterruptedResult) {
  const std::string& expected = uninterrupted_comparison();
  ASSERT_FALSE(expected.empty());
  std::mt19937 random(1807);                               // seeded: the same moments every time
  std::uniform_int_distribution<int> delay_ms(200, 1200);  // a hill run takes 0.3-1.5 s
  const fs::path dir = fresh_dir("study_interrupted");
  const fs::path log = temp_path("study_interrupted.log");
  const pid_t pid = spawn({"study", small_study().string(), "--out", dir.string(), "--jobs", "1"}, log, {}, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
  kill(-pid, SIGINT);  // the whole group, as Ctrl-C in a terminal
  EXPECT_EQ(wait_exit_status(pid), 1) << read_file(log);
  EXPECT_NE(read_file(log).find("stopped"), std::string::npos) << read_file(log);
  expect_every_run_valid_or_absent(dir);
  EXPECT_TRUE(fs::exists(dir / "comparison.csv")) << "the complete runs are compared";
  const CliRun resumed =
      run_cli(std::string("study ") + small_study().string() + " --out " + dir.string() + " --jobs 2");
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_EQ(read_file(dir / "comparison.csv"), expected);
}

TEST(FailureInjection, AStudyRunKilledOutrightIsReportedAndResumed) {
  const std::string& expected = uninterrupted_comparison();
  const fs::path dir = fresh_dir("study_killed");
  const fs::path log = temp_path("study_killed.log");
  const pid_t pid = spawn({"study", small_study().string(), "--out", dir.string(), "--jobs", "1"}, log, {}, true);
  // The first run's process, killed as the OOM killer would: no chance to write anything.
  std::vector<pid_t> runs;
  for (int tries = 0; tries < 200 && runs.empty(); ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    runs = children_of(pid);
  }
  ASSERT_FALSE(runs.empty()) << "the study started no run";
  kill(runs.front(), SIGKILL);
  EXPECT_EQ(wait_exit_status(pid), 1) << read_file(log);
  EXPECT_NE(read_file(log).find("killed by signal 9"), std::string::npos) << read_file(log);
  expect_every_run_valid_or_absent(dir);
  const CliRun resumed =
      run_cli(std::string("study ") + small_study().string() + " --out " + dir.string() + " --jobs 2");
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("5 resumed"), std::string::npos) << "only the killed run runs again\n" << resumed.out;
  EXPECT_EQ(read_file(dir / "comparison.csv"), expected);
}

TEST(FailureInjection, ASigtermToTheStudyAloneStopsItsRunsToo) {
  // A batch scheduler signals the study's process only; its runs (the town, 4500 s of traffic, many
  // seconds each) are told too and write their partial outputs now.
  const fs::path study = temp_file("town_study.json", R"({"scenario": ")" + kTown + R"(", "seeds": [1],
      "variants": [{"name": "heavy", "effects": {"payload_mass": 300}}]})");
  const fs::path dir = fresh_dir("study_sigterm");
  const fs::path log = temp_path("study_sigterm.log");
  const pid_t pid = spawn({"study", study.string(), "--out", dir.string(), "--jobs", "2"}, log, {}, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit_status(pid), 1) << read_file(log);
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  // That the runs stopped rather than ran to their end is the simulated_s below; this only bounds a
  // hang (a fixed 20 s failed on a loaded machine under the sanitizers, the outputs being written).
  EXPECT_LT(stop_s, 300.0) << "the study did not stop";
  for (const char* run : {"baseline/seed_1", "heavy/seed_1"}) {
    expect_valid_outputs(dir / run, true);
    EXPECT_LT(nlohmann::json::parse(read_file(dir / run / "summary.json"))["simulated_s"].get<double>(), 4500.0);
  }
}

// Alive and not a zombie (an orphan's parent may never reap it in a container).
bool running(pid_t pid) {
  const std::string stat = read_file(fs::path("/proc") / std::to_string(pid) / "stat");
  const std::size_t close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

TEST(FailureInjection, AStudyKilledOutrightTakesItsRunsWithIt) {
  // kill -9 of the study (the OOM killer, a lost node): its runs of the town, each many seconds of
  // traffic, stop at once with partial outputs instead of writing on into folders nobody waits for.
  const fs::path study = temp_file("town_study_killed.json", R"({"scenario": ")" + kTown + R"(", "seeds": [1],
      "variants": [{"name": "heavy", "effects": {"payload_mass": 300}}]})");
  const fs::path dir = fresh_dir("study_killed_outright");
  const fs::path log = temp_path("study_killed_outright.log");
  const pid_t pid = spawn({"study", study.string(), "--out", dir.string(), "--jobs", "2"}, log, {}, true);
  std::vector<pid_t> runs;
  for (int tries = 0; tries < 400 && runs.size() < 2; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    runs = children_of(pid);
  }
  ASSERT_EQ(runs.size(), 2u) << read_file(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit_status(pid), 128 + SIGKILL);
  for (const pid_t run : runs) {
    // Told by the kernel (PR_SET_PDEATHSIG), each writes its partial outputs first: up to minutes
    // under the sanitizers on a loaded machine.
    for (int tries = 0; tries < 6000 && running(run); ++tries)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_FALSE(running(run)) << "a run of the killed study goes on";
  }
  for (const char* run : {"baseline/seed_1", "heavy/seed_1"}) {
    if (fs::exists(dir / run / "summary.json")) expect_valid_outputs(dir / run, true);
  }
  EXPECT_TRUE(temporaries(dir).empty());
}

// The process of MPI rank `rank` running a study into `dir`, or 0 (from /proc: its environment).
pid_t mpi_rank_process(int rank, const fs::path& dir) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string environment = read_file(entry.path() / "environ"), command = read_file(entry.path() / "cmdline");
    std::replace(environment.begin(), environment.end(), '\0', '\n');
    // The study itself, not its runs (which inherit the environment): its first argument is "study".
    const std::size_t first = command.find('\0');
    if (first == std::string::npos || command.compare(first + 1, 6, "study\0", 6) != 0) continue;
    if (command.find(dir.string()) == std::string::npos) continue;
    if (("\n" + environment).find(std::string("\nOMPI_COMM_WORLD_RANK=") + std::to_string(rank) + "\n") !=
        std::string::npos) {
      return static_cast<pid_t>(std::stol(name));
    }
  }
  return 0;
}

TEST(FailureInjection, AnMpiRankThatDiesIsReportedAndTheStudyResumes) {
  if (run_cli_command("command -v mpirun").status != 0) GTEST_SKIP() << "no mpirun (openmpi-bin)";
  const std::string& expected = uninterrupted_comparison();
  const fs::path dir = fresh_dir("study_rank_died");
  const fs::path log = temp_path("study_rank_died.log");
  std::vector<std::string> words = {"/usr/bin/env", "mpirun", "--oversubscribe"};
  if (geteuid() == 0) words.push_back("--allow-run-as-root");
  words.insert(words.end(), {"-np", "2", LAB2ROAD_BINARY, "study", small_study().string(), "--out", dir.string()});
  const pid_t mpirun = fork();
  ASSERT_GE(mpirun, 0);
  if (mpirun == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  // Rank 1 once it runs its first run; killed outright, as a node lost.
  pid_t rank1 = 0;
  std::vector<pid_t> its_runs;
  for (int tries = 0; tries < 500 && its_runs.empty(); ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (rank1 == 0) rank1 = mpi_rank_process(1, dir);
    if (rank1 != 0) its_runs = children_of(rank1);
  }
  ASSERT_FALSE(its_runs.empty()) << "rank 1 started no run\n" << read_file(log);
  kill(rank1, SIGKILL);
  EXPECT_NE(wait_exit_status(mpirun), 0) << read_file(log);
  EXPECT_NE(read_file(log).find("signal 9"), std::string::npos) << "mpirun says the rank died\n" << read_file(log);
  // The runs the dead rank had started end with it (LAB2ROAD_STOP_WITH_PARENT), as partial runs.
  for (const pid_t run : its_runs) {
    for (int tries = 0; tries < 300 && running(run); ++tries)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_FALSE(running(run)) << "a run of the dead rank goes on";
  }
  kill(-mpirun, SIGKILL);  // whatever is left of the job
  expect_every_run_valid_or_absent(dir);
  const CliRun resumed =
      run_cli(std::string("study ") + small_study().string() + " --out " + dir.string() + " --jobs 2");
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_EQ(read_file(dir / "comparison.csv"), expected);
}

}  // namespace
}  // namespace lab2road::test
