// ifd: inverse flight dynamics from the command line. A thin gflags layer
// over ifd::Run (src/app/run.h); `ifd --help` lists the flags, `ifd --version`
// prints the version.
//
// The command line is parsed here rather than by gflags::ParseCommandLineFlags,
// which exits with status 1 on a flag it cannot parse and accepts the flags of
// every linked library: here only ifd's own flags (those defined in this file)
// are accepted, each value goes through gflags::SetCommandLineOption (which
// reports instead of exiting), and every bad flag exits with 2 (bad input)
// and a message naming it.
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "gflags/gflags.h"
#include "glog/logging.h"
#include "ifd/app/run.h"
#include "ifd/io/data_paths.h"

#ifndef IFD_VERSION
#define IFD_VERSION "unknown"
#endif

DEFINE_string(problem, "inverse", "inverse | trim | direct");
DEFINE_string(method, "time_elements",
              "inverse: time_elements | differentiation | integration");
DEFINE_bool(compare, false,
            "inverse: the time elements, differentiation and integration "
            "methods side by side, their controls overlaid (compare_*.png)");
DEFINE_string(maneuver, "",
              "inverse: straight_roll | helicoidal_roll | a file of "
              "data/maneuvers; trim: level | hover | turn | steady_roll | "
              "straight_roll | helicoidal_roll");
DEFINE_string(maneuver_file, "",
              "inverse: a maneuver described in a YAML file "
              "(docs/maneuvers.md); --maneuver=NAME also finds "
              "data/maneuvers/NAME.yaml");
DEFINE_string(trajectory, "",
              "inverse: a recorded trajectory (CSV: t, x, y, z and any of "
              "roll, pitch, heading, airspeed; docs/maneuvers.md) as the "
              "prescribed motion, in the soft form");
DEFINE_string(aircraft, ifd::DefaultAircraftPath().c_str(),
              "aircraft data file (YAML); default: a maneuver file's "
              "aircraft: key, else the A-4D");
DEFINE_string(output_dir, "", "directory for the output files");
DEFINE_int32(elements, 0, "number of time elements (odd); 0: default");
DEFINE_double(period, 0, "maneuver period T [s]; 0: the maneuver's default");
DEFINE_double(tolerance, 1e-10, "stop at this scaled residual max-norm");
DEFINE_int32(max_iterations, 20, "maximum Newton iterations");
DEFINE_string(trust_region, "levenberg_marquardt",
              "levenberg_marquardt | dogleg");
DEFINE_string(linear_solver, "sparse_schur",
              "sparse_schur | sparse_normal_cholesky | iterative_schur | "
              "dense_schur | dense_qr | dense_normal_cholesky");
DEFINE_string(sparse_library, "suite_sparse",
              "suite_sparse | eigen_sparse | cx_sparse");
DEFINE_string(solver, "ceres",
              "nonlinear solver: ceres | newton_lu | newton_block");
DEFINE_string(sparse_lu, "klu", "newton_lu's sparse LU: klu | umfpack");
DEFINE_string(limits, "",
              "inverse: apply the aircraft file's control_limits as bounds: "
              "all, none, or a comma list of controls (e.g. throttle); "
              "empty: the maneuver file's limits key");
DEFINE_double(
    regularization, 0,
    "inverse, soft form or limits: every control's deviation from its trim "
    "counts 1 per this many deg (the throttle per deg x pi/180); "
    "0: the maneuver's");
DEFINE_double(
    regularization_rate, 0,
    "inverse, soft form or limits: every control's rate from element to "
    "element counts 1 per this many deg/s (the throttle per "
    "deg/s x pi/180); 0: the maneuver's");
DEFINE_string(form, "",
              "inverse: nominal (constraints as equations; soft where limits "
              "make it infeasible) | soft (weighted least squares); empty: "
              "the maneuver file's form key");
DEFINE_int32(threads, 0,
             "threads for Jacobian evaluation and Schur elimination; 0: "
             "automatic (2, or 1 on a single core)");
DEFINE_int32(sequencing_above, 1001,
             "start from a solved coarser grid (mesh sequencing) above this "
             "many elements; 0: always start from the trims");
DEFINE_int32(coarsening, 8,
             "mesh sequencing: the coarser grid has about elements / "
             "coarsening elements (2 to 1000)");
DEFINE_int32(amplitude_steps, 0,
             "amplitude continuation of a maneuver file's path, from the "
             "steady flight to the maneuver in this many steps (each solve "
             "starting from the last); 0: only when the solve from the trims "
             "fails (then 4 steps, halved where one fails); -1: never");
DEFINE_bool(validate, true,
            "fly the computed controls (direct problem and continuous 6-DOF)");
DEFINE_bool(plots, true, "write PNG plots with gnuplot");
DEFINE_bool(quiet, false, "no iteration table");
DEFINE_bool(overwrite, false,
            "replace an --output_dir that holds an earlier run's files (as a "
            "whole; a folder with other files is never replaced)");
DEFINE_double(time, 0, "trim: time in the paper maneuver [s]");
DEFINE_double(speed, 0,
              "trim, and direct with --initial_state=level_trim: airspeed "
              "[m/s]; 0: the aircraft's");
