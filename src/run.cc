#include "src/run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "maneuvers/registry.h"
#include "src/aircraft.h"
#include "src/aircraft_model.h"
#include "src/direct.h"
#include "src/inverse.h"
#include "src/io.h"
#include "src/plots.h"
#include "src/solver_util.h"
#include "src/trim.h"
#include "src/validation.h"

namespace ifd {
namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "ifd: error: %s\n", message.c_str());
  return code;
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

// For display: values below the printed resolution as 0 (no "-0.0000").
double Shown(double value) { return std::abs(value) < 5e-5 ? 0.0 : value; }

void PrintTrim(const SteadyCondition& condition, const TrimResult& trim) {
  std::printf("trim: %s\n", condition.description.c_str());
  std::printf("  converged            %s in %d iterations, |r|_inf = %.3e\n",
              trim.converged ? "yes" : "no", trim.iterations,
              trim.residual_max_norm);
  std::printf("  roll, pitch, yaw     %10.4f %10.4f %10.4f deg\n",
              Shown(trim.euler[0] / kDegree), Shown(trim.euler[1] / kDegree),
              Shown(trim.euler[2] / kDegree));
  std::printf("  angle of attack      %10.4f deg\n",
              Shown(trim.alpha_aoa / kDegree));
  std::printf("  sideslip             %10.4f deg\n",
              Shown(trim.beta / kDegree));
  std::printf("  aileron              %10.4f deg\n",
              Shown(trim.delta[0] / kDegree));
  std::printf("  elevator             %10.4f deg\n",
              Shown(trim.delta[1] / kDegree));
  std::printf("  rudder               %10.4f deg\n",
              Shown(trim.delta[2] / kDegree));
  std::printf("  throttle             %10.5f\n", Shown(trim.delta[3]));
  std::printf("  body rates p, q, r   %10.4f %10.4f %10.4f deg/s\n",
              Shown(trim.omega_b[0] / kDegree),
              Shown(trim.omega_b[1] / kDegree),
              Shown(trim.omega_b[2] / kDegree));
  std::printf("  load factor          %10.5f\n", trim.load_factor);
}

bool LoadModel(const RunOptions& options, AircraftData* aircraft,
               std::unique_ptr<AircraftModel>* model, std::string* error) {
  if (!LoadAircraft(options.aircraft, aircraft, error)) return false;
  *model = MakeLinearAircraftModel(*aircraft);
  return true;
}

