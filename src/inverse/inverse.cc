#include "ifd/inverse/inverse.h"

#include <algorithm>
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
#include "ifd/inverse/node_blocks.h"
#include "ifd/inverse/periodic_scales.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/solvers/constrained_gauss_newton.h"
#include "ifd/solvers/newton_block.h"

namespace ifd {
PeriodicProblem::PeriodicProblem(Trajectory* trajectory)
    : trajectory_(trajectory) {}

std::unique_ptr<PeriodicProblem> PeriodicProblem::Create(
    const AircraftModel& model, const Maneuver& maneuver,
    Trajectory* trajectory, std::string* error, bool soft,
    const Trajectory* regularization_start, ProblemLayout layout) {
  std::unique_ptr<PeriodicProblem> periodic(new PeriodicProblem(trajectory));
  const int n = trajectory->num_elements();
  CHECK_EQ(static_cast<int>(trajectory->nodes.size()), n + 1);
  ceres::Problem& problem = periodic->problem_;
  periodic->layout_ = layout;
  CHECK(layout != ProblemLayout::kListed ||
        (!soft && !maneuver.period_unknown()))
      << "the listed layout is for the nominal form with a known period";
  // Translation gauge: x_1 is held (at the prescribed x(t_1), or the origin);
  // in the node-block layout by node 1's manifold, in the listed one by
  // ListedParameterBlocks.
  ResidualAdder add;
  if (layout == ProblemLayout::kNodeBlocks) {
    AddNodeBlocks(trajectory, &problem);
    add = [trajectory, &problem](ceres::CostFunction* cost,
                                 const std::vector<double*>& blocks) {
      return AddOnNodeBlocks(*trajectory, cost, blocks, &problem);
    };
  } else if (layout == ProblemLayout::kListed) {
    ResidualList* list = &periodic->listed_;
    add = [list](ceres::CostFunction* cost,
                 const std::vector<double*>& blocks) {
      return list->Add(cost, blocks);
    };
  } else {
    AddTrajectoryBlocks(trajectory, /*periodic=*/true, nullptr, &problem);
    problem.SetParameterBlockConstant(trajectory->nodes[0].x.data());
  }
  // An unknown period: one more parameter block, started at the grid's span
  // and kept positive (a bound far from any solution: it only stops a wild
  // first step from flipping time).
  periodic->period_unknown_ = maneuver.period_unknown();
  periodic->period_ = trajectory->t.back() - trajectory->t.front();
  CHECK_GT(periodic->period_, 0.0);
  double* period = periodic->period_block();
  if (period != nullptr) {
    problem.AddParameterBlock(period, 1);
    problem.SetParameterLowerBound(period, 0, 1e-3 * periodic->period_);
  }
  periodic->element_equations_ = AddAllElementEquations(
      model, trajectory, /*periodic=*/true, &problem, period, add);

  // With an unknown period the constraints' laws are laws of the phase, on
  // the maneuver's first-guess period.
  ConstraintBuilder builder(trajectory, model.scales(), &problem,
                            period != nullptr ? maneuver.period() : 0.0);
  builder.set_adder(add);
  std::vector<std::string> kinds;
  std::vector<const Constraint*> constraints;
  for (const std::unique_ptr<Constraint>& constraint : maneuver.constraints()) {
    constraints.push_back(constraint.get());
    kinds.push_back(constraint->name());
  }
  const std::string names = Join(kinds);
  // Issue 11: the constraints as equations or weighted residuals and the
  // regularization (src/inverse/least_squares.h).
  const Specification& spec = maneuver.specification();
  if (!AddSpecifiedConstraints(constraints, soft ? &spec : nullptr,
                               model.scales(), maneuver.period() / n, &builder,
                               &periodic->outputs_, error)) {
    return nullptr;
  }
  if (soft) {
    const Trajectory* reference =
        regularization_start != nullptr &&
                regularization_start->num_elements() == n
            ? regularization_start
            : trajectory;
    AddControlRegularization(spec, *reference, &builder);
  }
  periodic->soft_blocks_ = builder.blocks();
  const int needed = kNumControls * n + (period != nullptr ? 1 : 0);
  if (!soft && builder.equations() != needed) {
    std::ostringstream message;
    message << "maneuver " << maneuver.name() << " adds " << builder.equations()
            << " constraint equations for " << n << " elements ("
            << (names.empty() ? "no constraints" : names)
            << "); a periodic problem needs exactly " << kNumControls
            << " per element and node (one per control)";
    if (period != nullptr) {
      message << " and one more for the unknown period (a phase condition), "
                 "i.e. "
              << kNumControls << " x " << n << " + 1 = " << needed;
    } else {
      message << ", i.e. " << needed;
    }
    *error = message.str();
    return nullptr;
  }
  return periodic;
}

std::vector<BlockScales> PeriodicProblem::StepScales(
    const AircraftModel& model) const {
  return layout_ == ProblemLayout::kNodeBlocks
             ? NodeBlockStepScales(*trajectory_, model)
             : PeriodicStepScales(*trajectory_, model);
}

ceres::Problem& PeriodicProblem::problem() {
  CHECK(layout_ != ProblemLayout::kListed)
      << "the listed layout has no ceres::Problem";
  return problem_;
}

ResidualLookup PeriodicProblem::lookup() const {
  return layout_ == ProblemLayout::kListed ? listed_.Lookup()
                                           : LookupIn(problem_);
}

std::vector<ParameterBlockInfo> PeriodicProblem::ListedParameterBlocks() const {
  CHECK(layout_ == ProblemLayout::kListed);
  Trajectory& traj = *trajectory_;
  const int n = traj.num_elements();
  std::vector<ParameterBlockInfo> blocks;
  blocks.reserve(4 * static_cast<size_t>(n) + 1);
  for (ElementVector& e : traj.elements) {
    blocks.push_back({e.data(), nullptr, ElementLayout::kSize, false});
  }
  // As AddTrajectoryBlocks with the cycle closed: node n's attitude and
  // momenta are node 0's; x_0 held.
  for (int j = 0; j < n; ++j) {
    blocks.push_back({traj.nodes[j].q.data(), &quaternion_, 4, false});
    blocks.push_back({traj.nodes[j].pb.data(), nullptr, 6, false});
  }
  for (int j = 0; j <= n; ++j) {
    blocks.push_back({traj.nodes[j].x.data(), nullptr, 3, j == 0});
  }
  return blocks;
}

std::shared_ptr<ceres::ParameterBlockOrdering> PeriodicProblem::MakeOrdering()
    const {
  return MakeSchurOrdering(*trajectory_, problem_);
}

std::vector<ceres::ResidualBlockId> PeriodicProblem::HardBlocks() const {
  std::vector<ceres::ResidualBlockId> ids;
  for (const ElementEquationIds& e : element_equations_) {
    for (ceres::ResidualBlockId id :
         {e.momentum, e.position, e.rotation, e.angular}) {
      if (id != nullptr) ids.push_back(id);
    }
  }
  return ids;
}

double PeriodicProblem::DynamicsResidualMaxNorm() const {
  return ifd::DynamicsResidualMaxNorm(lookup(), HardBlocks());
}

void PeriodicProblem::FinishSolution() {
  Trajectory& traj = *trajectory_;
  const int n = traj.num_elements();
  if (period_unknown_) {
    // The grid of the period found: t_j = t_0 + s_j T.
    ScaleGridToPeriod(period_, &traj.t);
  }
  traj.nodes[n].q = traj.nodes[0].q;
  traj.nodes[n].pb = traj.nodes[0].pb;
  MakeQuaternionsContinuous(&traj);
}

Trajectory InterpolatePeriodic(const Trajectory& coarse,
                               const std::vector<double>& t,
                               const Eigen::Matrix3d& inertia) {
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
    if (tm < mid(0)) {
      e0 = nc - 1, e1 = 0, m0 = mid(nc - 1) - period, m1 = mid(0);
    } else if (tm >= mid(nc - 1)) {
      e0 = nc - 1, e1 = 0, m0 = mid(nc - 1), m1 = mid(0) + period;
    } else {
      while (tm >= mid(bracket + 1)) ++bracket;
      e0 = bracket;
      e1 = e0 + 1, m0 = mid(e0), m1 = mid(e1);
    }
    const double s = (tm - m0) / (m1 - m0);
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
  if (nc % 2 == 0) ++nc;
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
      InterpolatePeriodic(coarse.trajectory, fine_t, model.body().inertia);
  solution->sequencing_seconds = SecondsSince(start);
  return true;
}

// The Ceres options of the periodic solve (Newton-like trust region,
// SPARSE_SCHUR with the element blocks eliminated first).
bool MakeSolverOptions(const InverseOptions& options,
                       const PeriodicProblem& periodic,
                       ceres::Solver::Options* solver_options,
                       std::string* error) {
  SetNewtonOptions(options.max_iterations, solver_options);
  solver_options->trust_region_strategy_type = options.trust_region;
  solver_options->linear_solver_type = options.linear_solver;
  solver_options->sparse_linear_algebra_library_type = options.sparse_library;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  solver_options->num_threads =
      options.threads > 0 ? options.threads : std::max(1, std::min(2, cores));
  // The Schur ordering only where Ceres solves: building it costs 2 us per
  // element (a set and the ordering's map), which the square Newton's path
  // does not read.
  if (options.solver == NonlinearSolver::kCeres) {
    solver_options->linear_solver_ordering = periodic.MakeOrdering();
  }
  std::string options_error;
  if (!solver_options->IsValid(&options_error)) {
    *error = "solver options: " + options_error;
    return false;
  }
  return true;
}

// The solve's record from the monitor and the solver summary.
void RecordSolve(const ResidualMaxNormMonitor& monitor,
                 const ceres::Solver::Summary& summary,
                 InverseSolution* solution) {
  solution->history = monitor.history();
  solution->converged = monitor.converged();
  solution->iterations = monitor.iterations();
  solution->final_residual_max_norm = monitor.last_max_norm();
  solution->jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
  solution->linear_solver_seconds = summary.linear_solver_time_in_seconds;
  solution->residual_seconds = summary.residual_evaluation_time_in_seconds;
  solution->jacobian_evaluations = summary.num_jacobian_evaluations;
  solution->linear_solves = summary.num_linear_solves;
  solution->preprocessor_seconds = summary.preprocessor_time_in_seconds;
  solution->num_residuals = summary.num_residuals_reduced;
  solution->num_parameters = summary.num_effective_parameters_reduced;
  solution->ceres_message = summary.message;
}

}  // namespace

