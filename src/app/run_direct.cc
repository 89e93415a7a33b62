// --problem=direct: parse -> load -> initial state -> solve -> report.
#include <cmath>
#include <filesystem>
#include <memory>

#include "ifd/app/run_common.h"
#include "ifd/core/stopwatch.h"
#include "ifd/direct/direct.h"
#include "ifd/element/time_element.h"
#include "ifd/io/files.h"
#include "ifd/report/report.h"
#include "ifd/report/trajectory_files.h"
#include "ifd/trim/helicopter_trim.h"
#include "ifd/trim/trim.h"

namespace ifd {
namespace {

// The initial state: the trimmed level flight (--initial_state=level_trim),
// the first row of a nodes.csv file (--initial_state=FILE), or the
// nodes.csv next to the controls. Returns an exit code (kExitOk on success).
int InitialState(const RunOptions& options, const AircraftModel& model,
                 double t0, double dt0, NodeState* initial) {
  std::string error;
  if (options.initial_state == "level_trim") {
    const double speed =
        options.speed > 0 ? options.speed : model.reference_speed();
    const SteadyCondition level = model.trim_profile().level_zero_sideslip
                                      ? HelicopterLevelFlight(speed)
                                      : LevelFlight(speed, 0.0);
    TrimResult trim;
    DefaultTrimGuess(model, level, &trim.q, &trim.delta);
    if (!SolveTrim(model, level, TrimOptions(), &trim, &error)) {
      return Fail(kExitFailure, "--initial_state=level_trim: " + error);
    }
    *initial = MakeNodeState(model.body(), trim.q, Eigen::Vector3d::Zero(),
                             trim.v_b, trim.omega_b);
    return kExitOk;
  }
  std::string path = options.initial_state;
  if (path.empty()) {
    path = (std::filesystem::path(options.controls).parent_path() / "nodes.csv")
               .string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      return Fail(kExitBadInput,
                  "missing initial state: no --initial_state (a nodes.csv "
                  "file or level_trim) and no nodes.csv next to the "
                  "controls (" +
                      path + ")");
    }
  }
  double t_initial = 0;
  if (!ReadInitialNode(path, model.body(), initial, &t_initial, &error)) {
    return Fail(kExitBadInput, "initial state: " + error);
  }
  // Within 1e-6 of the first element's length (not relative to |t|).
  if (!(std::abs(t_initial - t0) <= 1e-6 * dt0)) {
    return Fail(kExitBadInput,
                "initial state " + path + " at t = " + FormatNumber(t_initial) +
                    " s but the controls start at t0 = " + FormatNumber(t0) +
                    " s");
  }
  return kExitOk;
}

}  // namespace

int RunDirect(const RunOptions& options) {
  const auto start = Now();
  // Parse.
  if (options.output_dir.empty()) {
    return Fail(kExitBadInput, "--output_dir is required");
  }
  if (options.controls.empty()) {
    return Fail(kExitBadInput,
                "--problem=direct needs --controls=FILE (elements.csv "
                "columns)");
  }
  // Output folder: checked and staged before any work; never one that
  // holds the run's inputs (the controls, the initial state, the nodes.csv
  // next to the controls, the aircraft).
  std::string error;
  OutputFolder output;
  const std::string nodes_next_to_controls =
      (std::filesystem::path(options.controls).parent_path() / "nodes.csv")
          .string();
  if (!output.Open(options.output_dir, options.overwrite,
                   {options.controls,
                    options.initial_state == "level_trim" ? std::string()
                    : options.initial_state.empty() ? nodes_next_to_controls
                                                    : options.initial_state,
                    options.aircraft},
                   &error)) {
    return Fail(kExitBadInput, error);
  }
  // Load.
  std::unique_ptr<AircraftModel> model;
  if (!LoadModel(options, &model, &error)) return Fail(kExitBadInput, error);
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  if (!ReadControls(options.controls, &t, &controls, &error,
                    model->controls())) {
    return Fail(kExitBadInput, "--controls: " + error);
  }
  NodeState initial;
  if (const int code =
          InitialState(options, *model, t[0], t[1] - t[0], &initial)) {
    return code;
  }
  // Solve.
  Trajectory trajectory;
  DirectReport direct;
  DirectOptions direct_options;  // --tolerance, --max_iterations per element
  direct_options.tolerance = options.tolerance;
  direct_options.max_iterations = options.max_iterations;
  if (!SolveDirect(*model, t, controls, initial, direct_options, &trajectory,
                   &direct, &error)) {
    return Fail(kExitFailure, error);
  }
  // Report.
  DirectRunReport report;
  report.options = &options;
  report.model = model.get();
  report.trajectory = &trajectory;
  report.direct = &direct;
  const Json summary = DirectSummaryJson(report, SecondsSince(start));
  if (!WriteOutput(&output, DirectFiles(report, summary), /*plots=*/false,
                   &error)) {
    return Fail(kExitFailure, error);
  }
  PrintDirectSummary(report);
  if (!options.quiet) {
    std::printf("wrote %s/{nodes,elements}.csv, summary.json\n",
                options.output_dir.c_str());
  }
  return kExitOk;
}

}  // namespace ifd