int RunTrim(const RunOptions& options) {
  AircraftData aircraft;
  std::unique_ptr<AircraftModel> model;
  std::string error;
  if (!LoadModel(options, &aircraft, &model, &error)) {
    return Fail(kExitBadInput, error);
  }
  const double speed = options.speed > 0 ? options.speed : aircraft.airspeed;
  if (!(speed > 0) || !std::isfinite(speed)) {
    return Fail(kExitBadInput, "--speed must be a positive speed in m/s");
  }
  std::unique_ptr<Maneuver> maneuver;
  SteadyCondition condition;
  const std::string& name =
      options.maneuver.empty() ? "level" : options.maneuver;
  if (name == "level") {
    condition = LevelFlight(speed, options.gamma_deg * kDegree);
  } else if (name == "turn") {
    const int given = (options.bank_deg != 0) + (options.turn_rate_deg_s != 0) +
                      (options.load_factor != 0);
    if (given != 1) {
      return Fail(kExitBadInput,
                  "--maneuver=turn needs exactly one of --bank_deg, "
                  "--turn_rate_deg_s, --load_factor");
    }
    if (options.bank_deg != 0) {
      if (std::abs(options.bank_deg) >= 90) {
        return Fail(kExitBadInput, "--bank_deg must lie in (-90, 90)");
      }
      condition = CoordinatedTurnFromBank(speed, options.bank_deg * kDegree);
    } else if (options.turn_rate_deg_s != 0) {
      condition =
          CoordinatedTurnFromRate(speed, options.turn_rate_deg_s * kDegree);
    } else {
      if (!(options.load_factor >= 1.0)) {
        return Fail(kExitBadInput,
                    "--load_factor must be at least 1 for a level turn");
      }
      condition = CoordinatedTurnFromLoadFactor(speed, options.load_factor);
    }
  } else if (name == "steady_roll") {
    condition = SteadyRoll(speed, options.roll_rate_deg_s * kDegree,
                           options.roll_deg * kDegree);
  } else if (const ManeuverInfo* info = FindManeuver(name)) {
    const double period =
        options.period > 0 ? options.period : info->default_period;
    if (options.period < 0 || !std::isfinite(options.period)) {
      return Fail(kExitBadInput, "--period must be a positive number of s");
    }
    if (options.time < 0 || options.time > period) {
      return Fail(kExitBadInput, "--time must lie in [0, period]");
    }
    maneuver = info->make(aircraft, period);
    condition = maneuver->SteadyConditionAt(options.time);
  } else {
    return Fail(kExitBadInput,
                "--maneuver=" + name +
                    ": unknown trim (use level, turn, steady_roll, " +
                    ManeuverNames() + ")");
  }
  TrimResult trim;
  DefaultTrimGuess(condition, &trim.q, &trim.delta);
  TrimOptions trim_options;
  trim_options.tolerance = options.tolerance;
  trim_options.max_iterations = options.max_iterations;
  if (!SolveTrim(*model, condition, trim_options, &trim, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!CheckEnvelope(condition, trim, TrimEnvelope(), &error)) {
    return Fail(kExitFailure, error);
  }
  PrintTrim(condition, trim);
  return 0;
}

std::string HistoryJson(const std::vector<IterationRecord>& history) {
  std::vector<std::string> items;
  for (const IterationRecord& r : history) {
    items.push_back(JsonWriter()
                        .Add("iteration", r.iteration)
                        .Add("cost", r.cost)
                        .Add("residual_max_norm", r.residual_max_norm)
                        .Add("step_norm", r.step_norm)
                        .Add("seconds", r.seconds)
                        .Add("step_accepted", r.step_accepted)
                        .str());
  }
  return JsonArray(items);
}

int RunInverse(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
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
  std::string error;
  if (!CheckPeriodicGrid(n, period, &error)) {
    return Fail(kExitBadInput, "--elements=" + std::to_string(n) +
                                   ", --period=" + FormatNumber(period) + ": " +
                                   error);
  }
  if (!(options.tolerance > 0)) {
    return Fail(kExitBadInput, "--tolerance must be positive");
  }
  InverseOptions inverse_options;
  inverse_options.tolerance = options.tolerance;
  inverse_options.max_iterations = options.max_iterations;
  inverse_options.threads = options.threads;
  inverse_options.sequencing_above = options.sequencing_above;
  inverse_options.print_iterations = !options.quiet;
  if (!ParseTrustRegion(options.trust_region, &inverse_options.trust_region,
                        &error) ||
      !ParseLinearSolver(options.linear_solver, &inverse_options.linear_solver,
                         &error) ||
      !ParseSparseLibrary(options.sparse_library,
                          &inverse_options.sparse_library, &error)) {
    return Fail(kExitBadInput, error);
  }
  if (options.threads < 0) {
    return Fail(kExitBadInput, "--threads must be 0 (automatic) or more");
  }
  AircraftData aircraft;
  std::unique_ptr<AircraftModel> model;
  if (!LoadModel(options, &aircraft, &model, &error)) {
    return Fail(kExitBadInput, error);
  }
  std::unique_ptr<Maneuver> maneuver = info->make(aircraft, period);
  if (!options.quiet) {
    std::printf("ifd: %s, %s, T = %g s, n = %d elements, tolerance %.1e\n",
                maneuver->name().c_str(), aircraft.name.c_str(), period, n,
                options.tolerance);
  }
  InverseSolution solution;
  if (!SolveInverse(*model, *maneuver, n, inverse_options, &solution, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!solution.converged) {
    std::ostringstream message;
    message << "the periodic solve of " << maneuver->name() << " (n = " << n
            << ") did not converge: scaled residual max-norm "
            << solution.final_residual_max_norm << " > tolerance "
            << options.tolerance << " after " << solution.iterations
            << " iterations (" << solution.ceres_message
            << "); no output written";
    return Fail(kExitFailure, message.str());
  }
  ValidationReport validation;
  if (options.validate &&
      !ValidateByFlying(*model, solution.trajectory, &validation, &error)) {
    return Fail(kExitFailure, error);
  }
  const TentativeSolution& tentative = solution.tentative;
  // Control extremes: the inverse problem has no control limits; say where
  // the maneuver asks for more than the aircraft has.
  Eigen::Vector4d control_min = Eigen::Vector4d::Constant(1e300);
  Eigen::Vector4d control_max = -control_min;
  for (int i = 0; i < n; ++i) {
    control_min = control_min.cwiseMin(solution.trajectory.controls(i));
    control_max = control_max.cwiseMax(solution.trajectory.controls(i));
  }
  if (control_max[3] > 1.0 || control_min[3] < 0.0) {
    std::fprintf(stderr,
                 "ifd: warning: the throttle reaches [%.3f, %.3f] of the "
                 "maximum thrust: outside [0, 1], the aircraft cannot fly "
                 "this maneuver as prescribed\n",
                 control_min[3], control_max[3]);
  }
  if (!options.quiet) {
    std::printf(
        "converged in %d iterations, |r|_inf = %.3e; trims: %.2f iterations "
        "per node (max %d)\n",
        solution.iterations, solution.final_residual_max_norm,
        tentative.trim_iterations_mean, tentative.trim_iterations_max);
    std::printf(
        "time: tentative %.4f s, periodic solve %.4f s (Jacobians %.4f s, "
        "linear solver %.4f s)\n",
        solution.tentative_seconds, solution.solve_seconds,
        solution.jacobian_seconds, solution.linear_solver_seconds);
    if (!solution.sequence.empty()) {
      std::string levels;
      for (int nc : solution.sequence) levels += std::to_string(nc) + " -> ";
      std::printf(
          "mesh sequencing: %s%d elements (%.4f s on the coarse "
          "levels)\n",
          levels.c_str(), n, solution.sequencing_seconds);
    }
    if (options.validate) {
      std::printf(
          "validation: direct problem max deviation %.3e m, %.3e deg; "
          "continuous 6-DOF %.3e m, %.3e deg\n",
          validation.direct.max_position,
          validation.direct.max_attitude / kDegree,
          validation.continuous.max_position,
          validation.continuous.max_attitude / kDegree);
    }
  }

  JsonWriter summary;
  summary.Add("problem", "inverse")
      .Add("maneuver", maneuver->name())
      .Add("aircraft", aircraft.name)
      .Add("aircraft_file", options.aircraft)
      .Add("elements", n)
      .Add("period_s", period)
      .Add("tolerance", options.tolerance)
      .Add("trust_region", options.trust_region)
      .Add("linear_solver", options.linear_solver)
      .Add("converged", solution.converged)
      .Add("iterations", solution.iterations)
      .Add("final_residual_max_norm", solution.final_residual_max_norm)
      .AddRaw("history", HistoryJson(solution.history))
      .Add("trim_iterations_mean", tentative.trim_iterations_mean)
      .Add("trim_iterations_max", tentative.trim_iterations_max)
      .Add("trim_seconds", tentative.trim_seconds)
      .Add("tentative_seconds", solution.tentative_seconds)
      .Add("solve_seconds", solution.solve_seconds)
      .Add("jacobian_seconds", solution.jacobian_seconds)
      .Add("linear_solver_seconds", solution.linear_solver_seconds)
      .Add("num_residuals", solution.num_residuals)
      .Add("num_parameters", solution.num_parameters);
  if (options.validate) {
    summary.AddRaw(
        "validation",
        JsonWriter()
            .Add("direct_max_position_m", validation.direct.max_position)
            .Add("direct_max_attitude_deg",
                 validation.direct.max_attitude / kDegree)
            .Add("continuous_max_position_m",
                 validation.continuous.max_position)
            .Add("continuous_max_attitude_deg",
                 validation.continuous.max_attitude / kDegree)
            .Add("direct_seconds", validation.direct.seconds)
            .Add("continuous_seconds", validation.continuous.seconds)
            .str());
  }
  const char* control_names[4] = {"aileron", "elevator", "rudder", "throttle"};
  JsonWriter extremes;
  for (int k = 0; k < 4; ++k) {
    const double unit = k < 3 ? kDegree : 1.0;
    const std::string suffix = k < 3 ? "_deg" : "";
    extremes.Add(std::string(control_names[k]) + "_min" + suffix,
                 control_min[k] / unit);
    extremes.Add(std::string(control_names[k]) + "_max" + suffix,
                 control_max[k] / unit);
  }
  summary.AddRaw("control_extremes", extremes.str());
  summary.Add("total_seconds", Seconds(start));

  std::map<std::string, std::string> files;
  files["nodes.csv"] = NodesCsv(model->body(), solution.trajectory);
  files["elements.csv"] = ElementsCsv(solution.trajectory);
  files["trim_nodes.csv"] = NodesCsv(model->body(), tentative.trajectory);
  files["trim_elements.csv"] = ElementsCsv(tentative.trajectory);
  files["summary.json"] = summary.str() + "\n";
  if (options.plots) files["plots.gp"] = PlotScript(maneuver->name());
  if (!WriteFiles(options.output_dir, files, &error)) {
    return Fail(kExitFailure, error);
  }
  if (options.plots && !RunGnuplot(options.output_dir, "plots.gp", &error)) {
    std::fprintf(stderr, "ifd: warning: %s\n", error.c_str());
  }
  if (!options.quiet) {
    std::printf(
        "wrote %s/{nodes,elements,trim_nodes,trim_elements}.csv, "
        "summary.json%s\n",
        options.output_dir.c_str(), options.plots ? ", plots" : "");
  }
  return 0;
}

int RunDirect(const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.output_dir.empty()) {
    return Fail(kExitBadInput, "--output_dir is required");
  }
  if (options.controls.empty()) {
    return Fail(kExitBadInput,
                "--problem=direct needs --controls=FILE (elements.csv "
                "columns)");
  }
  AircraftData aircraft;
  std::unique_ptr<AircraftModel> model;
  std::string error;
  if (!LoadModel(options, &aircraft, &model, &error)) {
    return Fail(kExitBadInput, error);
  }
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  if (!ReadControls(options.controls, &t, &controls, &error)) {
    return Fail(kExitBadInput, "--controls: " + error);
  }
  NodeState initial;
  if (options.initial_state == "level_trim") {
    // The trimmed wings-level flight at the aircraft's (or --speed) speed.
    const double speed = options.speed > 0 ? options.speed : aircraft.airspeed;
    const SteadyCondition level = LevelFlight(speed, 0.0);
    TrimResult trim;
    DefaultTrimGuess(level, &trim.q, &trim.delta);
    if (!SolveTrim(*model, level, TrimOptions(), &trim, &error)) {
      return Fail(kExitFailure, "--initial_state=level_trim: " + error);
    }
    initial = MakeNodeState(model->body(), trim.q, Eigen::Vector3d::Zero(),
                            trim.v_b, trim.omega_b);
  } else {
    std::string initial_path = options.initial_state;
    if (initial_path.empty()) {
      initial_path =
          (std::filesystem::path(options.controls).parent_path() / "nodes.csv")
              .string();
      if (!std::filesystem::exists(initial_path)) {
        return Fail(kExitBadInput,
                    "missing initial state: no --initial_state (a nodes.csv "
                    "file or level_trim) and no nodes.csv next to the "
                    "controls (" +
                        initial_path + ")");
      }
    }
    double t0 = 0;
    if (!ReadInitialNode(initial_path, model->body(), &initial, &t0, &error)) {
      return Fail(kExitBadInput, "initial state: " + error);
    }
    if (std::abs(t0 - t[0]) > 1e-9 * (1 + std::abs(t0))) {
      return Fail(kExitBadInput, "initial state at t = " + std::to_string(t0) +
                                     " s but the controls start at t0 = " +
                                     std::to_string(t[0]) + " s");
    }
  }
  Trajectory trajectory;
  DirectReport report;
  if (!SolveDirect(*model, t, controls, initial, DirectOptions(), &trajectory,
                   &report, &error)) {
    return Fail(kExitFailure, error);
  }
  std::map<std::string, std::string> files;
  files["nodes.csv"] = NodesCsv(model->body(), trajectory);
  files["elements.csv"] = ElementsCsv(trajectory);
  files["summary.json"] =
      JsonWriter()
          .Add("problem", "direct")
          .Add("aircraft", aircraft.name)
          .Add("controls_file", options.controls)
          .Add("elements", trajectory.num_elements())
          .Add("t0_s", t.front())
          .Add("t1_s", t.back())
          .Add("converged", true)
          .Add("iterations", report.total_iterations)
          .Add("max_iterations_per_element", report.max_iterations)
          .Add("final_residual_max_norm", report.max_residual_norm)
          .Add("solve_seconds", report.seconds)
          .Add("total_seconds", Seconds(start))
          .str() +
      "\n";
  if (!WriteFiles(options.output_dir, files, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!options.quiet) {
    const NodeState& last = trajectory.nodes.back();
    std::printf(
        "direct: %d elements, %d Newton iterations in all (max %d per "
        "element), worst |r|_inf %.2e, %.4f s\n",
        trajectory.num_elements(), report.total_iterations,
        report.max_iterations, report.max_residual_norm, report.seconds);
    std::printf("final position (%.4f, %.4f, %.4f) m at t = %.4f s\n",
                last.x[0], last.x[1], last.x[2], t.back());
    std::printf("wrote %s/{nodes,elements}.csv, summary.json\n",
                options.output_dir.c_str());
  }
  return 0;
}

}  // namespace

int Run(const RunOptions& options) {
  if (options.problem == "inverse") return RunInverse(options);
  if (options.problem == "trim") return RunTrim(options);
  if (options.problem == "direct") return RunDirect(options);
  return Fail(kExitBadInput, "--problem=" + options.problem +
                                 ": unknown problem (use inverse, trim or "
                                 "direct)");
}

}  // namespace ifd