namespace {

// The soft form's solve (issue 11): constrained Gauss-Newton on the
// assembled problem, the element equations hard, the weighted constraints
// (and regularization) the least-squares objective; with holds, the
// Lagrangian's gradient on the controls for the active set.
bool SolveSoft(const AircraftModel& model, const Maneuver& maneuver,
               const InverseOptions& options, const ControlHolds* holds,
               const std::vector<BlockScales>& scales,
               PeriodicProblem* periodic, InverseSolution* solution,
               TimePoint solve_start, std::string* error) {
  Trajectory& traj = *periodic->trajectory();
  ConstrainedGaussNewtonOptions cgn;
  cgn.max_iterations = std::max(options.max_iterations, 200);
  cgn.hard_tolerance = options.tolerance;
  cgn.step_tolerance = options.soft_step_tolerance;
  cgn.print_iterations = options.print_iterations;
  ConstrainedGaussNewtonResult result;
  SolveConstrainedGaussNewton(cgn, periodic->HardBlocks(),
                              periodic->soft_blocks(), scales,
                              &periodic->problem(), &result);
  solution->soft = true;
  solution->converged = result.converged;
  solution->iterations = result.iterations;
  solution->final_residual_max_norm = result.hard_max_norm;
  solution->ceres_message = result.message;
  solution->history.clear();
  solution->dynamics_residual_max_norm = periodic->DynamicsResidualMaxNorm();
  solution->outputs =
      EvaluateOutputDeviations(periodic->lookup(), traj, periodic->outputs());
  solution->control_gradient.assign(traj.num_elements(),
                                    Eigen::Vector4d::Zero());
  if (holds != nullptr && result.converged) {
    // The same problem without the holds: the multipliers of the held
    // controls are the Lagrangian's gradient there.
    std::unique_ptr<PeriodicProblem> free = PeriodicProblem::Create(
        model, maneuver, &traj, error, true, &solution->tentative.trajectory);
    if (free == nullptr) return false;
    std::vector<double*> blocks;
    for (ElementVector& e : traj.elements) blocks.push_back(e.data());
    const std::vector<double> g =
        LagrangianGradient(&free->problem(), free->HardBlocks(),
                           free->soft_blocks(), result.multipliers, blocks);
    for (int i = 0; i < traj.num_elements(); ++i) {
      for (int k = 0; k < kNumControls; ++k) {
        solution->control_gradient[i][k] =
            g[i * ElementLayout::kSize + ElementLayout::kDelta + k];
      }
    }
  }
  periodic->FinishSolution();
  solution->solve_seconds = SecondsSince(solve_start);
  return true;
}

// The continuation stages from a nominal solution outside the limits.
constexpr int kLimitStages = 4;

// One periodic solve from solution->trajectory, in the nominal or the soft
// form (issue 11: the soft form stops on the step test alone).
bool SolveOnce(const AircraftModel& model, const Maneuver& maneuver,
               const InverseOptions& options, bool soft,
               const ControlHolds* holds, InverseSolution* solution,
               std::string* error, bool allow_listed = true) {
  const auto solve_start = Now();
  Trajectory& traj = solution->trajectory;
  // The node-block layout where Ceres solves the nominal form; no
  // ceres::Problem where the element-block Newton does (the Ceres layout
  // again if its system does not fit the problem, for newton_lu).
  ProblemLayout layout = ProblemLayout::kTrajectory;
  if (options.node_blocks && !soft &&
      options.solver == NonlinearSolver::kCeres) {
    layout = ProblemLayout::kNodeBlocks;
  } else if (allow_listed && !soft && holds == nullptr &&
             options.solver == NonlinearSolver::kNewtonBlock &&
             !maneuver.period_unknown()) {
    layout = ProblemLayout::kListed;
  }
  const bool listed = layout == ProblemLayout::kListed;
  std::unique_ptr<PeriodicProblem> periodic =
      PeriodicProblem::Create(model, maneuver, &traj, error, soft,
                              &solution->tentative.trajectory, layout);
  if (periodic == nullptr) return false;
  ceres::Solver::Options solver_options;
  if (!MakeSolverOptions(options, *periodic, &solver_options, error)) {
    return false;
  }
  // The soft form has no zero residual: the monitor only records (its
  // residual test never passes) and Ceres stops on its own tests.
  const double tolerance = soft ? -1.0 : options.tolerance;
  std::unique_ptr<ResidualMaxNormMonitor> monitor_owner =
      listed ? std::make_unique<ResidualMaxNormMonitor>(
                   &periodic->listed()->blocks(), tolerance,
                   options.print_iterations)
             : std::make_unique<ResidualMaxNormMonitor>(
                   periodic->problem(), tolerance, options.print_iterations);
  ResidualMaxNormMonitor& monitor = *monitor_owner;
  std::vector<BlockScales> scales = periodic->StepScales(model);
  if (periodic->period_block() != nullptr) {
    // T / (2 pi): a scaled step of 1e-8 moves the phase at the end of the
    // period by 1e-8 rad.
    scales.push_back(
        {periodic->period_block(), {periodic->period() / (2 * kPi)}});
  }
  if (holds != nullptr) {
    HoldControls(*holds, &traj, &periodic->problem(), &scales);
  }
  if (!soft && options.step_tolerance > 0.0) {
    if (listed) {
      monitor.EnableStepTest(scales, periodic->ListedParameterBlocks(),
                             options.step_tolerance);
    } else {
      monitor.EnableStepTest(scales, options.step_tolerance);
    }
  }
  solver_options.callbacks.push_back(&monitor);
  ceres::Solver::Summary summary;
  if (options.solver != NonlinearSolver::kCeres &&
      periodic->period_block() != nullptr) {
    *error = std::string("--solver=") +
             (options.solver == NonlinearSolver::kNewtonBlock ? "newton_block"
                                                              : "newton_lu") +
             ": maneuver " + maneuver.name() +
             " has an unknown period, which only the Ceres solver "
             "(--solver=ceres) takes";
    return false;
  }
  if (soft) {
    return SolveSoft(model, maneuver, options, holds, scales, periodic.get(),
                     solution, solve_start, error);
  }
  if (options.solver != NonlinearSolver::kCeres) {
    NewtonLuOptions lu_options;
    lu_options.max_iterations = options.max_iterations;
    lu_options.num_threads = solver_options.num_threads;
    lu_options.library = options.sparse_lu;
    bool started;
    if (options.solver == NonlinearSolver::kNewtonBlock) {
      PeriodicStructure structure;
      structure.trajectory = &traj;
      structure.problem = listed ? nullptr : &periodic->problem();
      structure.listed = periodic->listed();
      structure.element_equations = &periodic->element_equations();
      std::string fallback;
      started = SolveNewtonBlock(lu_options, model, structure, &monitor,
                                 &summary, &fallback);
      if (!started && listed && !fallback.empty()) {
        // Not solved (the system did not fit): on a ceres::Problem, where
        // newton_lu takes it.
        return SolveOnce(model, maneuver, options, soft, holds, solution, error,
                         /*allow_listed=*/false);
      }
      if (!fallback.empty()) {
        summary.message +=
            " (newton_block does not fit the problem: " + fallback +
            "; solved by newton_lu)";
      }
    } else {
      started =
          SolveNewtonLu(lu_options, &periodic->problem(), &monitor, &summary);
    }
    if (!started) {
      *error = summary.message;
      return false;
    }
  } else {
    ceres::Solve(solver_options, &periodic->problem(), &summary);
  }
  solution->soft = false;
  solution->dynamics_residual_max_norm = periodic->DynamicsResidualMaxNorm();
  solution->outputs =
      EvaluateOutputDeviations(periodic->lookup(), traj, periodic->outputs());
  periodic->FinishSolution();
  RecordSolve(monitor, summary, solution);
  solution->solve_seconds = SecondsSince(solve_start);
  return true;
}

}  // namespace