DEFINE_double(gamma_deg, 0, "trim level: flight-path angle [deg]");
DEFINE_double(bank_deg, 0, "trim turn: bank angle [deg]");
DEFINE_double(turn_rate_deg_s, 0, "trim turn: turn rate [deg/s]");
DEFINE_double(load_factor, 0, "trim turn: load factor [-]");
DEFINE_double(roll_rate_deg_s, 0, "trim steady_roll: roll rate [deg/s]");
DEFINE_double(roll_deg, 0, "trim steady_roll: roll angle now [deg]");
DEFINE_string(controls, "", "direct: control file with elements.csv columns");
DEFINE_string(initial_state, "",
              "direct: nodes.csv-style file whose first row is the initial "
              "state, or level_trim (trimmed level flight at --speed); "
              "default: nodes.csv next to --controls");
DEFINE_string(sweep, "",
              "a sweep file (YAML, see data/sweeps/): run its cases in "
              "parallel into --output_dir (cases.csv, sweep.json, "
              "feasibility.png)");
DEFINE_string(merge, "",
              "join the folders of a sweep's shards (DIR,DIR,... or a glob "
              "such as 'out/shard_*') into --output_dir");
DEFINE_string(shard, "",
              "sweep: K/N runs the K-th of N deterministic slices (e.g. "
              "$SLURM_ARRAY_TASK_ID/N); default: all cases");
DEFINE_int32(jobs, 0, "sweep: cases in parallel; 0: the number of cores");
DEFINE_bool(keep_cases, false,
            "sweep: each case's inverse-run files in case_<index>/");
DEFINE_bool(resume, false,
            "sweep: continue the sweep in --output_dir, skipping the cases "
            "already in its cases.csv");
DEFINE_bool(continuation, true,
            "sweep: start each case from its solved neighbour's solution "
            "when that is closer than the trims");

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// --help: ifd's flags by problem. Every flag of this file is in one group
// (checked when the help is printed).
struct FlagGroup {
  const char* title;
  std::vector<const char*> flags;
};

const std::vector<FlagGroup>& FlagGroups() {
  static const std::vector<FlagGroup> groups = {
      {"common",
       {"problem", "maneuver", "aircraft", "output_dir", "overwrite",
        "tolerance", "max_iterations", "speed", "quiet"}},
      {"inverse (--problem=inverse, the default)",
       {"maneuver_file",  "trajectory",      "elements",
        "period",         "trust_region",    "linear_solver",
        "sparse_library", "threads",         "sequencing_above",
        "coarsening",     "amplitude_steps", "validate",
        "plots",          "method",          "compare",
        "solver",         "sparse_lu",       "limits",
        "form",           "regularization",  "regularization_rate"}},
      {"trim (--problem=trim)",
       {"time", "gamma_deg", "bank_deg", "turn_rate_deg_s", "load_factor",
        "roll_rate_deg_s", "roll_deg"}},
      {"direct (--problem=direct)", {"controls", "initial_state"}},
      {"sweep (--sweep=FILE, --merge=DIR,...; the inverse flags apply)",
       {"sweep", "merge", "shard", "jobs", "keep_cases", "resume",
        "continuation"}},
  };
  return groups;
}

bool IsOwnFlag(const std::string& name, gflags::CommandLineFlagInfo* info) {
  return gflags::GetCommandLineFlagInfo(name.c_str(), info) &&
         info->filename == __FILE__;
}

void PrintHelp() {
  std::printf(
      "ifd %s: inverse flight dynamics (Borri, Bottasso & Montelaghi 1997)\n"
      "  ifd --maneuver=straight_roll --output_dir=out/straight_roll\n"
      "  ifd --problem=trim --maneuver=turn --bank_deg=60\n"
      "  ifd --problem=direct --controls=out/straight_roll/elements.csv "
      "--output_dir=out/flown\n"
      "Exit status: 0 success, 1 a solve that fails or does not converge, "
      "2 bad input.\n",
      IFD_VERSION);
  std::vector<gflags::CommandLineFlagInfo> all;
  gflags::GetAllFlags(&all);
  std::vector<std::string> grouped;
  for (const FlagGroup& group : FlagGroups()) {
    std::printf("\n%s:\n", group.title);
    for (const char* name : group.flags) {
      gflags::CommandLineFlagInfo info;
      CHECK(IsOwnFlag(name, &info)) << "help lists an unknown flag " << name;
      std::printf("  --%s (%s; default: %s)\n      %s\n", name,
                  info.type.c_str(),
                  info.type == "string" && info.default_value.empty()
                      ? "none"
                      : info.default_value.c_str(),
                  info.description.c_str());
      grouped.push_back(name);
    }
  }
  std::printf("\nother:\n  --help  this text\n  --version  the version\n");
  for (const gflags::CommandLineFlagInfo& info : all) {
    if (info.filename != __FILE__) continue;
    bool listed = false;
    for (const std::string& name : grouped)
      listed = listed || name == info.name;
    CHECK(listed) << "flag --" << info.name << " is in no help group";
  }
}

