// Newton-like Ceres settings and the stop on the max-norm of the scaled
// residual (docs/method.md section 8), shared by the trim, direct and inverse
// drivers.
#ifndef IFD_SOLVERS_SOLVER_UTIL_H_
#define IFD_SOLVERS_SOLVER_UTIL_H_

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ceres/cost_function.h"
#include "ceres/iteration_callback.h"
#include "ceres/manifold.h"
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

// A residual block's cost function and parameter blocks by its id, into
// *view (of a ceres::Problem: LookupIn; of a ResidualList:
// ResidualList::Lookup).
using ResidualLookup =
    std::function<void(ceres::ResidualBlockId, ResidualBlockView*)>;
ResidualLookup LookupIn(const ceres::Problem& problem);

// The residual blocks of a problem built without a ceres::Problem (the
// element-block Newton's path, src/solvers/newton_block.h, which needs nothing
// of one but the cost functions and their blocks: building the Ceres problem
// and looking its blocks up took 2.2 s of an 8 s solve at n = 100001). It
// owns the cost functions; an id is the entry's index + 1, cast to
// ceres::ResidualBlockId (meaningful to this list only).
class ResidualList {
 public:
  ResidualList() = default;
  ResidualList(const ResidualList&) = delete;
  ResidualList& operator=(const ResidualList&) = delete;

  // Adds `cost` (taking ownership) on `parameters`.
  ceres::ResidualBlockId Add(ceres::CostFunction* cost,
                             const std::vector<double*>& parameters);
  const std::vector<ResidualBlockView>& blocks() const { return blocks_; }
  // The entry of an id of this list (CHECKed).
  const ResidualBlockView& Get(ceres::ResidualBlockId id) const;
  ceres::ResidualBlockId IdOf(size_t index) const;
  ResidualLookup Lookup() const;

 private:
  std::vector<ResidualBlockView> blocks_;
  std::vector<std::unique_ptr<ceres::CostFunction>> owned_;
};

// Max-norm of all residuals at the current parameter values, evaluated block
// by block (no Jacobians). Returns +inf if a block cannot be evaluated.
double ResidualMaxNorm(const std::vector<ResidualBlockView>& blocks);
double ResidualMaxNorm(const ceres::Problem& problem);

struct IterationRecord {
  int iteration = 0;
  double cost = 0;               // 1/2 |r|^2
  double residual_max_norm = 0;  // |r|_inf (scaled)
  double step_norm = 0;          // |dx| in the tangent space (unscaled)
  // max_k |dx_k| / s_k over the unknowns, dx = Minus(x_new, x_old) in each
  // block's tangent space, s_k the unknown's reference scale (see
  // BlockScales); 0 for a rejected step or iteration 0, -1 when the monitor
  // has no scales.
  double scaled_step_max_norm = -1;
  // The monitor's estimate e_k of the error of the scaled unknowns after
  // the last accepted step (+inf when unknown, -1 without scales).
  double error_estimate = -1;
  double seconds = 0;  // cumulative
  bool step_accepted = true;
};

// Reference scales of the unknowns of one parameter block, one per
// coordinate of its tangent space (the coordinates of its manifold's Minus;
// the ambient ones without a manifold). Each must be positive and finite.
struct BlockScales {
  const double* block = nullptr;
  std::vector<double> tangent;
};

// A parameter block as the step test needs to know it.
struct ParameterBlockInfo {
  double* values = nullptr;
  const ceres::Manifold* manifold = nullptr;  // nullptr: Euclidean
  int size = 0;                               // ambient
  bool constant = false;
};

// Records the history and stops the solve once it has converged:
//
//   |r|_inf <= tolerance         (scaled residuals), and, when EnableStepTest
//   e_k <= step_tolerance        (estimated error of the scaled unknowns)
//
// The residual test alone does not bound the error of the unknowns: with
// cond(J) growing like n a point can have a residual below the tolerance
// and still be far from the root (at n = 10001 one Newton step lands at
// |r|_inf = 9e-11 with the controls 2.6e-4 rad away). The error is estimated
// from the scaled max-norms s_k of the accepted Newton steps (the classical
// estimate for a contracting Newton iteration, Hairer & Wanner, Solving
// ODEs II, section IV.8):
//
//   theta_k = s_k / s_{k-1},  e_k = theta_k / (1 - theta_k) s_k  (theta_k < 1)
//   e_k = +inf if theta_k >= 1 (not contracting);  e_1 = s_1 (no rate yet)
//
// In the quadratic regime theta_k ~ C s_{k-1} and the true error after step
// k, ~ C s_k^2, is below e_k. The start (iteration 0) has no step, so with
// the step test at least one Newton step is always taken.
//
// Works as a Ceres IterationCallback (needs
// Solver::Options::update_state_every_iteration = true, which
// SetNewtonOptions sets) and, through Record, for any other Newton loop that
// updates the parameter blocks in place. Residual blocks are listed once at
// construction: build the problem first.
class ResidualMaxNormMonitor : public ceres::IterationCallback {
 public:
  ResidualMaxNormMonitor(const ceres::Problem& problem, double tolerance,
                         bool print_table);
  // The same on listed residual blocks (a problem without a ceres::Problem,
  // ResidualList::blocks()), which must outlive the monitor.
  ResidualMaxNormMonitor(const std::vector<ResidualBlockView>* blocks,
                         double tolerance, bool print_table);
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override;