bool SolvePeriodicFrom(const AircraftModel& model, const Maneuver& maneuver,
                       const InverseOptions& options, InverseSolution* solution,
                       std::string* error) {
  const Specification& spec = maneuver.specification();
  const bool soft = spec.form == SpecificationForm::kSoft;
  if ((soft || spec.any_limits()) &&
      options.solver != NonlinearSolver::kCeres) {
    *error =
        "control limits and the soft form need the Ceres solver "
        "(--solver=ceres): the Newton solvers of --solver solve the square "
        "nominal system only";
    return false;
  }
  if (!spec.any_limits()) {
    return SolveOnce(model, maneuver, options, soft, nullptr, solution, error);
  }
  // Nominal form: the unlimited solve; if its controls stay inside the
  // limits, that is the answer.
  const Trajectory start = solution->trajectory;
  if (!soft) {
    if (!SolveOnce(model, maneuver, options, false, nullptr, solution, error)) {
      return false;
    }
    ControlHolds probe(solution->trajectory.num_elements(),
                       std::array<int, kNumControls>{});
    Trajectory clamped = solution->trajectory;
    if (solution->converged &&
        HoldViolations(BoundsOf(model, spec.limits), &clamped, &probe) == 0) {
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
  }
  // The soft form within the limits: an active-set loop around the solve
  // (docs/method.md section 10). The start's controls outside the limits
  // are moved onto them and held; after each solve the free controls that
  // left the limits are held on them, then the held ones whose multiplier
  // has the wrong sign are released, until neither happens. From a
  // converged nominal solution the limits are reached in kStages steps
  // (continuation: each stage's limits move a fraction of the nominal
  // excess), since clamping the whole excess at once leaves the dynamics
  // far from feasible.
  const ControlBounds bounds = BoundsOf(model, spec.limits);
  ControlBounds excess;  // by how much the nominal solution leaves them
  const bool from_nominal = !soft && solution->converged;
  if (from_nominal) {
    for (int k = 0; k < kNumControls; ++k) {
      if (!bounds.on[k]) continue;
      for (int i = 0; i < solution->trajectory.num_elements(); ++i) {
        const double value = solution->trajectory.controls(i)[k];
        excess.lower[k] = std::max(excess.lower[k], bounds.lower[k] - value);
        excess.upper[k] = std::max(excess.upper[k], value - bounds.upper[k]);
      }
    }
  } else {
    solution->trajectory = start;
  }
  ControlHolds holds(start.num_elements(), std::array<int, kNumControls>{});
  const std::string note = solution->note;
  const int nominal_iterations = solution->nominal_iterations;
  int total_iterations = 0, rounds = 0;
  constexpr int kMaxActiveSetRounds = 50;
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
    for (int round = 0;; ++round) {
      if (!SolveOnce(model, maneuver, options, true, &holds, solution, error)) {
        return false;
      }
      total_iterations += solution->iterations;
      solution->active_set_rounds = ++rounds;
      if (!solution->converged) break;
      int changed = HoldViolations(stage_bounds, &solution->trajectory, &holds);
      if (changed == 0) {
        changed = ReleaseHolds(solution->control_gradient, &holds);
      }
      if (options.print_iterations) {
        std::printf(
            "limits stage %d/%d, active set round %d: %d iterations, %d "
            "controls changed\n",
            stage, stages, round + 1, solution->iterations, changed);
      }
      if (changed == 0) break;
      if (round + 1 == kMaxActiveSetRounds) {
        solution->converged = false;
        solution->ceres_message =
            "the active set of the control limits did "
            "not settle in " +
            std::to_string(kMaxActiveSetRounds) + " rounds";
        break;
      }
    }
    if (!solution->converged) break;
  }
  solution->iterations = total_iterations;
  solution->note = note;
  solution->nominal_iterations = nominal_iterations;
  return true;
}