// Whether --aircraft was on the command line (a maneuver file's aircraft:
// key applies otherwise).
bool aircraft_given = false;

int BadFlag(const std::string& message) {
  std::fprintf(stderr, "ifd: error: %s (see ifd --help)\n", message.c_str());
  return kExitBadInput;
}

// Parses argv into ifd's flags. Returns -1 to go on, otherwise the exit code
// (0 after --help or --version).
int ParseFlags(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.size() < 2 || arg[0] != '-') {
      return BadFlag("unexpected argument '" + arg + "'");
    }
    if (arg == "--") {
      if (i + 1 < argc) {
        return BadFlag("unexpected argument '" + std::string(argv[i + 1]) +
                       "'");
      }
      break;
    }
    const size_t dashes = arg[1] == '-' ? 2 : 1;
    const size_t equals = arg.find('=');
    std::string name =
        arg.substr(dashes, equals == std::string::npos ? std::string::npos
                                                       : equals - dashes);
    const bool has_value = equals != std::string::npos;
    std::string value = has_value ? arg.substr(equals + 1) : "";
    if (name == "help" || name == "helpfull" || name == "helpshort" ||
        name == "h" || name == "?") {
      PrintHelp();
      return 0;
    }
    if (name == "version") {
      std::printf("ifd %s\n", IFD_VERSION);
      return 0;
    }
    gflags::CommandLineFlagInfo info;
    if (!IsOwnFlag(name, &info)) {
      // --noNAME for a boolean flag.
      if (!has_value && name.size() > 2 && name.compare(0, 2, "no") == 0 &&
          IsOwnFlag(name.substr(2), &info) && info.type == "bool") {
        name = name.substr(2);
        value = "false";
      } else {
        return BadFlag("unknown flag '" + arg + "'");
      }
    } else if (!has_value) {
      if (info.type == "bool") {
        value = "true";
      } else if (i + 1 < argc) {
        value = argv[++i];  // --name value
      } else {
        return BadFlag("--" + name + " needs a value (" + info.type + ")");
      }
    }
    if (name == "aircraft") aircraft_given = true;
    if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      return BadFlag("--" + name + "=" + value + ": not a valid " + info.type +
                     (info.type == "int32" ? " (a 32-bit integer)" : ""));
    }
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  // Messages of glog (and of a CHECK that should never fire) go to stderr,
  // never to log files in /tmp.
  FLAGS_logtostderr = true;
  google::InitGoogleLogging(argv[0]);
  if (const int code = ParseFlags(argc, argv); code >= 0) return code;
  ifd::RunOptions options;
  options.problem = FLAGS_problem;
  options.method = FLAGS_method;
  options.compare = FLAGS_compare;
  options.maneuver = FLAGS_maneuver;
  options.maneuver_file = FLAGS_maneuver_file;
  options.trajectory = FLAGS_trajectory;
  options.aircraft = FLAGS_aircraft;
  options.aircraft_default = !aircraft_given;
  options.output_dir = FLAGS_output_dir;
  options.elements = FLAGS_elements;
  options.period = FLAGS_period;
  options.tolerance = FLAGS_tolerance;
  options.max_iterations = FLAGS_max_iterations;
  options.trust_region = FLAGS_trust_region;
  options.linear_solver = FLAGS_linear_solver;
  options.sparse_library = FLAGS_sparse_library;
  options.solver = FLAGS_solver;
  options.sparse_lu = FLAGS_sparse_lu;
  options.limits = FLAGS_limits;
  options.form = FLAGS_form;
  options.regularization = FLAGS_regularization;
  options.regularization_rate = FLAGS_regularization_rate;
  options.threads = FLAGS_threads;
  options.sequencing_above = FLAGS_sequencing_above;
  options.coarsening = FLAGS_coarsening;
  options.amplitude_steps = FLAGS_amplitude_steps;
  options.validate = FLAGS_validate;
  options.plots = FLAGS_plots;
  options.quiet = FLAGS_quiet;
  options.overwrite = FLAGS_overwrite;
  options.time = FLAGS_time;
  options.speed = FLAGS_speed;
  options.gamma_deg = FLAGS_gamma_deg;
  options.bank_deg = FLAGS_bank_deg;
  options.turn_rate_deg_s = FLAGS_turn_rate_deg_s;
  options.load_factor = FLAGS_load_factor;
  options.roll_rate_deg_s = FLAGS_roll_rate_deg_s;
  options.roll_deg = FLAGS_roll_deg;
  options.controls = FLAGS_controls;
  options.initial_state = FLAGS_initial_state;
  options.sweep = FLAGS_sweep;
  options.merge = FLAGS_merge;
  options.shard = FLAGS_shard;
  options.jobs = FLAGS_jobs;
  options.keep_cases = FLAGS_keep_cases;
  options.resume = FLAGS_resume;
  options.continuation = FLAGS_continuation;
  // The last resort: every failure ends with a message and an exit code,
  // never std::terminate. Run() checks its inputs, so reaching these is a
  // bug or the machine running out of memory.
  try {
    return ifd::Run(options);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "ifd: error: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ifd: error: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "ifd: error: internal error (unknown exception)\n");
  }
  return kExitFailure;
}
