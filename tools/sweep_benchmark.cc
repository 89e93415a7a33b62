// ifd_sweep_benchmark: the throughput of a sweep (docs/sweeps.md), in cases
// per second, three ways on the same cases (a 10 x 6 sub-grid of the shipped
// straight-roll sweep, n = 61, no validation, no plots):
//   --jobs=1 and --jobs=2 in one process (interleaved, medians of
//   --repeats), with and without continuation, and
//   one `ifd` process per case, one after another (what a shell loop
//   does; the aircraft files it needs are written beforehand, untimed).
// Prints a table; run it on an idle machine for figures that mean much.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gflags/gflags.h"
#include "ifd/app/run.h"
#include "ifd/core/stopwatch.h"
#include "ifd/io/data_paths.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/study/key_path.h"

extern char** environ;

DEFINE_int32(repeats, 3, "runs of each in-process configuration");
DEFINE_int32(loop_cases, 60, "cases of the one-process-per-case loop");

namespace {

using ifd::Now;
using ifd::SecondsSince;

namespace fs = std::filesystem;

// CPU seconds of this process, or of its waited-for children.
double CpuSeconds(int who) {
  rusage usage;
  getrusage(who, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null",
                                   O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned =
      posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The sweep file of the benchmark in `root`: a 10 x 6 sub-grid of the
// shipped straight-roll sweep, n = 61.
std::string WriteSweepFile(const fs::path& root) {
  const std::string sweep = (root / "sweep.yaml").string();
  std::ofstream(sweep) << "maneuver: straight_roll\n"
                       << "aircraft: " << ifd::DefaultAircraftPath() << "\n"
                       << "elements: 61\n"
                       << "vary:\n"
                       << "  period: {from: 3, to: 12, step: 1}\n"
                       << "  aircraft.flight_condition.airspeed_m_s: "
                          "{from: 150, to: 230, step: 16}\n";
  return sweep;
}

// An in-process configuration and its timings.
struct Config {
  const char* name;
  int jobs;
  bool continuation;
  std::vector<double> seconds, cpu;
};

// The in-process configurations, interleaved over --repeats runs after a
// warm-up.
std::vector<Config> RunInProcess(const std::string& sweep,
                                 const fs::path& root) {
  double last_cpu = 0;
  auto run = [&](int jobs, bool continuation) {
    ifd::RunOptions o;
    o.sweep = sweep;
    o.output_dir = (root / "out").string();
    o.overwrite = true;
    o.validate = false;
    o.plots = false;
    o.quiet = true;
    o.jobs = jobs;
    o.continuation = continuation;
    const auto start = Now();
    const double cpu = CpuSeconds(RUSAGE_SELF);
    const int code = ifd::Run(o);
    const double s = SecondsSince(start);
    last_cpu = CpuSeconds(RUSAGE_SELF) - cpu;
    if (code != 0) std::fprintf(stderr, "sweep failed with %d\n", code);
    return s;
  };
  std::vector<Config> configs = {
      {"in process, --jobs=1", 1, true, {}, {}},
      {"in process, --jobs=2", 2, true, {}, {}},
      {"in process, --jobs=1, no continuation", 1, false, {}, {}},
      {"in process, --jobs=2, no continuation", 2, false, {}, {}}};
  run(2, true);  // warm-up
  for (int r = 0; r < FLAGS_repeats; ++r) {
    for (Config& c : configs) {
      c.seconds.push_back(run(c.jobs, c.continuation));
      c.cpu.push_back(last_cpu);
    }
  }
  return configs;
}

// The one-process-per-case loop's commands: the aircraft files first, into
// `root` (untimed).
std::vector<std::vector<std::string>> LoopCommands(const fs::path& root) {
  std::string text, error;
  ifd::ReadTextFile(ifd::DefaultAircraftPath(), "aircraft", &text, &error);
  std::vector<std::vector<std::string>> commands;
  for (int i = 0; i < FLAGS_loop_cases; ++i) {
    const double period = 3 + (i / 6) % 10;
    const double speed = 150 + 16 * (i % 6);
    std::string patched;
    ifd::PatchYamlNumber(text, "flight_condition.airspeed_m_s", speed, &patched,
                         &error);
    const std::string aircraft =
        (root / ("a4d_" + std::to_string(i) + ".yaml")).string();
    std::ofstream(aircraft) << patched;
    commands.push_back(
        {IFD_BINARY, "--maneuver=straight_roll", "--elements=61",
         "--period=" + std::to_string(period), "--aircraft=" + aircraft,
         "--output_dir=" + (root / ("loop_" + std::to_string(i))).string(),
         "--validate=false", "--plots=false", "--quiet"});
  }
  return commands;
}

// The table and the ratios.
void PrintResults(int cases, const std::vector<Config>& configs, double loop,
                  double loop_cpu, int failed) {
  std::printf(
      "%d cases (straight roll, n = 61, no validation), medians of %d "
      "runs; %d cores\n\n",
      cases, FLAGS_repeats, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
  std::printf(
      "| configuration | s per sweep | cases/s | CPU s per sweep | cases per "
      "CPU s |\n|---|---|---|---|---|\n");
  for (const Config& c : configs) {
    const double s = Median(c.seconds), cpu = Median(c.cpu);
    std::printf("| %s | %.3f | %.1f | %.3f | %.1f |\n", c.name, s, cases / s,
                cpu, cases / cpu);
  }
  const double loop_rate = FLAGS_loop_cases / loop;
  std::printf(
      "| one ifd process per case (%d cases%s) | %.3f | %.1f | %.3f | %.1f "
      "|\n\n",
      FLAGS_loop_cases, failed ? ", some failed" : "",
      loop * cases / FLAGS_loop_cases, loop_rate,
      loop_cpu * cases / FLAGS_loop_cases, FLAGS_loop_cases / loop_cpu);
  const double one = cases / Median(configs[0].seconds);
  const double two = cases / Median(configs[1].seconds);
  std::printf(
      "--jobs=2 / --jobs=1: %.2fx; --jobs=2 / process per case: "
      "%.2fx; --jobs=1 / process per case: %.2fx\n",
      two / one, two / loop_rate, one / loop_rate);
  std::printf(
      "continuation: --jobs=1 %.2fx, --jobs=2 %.2fx of the time "
      "without\n",
      Median(configs[0].seconds) / Median(configs[2].seconds),
      Median(configs[1].seconds) / Median(configs[3].seconds));
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  const fs::path root = fs::temp_directory_path() /
                        ("ifd_sweep_benchmark_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string sweep = WriteSweepFile(root);
  const int cases = 60;
  const std::vector<Config> configs = RunInProcess(sweep, root);
  const std::vector<std::vector<std::string>> commands = LoopCommands(root);
  const double loop_cpu_start = CpuSeconds(RUSAGE_CHILDREN);
  const auto loop_start = Now();
  int failed = 0;
  for (const auto& command : commands) failed += Spawn(command) != 0;
  const double loop = SecondsSince(loop_start);
  const double loop_cpu = CpuSeconds(RUSAGE_CHILDREN) - loop_cpu_start;
  PrintResults(cases, configs, loop, loop_cpu, failed);
  fs::remove_all(root);
  return failed ? 1 : 0;
}