  // The same with |r|_inf already known (a solver that has just evaluated
  // the residuals). The parameter blocks must hold the current iterate.
  ceres::CallbackReturnType Record(const ceres::IterationSummary& summary,
                                   double residual_max_norm);

  // Adds the step test. `scales` must cover every non-constant parameter
  // block of the problem (CHECKed); entries for constant blocks are
  // ignored. Call before the solve: the current values are the reference
  // for the first step. step_tolerance > 0.
  void EnableStepTest(const std::vector<BlockScales>& scales,
                      double step_tolerance);
  // The same with the parameter blocks given (the monitor built on listed
  // residual blocks): every non-constant one of `blocks` must be scaled.
  void EnableStepTest(const std::vector<BlockScales>& scales,
                      const std::vector<ParameterBlockInfo>& blocks,
                      double step_tolerance);

  bool converged() const { return converged_; }
  double tolerance() const { return tolerance_; }
  // Why the solve stopped short, for messages: "the starting point cannot
  // be evaluated (...)" when no residual could be computed there (Ceres then
  // stops before its first iteration), else "scaled residual max-norm X >
  // tolerance Y after N iterations".
  std::string DescribeStop() const;
  // At the last iteration; at construction (the start) before any, +inf
  // if the start cannot be evaluated.
  double last_max_norm() const;
  // Estimated error of the scaled unknowns, e_k above (-1 without the step
  // test, +inf before the first step).
  double error_estimate() const { return error_estimate_; }
  const std::vector<IterationRecord>& history() const { return history_; }
  // Newton iterations taken (accepted steps up to convergence).
  int iterations() const;

 private:
  struct ScaledBlock {
    double* values;
    const ceres::Manifold* manifold;  // nullptr: Euclidean
    int size;
    int tangent_size;
    size_t inverse_scale;  // offset of its tangent_size entries
    size_t previous;       // offset of its size values at the last record
  };
  // Scaled max-norm of x - previous, and previous := x.
  double TakeScaledStep();

  // The residual blocks: the problem's, listed at the first callback that
  // needs them, or listed ones given at construction.
  const std::vector<ResidualBlockView>& Blocks() const;

  const ceres::Problem* problem_ = nullptr;
  const std::vector<ResidualBlockView>* listed_ = nullptr;
  mutable std::vector<ResidualBlockView> blocks_;
  const double tolerance_;
  const bool print_table_;
  double step_tolerance_ = 0;  // 0: no step test
  std::vector<ScaledBlock> scaled_blocks_;
  std::vector<double> inverse_scales_, previous_;  // ScaledBlock's storage
  bool converged_ = false;
  mutable double last_max_norm_;
  mutable bool start_evaluated_ = false;  // last_max_norm_ at the start
  double last_scaled_step_ = -1;          // s_k of the last accepted step
  double error_estimate_ = -1;
  std::vector<IterationRecord> history_;
};

// Runs f(begin, end, thread) over [0, count) split into num_threads chunks
// (the calling thread takes the first), for the square Newton's evaluations.
template <typename F>
void ParallelChunks(int count, int num_threads, const F& f) {
  num_threads = std::max(1, std::min(num_threads, count));
  if (num_threads == 1) {
    f(0, count, 0);
    return;
  }
  std::vector<std::thread> threads;
  for (int t = 1; t < num_threads; ++t) {
    threads.emplace_back(f, count * t / num_threads,
                         count * (t + 1) / num_threads, t);
  }
  f(0, count / num_threads, 0);
  for (std::thread& thread : threads) thread.join();
}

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

#endif  // IFD_SOLVERS_SOLVER_UTIL_H_
