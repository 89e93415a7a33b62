// Newton with consistent linearization on a square system (the algorithm of
// Borri, Bottasso & Montelaghi 1997): the residuals and the Jacobian of a
// ceres::Problem's own cost functions, in the tangent spaces of its
// manifolds, factored by a sparse LU (SuiteSparse KLU or UMFPACK: symbolic
// analysis once, a numeric factorization per iteration), full Newton steps
// applied through each block's manifold Plus, with a backtracking safeguard
// on the residual norm. No normal equations: the linear solve sees cond(J),
// not cond(J)^2.
#ifndef IFD_SOLVERS_NEWTON_LU_H_
#define IFD_SOLVERS_NEWTON_LU_H_

#include <string>

#include "ceres/problem.h"
#include "ceres/solver.h"
#include "ifd/core/stopwatch.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

enum class SparseLu { kKlu, kUmfpack };

struct NewtonLuOptions {
  int max_iterations = 20;
  int num_threads = 1;  // residual and Jacobian evaluation
  SparseLu library = SparseLu::kKlu;
  // Backtracking: a step alpha dx (alpha = 1, 1/2, ...) is accepted if
  //   |r(x + alpha dx)|_2 <= (1 - sufficient_decrease alpha) |r(x)|_2,
  // or if the residual stays within the monitor's tolerance (at the floor
  // of rounding a norm decrease cannot be measured, and the step is what
  // the stop's step test needs). At most max_backtracks halvings.
  double sufficient_decrease = 1e-4;
  int max_backtracks = 10;
};

// A square system r(x) = 0 as the Newton loop (SolveSquareNewton) sees it:
// the residuals in the system's own order, a linearization at the current
// values and its solve, and the update of the unknowns in place.
class SquareNewtonSystem {
 public:
  virtual ~SquareNewtonSystem() = default;
  virtual std::string name() const = 0;  // for messages
  virtual int size() const = 0;          // residuals = tangent unknowns
  // r(x) at the current values into residuals (size()); with linearize,
  // also the Jacobian for the next Solve. False if it cannot be evaluated.
  virtual bool Evaluate(bool linearize, double* residuals) = 0;
  // b := J^{-1} b, J of the last Evaluate(true, r), for b = -r (the Newton
  // step: a system may fold -r into its factorization while it linearizes,
  // as the element-block system does, and then refuses any other b). At
  // most one Solve per linearization. False with *error.
  virtual bool Solve(double* b, std::string* error) = 0;
  // Save: remember the current values x0; Update: x := Plus(x0, alpha dx)
  // block by block (false if a manifold refuses); Restore: x := x0.
  virtual void Save() = 0;
  virtual bool Update(const double* dx, double alpha) = 0;
  virtual void Restore() = 0;
};

// The Newton loop with backtracking (NewtonLuOptions) on *system from its
// current values, recording every iterate in *monitor and stopping when it
// reports convergence; `start` is when the caller began (the time before
// the loop counts as preprocessing). Fills *summary as SolveNewtonLu says.
void SolveSquareNewton(const NewtonLuOptions& options,
                       SquareNewtonSystem* system,
                       ResidualMaxNormMonitor* monitor, TimePoint start,
                       ceres::Solver::Summary* summary);

// Solves *problem from its current values until *monitor (built on
// *problem, with the tolerance and, if wanted, the step test) reports
// convergence, or max_iterations Newton steps. The problem must be square:
// its residual count equal to the summed tangent sizes of its non-constant
// parameter blocks (constant blocks are held). The parameter blocks hold
// the last accepted iterate on return.
//
// Fills the fields of *summary that have a meaning here: termination_type
// (CONVERGENCE, NO_CONVERGENCE or FAILURE), message, num_residuals_reduced,
// num_effective_parameters_reduced, the evaluation counts and times
// (residual evaluations include the line search's), preprocessor time
// (sparsity pattern and symbolic analysis), linear solver time (numeric
// factorization and solve), total time. Returns false only when the solve
// cannot start (not square, symbolic analysis fails), with the message.
bool SolveNewtonLu(const NewtonLuOptions& options, ceres::Problem* problem,
                   ResidualMaxNormMonitor* monitor,
                   ceres::Solver::Summary* summary);

// Parses "klu" / "umfpack" (--sparse_lu); false with *error naming the
// flag otherwise.
bool ParseSparseLu(const std::string& name, SparseLu* library,
                   std::string* error);

}  // namespace ifd

#endif  // IFD_SOLVERS_NEWTON_LU_H_