TrimOptions TrimOptionsOf(const InverseOptions& options) {
  TrimOptions trim = options.trim;
  trim.newton = trim.newton || options.solver != NonlinearSolver::kCeres;
  return trim;
}

bool SolveInverse(const AircraftModel& model, const Maneuver& maneuver, int n,
                  const InverseOptions& options, InverseSolution* solution,
                  std::string* error) {
  if (!CheckPeriodicGrid(n, maneuver.period(), error)) return false;
  *solution = InverseSolution();
  const std::vector<double> t = UniformGrid(maneuver.period(), n);
  // 1. The tentative solution: the trims.
  const auto tentative_start = Now();
  if (!BuildTentativeSolution(model, maneuver, t, TrimOptionsOf(options),
                              &solution->tentative, error)) {
    return false;
  }
  solution->tentative_seconds = SecondsSince(tentative_start);
  // 2. The Newton start: the trims, or a coarser grid's solution.
  if (options.sequencing_above > 0 && n > options.sequencing_above) {
    if (!StartFromCoarserGrid(model, maneuver, t, options, solution, error)) {
      return false;
    }
  } else {
    solution->trajectory = solution->tentative.trajectory;
  }
  // 3. The periodic problem and its Newton solve.
  return SolvePeriodicFrom(model, maneuver, options, solution, error);
}

}  // namespace ifd
