// Command-line robustness (docs/validation.md section 8): the built `ifd`
// binary (IFD_BINARY, given by CMake) run through posix_spawn on a table of bad
// and edge invocations, as a hostile or careless user would type them. Every
// row asserts the exit code, that no signal ended the process (no CHECK abort,
// no std::terminate), a message naming the input, a bounded error output,
// and that the folder the case works in (its inputs, its --output_dir) is
// exactly as before unless the run succeeded. The rows of the maneuver files
// and recorded trajectories are cli_file_cases_test.cc's.
#include "tests/app/cli_robustness.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"

extern char** environ;

namespace ifd_cli_test {
namespace {

namespace fs = std::filesystem;

#ifndef IFD_BINARY
#error "IFD_BINARY must name the ifd executable"
#endif

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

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

namespace {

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

}  // namespace

fs::path CliRobustnessTest::base_;
std::map<std::string, std::string> CliRobustnessTest::good_;

void CliRobustnessTest::SetUpTestSuite() {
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

void CliRobustnessTest::TearDownTestSuite() { fs::remove_all(base_); }

std::string CliRobustnessTest::Content(std::string spec) {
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

namespace {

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

const char kControlsHeader[] =
    "element,t0,t1,aileron,elevator,rudder,throttle\n";

// Flags that do not parse, unknown flags, stray arguments.
std::vector<Case> FlagCases() {
  return {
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
  };
}

// The inverse problem: every number non-numeric above; here negative,
// zero, NaN, inf, huge and tiny; unknown names.
std::vector<Case> InverseFlagCases() {
  return {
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
  };
}

// The output folder: missing, unwritable, not a folder, not empty, with
// files ifd does not write; a run that does not converge writes nothing.
std::vector<Case> OutputDirCases() {
  return {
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
  };
}

// Aircraft files.
std::vector<Case> AircraftCases() {
  return {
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
  };
}

// The trim.
std::vector<Case> TrimCases() {
  return {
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
  };
}

// The direct problem and its files.
std::vector<Case> DirectCases() {
  const std::string h = kControlsHeader;
  return {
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
  };
}

// Edge invocations that must work.
std::vector<Case> EdgeCases() {
  return {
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

// The table: every class of row above, in order.
std::vector<Case> Cases() {
  return Concatenated({FlagCases(), InverseFlagCases(), OutputDirCases(),
                       AircraftCases(), TrimCases(), DirectCases(),
                       EdgeCases()});
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Table, CliRobustnessTest, ::testing::ValuesIn(Cases()),
                         CaseName);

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

}  // namespace ifd_cli_test
