#include "ifd/report/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/io/csv.h"
#include "ifd/io/files.h"
#include "ifd/report/plots.h"
#include "ifd/report/trajectory_files.h"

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

// The output's value in its display unit.
double Displayed(const OutputDeviation& d, double si) {
  return si / d.display_scale;
}

// The soft form's summary: the form, the prescribed outputs' deviations and the
// limits.
void PrintSpecificationSummary(const InverseReport& r) {
  const InverseSolution& s = *r.solution;
  if (!s.note.empty()) std::printf("%s\n", s.note.c_str());
  if (s.soft) {
    std::printf(
        "soft form: element equations kept to a scaled residual max-norm of "
        "%.3e\n",
        s.dynamics_residual_max_norm);
    std::printf("  %-18s %12s %12s %12s  %s\n", "prescribed output",
                "reference", "max dev", "RMS dev", "unit");
    for (const OutputDeviation& d : s.outputs) {
      std::printf("  %-18s %12.4g %12.4g %12.4g  %s\n", d.name.c_str(),
                  Displayed(d, d.reference), Displayed(d, d.max),
                  Displayed(d, d.rms),
                  d.display_unit.empty() ? "-" : d.display_unit.c_str());
    }
  }
  for (size_t k = 0; k < r.limit_use.size(); ++k) {
    const ControlLimitUse& u = r.limit_use[k];
    if (!u.applied) continue;
    const ControlInfo& c = r.model->controls()[k];
    std::printf(
        "  limit %-12s [%g, %g] %s: %.4g s on the lower, %.4g s on the "
        "upper limit\n",
        c.name.c_str(), u.lower / c.display_scale, u.upper / c.display_scale,
        c.display_unit.empty() ? "-" : c.display_unit.c_str(),
        u.seconds_on_lower, u.seconds_on_upper);
  }
}

// A limit for JSON: infinite ones as null.
Json LimitJson(double value, double scale) {
  return std::isfinite(value) ? Json(value / scale) : Json(nullptr);
}

}  // namespace

Json SpecificationJson(const InverseReport& r) {
  const InverseSolution& s = *r.solution;
  Json j = {{"form", s.soft ? "soft" : "nominal"},
            {"note", s.note},
            {"nominal_iterations", s.nominal_iterations},
            {"start_controls_clamped", s.clamped_start_entries},
            {"active_set_rounds", s.active_set_rounds},
            {"dynamics_residual_max_norm", s.dynamics_residual_max_norm}};
  Json outputs = Json::array();
  for (const OutputDeviation& d : s.outputs) {
    outputs.push_back({{"name", d.name},
                       {"unit", d.display_unit},
                       {"reference", Displayed(d, d.reference)},
                       {"max_deviation", Displayed(d, d.max)},
                       {"rms_deviation", Displayed(d, d.rms)}});
  }
  j["outputs"] = outputs;
  Json limits = Json::object();
  for (size_t k = 0; k < r.limit_use.size(); ++k) {
    const ControlLimitUse& u = r.limit_use[k];
    const ControlInfo& c = r.model->controls()[k];
    limits[c.name] = {
        {"applied", u.applied},
        {"unit", c.display_unit},
        {"lower", LimitJson(u.lower, c.display_scale)},
        {"upper", LimitJson(u.upper, c.display_scale)},
        {"seconds_on_lower", u.seconds_on_lower},
        {"seconds_on_upper", u.seconds_on_upper},
        {"seconds_on_limit", u.seconds_on_lower + u.seconds_on_upper}};
  }
  j["control_limits"] = limits;
  // The regularization's references per control, in its display unit (and
  // per second): null where none.
  const Specification& spec = r.maneuver->specification();
  Json regularization = Json::object();
  for (int k = 0; k < kNumControls; ++k) {
    const ControlInfo& c = r.model->controls()[k];
    const auto shown = [&](double ref) {
      return ref > 0.0 ? Json(ref / c.display_scale) : Json(nullptr);
    };
    regularization[c.name] = {
        {"deviation", shown(spec.regularization[k])},
        {"rate_per_s", shown(spec.rate_regularization[k])}};
  }
  j["regularization"] = regularization;
  return j;
}

