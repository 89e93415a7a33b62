// --method=differentiation|integration: parse -> load -> march -> validate
// -> report.
#include "src/baselines/run_baseline.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "maneuvers/registry.h"
#include "src/baselines/differentiation.h"
#include "src/baselines/integration.h"
#include "src/io.h"
#include "src/plots.h"
#include "src/report.h"
#include "src/run_common.h"
#include "src/validation.h"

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

int RunBaselineInverse(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Parse.
  const MarchingMethod* method = nullptr;
  for (const MarchingMethod& m : kMarchingMethods) {
    if (options.method == m.name) method = &m;
  }
  if (method == nullptr) {
    return Fail(kExitBadInput, "--method=" + options.method +
                                   ": unknown method (use " +
                                   InverseMethodNames() + ")");
  }
  if (options.output_dir.empty()) {
    return Fail(kExitBadInput, "--output_dir is required");
  }
  const ManeuverInfo* info = FindManeuver(options.maneuver);
  if (info == nullptr) {
    return Fail(kExitBadInput,
                "--maneuver=" + options.maneuver +
                    ": unknown maneuver (known: " + ManeuverNames() + ")");
  }
  if (options.period < 0 || !std::isfinite(options.period)) {
    return Fail(kExitBadInput,
                "--period=" + FormatNumber(options.period) +
                    ": the period must be a positive number of seconds");
  }
  const double period =
      options.period > 0 ? options.period : info->default_period;
  const int n =
      options.elements != 0 ? options.elements : info->default_elements;
  if (n < 1) {
    return Fail(kExitBadInput, "--elements=" + std::to_string(n) +
                                   ": a march needs at least one step");
  }
  if (!(options.tolerance > 0)) {
    return Fail(kExitBadInput, "--tolerance must be positive");
  }
  MarchingOptions marching;
  marching.tolerance = options.tolerance;
  // Load.
  std::unique_ptr<AircraftModel> model;
  std::string error;
  if (!LoadModel(options, &model, &error)) return Fail(kExitBadInput, error);
  const std::unique_ptr<Maneuver> maneuver = info->make(*model, period);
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
  if (!output.Open(options.output_dir, options.overwrite, {options.aircraft},
                   &error)) {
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
  if (options.plots) {
    files["plots.gp"] =
        PlotScript(maneuver->name() + " (" + options.method + " method)",
                   model->controls(), /*with_trims=*/false);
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
    std::printf("wrote %s/{nodes,elements}.csv, summary.json%s\n",
                options.output_dir.c_str(), options.plots ? ", plots" : "");
  }
  return kExitOk;
}

}  // namespace ifd
