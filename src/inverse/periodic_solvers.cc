#include "ifd/inverse/periodic_solvers.h"

#include <algorithm>
#include <memory>
#include <thread>

#include "ceres/solver.h"
#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/core/text.h"
#include "ifd/solvers/constrained_gauss_newton.h"
#include "ifd/solvers/newton_block.h"
#include "ifd/solvers/newton_lu.h"

namespace ifd {
namespace {

// The rows' solve functions: the nominal form from the trajectory's values.
SolveStart SolveByCeres(const PeriodicSolve& call, std::string*) {
  ceres::Solve(*call.solver_options, &call.periodic->problem(), call.summary);
  return SolveStart::kSolved;
}

NewtonLuOptions NewtonOptionsOf(const PeriodicSolve& call) {
  NewtonLuOptions options;
  options.max_iterations = call.options->max_iterations;
  options.num_threads = call.solver_options->num_threads;
  options.library = call.options->sparse_lu;
  return options;
}

SolveStart SolveByNewtonLu(const PeriodicSolve& call, std::string* error) {
  if (!SolveNewtonLu(NewtonOptionsOf(call), &call.periodic->problem(),
                     call.monitor, call.summary)) {
    *error = call.summary->message;
    return SolveStart::kNotStarted;
  }
  return SolveStart::kSolved;
}

SolveStart SolveByNewtonBlock(const PeriodicSolve& call, std::string* error) {
  PeriodicProblem& periodic = *call.periodic;
  const bool listed = periodic.listed() != nullptr;
  PeriodicStructure structure;
  structure.trajectory = periodic.trajectory();
  structure.problem = listed ? nullptr : &periodic.problem();
  structure.listed = periodic.listed();
  structure.element_equations = &periodic.element_equations();
  std::string fallback;
  const bool started =
      SolveNewtonBlock(NewtonOptionsOf(call), *call.model, structure,
                       call.monitor, call.summary, &fallback);
  // Not solved (the system did not fit the listed problem): on a
  // ceres::Problem, where newton_lu takes it.
  if (!started && listed && !fallback.empty()) return SolveStart::kRetryOnCeres;
  if (!fallback.empty()) {
    call.summary->message +=
        " (newton_block does not fit the problem: " + fallback +
        "; solved by newton_lu)";
  }
  if (!started) {
    *error = call.summary->message;
    return SolveStart::kNotStarted;
  }
  return SolveStart::kSolved;
}

// The Ceres options of the periodic solve (Newton-like trust region,
// SPARSE_SCHUR with the element blocks eliminated first).
bool MakeSolverOptions(const InverseOptions& options,
                       const PeriodicSolver& solver,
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
  if (solver.schur_ordering) {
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

// The soft form's solve (docs/method.md section 10): constrained Gauss-Newton
// on the assembled problem, the element equations hard, the weighted
// constraints (and regularization) the least-squares objective; with holds, the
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

}  // namespace

const std::vector<PeriodicSolver>& PeriodicSolvers() {
  static const std::vector<PeriodicSolver> kSolvers = {
      {"ceres", "the Ceres solver", ProblemLayout::kTrajectory,
       /*node_blocks=*/true, /*schur_ordering=*/true, /*unknown_period=*/true,
       /*two_point=*/true, /*limits=*/true, /*newton_trims=*/false,
       &SolveByCeres},
      {"newton_lu", "the square Newton with a sparse LU",
       ProblemLayout::kTrajectory, false, false, false, true, false, true,
       &SolveByNewtonLu},
      {"newton_block", "the square Newton with the element-block elimination",
       ProblemLayout::kListed, false, false, false, false, false, true,
       &SolveByNewtonBlock},
  };
  return kSolvers;
}

const PeriodicSolver* FindPeriodicSolver(const std::string& name,
                                         std::string* error) {
  const PeriodicSolver* solver = FindByName(PeriodicSolvers(), name);
  if (solver == nullptr && error != nullptr) {
    *error = "--solver=" + name + ": unknown solver (use " +
             NamesOf(PeriodicSolvers()) + ")";
  }
  return solver;
}

std::string SolversThatTake(bool PeriodicSolver::*takes) {
  std::vector<std::string> names;
  for (const PeriodicSolver& solver : PeriodicSolvers()) {
    if (solver.*takes) {
      names.push_back(std::string(solver.summary) +
                      " (--solver=" + solver.name + ")");
    }
  }
  return Join(names);
}

namespace {

// SolveOnce's steps.
// The layout: the node-block layout where a solver that takes it solves the
// nominal form; no ceres::Problem where a listed solver does (the
// trajectory's own blocks again if its system does not fit, allow_listed
// false).
ProblemLayout LayoutOf(const PeriodicSolver& solver,
                       const InverseOptions& options, const Maneuver& maneuver,
                       bool soft, const ControlHolds* holds,
                       bool allow_listed) {
  if (!maneuver.closes_on_itself()) return ProblemLayout::kTrajectory;
  if (options.node_blocks && !soft && solver.node_blocks) {
    return ProblemLayout::kNodeBlocks;
  }
  if (allow_listed && !soft && holds == nullptr &&
      solver.layout == ProblemLayout::kListed && !maneuver.period_unknown()) {
    return ProblemLayout::kListed;
  }
  return ProblemLayout::kTrajectory;
}

// The stop's monitor on the problem's residual blocks. The soft form has no
// zero residual: the monitor only records (its residual test never passes)
// and the solver stops on its own tests.
std::unique_ptr<ResidualMaxNormMonitor> MakeMonitor(
    PeriodicProblem* periodic, const InverseOptions& options, bool soft) {
  const double tolerance = soft ? -1.0 : options.tolerance;
  if (periodic->listed() != nullptr) {
    return std::make_unique<ResidualMaxNormMonitor>(
        &periodic->listed()->blocks(), tolerance, options.print_iterations);
  }
  return std::make_unique<ResidualMaxNormMonitor>(
      periodic->problem(), tolerance, options.print_iterations);
}

// The step test's scales of every unknown (the period's: T / (2 pi), so
// that a scaled step of 1e-8 moves the phase at the end of the period by
// 1e-8 rad), the held controls fixed, and the step test where the nominal
// form stops on it.
std::vector<BlockScales> PrepareScales(const AircraftModel& model,
                                       const InverseOptions& options, bool soft,
                                       const ControlHolds* holds,
                                       PeriodicProblem* periodic,
                                       ResidualMaxNormMonitor* monitor) {
  std::vector<BlockScales> scales = periodic->StepScales(model);
  if (periodic->period_block() != nullptr) {
    scales.push_back(
        {periodic->period_block(), {periodic->period() / (2 * kPi)}});
  }
  if (holds != nullptr) {
    HoldControls(*holds, periodic->trajectory(), &periodic->problem(), &scales);
  }
  if (!soft && options.step_tolerance > 0.0) {
    if (periodic->listed() != nullptr) {
      monitor->EnableStepTest(scales, periodic->ListedParameterBlocks(),
                              options.step_tolerance);
    } else {
      monitor->EnableStepTest(scales, options.step_tolerance);
    }
  }
  return scales;
}

bool SolveOnceOn(const AircraftModel& model, const Maneuver& maneuver,
                 const InverseOptions& options, bool soft,
                 const ControlHolds* holds, InverseSolution* solution,
                 std::string* error, bool allow_listed) {
  const auto solve_start = Now();
  const PeriodicSolver* solver = FindPeriodicSolver(options.solver, error);
  if (solver == nullptr) return false;
  if (!solver->two_point && !maneuver.closes_on_itself()) {
    *error =
        "--solver=" + options.solver + ": maneuver " + maneuver.name() +
        (maneuver.periodic()
             ? std::string(" is periodic up to a heading change")
             : " is a two-point problem (boundary: " +
                   std::string(BoundaryFormName(maneuver.boundary())) + ")") +
        ", which only " + SolversThatTake(&PeriodicSolver::two_point) +
        " takes";
    return false;
  }
  Trajectory& traj = solution->trajectory;
  const TwoPointForm two_point{
      maneuver.boundary(),
      solution->split_measured ? &solution->unstable_directions : nullptr};
  std::unique_ptr<PeriodicProblem> periodic = PeriodicProblem::Create(
      model, maneuver, &traj, error, soft, &solution->tentative.trajectory,
      LayoutOf(*solver, options, maneuver, soft, holds, allow_listed),
      maneuver.periodic() ? nullptr : &two_point);
  if (periodic == nullptr) return false;
  ceres::Solver::Options solver_options;
  if (!MakeSolverOptions(options, *solver, *periodic, &solver_options, error)) {
    return false;
  }
  const std::unique_ptr<ResidualMaxNormMonitor> monitor =
      MakeMonitor(periodic.get(), options, soft);
  const std::vector<BlockScales> scales =
      PrepareScales(model, options, soft, holds, periodic.get(), monitor.get());
  solver_options.callbacks.push_back(monitor.get());
  if (!solver->unknown_period && periodic->period_block() != nullptr) {
    *error = "--solver=" + options.solver + ": maneuver " + maneuver.name() +
             " has an unknown period, which only " +
             SolversThatTake(&PeriodicSolver::unknown_period) + " takes";
    return false;
  }
  if (soft) {
    return SolveSoft(model, maneuver, options, holds, scales, periodic.get(),
                     solution, solve_start, error);
  }
  ceres::Solver::Summary summary;
  const PeriodicSolve call{&model,          &options,      periodic.get(),
                           &solver_options, monitor.get(), &summary};
  switch (solver->solve(call, error)) {
    case SolveStart::kNotStarted:
      return false;
    case SolveStart::kRetryOnCeres:
      return SolveOnceOn(model, maneuver, options, soft, holds, solution, error,
                         /*allow_listed=*/false);
    case SolveStart::kSolved:
      break;
  }
  solution->soft = false;
  solution->dynamics_residual_max_norm = periodic->DynamicsResidualMaxNorm();
  solution->outputs =
      EvaluateOutputDeviations(periodic->lookup(), traj, periodic->outputs());
  periodic->FinishSolution();
  RecordSolve(*monitor, summary, solution);
  solution->solve_seconds = SecondsSince(solve_start);
  return true;
}

}  // namespace

bool SolveOnce(const AircraftModel& model, const Maneuver& maneuver,
               const InverseOptions& options, bool soft,
               const ControlHolds* holds, InverseSolution* solution,
               std::string* error) {
  return SolveOnceOn(model, maneuver, options, soft, holds, solution, error,
                     /*allow_listed=*/true);
}

}  // namespace ifd