std::string OutputsCsv(const InverseReport& r) {
  const InverseSolution& s = *r.solution;
  std::string csv = "output,unit,t,deviation\n";
  for (const OutputDeviation& d : s.outputs) {
    for (size_t k = 0; k < d.t.size(); ++k) {
      csv += d.name + "," + d.display_unit;
      AppendExact(d.t[k], &csv, true);
      AppendExact(Displayed(d, d.value[k]), &csv, true);
      csv += '\n';
    }
  }
  return csv;
}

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
  std::printf("ifd: %s, %s, T = %g s, n = %d elements, tolerance %.1e%s\n",
              r.maneuver->name().c_str(), r.model->name().c_str(), r.period,
              r.elements, r.options->tolerance,
              r.maneuver->periodic()
                  ? ""
                  : (std::string(", from trim A to trim B (") +
                     TwoPointFormName(*r.maneuver) + " form)")
                        .c_str());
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
  if (!r.maneuver->periodic()) PrintTwoPointSummary(r);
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
  PrintSpecificationSummary(r);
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
  summary["boundary"] = BoundaryFormName(r.maneuver->boundary());
  if (!r.maneuver->periodic()) summary["two_point"] = TwoPointJson(r);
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
  summary["specification"] = SpecificationJson(r);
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
  const auto append = [&text](double value) {
    AppendExact(value, &text, true);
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

namespace {

// limits.csv: per element its mid-time and, per control with limits
// applied, the control value where it is on a limit (else empty), in
// display units.
std::string LimitsCsv(const InverseReport& r) {
  const Trajectory& traj = r.solution->trajectory;
  const std::vector<ControlInfo>& controls = r.model->controls();
  std::string csv = "t";
  for (size_t k = 0; k < r.limit_use.size(); ++k) {
    if (r.limit_use[k].applied) csv += "," + controls[k].name;
  }
  csv += "\n";
  for (int i = 0; i < traj.num_elements(); ++i) {
    AppendExact(0.5 * (traj.t[i] + traj.t[i + 1]), &csv);
    for (size_t k = 0; k < r.limit_use.size(); ++k) {
      if (!r.limit_use[k].applied) continue;
      csv += ",";
      if (r.limit_use[k].on_limit[i]) {
        AppendExact(traj.controls(i)[k] / controls[k].display_scale, &csv);
      }
    }
    csv += "\n";
  }
  return csv;
}

// Plots of the limits and the soft form: each limited control with its limits
// and the elements on them marked (<control>_limits.png); each prescribed
// output's deviation against time in the soft form (deviation_<output>.png).
std::string LimitPlotScript(const InverseReport& r) {
  const std::vector<ControlInfo>& controls = r.model->controls();
  const std::string title = r.maneuver->name();
  std::ostringstream s;
  for (size_t k = 0; k < r.limit_use.size(); ++k) {
    const ControlLimitUse& u = r.limit_use[k];
    if (!u.applied) continue;
    const ControlInfo& c = controls[k];
    const std::string unit = c.display_unit.empty() ? "-" : c.display_unit;
    char scale[32];
    std::snprintf(scale, sizeof(scale), "%.17g", 1.0 / c.display_scale);
    s << "set output '" << c.name << "_limits.png'\n"
      << "set title '" << title << ": " << c.name << " and its limits'\n"
      << "set ylabel '" << c.name << " [" << unit << "]'\n"
      << "plot 'elements.csv' using (($2+$3)/2):(column('" << c.name << "')*"
      << scale << ") with lines lw 3 lc rgb '#1f4e9c' title 'solution'";
    for (double limit : {u.lower, u.upper}) {
      if (std::isfinite(limit)) {
        s << ", \\\n     " << limit / c.display_scale
          << " with lines dt 2 lw 2 lc rgb '#7f7f7f' notitle";
      }
    }
    s << ", \\\n     'limits.csv' using 1:(column('" << c.name
      << "')) with points pt 7 ps 1 lc rgb '#c0392b' title 'on a limit'\n";
  }
  if (r.solution->soft) {
    for (const OutputDeviation& d : r.solution->outputs) {
      const std::string unit = d.display_unit.empty() ? "-" : d.display_unit;
      s << "set output 'deviation_" << d.name << ".png'\n"
        << "set title '" << title << ": " << d.name
        << ", achieved - prescribed'\n"
        << "set ylabel '|deviation| [" << unit << "]'\n"
        << "plot 'outputs.csv' using 3:(strcol(1) eq '" << d.name
        << "' ? $4 : NaN) with linespoints lw 2 lc rgb '#1f4e9c' title '"
        << d.name << "'\n";
    }
  }
  s << "unset output\n";
  return s.str();
}

}  // namespace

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
  if (r.solution->soft) files["outputs.csv"] = OutputsCsv(r);
  if (r.options->plots) {
    // The path picture last: it sets its own terminal, labels and ranges.
    files["plots.gp"] = PlotScript(r.maneuver->name(), controls) +
                        LimitPlotScript(r) +
                        PathPlotScript(r.maneuver->name(), box);
  }
  bool any_limits = false;
  for (const ControlLimitUse& u : r.limit_use) any_limits |= u.applied;
  if (any_limits) files["limits.csv"] = LimitsCsv(r);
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
