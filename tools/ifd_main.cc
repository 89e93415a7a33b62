// ifd: inverse flight dynamics from the command line. A thin gflags layer
// over ifd::Run (src/run.h); `ifd --help` lists the flags.
#include <cstdio>

#include "gflags/gflags.h"
#include "glog/logging.h"
#include "src/run.h"

#ifndef IFD_DEFAULT_AIRCRAFT
#define IFD_DEFAULT_AIRCRAFT "data/aircraft/a4d.yaml"
#endif

DEFINE_string(problem, "inverse", "inverse | trim | direct");
DEFINE_string(method, "time_elements",
              "inverse: time_elements | differentiation | integration");
DEFINE_string(maneuver, "",
              "inverse: straight_roll | helicoidal_roll; trim: level | turn | "
              "steady_roll | straight_roll | helicoidal_roll");
DEFINE_string(aircraft, IFD_DEFAULT_AIRCRAFT, "aircraft data file (YAML)");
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
DEFINE_int32(threads, 0,
             "threads for Jacobian evaluation and Schur elimination; 0: "
             "automatic (2, or 1 on a single core)");
DEFINE_int32(sequencing_above, 1001,
             "start from a solved coarser grid (mesh sequencing) above this "
             "many elements; 0: always start from the trims");
DEFINE_bool(validate, true,
            "fly the computed controls (direct problem and continuous 6-DOF)");
DEFINE_bool(plots, true, "write PNG plots with gnuplot");
DEFINE_bool(quiet, false, "no iteration table");
DEFINE_double(time, 0, "trim: time in the paper maneuver [s]");
DEFINE_double(speed, 0, "trim: airspeed [m/s]; 0: the aircraft's");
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

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "inverse flight dynamics (Borri, Bottasso & Montelaghi 1997)\n"
      "  ifd --maneuver=straight_roll --output_dir=out/straight_roll\n"
      "  ifd --problem=trim --maneuver=turn --bank_deg=60\n"
      "  ifd --problem=direct --controls=out/straight_roll/elements.csv "
      "--output_dir=out/flown");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  if (argc > 1) {
    std::fprintf(stderr, "ifd: error: unexpected argument '%s'\n", argv[1]);
    return 2;
  }
  ifd::RunOptions options;
  options.problem = FLAGS_problem;
  options.method = FLAGS_method;
  options.maneuver = FLAGS_maneuver;
  options.aircraft = FLAGS_aircraft;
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
  options.threads = FLAGS_threads;
  options.sequencing_above = FLAGS_sequencing_above;
  options.validate = FLAGS_validate;
  options.plots = FLAGS_plots;
  options.quiet = FLAGS_quiet;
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
  return ifd::Run(options);
}
