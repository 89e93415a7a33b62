#include "ifd/inverse/inverse.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

#include "Eigen/Geometry"
#include "ceres/manifold.h"
#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/core/text.h"
#include "ifd/element/time_element.h"
#include "ifd/inverse/periodic_solvers.h"

namespace ifd {
Trajectory InterpolatePeriodic(const Trajectory& coarse,
                               const std::vector<double>& t,
                               const Eigen::Matrix3d& inertia, bool periodic) {
  const int nc = coarse.num_elements();
  const int n = static_cast<int>(t.size()) - 1;
  const double period = coarse.t.back() - coarse.t.front();
  CHECK_GE(nc, 1);
  CHECK_NEAR(t.back() - t.front(), period, 1e-9 * period);
  Trajectory fine;
  fine.t = t;
  fine.nodes.resize(n + 1);
  fine.elements.resize(n);
  // Nodes.
  int k = 0;
  for (int j = 0; j <= n; ++j) {
    while (k < nc - 1 && t[j] > coarse.t[k + 1]) ++k;
    const double s = (t[j] - coarse.t[k]) / coarse.dt(k);
    const NodeState& a = coarse.nodes[k];
    const NodeState& b = coarse.nodes[k + 1];
    Eigen::Quaterniond qa(a.q[0], a.q[1], a.q[2], a.q[3]);
    Eigen::Quaterniond qb(b.q[0], b.q[1], b.q[2], b.q[3]);
    const Eigen::Quaterniond q = qa.normalized().slerp(s, qb.normalized());
    fine.nodes[j].q << q.w(), q.x(), q.y(), q.z();
    fine.nodes[j].x = (1 - s) * a.x + s * b.x;
    fine.nodes[j].pb = (1 - s) * a.pb + s * b.pb;
  }
  MakeQuaternionsContinuous(&fine);
  // Elements: v and delta between coarse mid-times, periodically.
  auto mid = [&](int e) { return 0.5 * (coarse.t[e] + coarse.t[e + 1]); };
  // The fine mid-times increase: the bracketing coarse element only moves
  // forward (a search from element 0 for each fine element cost O(n nc),
  // 0.35 s at n = 100001 from 12501).
  int bracket = 0;
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (t[i] + t[i + 1]);
    int e0, e1;
    double m0, m1;
    if (!periodic && (tm < mid(0) || tm >= mid(nc - 1))) {
      // A two-point grid's ends: the end element's values.
      e0 = e1 = tm < mid(0) ? 0 : nc - 1;
      m0 = mid(e0), m1 = m0 + 1.0;
    } else if (tm < mid(0)) {
      e0 = nc - 1, e1 = 0, m0 = mid(nc - 1) - period, m1 = mid(0);
    } else if (tm >= mid(nc - 1)) {
      e0 = nc - 1, e1 = 0, m0 = mid(nc - 1), m1 = mid(0) + period;
    } else {
      while (tm >= mid(bracket + 1)) ++bracket;
      e0 = bracket;
      e1 = e0 + 1, m0 = mid(e0), m1 = mid(e1);
    }
    const double s = e0 == e1 ? 0.0 : (tm - m0) / (m1 - m0);
    ElementVector& e = fine.elements[i];
    e = (1 - s) * coarse.elements[e0] + s * coarse.elements[e1];
    FillRotationFromAttitudes(fine.nodes[i].q, fine.nodes[i + 1].q,
                              t[i + 1] - t[i], inertia, &e);
  }
  return fine;
}

