// --method=differentiation|integration: parse -> load -> march -> validate
// -> report.
#include "ifd/app/run_baseline.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "ifd/app/compare.h"
#include "ifd/app/run_common.h"
#include "ifd/baselines/differentiation.h"
#include "ifd/baselines/integration.h"
#include "ifd/core/name_table.h"
#include "ifd/core/stopwatch.h"
#include "ifd/direct/validation.h"
#include "ifd/io/files.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/report/plots.h"
#include "ifd/report/report.h"
#include "ifd/report/trajectory_files.h"

namespace ifd {
namespace {

// The marching methods, an explicit table.
struct MarchingMethod {
  const char* name;
  bool (*solve)(const AircraftModel&, const Maneuver&, int,
                const MarchingOptions&, MarchingSolution*, std::string*);
};

constexpr MarchingMethod kMarchingMethods[] = {
    {"differentiation", &SolveDifferentiation},
    {"integration", &SolveIntegration},
};

Json MarchingSummaryJson(const RunOptions& o, const AircraftModel& model,
                         const Maneuver& maneuver, const MarchingSolution& s,
                         const ValidationReport* validation,
                         double total_seconds) {
  Json summary = {
      {"problem", "inverse"},
      {"method", s.method},
      {"maneuver", maneuver.name()},
      {"aircraft", model.name()},
      {"aircraft_file", o.aircraft},
      {"elements", s.trajectory.num_elements()},
      {"period_s", maneuver.period()},
      {"tolerance", o.tolerance},
      {"converged", s.completed},
      {"iterations", s.total_iterations},
      {"max_iterations_per_step", s.max_iterations},
      {"final_residual_max_norm", s.max_residual},
      {"solve_seconds", s.seconds},
  };
  if (validation != nullptr) {
    summary["validation"] = {
        {"continuous_max_position_m", validation->continuous.max_position},
        {"continuous_max_attitude_deg",
         validation->continuous.max_attitude / kDegree},
        {"direct_max_position_m", validation->direct.max_position},
        {"direct_max_attitude_deg", validation->direct.max_attitude / kDegree},
    };
  }
  const ControlExtremes e = FindControlExtremes(s.trajectory);
  Json extremes = Json::object();
  for (int k = 0; k < kNumControls; ++k) {
    const ControlInfo& c = model.controls()[k];
    const std::string suffix =
        c.display_unit.empty() ? "" : "_" + c.display_unit;
    extremes[c.name + "_min" + suffix] = e.min[k] / c.display_scale;
    extremes[c.name + "_max" + suffix] = e.max[k] / c.display_scale;
  }
  summary["control_extremes"] = extremes;
  summary["total_seconds"] = total_seconds;
  return summary;
}

}  // namespace

std::string InverseMethodNames() {
  std::string names = "time_elements";
  for (const MarchingMethod& m : kMarchingMethods)
    names += ", " + std::string(m.name);
  return names;
}

namespace {

// What a marching run is asked for, checked before any work.
struct MarchingSetup {
  const MarchingMethod* method = nullptr;
  MarchedManeuver maneuver;
  double period = 0;
  int steps = 0;
};

bool ParseMarching(const RunOptions& options, MarchingSetup* setup,
                   std::string* error) {
  setup->method = FindByName(kMarchingMethods, options.method);
  if (setup->method == nullptr) {
    *error = "--method=" + options.method + ": unknown method (use " +
             InverseMethodNames() + ")";
    return false;
  }
  if (options.output_dir.empty()) {
    *error = "--output_dir is required";
    return false;
  }
  if (!FindMarchedManeuver(options, &setup->maneuver, error)) return false;
  if (options.period < 0 || !std::isfinite(options.period)) {
    *error = "--period=" + FormatNumber(options.period) +
             ": the period must be a positive number of seconds";
    return false;
  }
  setup->period = options.period > 0 ? options.period : setup->maneuver.period;
  setup->steps =
      options.elements != 0 ? options.elements : setup->maneuver.elements;
  if (setup->steps < 1) {
    *error = "--elements=" + std::to_string(setup->steps) +
             ": a march needs at least one step";
    return false;
  }
  if (!(options.tolerance > 0)) {
    *error = "--tolerance must be positive";
    return false;
  }
  return true;
}

}  // namespace

int RunBaselineInverse(const RunOptions& options) {
  const auto start = Now();
  // Parse.
  MarchingSetup setup;
  std::string error;
  if (!ParseMarching(options, &setup, &error)) {
    return Fail(kExitBadInput, error);
  }
  const MarchingMethod* method = setup.method;
  const double period = setup.period;
  const int n = setup.steps;
  MarchingOptions marching;
  marching.tolerance = options.tolerance;
  // Load.
  RunOptions load = options;
  load.aircraft = MarchedAircraft(options, setup.maneuver);
  std::unique_ptr<AircraftModel> model;
  if (!LoadModel(load, &model, &error)) return Fail(kExitBadInput, error);
  const std::unique_ptr<Maneuver> maneuver =
      MakeMarchedManeuver(setup.maneuver, *model, period, &error);
  if (maneuver == nullptr) return Fail(kExitBadInput, error);
  if (!CheckMarchable(*maneuver, n, model->scales(), &error)) {
    return Fail(kExitBadInput, "--method=" + options.method + ": " + error);
  }
  if (!options.quiet) {
    std::printf("ifd: %s by the %s method, %s, T = %g s, n = %d steps\n",
                maneuver->name().c_str(), method->name, model->name().c_str(),
                period, n);
  }
  // Output folder: checked and staged before the march.
  OutputFolder output;
  if (!output.Open(options.output_dir, options.overwrite,
                   {load.aircraft, options.maneuver_file}, &error)) {
    return Fail(kExitBadInput, error);
  }
  // March.
  MarchingSolution solution;
  if (!method->solve(*model, *maneuver, n, marching, &solution, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!solution.completed) {
    return Fail(kExitFailure, FailureMessage(solution) + "; no output written");
  }
  // Validate.
  ValidationReport validation;
  if (options.validate &&
      !ValidateByFlying(*model, solution.trajectory, &validation, &error)) {
    return Fail(kExitFailure, error);
  }
  // Report.
  const Json summary = MarchingSummaryJson(
      options, *model, *maneuver, solution,
      options.validate ? &validation : nullptr, SecondsSince(start));
  OutputFiles files;
  files["nodes.csv"] = NodesCsv(model->body(), solution.trajectory);
  files["elements.csv"] = ElementsCsv(solution.trajectory, model->controls());
  files["summary.json"] = summary.dump(1) + "\n";
  PathBox box;
  files["path.csv"] =
      InversePathCsv(*maneuver, solution.trajectory,
                     options.validate ? &validation : nullptr, &box);
  if (options.plots) {
    const std::string title =
        maneuver->name() + " (" + options.method + " method)";
    files["plots.gp"] =
        PlotScript(title, model->controls(), /*with_trims=*/false) +
        PathPlotScript(title, box);
  }
  if (!WriteOutput(&output, files, options.plots, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!options.quiet) {
    std::printf("completed: %d Newton iterations (max %d per step), %.4f s\n",
                solution.total_iterations, solution.max_iterations,
                solution.seconds);
    if (options.validate) {
      std::printf(
          "validation: continuous 6-DOF max deviation %.3e m, %.3e "
          "deg\n",
          validation.continuous.max_position,
          validation.continuous.max_attitude / kDegree);
    }
    std::printf("wrote %s/{nodes,elements,path}.csv, summary.json%s\n",
                options.output_dir.c_str(), options.plots ? ", plots" : "");
  }
  return kExitOk;
}

}  // namespace ifd
