// The options of a run: what the command line asks of a problem, as the
// runners (src/app/) read them and the reports record them in
// summary.json. tools/ifd_main.cc maps the flags onto it.
#ifndef IFD_REPORT_RUN_OPTIONS_H_
#define IFD_REPORT_RUN_OPTIONS_H_

#include <string>

namespace ifd {

struct RunOptions {
  std::string problem = "inverse";  // inverse | trim | direct
  std::string maneuver;             // see --help
  std::string maneuver_file;        // inverse: a maneuver file (YAML)
  std::string trajectory;           // inverse: a recorded trajectory (CSV)
  std::string aircraft;             // YAML file
  std::string output_dir;           // where the files go (inverse, direct)
  int elements = 0;                 // 0: the maneuver's default
  double period = 0;                // [s]; 0: the maneuver's default
  double tolerance = 1e-10;
  int max_iterations = 20;
  std::string trust_region = "levenberg_marquardt";
  std::string linear_solver = "sparse_schur";
  std::string sparse_library = "suite_sparse";
  bool overwrite = false;  // replace an earlier run's --output_dir as a whole
  // The nonlinear solver (InverseOptions::solver): ceres | newton_lu; and
  // the sparse LU of newton_lu: klu | umfpack.
  std::string solver = "ceres";
  std::string sparse_lu = "klu";
  int threads = 0;  // 0: automatic (InverseOptions::threads)
  // Control limits applied (all | none | control,control,...;
  // empty: the maneuver's) and the form (nominal | soft; empty: the
  // maneuver's).
  std::string limits;
  std::string form;
  // The soft form's regularization of every control (0: the maneuver's):
  // its deviation from the trims [deg; the throttle in deg x pi / 180] and
  // its rate [deg/s; likewise], the references of docs/method.md
  // section 10.
  double regularization = 0;
  double regularization_rate = 0;
  int sequencing_above = 1001;  // mesh sequencing above this n; 0: off
  int coarsening = 8;           // mesh sequencing's coarse grid: about n / this
  // Amplitude continuation of a maneuver file (src/inverse/continuation.h): N >
  // 0 steps always; 0: 4 steps when the solve from the trims fails; -1: never.
  int amplitude_steps = 0;
  bool validate = true;
  bool plots = true;
  bool quiet = false;  // no iteration table
  // --aircraft was not given (the command line's default): a maneuver file
  // that names its aircraft (`aircraft:`) then flies that one instead.
  bool aircraft_default = false;
  // Trim:
  double time = 0;       // [s], for the paper maneuvers
  double speed = 0;      // [m/s]; 0: the aircraft's airspeed
  double gamma_deg = 0;  // level: flight-path angle
  double bank_deg = 0;   // turn: one of bank, rate, load factor
  double turn_rate_deg_s = 0;
  double load_factor = 0;
  double roll_rate_deg_s = 0;  // steady_roll
  double roll_deg = 0;         // steady_roll: roll angle at the instant
  // Direct:
  std::string controls;  // elements.csv-style file
  // nodes.csv-style file (first row), or "level_trim" (the trimmed level
  // flight at --speed); default: the nodes.csv next to the controls.
  std::string initial_state;

  // Inverse: time_elements (the periodic solve) | differentiation |
  // integration (the marching baselines of src/baselines/).
  std::string method = "time_elements";
  bool compare = false;  // inverse: the three methods side by side

  // Sweeps (src/study/sweep_spec.h, src/app/run_sweep.cc): --sweep or --merge
  // select the sweep runner instead of --problem.
  std::string sweep;         // the sweep file (YAML)
  std::string merge;         // shard folders to join: DIR,DIR,... or globs
  std::string shard;         // "K/N": the K-th of N slices; empty: all
  int jobs = 0;              // cases in parallel; 0: the number of cores
  bool keep_cases = false;   // each case's files in case_<index>/
  bool resume = false;       // skip the cases already in cases.csv
  bool continuation = true;  // start from a solved neighbour when closer
};

}  // namespace ifd

#endif  // IFD_REPORT_RUN_OPTIONS_H_