namespace {

// Step "start from a coarser grid" (mesh sequencing, see SolveInverse): the
// coarse grid's solution interpolated onto `t`.
bool StartFromCoarserGrid(const AircraftModel& model, const Maneuver& maneuver,
                          const std::vector<double>& t,
                          const InverseOptions& options,
                          InverseSolution* solution, std::string* error) {
  const auto start = Now();
  const int n = static_cast<int>(t.size()) - 1;
  int nc = n / std::max(options.coarsening, 2);
  if (nc % 2 == 0 && maneuver.periodic()) ++nc;
  nc = std::max(nc, 3);
  InverseOptions coarse_options = options;
  coarse_options.print_iterations = false;
  InverseSolution coarse;
  if (!SolveInverse(model, maneuver, nc, coarse_options, &coarse, error)) {
    return false;
  }
  if (!coarse.converged) {
    *error = "mesh sequencing: the coarse grid of " + std::to_string(nc) +
             " elements did not converge (" + coarse.ceres_message + ")";
    return false;
  }
  solution->sequence = coarse.sequence;
  solution->sequence.push_back(nc);
  // An unknown period: the fine grid on the coarse grid's period.
  std::vector<double> fine_t = t;
  if (maneuver.period_unknown()) {
    ScaleGridToPeriod(coarse.trajectory.t.back() - coarse.trajectory.t[0],
                      &fine_t);
  }
  solution->trajectory =
      InterpolatePeriodic(coarse.trajectory, fine_t, model.body().inertia,
                          maneuver.closes_on_itself());
  solution->sequencing_seconds = SecondsSince(start);
  return true;
}

// The continuation stages from a nominal solution outside the limits.
constexpr int kLimitStages = 4;

// Step "nominal first" of a problem with limits: the unlimited solve; true
// with *done where its controls stay inside the limits (that is the
// answer), else the note that says why the soft form follows.
bool SolveNominalFirst(const AircraftModel& model, const Maneuver& maneuver,
                       const InverseOptions& options, InverseSolution* solution,
                       bool* done, std::string* error) {
  *done = false;
  if (!SolveOnce(model, maneuver, options, false, nullptr, solution, error)) {
    return false;
  }
  const Specification& spec = maneuver.specification();
  ControlHolds probe(solution->trajectory.num_elements(),
                     std::array<int, kNumControls>{});
  Trajectory clamped = solution->trajectory;
  if (solution->converged &&
      HoldViolations(BoundsOf(model, spec.limits), &clamped, &probe) == 0) {
    *done = true;
    return true;
  }
  std::ostringstream note;
  note << "the nominal solution "
       << (solution->converged ? "leaves the control limits"
                               : "did not converge")
       << ": solved in the soft form within the limits";
  solution->note = note.str();
  solution->nominal_iterations = solution->iterations;
  if (options.print_iterations) std::printf("%s\n", note.str().c_str());
  return true;
}

// By how much the controls of `trajectory` leave `bounds`, per control.
ControlBounds ExcessOver(const ControlBounds& bounds,
                         const Trajectory& trajectory) {
  ControlBounds excess;
  for (int k = 0; k < kNumControls; ++k) {
    if (!bounds.on[k]) continue;
    for (int i = 0; i < trajectory.num_elements(); ++i) {
      const double value = trajectory.controls(i)[k];
      excess.lower[k] = std::max(excess.lower[k], bounds.lower[k] - value);
      excess.upper[k] = std::max(excess.upper[k], value - bounds.upper[k]);
    }
  }
  return excess;
}

// One stage of the limits' continuation: the soft form within
// `stage_bounds` by the active set, from solution->trajectory; the rounds
// and iterations added to *rounds and *iterations.
bool SolveActiveSetStage(const AircraftModel& model, const Maneuver& maneuver,
                         const InverseOptions& options,
                         const ControlBounds& stage_bounds, int stage,
                         int stages, ControlHolds* holds,
                         InverseSolution* solution, int* rounds,
                         int* iterations, std::string* error) {
  constexpr int kMaxActiveSetRounds = 50;
  for (int round = 0;; ++round) {
    if (!SolveOnce(model, maneuver, options, true, holds, solution, error)) {
      return false;
    }
    *iterations += solution->iterations;
    solution->active_set_rounds = ++*rounds;
    if (!solution->converged) return true;
    int changed = HoldViolations(stage_bounds, &solution->trajectory, holds);
    if (changed == 0) changed = ReleaseHolds(solution->control_gradient, holds);
    if (options.print_iterations) {
      std::printf(
          "limits stage %d/%d, active set round %d: %d iterations, %d "
          "controls changed\n",
          stage, stages, round + 1, solution->iterations, changed);
    }
    if (changed == 0) return true;
    if (round + 1 == kMaxActiveSetRounds) {
      solution->converged = false;
      solution->ceres_message =
          "the active set of the control limits did "
          "not settle in " +
          std::to_string(kMaxActiveSetRounds) + " rounds";
      return true;
    }
  }
}

// The soft form within the limits: an active-set loop around the solve
// (docs/method.md section 10). The start's controls outside the limits are
// moved onto them and held; after each solve the free controls that left
// the limits are held on them, then the held ones whose multiplier has the
// wrong sign are released, until neither happens. From a converged nominal
// solution the limits are reached in kLimitStages steps (continuation:
// each stage's limits move a fraction of the nominal excess), since
// clamping the whole excess at once leaves the dynamics far from feasible.
bool SolveWithinLimits(const AircraftModel& model, const Maneuver& maneuver,
                       const InverseOptions& options, const Trajectory& start,
                       bool from_nominal, InverseSolution* solution,
                       std::string* error) {
  const ControlBounds bounds = BoundsOf(model, maneuver.specification().limits);
  ControlBounds excess;
  if (from_nominal) {
    excess = ExcessOver(bounds, solution->trajectory);
  } else {
    solution->trajectory = start;
  }
  ControlHolds holds(start.num_elements(), std::array<int, kNumControls>{});
  const std::string note = solution->note;
  const int nominal_iterations = solution->nominal_iterations;
  int total_iterations = 0, rounds = 0;
  const int stages = from_nominal ? kLimitStages : 1;
  for (int stage = 1; stage <= stages; ++stage) {
    ControlBounds stage_bounds = bounds;
    const double relax = 1.0 - static_cast<double>(stage) / stages;
    for (int k = 0; k < kNumControls; ++k) {
      stage_bounds.lower[k] -= relax * excess.lower[k];
      stage_bounds.upper[k] += relax * excess.upper[k];
    }
    const int clamped =
        HoldViolations(stage_bounds, &solution->trajectory, &holds);
    if (stage == 1) solution->clamped_start_entries = clamped;
    if (!SolveActiveSetStage(model, maneuver, options, stage_bounds, stage,
                             stages, &holds, solution, &rounds,
                             &total_iterations, error)) {
      return false;
    }
    if (!solution->converged) break;
  }
  solution->iterations = total_iterations;
  solution->note = note;
  solution->nominal_iterations = nominal_iterations;
  return true;
}

}  // namespace

