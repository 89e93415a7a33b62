// The nonlinear solvers of the periodic problem (--solver, docs/method.md
// section 8), an explicit table like the maneuver registry. A row says what
// its solver takes (an unknown period, limits and the soft form), the
// layout of the unknowns it solves on, and how it solves the nominal form;
// SolveOnce does the rest (the problem, the stop's monitor and step test,
// the soft form's constrained Gauss-Newton, the record of the solve) the
// same way for every row. Adding a solver: one row of PeriodicSolvers()
// and its solve function.
#ifndef IFD_INVERSE_PERIODIC_SOLVERS_H_
#define IFD_INVERSE_PERIODIC_SOLVERS_H_

#include <string>
#include <vector>

#include "ceres/solver.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/periodic/least_squares.h"
#include "ifd/periodic/periodic_problem.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

// What a row's solve function is given: the assembled nominal problem over
// the trajectory (its current values the start), the stop's monitor, the
// Ceres options (threads; Ceres's own settings) and where the solver's
// summary goes.
struct PeriodicSolve {
  const AircraftModel* model = nullptr;
  const InverseOptions* options = nullptr;
  PeriodicProblem* periodic = nullptr;
  const ceres::Solver::Options* solver_options = nullptr;
  ResidualMaxNormMonitor* monitor = nullptr;
  ceres::Solver::Summary* summary = nullptr;
};

enum class SolveStart {
  kSolved,       // the solver ran (converged or not: the monitor says)
  kNotStarted,   // it could not start: *error says why
  kRetryOnCeres  // the listed layout did not fit: solve again on Ceres's
};

struct PeriodicSolver {
  const char* name;     // --solver
  const char* summary;  // for --help and the docs
  // The layout of the nominal form: kListed (the residual blocks without a
  // ceres::Problem) where the period is known and no controls are held,
  // otherwise the trajectory's own blocks.
  ProblemLayout layout;
  bool node_blocks;     // takes InverseOptions::node_blocks
  bool schur_ordering;  // its Ceres options carry the Schur ordering
  bool unknown_period;  // takes a maneuver whose period is unknown
  bool two_point;       // takes a two-point maneuver (docs/method.md 11)
  bool limits;          // takes control limits and the soft form
  bool newton_trims;    // its trims by plain Newton (TrimOptionsOf)
  SolveStart (*solve)(const PeriodicSolve& call, std::string* error);
};

// ceres (Ceres's trust region on SPARSE_SCHUR, the default), newton_lu (the
// square Newton with a sparse LU, src/solvers/newton_lu.h) and newton_block
// (the same with the element-block elimination, src/solvers/newton_block.h).
const std::vector<PeriodicSolver>& PeriodicSolvers();
// The row named `name`; nullptr with *error naming --solver and the choices.
const PeriodicSolver* FindPeriodicSolver(const std::string& name,
                                         std::string* error);

// The rows that take what `takes` names, for messages: "the Ceres solver
// (--solver=ceres)" for &PeriodicSolver::unknown_period.
std::string SolversThatTake(bool PeriodicSolver::*takes);

// One periodic solve from solution->trajectory by options.solver, in the
// nominal or the soft form (which stops on the step test alone); with
// holds, the held controls of the limits' active set (soft form only).
// False with *error on bad input; a solve that does not converge returns
// true with solution->converged = false.
bool SolveOnce(const AircraftModel& model, const Maneuver& maneuver,
               const InverseOptions& options, bool soft,
               const ControlHolds* holds, InverseSolution* solution,
               std::string* error);

}  // namespace ifd

#endif  // IFD_INVERSE_PERIODIC_SOLVERS_H_
