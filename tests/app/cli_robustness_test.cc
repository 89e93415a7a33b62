// Command-line robustness (issue 16): the built `ifd` binary (IFD_BINARY,
// given by CMake) run through posix_spawn on a table of bad and edge
// invocations, as a hostile or careless user would type them. Every row
// asserts the exit code, that no signal ended the process (no CHECK abort,
// no std::terminate), a message naming the input, a bounded error output,
// and that the folder the case works in (its inputs, its --output_dir) is
// exactly as before unless the run succeeded.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

#ifndef IFD_BINARY
#error "IFD_BINARY must name the ifd executable"
#endif

struct Outcome {
  bool exited = false;
  int code = -1;
  int signal = 0;
  std::string out, err;
  bool log_files = false;  // glog wrote files (it must log to stderr only)
};

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Runs ifd with `args`, stdout and stderr to files in `logs`.
Outcome RunIfd(const std::vector<std::string>& args, const fs::path& logs) {
  fs::create_directories(logs);
  const std::string out_path = (logs / "stdout").string();
  const std::string err_path = (logs / "stderr").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null",
                                   O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {IFD_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  // glog would put its files in $TMPDIR: give it an empty one to check.
  const fs::path tmp = logs / "tmp";
  fs::create_directories(tmp);
  std::vector<std::string> env = {"TMPDIR=" + tmp.string()};
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("TMPDIR=", 0) != 0) env.push_back(*e);
  }
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  Outcome outcome;
  const int spawned = posix_spawn(&pid, IFD_BINARY, &actions, nullptr,
                                  argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    outcome.err = "posix_spawn failed";
    return outcome;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  outcome.exited = WIFEXITED(status);
  outcome.code = outcome.exited ? WEXITSTATUS(status) : -1;
  outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  outcome.out = ReadAll(out_path);
  outcome.err = ReadAll(err_path);
  outcome.log_files = !fs::is_empty(tmp);
  return outcome;
}

// Every path under `dir` with its contents ("<dir>" for folders).
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> tree;
  if (!fs::exists(dir)) return tree;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    tree[name] = entry.is_directory() ? "<dir>" : ReadAll(entry.path());
  }
  return tree;
}

std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// A row of the table. In args and files, {dir} is the case's own folder;
// a file whose content starts with "@" is a copy of that file of the good
// run ("@elements.csv", "@nodes.csv", "@a4d.yaml"), optionally followed by
// "|from|to" edits.
struct Case {
  std::string name;
  std::vector<std::string> args;
  int code;
  std::vector<std::string> messages;  // each must appear in stderr
  std::map<std::string, std::string> files = {};
  std::vector<std::string> outputs = {};  // files a successful run writes
};