bool MeasureTwoPoint(const AircraftModel& model, const Maneuver& maneuver,
                     const InverseOptions& options, InverseSolution* solution,
                     std::string* error) {
  const Trajectory& trims = solution->tentative.trajectory;
  auto measure = [&](const TwoPointForm& form, BoundaryGrowth* growth) {
    Trajectory copy = trims;
    std::unique_ptr<PeriodicProblem> problem =
        PeriodicProblem::Create(model, maneuver, &copy, error, false, &trims,
                                ProblemLayout::kTrajectory, &form);
    if (problem == nullptr) return false;
    *growth = MeasureBoundaryGrowth(&problem->problem(), copy,
                                    problem->element_equations()[0].momentum);
    return true;
  };
  // The unstable directions one at a time, fastest first: each found where
  // a start defect grows most, then conditioned at the end, until a defect
  // no longer grows (docs/method.md section 11.2).
  BoundaryGrowth& iv = solution->initial_value_growth;
  if (!measure({BoundaryForm::kInitialValue, nullptr}, &iv)) return false;
  solution->split_measured = iv.ok;
  Eigen::MatrixXd& u = solution->unstable_directions;
  u.resize(0, 3);
  BoundaryGrowth growth = iv;
  while (growth.ok && growth.unstable > 0 && u.rows() < 3) {
    u.conservativeResize(u.rows() + 1, 3);
    u.row(u.rows() - 1) = growth.directions.row(0);
    if (!measure({BoundaryForm::kSplit, &u}, &growth)) return false;
  }
  solution->split_measured = iv.ok && growth.ok;
  solution->growth = maneuver.boundary() == BoundaryForm::kSplit ? growth : iv;
  if (options.print_iterations && iv.ok &&
      maneuver.boundary() == BoundaryForm::kInitialValue && u.rows() > 0) {
    std::fprintf(stderr,
                 "ifd: warning: the initial-value form amplifies a defect at "
                 "the start as e^(%.3g t), by 10^%.3g over T = %g s (the zero "
                 "dynamics of these constraints are unstable in %d "
                 "attitude direction%s): boundary: split bounds it "
                 "(docs/method.md section 11)\n",
                 iv.rate, iv.log10_factor, maneuver.period(),
                 static_cast<int>(u.rows()), u.rows() == 1 ? "" : "s");
  }
  return true;
}

