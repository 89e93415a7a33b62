// Newton-like Ceres settings and the stop on the max-norm of the scaled
// residual (docs/method.md section 8), shared by the trim, direct and inverse
// drivers.
#ifndef IFD_SRC_SOLVER_UTIL_H_
#define IFD_SRC_SOLVER_UTIL_H_

#include <string>
#include <vector>

#include "ceres/iteration_callback.h"
#include "ceres/problem.h"
#include "ceres/solver.h"

namespace ifd {

// A residual block as the monitor evaluates it: its cost function and the
// addresses of its parameter blocks (which hold the current values).
struct ResidualBlockView {
  const ceres::CostFunction* cost = nullptr;
  std::vector<double*> parameters;
};
std::vector<ResidualBlockView> ListResidualBlocks(
    const ceres::Problem& problem);

// Max-norm of all residuals at the current parameter values, evaluated block
// by block (no Jacobians). Returns +inf if a block cannot be evaluated.
double ResidualMaxNorm(const std::vector<ResidualBlockView>& blocks);
double ResidualMaxNorm(const ceres::Problem& problem);

struct IterationRecord {
  int iteration = 0;
  double cost = 0;               // 1/2 |r|^2
  double residual_max_norm = 0;  // |r|_inf (scaled)
  double step_norm = 0;          // |dx| in the tangent space
  double seconds = 0;            // cumulative
  bool step_accepted = true;
};

// Stops the solve once |r|_inf <= tolerance and records the history. Needs
// Solver::Options::update_state_every_iteration = true (SetNewtonOptions sets
// it). Residual blocks are listed once at construction: build the problem
// first.
class ResidualMaxNormMonitor : public ceres::IterationCallback {
 public:
  ResidualMaxNormMonitor(const ceres::Problem& problem, double tolerance,
                         bool print_table);
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override;

  bool converged() const { return converged_; }
  double last_max_norm() const { return last_max_norm_; }
  const std::vector<IterationRecord>& history() const { return history_; }
  // Newton iterations taken (accepted steps up to convergence).
  int iterations() const;

 private:
  const std::vector<ResidualBlockView> blocks_;  // listed once
  const double tolerance_;
  const bool print_table_;
  bool converged_ = false;
  double last_max_norm_ = 0;
  std::vector<IterationRecord> history_;
};

// Trust-region solver options for Newton-like convergence on a square
// system: huge initial trust region (LM becomes Gauss-Newton, i.e. Newton on
// a square system), no stop on cost/gradient/step, the monitor's stop, and
// a floor on the LM/dogleg diagonal below every column norm (see the .cc).
void SetNewtonOptions(int max_iterations, ceres::Solver::Options* options);

// Solves a small square problem (a trim, one direct element) by Newton with
// dense QR until *monitor (built on *problem) sees its tolerance. Returns
// the Ceres summary message.
std::string SolveSmallProblem(int max_iterations, ceres::Problem* problem,
                              ResidualMaxNormMonitor* monitor);

}  // namespace ifd

#endif  // IFD_SRC_SOLVER_UTIL_H_
