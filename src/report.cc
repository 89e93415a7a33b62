#include "src/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "glog/logging.h"
#include "src/io.h"
#include "src/notation.h"
#include "src/plots.h"

namespace ifd {
namespace {

// The period of the solution (found, where it was unknown).
double SolvedPeriod(const InverseSolution& s) {
  const std::vector<double>& t = s.trajectory.t;
  return t.empty() ? 0.0 : t.back() - t.front();
}

// For display: values below the printed resolution as 0 (no "-0.0000").
double Shown(double value) { return std::abs(value) < 5e-5 ? 0.0 : value; }

// "  aileron              %10.4f deg" for an angle, "%10.5f" for a fraction.
void PrintControl(const ControlInfo& control, double value) {
  if (control.display_unit.empty()) {
    std::printf("  %-21s%10.5f\n", control.name.c_str(), Shown(value));
  } else {
    std::printf("  %-21s%10.4f %s\n", control.name.c_str(),
                Shown(value / control.display_scale),
                control.display_unit.c_str());
  }
}

Json HistoryJson(const std::vector<IterationRecord>& history) {
  Json items = Json::array();
  for (const IterationRecord& r : history) {
    items.push_back({{"iteration", r.iteration},
                     {"cost", r.cost},
                     {"residual_max_norm", r.residual_max_norm},
                     {"step_norm", r.step_norm},
                     {"seconds", r.seconds},
                     {"step_accepted", r.step_accepted}});
  }
  return items;
}

std::string Dump(const Json& json) { return json.dump(1) + "\n"; }

}  // namespace

void PrintTrim(const AircraftModel& model, const SteadyCondition& condition,
               const TrimResult& trim) {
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
  for (int k = 0; k < kNumControls; ++k) {
    PrintControl(model.controls()[k], trim.delta[k]);
  }
  std::printf("  body rates p, q, r   %10.4f %10.4f %10.4f deg/s\n",
              Shown(trim.omega_b[0] / kDegree),
              Shown(trim.omega_b[1] / kDegree),
              Shown(trim.omega_b[2] / kDegree));
  std::printf("  load factor          %10.5f\n", trim.load_factor);
}

ControlExtremes FindControlExtremes(const Trajectory& trajectory) {
  ControlExtremes e;
  for (int i = 0; i < trajectory.num_elements(); ++i) {
    e.min = e.min.cwiseMin(trajectory.controls(i));
    e.max = e.max.cwiseMax(trajectory.controls(i));
  }
  return e;
}

void WarnControlExtremes(const InverseReport& r) {
  // The inverse problem has no control limits; say where the maneuver asks
  // for more thrust than the aircraft has.
  for (int k = 0; k < kNumControls; ++k) {
    const ControlInfo& control = r.model->controls()[k];
    if (control.unit != "-") continue;
    if (r.extremes.max[k] > 1.0 || r.extremes.min[k] < 0.0) {
      std::fprintf(stderr,
                   "ifd: warning: the %s reaches [%.3f, %.3f] of its "
                   "maximum: outside [0, 1], the aircraft cannot fly this "
                   "maneuver as prescribed\n",
                   control.name.c_str(), r.extremes.min[k], r.extremes.max[k]);
    }
  }
}

void PrintInverseStart(const InverseReport& r) {
  if (r.options->quiet) return;
  if (r.maneuver->period_unknown()) {
    std::printf(
        "ifd: %s, %s, T unknown (first guess %g s), n = %d elements, "
        "tolerance %.1e\n",
        r.maneuver->name().c_str(), r.model->name().c_str(), r.period,
        r.elements, r.options->tolerance);
    return;
  }
  std::printf("ifd: %s, %s, T = %g s, n = %d elements, tolerance %.1e\n",
              r.maneuver->name().c_str(), r.model->name().c_str(), r.period,
              r.elements, r.options->tolerance);
}

void PrintInverseSummary(const InverseReport& r) {
  if (r.options->quiet) return;
  const InverseSolution& s = *r.solution;
  std::printf(
      "converged in %d iterations, |r|_inf = %.3e; trims: %.2f iterations "
      "per node (max %d)\n",
      s.iterations, s.final_residual_max_norm, s.tentative.trim_iterations_mean,
      s.tentative.trim_iterations_max);
  if (r.continuation != nullptr && !r.continuation->empty()) {
    std::string steps;
    for (const ContinuationStep& step : *r.continuation) {
      char buffer[96];
      std::snprintf(buffer, sizeof(buffer), "%s%.4g (%d iterations%s)",
                    steps.empty() ? "" : ", ", step.amplitude, step.iterations,
                    step.converged ? "" : ", not converged: halved");
      steps += buffer;
    }
    std::printf(
        "amplitude continuation: a = %s; the trims (trim_*.csv) are those of "
        "a = %.4g\n",
        steps.c_str(), r.continuation->front().amplitude);
  }
  if (r.maneuver->period_unknown()) {
    std::printf("period found: T = %.10g s (first guess %g s)\n",
                SolvedPeriod(s), r.period);
  }
  std::printf(
      "time: tentative %.4f s, periodic solve %.4f s (Jacobians %.4f s, "
      "linear solver %.4f s)\n",
      s.tentative_seconds, s.solve_seconds, s.jacobian_seconds,
      s.linear_solver_seconds);
  if (!s.sequence.empty()) {
    std::string levels;
    for (int nc : s.sequence) levels += std::to_string(nc) + " -> ";
    std::printf(
        "mesh sequencing: %s%d elements (%.4f s on the coarse levels)\n",
        levels.c_str(), r.elements, s.sequencing_seconds);
  }
  if (r.validation != nullptr) {
    const ValidationReport& v = *r.validation;
    std::printf(
        "validation: direct problem max deviation %.3e m, %.3e deg; "
        "continuous 6-DOF %.3e m, %.3e deg\n",
        v.direct.max_position, v.direct.max_attitude / kDegree,
        v.continuous.max_position, v.continuous.max_attitude / kDegree);
  }
}

Json InverseSummaryJson(const InverseReport& r, double total_seconds) {
  const RunOptions& o = *r.options;
  const InverseSolution& s = *r.solution;
  const TentativeSolution& tentative = s.tentative;
  Json summary = {
      {"problem", "inverse"},
      {"maneuver", r.maneuver->name()},
      {"aircraft", r.model->name()},
      {"aircraft_file", o.aircraft},
      {"elements", r.elements},
      {"period_s", SolvedPeriod(s)},
      {"period_unknown", r.maneuver->period_unknown()},
      {"tolerance", o.tolerance},
      {"trust_region", o.trust_region},
      {"linear_solver", o.linear_solver},
      {"solver", o.solver},
      {"converged", s.converged},
      {"iterations", s.iterations},
      {"final_residual_max_norm", s.final_residual_max_norm},
      {"history", HistoryJson(s.history)},
      {"trim_iterations_mean", tentative.trim_iterations_mean},
      {"trim_iterations_max", tentative.trim_iterations_max},
      {"trim_seconds", tentative.trim_seconds},
      {"tentative_seconds", s.tentative_seconds},
      {"solve_seconds", s.solve_seconds},
      {"jacobian_seconds", s.jacobian_seconds},
      {"linear_solver_seconds", s.linear_solver_seconds},
      {"num_residuals", s.num_residuals},
      {"num_parameters", s.num_parameters},
  };
  if (r.validation != nullptr) {
    const ValidationReport& v = *r.validation;
    summary["validation"] = {
        {"direct_max_position_m", v.direct.max_position},
        {"direct_max_attitude_deg", v.direct.max_attitude / kDegree},
        {"continuous_max_position_m", v.continuous.max_position},
        {"continuous_max_attitude_deg", v.continuous.max_attitude / kDegree},
        {"direct_seconds", v.direct.seconds},
        {"continuous_seconds", v.continuous.seconds},
    };
  }
  Json extremes = Json::object();
  for (int k = 0; k < kNumControls; ++k) {
    const ControlInfo& c = r.model->controls()[k];
    const std::string suffix =
        c.display_unit.empty() ? "" : "_" + c.display_unit;
    extremes[c.name + "_min" + suffix] = r.extremes.min[k] / c.display_scale;
    extremes[c.name + "_max" + suffix] = r.extremes.max[k] / c.display_scale;
  }
  summary["control_extremes"] = extremes;
  if (r.maneuver->period_unknown()) summary["period_guess_s"] = r.period;
  if (r.continuation != nullptr && !r.continuation->empty()) {
    Json steps = Json::array();
    for (const ContinuationStep& step : *r.continuation) {
      steps.push_back({{"amplitude", step.amplitude},
                       {"converged", step.converged},
                       {"iterations", step.iterations},
                       {"final_residual_max_norm", step.residual_max_norm}});
    }
    summary["amplitude_continuation"] = steps;
  }
  summary["total_seconds"] = total_seconds;
  return summary;
}

PrescribedPath SamplePrescribedPath(const ReferenceMotion& reference,
                                    const std::vector<double>& t,
                                    const Eigen::Vector3d& x0) {
  PrescribedPath path;
  path.given = !t.empty() && reference.Position(t.front()).has_value();
  path.x.resize(t.size());
  path.s.resize(t.size());
  if (t.empty()) return path;
  path.x[0] = path.given ? *reference.Position(t[0]) : x0;
  path.s[0] = 0;
  constexpr int kIntervals = 16;  // even: Simpson
  for (size_t j = 1; j < t.size(); ++j) {
    const double h = (t[j] - t[j - 1]) / kIntervals;
    Eigen::Vector3d dx = Eigen::Vector3d::Zero();
    double ds = 0;
    for (int k = 0; k <= kIntervals; ++k) {
      const double w = (k == 0 || k == kIntervals) ? 1 : (k % 2 ? 4 : 2);
      const Eigen::Vector3d v = reference.Velocity(t[j - 1] + k * h);
      dx += w * v;
      ds += w * v.norm();
    }
    path.x[j] = path.given ? *reference.Position(t[j])
                           : Eigen::Vector3d(path.x[j - 1] + dx * h / 3);
    path.s[j] = path.s[j - 1] + ds * h / 3;
  }
  return path;
}

std::string PathCsv(const PrescribedPath& prescribed,
                    const Trajectory& solution,
                    const std::vector<Eigen::Vector3d>* flown, PathBox* box) {
  const size_t rows = solution.nodes.size();
  CHECK_EQ(prescribed.x.size(), rows);
  CHECK_EQ(solution.t.size(), rows);
  if (flown != nullptr) CHECK_EQ(flown->size(), rows);
  PathBox b;
  if (rows > 0) b.lo = b.hi = prescribed.x[0];
  const auto extend = [&b](const Eigen::Vector3d& x) {
    b.lo = b.lo.cwiseMin(x);
    b.hi = b.hi.cwiseMax(x);
  };
  std::string text = "node,t,s,x_prescribed,y_prescribed,z_prescribed,x,y,z";
  if (flown != nullptr) text += ",x_flown,y_flown,z_flown";
  text += "\n";
  char buffer[40];
  const auto append = [&text, &buffer](double value) {
    std::snprintf(buffer, sizeof(buffer), ",%.17g", value);
    text += buffer;
  };
  for (size_t j = 0; j < rows; ++j) {
    text += std::to_string(j + 1);
    append(solution.t[j]);
    append(prescribed.s[j]);
    std::vector<const Eigen::Vector3d*> points = {&prescribed.x[j],
                                                  &solution.nodes[j].x};
    if (flown != nullptr) points.push_back(&(*flown)[j]);
    for (const Eigen::Vector3d* x : points) {
      for (int k = 0; k < 3; ++k) append((*x)[k]);
      extend(*x);
    }
    text += "\n";
    b.s_max = std::max(b.s_max, prescribed.s[j]);
  }
  b.flown = flown != nullptr;
  if (box != nullptr) *box = b;
  return text;
}

std::string InversePathCsv(const Maneuver& maneuver, const Trajectory& solution,
                           const ValidationReport* validation, PathBox* box) {
  const std::vector<Eigen::Vector3d>* flown =
      validation != nullptr &&
              validation->continuous_path.size() == solution.nodes.size()
          ? &validation->continuous_path
          : nullptr;
  return PathCsv(SamplePrescribedPath(maneuver.reference(), solution.t,
                                      solution.nodes.at(0).x),
                 solution, flown, box);
}

OutputFiles InverseFiles(const InverseReport& r, const Json& summary) {
  const RigidBody& body = r.model->body();
  const std::vector<ControlInfo>& controls = r.model->controls();
  OutputFiles files;
  files["nodes.csv"] = NodesCsv(body, r.solution->trajectory);
  files["elements.csv"] = ElementsCsv(r.solution->trajectory, controls);
  files["trim_nodes.csv"] = NodesCsv(body, r.solution->tentative.trajectory);
  files["trim_elements.csv"] =
      ElementsCsv(r.solution->tentative.trajectory, controls);
  files["summary.json"] = Dump(summary);
  PathBox box;
  files["path.csv"] =
      InversePathCsv(*r.maneuver, r.solution->trajectory, r.validation, &box);
  if (r.options->plots) {
    files["plots.gp"] = PlotScript(r.maneuver->name(), controls) +
                        PathPlotScript(r.maneuver->name(), box);
  }
  return files;
}

void PrintDirectSummary(const DirectRunReport& r) {
  if (r.options->quiet) return;
  const Trajectory& trajectory = *r.trajectory;
  const NodeState& last = trajectory.nodes.back();
  std::printf(
      "direct: %d elements, %d Newton iterations in all (max %d per "
      "element), worst |r|_inf %.2e, %.4f s\n",
      trajectory.num_elements(), r.direct->total_iterations,
      r.direct->max_iterations, r.direct->max_residual_norm, r.direct->seconds);
  std::printf("final position (%.4f, %.4f, %.4f) m at t = %.4f s\n", last.x[0],
              last.x[1], last.x[2], trajectory.t.back());
}

Json DirectSummaryJson(const DirectRunReport& r, double total_seconds) {
  const Trajectory& trajectory = *r.trajectory;
  return {
      {"problem", "direct"},
      {"aircraft", r.model->name()},
      {"controls_file", r.options->controls},
      {"elements", trajectory.num_elements()},
      {"t0_s", trajectory.t.front()},
      {"t1_s", trajectory.t.back()},
      {"converged", true},
      {"iterations", r.direct->total_iterations},
      {"max_iterations_per_element", r.direct->max_iterations},
      {"final_residual_max_norm", r.direct->max_residual_norm},
      {"solve_seconds", r.direct->seconds},
      {"total_seconds", total_seconds},
  };
}

OutputFiles DirectFiles(const DirectRunReport& r, const Json& summary) {
  OutputFiles files;
  files["nodes.csv"] = NodesCsv(r.model->body(), *r.trajectory);
  files["elements.csv"] = ElementsCsv(*r.trajectory, r.model->controls());
  files["summary.json"] = Dump(summary);
  return files;
}

bool WriteOutput(OutputFolder* folder, const OutputFiles& files, bool plots,
                 std::string* error) {
  if (!folder->Write(files, error)) return false;
  std::string plot_error;
  if (plots && files.count("plots.gp") > 0 &&
      !RunGnuplot(folder->staging(), "plots.gp", &plot_error)) {
    folder->RemoveStaged(".png");
    std::fprintf(stderr, "ifd: warning: %s; no plots written\n",
                 plot_error.c_str());
  }
  return folder->Commit(error);
}

}  // namespace ifd