// Reads the default aircraft and the outputs of one good, small run.
class CliRobustnessTest : public ::testing::TestWithParam<Case> {
 public:
  static void SetUpTestSuite() {
    base_ = fs::temp_directory_path() /
            ("ifd_cli_robustness_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_);
    const Outcome good = RunIfd({"--maneuver=straight_roll", "--elements=31",
                                 "--plots=false", "--validate=false", "--quiet",
                                 "--output_dir=" + (base_ / "good").string()},
                                base_ / "good_logs");
    ASSERT_EQ(good.code, 0) << good.err;
    good_["elements.csv"] = ReadAll(base_ / "good" / "elements.csv");
    good_["nodes.csv"] = ReadAll(base_ / "good" / "nodes.csv");
    good_["a4d.yaml"] = ReadAll(IFD_SOURCE_DIR "/data/aircraft/a4d.yaml");
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

 protected:
  static std::string Content(std::string spec) {
    if (spec.empty() || spec[0] != '@') return spec;
    std::vector<std::string> parts;
    std::stringstream stream(spec.substr(1));
    for (std::string part; std::getline(stream, part, '|');) {
      parts.push_back(part);
    }
    std::string text = good_.at(parts[0]);
    for (size_t k = 1; k + 1 < parts.size(); k += 2) {
      const size_t at = text.find(parts[k]);
      EXPECT_NE(at, std::string::npos) << parts[k];
      if (at != std::string::npos)
        text.replace(at, parts[k].size(), parts[k + 1]);
    }
    return text;
  }

  static fs::path base_;
  static std::map<std::string, std::string> good_;
};

fs::path CliRobustnessTest::base_;
std::map<std::string, std::string> CliRobustnessTest::good_;

TEST_P(CliRobustnessTest, ExitCodeMessageNoSignalFolderUntouched) {
  const Case& c = GetParam();
  const fs::path dir = base_ / ("case_" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, spec] : c.files) {
    if (spec == "<dir>") {
      fs::create_directories(dir / name);
    } else {
      WriteAll(dir / name, Content(spec));
    }
  }
  std::vector<std::string> args;
  for (const std::string& a : c.args)
    args.push_back(Replace(a, "{dir}", dir.string()));
  const auto before = Snapshot(dir);
  const Outcome outcome = RunIfd(args, base_ / ("logs_" + c.name));
  EXPECT_TRUE(outcome.exited) << "ended by signal " << outcome.signal << "\n"
                              << outcome.err;
  EXPECT_EQ(outcome.code, c.code) << outcome.err;
  for (const std::string& message : c.messages) {
    EXPECT_NE(outcome.err.find(Replace(message, "{dir}", dir.string())),
              std::string::npos)
        << "message '" << message << "' not in:\n"
        << outcome.err.substr(0, 2000);
  }
  for (const char* bad : {"Check failed", "terminate called", "*** "}) {
    EXPECT_EQ(outcome.err.find(bad), std::string::npos) << outcome.err;
  }
  EXPECT_LT(outcome.err.size(), 16384u) << "unbounded error output";
  EXPECT_FALSE(outcome.log_files) << "log files written";
  if (c.code != 0) {
    EXPECT_NE(outcome.err.find("ifd: error: "), std::string::npos)
        << outcome.err;
    EXPECT_EQ(Snapshot(dir), before) << "the case's folder was changed";
  } else {
    for (const std::string& output : c.outputs) {
      EXPECT_TRUE(fs::exists(dir / output)) << output;
    }
    // No staging folder left beside the output.
    for (const auto& [name, content] : Snapshot(dir)) {
      EXPECT_EQ(name.find(".ifd-"), std::string::npos) << name;
    }
  }
}

const std::string kOut = "--output_dir={dir}/out";
const std::string kFast = "--plots=false";
const std::string kNoValidate = "--validate=false";
const std::string kN31 = "--elements=31";
const std::string kRoll = "--maneuver=straight_roll";

// An inverse run with `flag`: straight roll, fast settings, output in the
// case's folder.
Case Inverse(const std::string& name, const std::string& flag,
             const std::vector<std::string>& messages, int code = 2) {
  return {name, {kRoll, kN31, kFast, kNoValidate, kOut, flag}, code, messages};
}
Case Trim(const std::string& name, const std::vector<std::string>& flags,
          const std::vector<std::string>& messages) {
  std::vector<std::string> args = {"--problem=trim"};
  args.insert(args.end(), flags.begin(), flags.end());
  return {name, args, 2, messages};
}
Case Aircraft(const std::string& name, const std::string& yaml,
              const std::vector<std::string>& messages) {
  return {name,
          {"--problem=trim", "--aircraft={dir}/aircraft.yaml"},
          2,
          messages,
          {{"aircraft.yaml", yaml}}};
}
Case Direct(const std::string& name, const std::string& controls,
            const std::vector<std::string>& messages,
            const std::vector<std::string>& extra = {},
            std::map<std::string, std::string> files = {}) {
  std::vector<std::string> args = {"--problem=direct",
                                   "--controls={dir}/in/elements.csv", kOut};
  args.insert(args.end(), extra.begin(), extra.end());
  files["in/elements.csv"] = controls;
  if (files.count("in/nodes.csv") == 0) files["in/nodes.csv"] = "@nodes.csv";
  return {name, args, 2, messages, files};
}

std::string ManyUnknownKeys() {
  std::string yaml = "@a4d.yaml|name: A-4D|name: A-4D\n";
  for (int k = 0; k < 100000; ++k) yaml += "junk" + std::to_string(k) + ": 1\n";
  return yaml;
}

// A valid maneuver file (a wings-level 100 m climb, the loader tests'
// popup), and the rows of --maneuver_file: each edits it into one bad
// specification, which the loader refuses (exit 2) with the file, line and
// key before any solve and without touching the output folder.
const char kManeuver[] =
    "name: popup_cli\n"                                                   // 1
    "period_s: 20\n"                                                      // 2
    "elements: 31\n"                                                      // 3
    "speed_m_s: aircraft\n"                                               // 4
    "offset_m: [3864.864, 0, -100]\n"                                     // 5
    "motion:\n"                                                           // 6
    "  position:\n"                                                       // 7
    "    - line: {velocity_m_s: [193.2432, 0, 0]}\n"                      // 8
    "    - quintic: {axis: z, amplitude: -100, start_s: 2, end_s: 18}\n"  // 9
    "  roll_deg:\n"                                                       // 10
    "    - polynomial: {coefficients: [0]}\n"                             // 11
    "constraints:\n"                                                      // 12
    "  - type: path\n"                                                    // 13
    "  - type: roll_angle\n";                                             // 14

std::string EditedManeuver(const std::string& from, const std::string& to) {
  std::string text = kManeuver;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Case ManeuverFile(const std::string& name, const std::string& yaml,
                  const std::vector<std::string>& messages,
                  const std::vector<std::string>& extra = {},
                  std::map<std::string, std::string> files = {}) {
  std::vector<std::string> args = {"--maneuver_file={dir}/m.yaml", kFast,
                                   kNoValidate, kOut};
  args.insert(args.end(), extra.begin(), extra.end());
  files.emplace("m.yaml", yaml);  // unless the row makes it a folder
  return {name, args, 2, messages, files};
}

std::vector<Case> ManeuverFileCases() {
  return {
      ManeuverFile("mfile_missing", kManeuver,
                   {"{dir}/missing.yaml: cannot open the maneuver file"},
                   {"--maneuver_file={dir}/missing.yaml"}),
      ManeuverFile("mfile_folder", kManeuver,
                   {"{dir}/m.yaml: cannot open the maneuver file",
                    "not a "
                    "regular file"},
                   {"--maneuver_file={dir}/m.yaml"}, {{"m.yaml", "<dir>"}}),
      ManeuverFile("mfile_syntax", "name: [popup\n",
                   {"m.yaml:", "YAML syntax error"}),
      ManeuverFile(
          "mfile_unknown_key",
          EditedManeuver("elements: 31\n", "elements: 31\nperiod: 3\n"),
          {"m.yaml:4: period: unknown key (expected one of: name,"}),
      ManeuverFile("mfile_unknown_motion_key",
                   EditedManeuver("  roll_deg:", "  roll:"),
                   {"m.yaml:10: motion.roll: unknown key"}),
      ManeuverFile("mfile_unknown_constraint",
                   EditedManeuver("type: path", "type: trajectory"),
                   {"m.yaml:13: constraints[0].type: unknown constraint type "
                    "'trajectory' (known: roll_angle, wing_axis,",
                    "airspeed, flight_path_angle, sideslip, phase)"}),
      ManeuverFile("mfile_constraint_parameter",
                   EditedManeuver("  - type: path\n",
                                  "  - {type: path, speed_m_s: 190}\n"),
                   {"m.yaml:13: constraints[0].speed_m_s: is not a parameter "
                    "of path (it has none)"}),
      ManeuverFile("mfile_count_too_many",
                   EditedManeuver("  - type: roll_angle\n",
                                  "  - type: roll_angle\n"
                                  "  - type: element_velocity\n"),
                   {"m.yaml:12: constraints: the constraints give path 3 + "
                    "roll_angle 1 + element_velocity 3 = 7 equations per "
                    "element and node; a periodic problem needs 4, one per "
                    "control (aileron, elevator, rudder, throttle)"}),
      ManeuverFile("mfile_count_too_few",
                   EditedManeuver("  - type: path\n", ""),
                   {"the constraints give roll_angle 1 = 1 equations per "
                    "element and node; a periodic problem needs 4"}),
      ManeuverFile("mfile_phase_with_given_period",
                   EditedManeuver("  - type: roll_angle\n",
                                  "  - type: roll_angle\n  - type: phase\n"),
                   {"m.yaml:12: constraints: the constraints give phase 1 = 1 "
                    "equations in all besides those per element and node"}),
      ManeuverFile("mfile_roll_not_periodic",
                   EditedManeuver("coefficients: [0]}",
                                  "coefficients: [0]}\n"
                                  "    - ramp: {change: 90}"),
                   {"m.yaml:10: motion.roll_deg: changes by 90 deg over the "
                    "period, not a multiple of 360 deg"}),
      ManeuverFile("mfile_airspeed_not_periodic",
                   EditedManeuver("  - type: path\n",
                                  "  - type: path\n  - {type: airspeed, "
                                  "speed_m_s: [{ramp: {change: 10}}, "
                                  "{polynomial: {coefficients: [190]}}]}\n"),
                   {"m.yaml:14: constraints[1].speed_m_s: the airspeed law is "
                    "not periodic: 190 m/s at 0, 200 m/s at T = 20 s"}),
      ManeuverFile("mfile_expression_syntax",
                   EditedManeuver("- polynomial: {coefficients: [0]}",
                                  "- expression: {value: \"2*q\"}"),
                   {"m.yaml:11: motion.roll_deg[0].expression.value: position "
                    "3 of the expression '2*q': Unexpected token \"q\""}),
      ManeuverFile("mfile_table_times_not_increasing",
                   EditedManeuver("- polynomial: {coefficients: [0]}",
                                  "- table: {file: bank.csv}"),
                   {"m.yaml:11: motion.roll_deg[0].table.file: ",
                    "bank.csv:4: t: the times must increase, got 5 after 5"},
                   {}, {{"bank.csv", "t,value\n0,0\n5,30\n5,40\n20,0\n"}}),
      ManeuverFile("mfile_table_missing",
                   EditedManeuver("- polynomial: {coefficients: [0]}",
                                  "- table: {file: nope.csv}"),
                   {"m.yaml:11: motion.roll_deg[0].table.file: ", "nope.csv"}),
      ManeuverFile("mfile_elements_even",
                   EditedManeuver("elements: 31", "elements: 30"),
                   {"m.yaml:3: elements: must be an odd whole number in [3, ",
                    "got 30"}),
      ManeuverFile("mfile_elements_flag_even", kManeuver, {"--elements=30"},
                   {"--elements=30"}),
      ManeuverFile("mfile_period_zero",
                   EditedManeuver("period_s: 20", "period_s: 0"),
                   {"m.yaml:2: period_s: must be >= 0.1"}),
      ManeuverFile("mfile_period_negative",
                   EditedManeuver("period_s: 20", "period_s: -20"),
                   {"m.yaml:2: period_s: must be >= 0.1"}),
      ManeuverFile("mfile_period_flag_negative", kManeuver, {"--period=-6"},
                   {"--period=-6"}),
      ManeuverFile("mfile_with_compare", kManeuver,
                   {"--maneuver_file", "marching baselines"}, {"--compare"}),
      // The unedited file solves and writes its run.
      {"mfile_valid",
       {"--maneuver_file={dir}/m.yaml", kFast, kNoValidate, "--quiet", kOut},
       0,
       {},
       {{"m.yaml", kManeuver}},
       {"out/summary.json", "out/path.csv", "out/nodes.csv"}},
  };
}

// A recorded trajectory (--trajectory): level flight at 193.24 m/s, 8 rows
// over 7 s (7 elements by default).
std::string LevelRecord(int rows = 8) {
  std::string text = "t,x,y,z,roll\n";
  for (int i = 0; i < rows; ++i) {
    text +=
        std::to_string(i) + "," + std::to_string(193.24 * i) + ",0,-1000,0\n";
  }
  return text;
}

Case Record(const std::string& name, const std::string& csv,
            const std::vector<std::string>& messages,
            const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"--trajectory={dir}/r.csv", kFast,
                                   kNoValidate, kOut};
  args.insert(args.end(), extra.begin(), extra.end());
  return {name, args, 2, messages, {{"r.csv", csv}}};
}

std::vector<Case> RecordCases() {
  std::string backwards = LevelRecord();
  backwards.replace(backwards.find("\n3,"), 3, "\n1,");
  return {
      Record("traj_missing", LevelRecord(),
             {"{dir}/missing.csv: cannot read the trajectory file"},
             {"--trajectory={dir}/missing.csv"}),
      Record("traj_missing_column", "t,x,y,roll\n0,0,0,0\n1,1,0,0\n",
             {"r.csv: line 1: missing column(s) z"}),
      Record("traj_unknown_column", "t,x,y,z,roll,alpha\n0,0,0,0,0,0\n",
             {"r.csv: line 1: unknown column 'alpha'"}),
      Record("traj_times_not_increasing", backwards,
             {"r.csv: line 5: t = 1 s does not increase"}),
      Record("traj_too_few_rows", LevelRecord(),
             {"r.csv: 8 data rows are too few for a grid of 31 elements"},
             {"--elements=31"}),
      Record("traj_even_elements", LevelRecord(), {"--elements=6"},
             {"--elements=6"}),
      Record("traj_with_maneuver", LevelRecord(),
             {"--trajectory", "no --maneuver or --maneuver_file"},
             {"--maneuver=straight_roll"}),
      Record("traj_with_period", LevelRecord(), {"--period"}, {"--period=6"}),
      Record("traj_regularization_nominal", LevelRecord(),
             {"--regularization", "soft form only"},
             {"--form=nominal", "--regularization=1"}),
      Record("traj_regularization_negative", LevelRecord(),
             {"--regularization_rate=-1"}, {"--regularization_rate=-1"}),
      Record("traj_with_compare", LevelRecord(),
             {"--trajectory", "marching baselines"}, {"--compare"}),
      // The record solves (soft form) and writes its run.
      {"traj_valid",
       {"--trajectory={dir}/r.csv", kFast, kNoValidate, "--quiet", kOut},
       0,
       {},
       {{"r.csv", LevelRecord()}},
       {"out/summary.json", "out/outputs.csv", "out/path.csv"}},
  };
}

const char kControlsHeader[] =
    "element,t0,t1,aileron,elevator,rudder,throttle\n";

std::vector<Case> Cases() {
  const std::string h = kControlsHeader;
  return {
      // Flags that do not parse, unknown flags, stray arguments.
      {"elements_text", {"--elements=abc"}, 2, {"--elements=abc"}},
      {"elements_empty", {"--elements="}, 2, {"--elements="}},
      {"elements_overflow", {"--elements=99999999999"}, 2, {"--elements"}},
      {"elements_fraction", {"--elements=1.5"}, 2, {"--elements=1.5"}},
      {"elements_no_value", {"--elements"}, 2, {"--elements needs a value"}},
      {"period_text", {"--period=six"}, 2, {"--period=six"}},
      {"tolerance_suffix", {"--tolerance=1e-10x"}, 2, {"--tolerance"}},
      {"unknown_flag", {"--bogus=1"}, 2, {"--bogus"}},
      {"glog_flag", {"--v=2"}, 2, {"--v=2"}},
      {"bool_text", {"--plots=maybe"}, 2, {"--plots=maybe"}},
      {"positional", {"extra"}, 2, {"'extra'"}},
      {"after_double_dash", {"--", "x"}, 2, {"'x'"}},
      // Inverse problem: every number non-numeric above; here negative,
      // zero, NaN, inf, huge and tiny.
      Inverse("elements_negative", "--elements=-1", {"--elements=-1"}),
      Inverse("elements_one", "--elements=1", {"--elements=1"}),
      Inverse("elements_even", "--elements=4", {"--elements=4"}),
      Inverse("elements_int_max", "--elements=2147483647", {"--elements"}),
      Inverse("elements_billion", "--elements=1000000001", {"--elements"}),
      Inverse("elements_memory", "--elements=999999",
              {"--elements=999999", "memory"}),
      Inverse("period_nan", "--period=nan", {"--period=nan"}),
      Inverse("period_inf", "--period=inf", {"--period=inf"}),
      Inverse("period_negative", "--period=-6", {"--period=-6"}),
      Inverse("period_tiny", "--period=1e-300", {"--period"}),
      Inverse("period_huge", "--period=1e300", {"--period"}),
      {"helix_period_huge",
       {"--maneuver=helicoidal_roll", kN31, kFast, kOut, "--period=1e300"},
       2,
       {"--period"}},
      Inverse("tolerance_inf", "--tolerance=inf", {"--tolerance=inf"}),
      Inverse("tolerance_nan", "--tolerance=nan", {"--tolerance=nan"}),
      Inverse("tolerance_zero", "--tolerance=0", {"--tolerance=0"}),
      Inverse("tolerance_negative", "--tolerance=-1", {"--tolerance=-1"}),
      Inverse("tolerance_tiny", "--tolerance=1e-300", {"--tolerance"}),
      Inverse("tolerance_huge", "--tolerance=1e300", {"--tolerance"}),
      Inverse("iterations_negative", "--max_iterations=-1",
              {"--max_iterations=-1"}),
      Inverse("iterations_zero", "--max_iterations=0", {"--max_iterations=0"}),
      Inverse("iterations_huge", "--max_iterations=2147483647",
              {"--max_iterations"}),
      Inverse("threads_negative", "--threads=-1", {"--threads=-1"}),
      Inverse("threads_huge", "--threads=100000", {"--threads=100000"}),
      Inverse("sequencing_negative", "--sequencing_above=-5",
              {"--sequencing_above=-5"}),
      Inverse("coarsening_one", "--coarsening=1", {"--coarsening=1"}),
      Inverse("speed_nan_unused", "--speed=nan", {"--speed=nan"}),
      Inverse("maneuver_unknown", "--maneuver=loop", {"--maneuver=loop"}),
      Inverse("maneuver_empty", "--maneuver=", {"--maneuver="}),
      Inverse("problem_unknown", "--problem=fly", {"--problem=fly"}),
      Inverse("trust_region_unknown", "--trust_region=newton",
              {"--trust_region=newton"}),
      Inverse("linear_solver_unknown", "--linear_solver=magic",
              {"--linear_solver=magic"}),
      Inverse("sparse_library_unknown", "--sparse_library=mkl",
              {"--sparse_library=mkl"}),
      Inverse("limits_unknown_control", "--limits=flaps",
              {"--limits=flaps", "unknown control 'flaps'"}),
      Inverse("form_unknown", "--form=hard", {"--form=hard"}),
      {"output_dir_missing", {kRoll, kN31}, 2, {"--output_dir"}},
      Inverse("output_dir_unwritable", "--output_dir=/proc/ifd_out",
              {"--output_dir=/proc/ifd_out"}),
      {"output_dir_is_file",
       {kRoll, kN31, kFast, "--output_dir={dir}/file"},
       2,
       {"--output_dir={dir}/file", "not a folder"},
       {{"file", "x"}}},
      {"output_dir_under_file",
       {kRoll, kN31, kFast, "--output_dir={dir}/file/out"},
       2,
       {"--output_dir={dir}/file/out"},
       {{"file", "x"}}},
      {"output_dir_not_empty",
       {kRoll, kN31, kFast, kOut},
       2,
       {"--output_dir={dir}/out", "--overwrite"},
       {{"out/summary.json", "{}"}, {"out/alpha.png", "old"}}},
      {"overwrite_foreign_files",
       {kRoll, kN31, kFast, kOut, "--overwrite"},
       2,
       {"thesis.tex"},
       {{"out/summary.json", "{}"}, {"out/thesis.tex", "precious"}}},
      {"inverse_not_converged",
       {kRoll, kN31, kFast, kNoValidate, kOut, "--max_iterations=1"},
       1,
       {"did not converge", "no output written"}},
      // Aircraft files.
      Inverse("aircraft_missing", "--aircraft={dir}/missing.yaml",
              {"{dir}/missing.yaml"}),
      Inverse("aircraft_folder", "--aircraft={dir}",
              {"{dir}", "not a regular"}),
      Aircraft("aircraft_empty", "", {"aircraft.yaml", "empty"}),
      Aircraft("aircraft_blank", "\n  \n", {"aircraft.yaml", "empty"}),
      Aircraft("aircraft_syntax", "name: [unclosed\n",
               {"aircraft.yaml", "YAML syntax error"}),
      Aircraft("aircraft_list", "- 1\n- 2\n", {"aircraft.yaml", "mapping"}),
      Aircraft("aircraft_airspeed_tiny",
               "@a4d.yaml|airspeed_m_s: 193.2432|airspeed_m_s: 1e-300",
               {"airspeed_m_s"}),
      Aircraft("aircraft_mass_tiny",
               "@a4d.yaml|mass_kg: 7973.26|mass_kg: 1e-200", {"mass_kg"}),
      Aircraft("aircraft_chord_tiny",
               "@a4d.yaml|chord_m: 3.29184|chord_m: 1e-200", {"chord_m"}),
      Aircraft("aircraft_nan", "@a4d.yaml|CLa: 3.50|CLa: .nan", {"CLa"}),
      Aircraft("aircraft_huge_coefficient", "@a4d.yaml|CLa: 3.50|CLa: 1e300",
               {"CLa"}),
      Aircraft("aircraft_law_unknown",
               "@a4d.yaml|\nlaw: linear_derivatives|\nlaw: neural", {"neural"}),
      Aircraft("aircraft_deep_nesting", "a: " + std::string(100000, '['),
               {"aircraft.yaml", "YAML syntax error"}),
      Inverse("aircraft_path_too_long",
              "--aircraft={dir}/" + std::string(5000, 'a'), {"too long"}),
      Inverse("output_dir_name_too_long",
              "--output_dir={dir}/" + std::string(300, 'a'), {"--output_dir"}),
      Aircraft("aircraft_100000_unknown_keys", ManyUnknownKeys(),
               {"unknown key", "more problems"}),
      // Trim.
      Trim("trim_gamma_nan", {"--maneuver=level", "--gamma_deg=nan"},
           {"--gamma_deg=nan"}),
      Trim("trim_gamma_90", {"--maneuver=level", "--gamma_deg=90"},
           {"--gamma_deg=90"}),
      Trim("trim_bank_nan", {"--maneuver=turn", "--bank_deg=nan"},
           {"--bank_deg=nan"}),
      Trim("trim_bank_90", {"--maneuver=turn", "--bank_deg=90"},
           {"--bank_deg=90"}),
      Trim("trim_rate_nan", {"--maneuver=turn", "--turn_rate_deg_s=nan"},
           {"--turn_rate_deg_s=nan"}),
      Trim("trim_rate_huge", {"--maneuver=turn", "--turn_rate_deg_s=1e300"},
           {"--turn_rate_deg_s"}),
      Trim("trim_load_factor_low", {"--maneuver=turn", "--load_factor=0.5"},
           {"--load_factor=0.5"}),
      Trim("trim_turn_nothing", {"--maneuver=turn"}, {"--maneuver=turn"}),
      Trim("trim_roll_rate_inf",
           {"--maneuver=steady_roll", "--roll_rate_deg_s=inf"},
           {"--roll_rate_deg_s=inf"}),
      Trim("trim_time_nan", {"--maneuver=straight_roll", "--time=nan"},
           {"--time=nan"}),
      Trim("trim_time_negative", {"--maneuver=straight_roll", "--time=-1"},
           {"--time=-1"}),
      Trim("trim_time_after_period", {"--maneuver=straight_roll", "--time=7"},
           {"--time=7"}),
      Trim("trim_helix_period_huge",
           {"--maneuver=helicoidal_roll", "--period=1e300"}, {"--period"}),
      Trim("trim_speed_tiny", {"--speed=1e-300"}, {"--speed=1e-300"}),
      Trim("trim_speed_negative", {"--speed=-5"}, {"--speed=-5"}),
      Trim("trim_speed_nan", {"--speed=nan"}, {"--speed=nan"}),
      Trim("trim_speed_huge", {"--speed=1e300"}, {"--speed"}),
      Trim("trim_unknown", {"--maneuver=loop"}, {"--maneuver=loop"}),
      // Direct problem and its files.
      {"direct_no_controls", {"--problem=direct", kOut}, 2, {"--controls"}},
      Direct("controls_missing", "@elements.csv", {"{dir}/nope.csv"},
             {"--controls={dir}/nope.csv"}),
      Direct("controls_empty", "", {"elements.csv", "empty"}),
      Direct("controls_header_only", h, {"no data rows"}),
      Direct("controls_ragged", h + "1,0,1,0,0,0\n",
             {"elements.csv:2", "fields"}),
      Direct("controls_nan", h + "1,0,1,nan,0,0,0.3\n",
             {"column aileron", "not a finite number"}),
      Direct("controls_missing_column", "t0,t1\n0,1\n", {"missing column"}),
      Direct("controls_gap_at_large_time",
             h + "1,1000000,1000000.01,0,0,0,0.3\n"
                 "2,1000000.0105,1000000.02,0,0,0,0.3\n",
             {"data row 2", "contiguous"}),
      Direct("controls_tiny_step", h + "1,0,1e-300,0,0,0,0.3\n",
             {"element length"}),
      Direct("controls_huge_control", h + "1,0,0.1,1e300,0,0,0.3\n",
             {"a control is beyond"}),
      Direct("controls_with_bom_no_nodes",
             "\xEF\xBB\xBF" + h + "1,0,0.1,0,0,0,0.3\n",
             {"in/nodes.csv", "not a regular file"}, {},
             {{"in/nodes.csv", "<dir>"}}),
      Direct("initial_quaternion_not_unit", "@elements.csv",
             {"unit quaternion"}, {},
             {{"in/nodes.csv", std::string("node,t,x,y,z,qw,qx,qy,qz,phi,theta,"
                                           "psi,u,v,w,p,q,r\n"
                                           "1,0,0,0,0,2,0,0,0,0,0,0,190,0,10,"
                                           "0,0,0\n")}}),
      Direct("initial_at_rest", "@elements.csv", {"airspeed"}, {},
             {{"in/nodes.csv", std::string("node,t,x,y,z,qw,qx,qy,qz,phi,theta,"
                                           "psi,u,v,w,p,q,r\n"
                                           "1,0,0,0,0,1,0,0,0,0,0,0,0,0,0,"
                                           "0,0,0\n")}}),
      Direct("initial_wrong_time", "@elements.csv", {"t0"}, {},
             {{"in/nodes.csv", std::string("node,t,x,y,z,qw,qx,qy,qz,phi,theta,"
                                           "psi,u,v,w,p,q,r\n"
                                           "1,3,0,0,0,1,0,0,0,0,0,0,190,0,10,"
                                           "0,0,0\n")}}),
      Direct("initial_state_folder", "@elements.csv", {"not a regular file"},
             {"--initial_state={dir}/in"}),
      Direct("level_trim_speed_negative", "@elements.csv", {"--speed=-5"},
             {"--initial_state=level_trim", "--speed=-5"}),
      {"direct_into_its_inputs",
       {"--problem=direct", "--controls={dir}/in/elements.csv",
        "--output_dir={dir}/in", "--overwrite"},
       2,
       {"input"},
       {{"in/elements.csv", "@elements.csv"},
        {"in/nodes.csv", "@nodes.csv"},
        {"in/summary.json", "{}"}}},
      // Edge invocations that must work.
      {"help", {"--help"}, 0, {}},
      {"version", {"--version"}, 0, {}},
      {"quote_in_output_dir",
       {kRoll, kN31, kNoValidate, "--quiet", "--output_dir={dir}/pilot's run"},
       0,
       {},
       {},
       {"pilot's run/summary.json", "pilot's run/alpha.png"}},
      {"overwrite_replaces_a_run",
       {kRoll, kN31, kFast, kNoValidate, "--quiet", kOut, "--overwrite"},
       0,
       {},
       {{"out/summary.json", "{}"}, {"out/alpha.png", "old"}},
       {"out/summary.json"}},
      {"direct_bom_controls",
       {"--problem=direct", "--controls={dir}/in/elements.csv", kOut,
        "--quiet"},
       0,
       {},
       {{"in/elements.csv",
         "@elements.csv|element,t0|\xEF\xBB\xBF"
         "element,t0"},
        {"in/nodes.csv", "@nodes.csv"}},
       {"out/nodes.csv"}},
  };
}

INSTANTIATE_TEST_SUITE_P(ManeuverFile, CliRobustnessTest,
                         ::testing::ValuesIn(ManeuverFileCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

INSTANTIATE_TEST_SUITE_P(Record, CliRobustnessTest,
                         ::testing::ValuesIn(RecordCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

INSTANTIATE_TEST_SUITE_P(Table, CliRobustnessTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

TEST(CliRobustnessTableTest, HasAtLeastSixtyCases) {
  EXPECT_GE(Cases().size(), 60u);
}

TEST(CliHelpTest, ListsIfdsFlagsOnlyByProblem) {
  const fs::path logs = fs::temp_directory_path() /
                        ("ifd_cli_help_" + std::to_string(::getpid()));
  const Outcome help = RunIfd({"--help"}, logs);
  EXPECT_EQ(help.code, 0);
  for (const char* text : {"common:", "inverse", "trim", "direct", "--elements",
                           "--controls", "--overwrite"}) {
    EXPECT_NE(help.out.find(text), std::string::npos) << text;
  }
  for (const char* foreign : {"--logtostderr", "--flagfile", "--minloglevel"}) {
    EXPECT_EQ(help.out.find(foreign), std::string::npos) << foreign;
  }
  const Outcome version = RunIfd({"--version"}, logs);
  EXPECT_EQ(version.code, 0);
  EXPECT_EQ(version.out.rfind("ifd ", 0), 0u) << version.out;
  fs::remove_all(logs);
}

}  // namespace