bool SolvePeriodicFrom(const AircraftModel& model, const Maneuver& maneuver,
                       const InverseOptions& options, InverseSolution* solution,
                       std::string* error) {
  const Specification& spec = maneuver.specification();
  const bool soft = spec.form == SpecificationForm::kSoft;
  const PeriodicSolver* solver = FindPeriodicSolver(options.solver, error);
  if (solver == nullptr) return false;
  if ((soft || spec.any_limits()) && !solver->limits) {
    *error = "control limits and the soft form need " +
             SolversThatTake(&PeriodicSolver::limits) +
             ": --solver=" + options.solver +
             " solves the square nominal system only";
    return false;
  }
  if (!spec.any_limits()) {
    return SolveOnce(model, maneuver, options, soft, nullptr, solution, error);
  }
  const Trajectory start = solution->trajectory;
  if (!soft) {
    bool done = false;
    if (!SolveNominalFirst(model, maneuver, options, solution, &done, error)) {
      return false;
    }
    if (done) return true;
  }
  return SolveWithinLimits(model, maneuver, options, start,
                           !soft && solution->converged, solution, error);
}

TrimOptions TrimOptionsOf(const InverseOptions& options) {
  TrimOptions trim = options.trim;
  const PeriodicSolver* solver = FindPeriodicSolver(options.solver, nullptr);
  trim.newton = trim.newton || (solver != nullptr && solver->newton_trims);
  return trim;
}

bool SolveInverse(const AircraftModel& model, const Maneuver& maneuver, int n,
                  const InverseOptions& options, InverseSolution* solution,
                  std::string* error) {
  if (!CheckPeriodicGrid(n, maneuver.period(), error, maneuver.periodic())) {
    return false;
  }
  *solution = InverseSolution();
  const std::vector<double> t = UniformGrid(maneuver.period(), n);
  // 1. The tentative solution: the trims.
  const auto tentative_start = Now();
  if (!BuildTentativeSolution(model, maneuver, t, TrimOptionsOf(options),
                              &solution->tentative, error)) {
    return false;
  }
  solution->tentative_seconds = SecondsSince(tentative_start);
  // A two-point maneuver: the zero dynamics' unstable directions, from the
  // initial-value form on the tentative solution.
  if (!maneuver.periodic() &&
      maneuver.specification().form != SpecificationForm::kSoft &&
      !MeasureTwoPoint(model, maneuver, options, solution, error)) {
    return false;
  }
  // 2. The Newton start: the trims, or a coarser grid's solution.
  if (options.sequencing_above > 0 && n > options.sequencing_above) {
    if (!StartFromCoarserGrid(model, maneuver, t, options, solution, error)) {
      return false;
    }
  } else {
    solution->trajectory = solution->tentative.trajectory;
  }
  // 3. The periodic problem and its Newton solve.
  if (!SolvePeriodicFrom(model, maneuver, options, solution, error)) {
    return false;
  }
  if (!maneuver.periodic()) {
    const Trajectory& ends = solution->tentative.trajectory;
    const Trajectory& traj = solution->trajectory;
    solution->start_deviation =
        EndStateDeviation(model.body(), traj.nodes[0], ends.nodes[0]);
    solution->end_deviation =
        EndStateDeviation(model.body(), traj.nodes[n], ends.nodes[n]);
  }
  return true;
}

}  // namespace ifd
