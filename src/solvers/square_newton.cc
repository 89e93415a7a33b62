// The Newton loop of the square solvers (SolveSquareNewton,
// src/solvers/newton_lu.h): full Newton steps, halved until the residual
// norm decreases enough, on any SquareNewtonSystem.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ceres/iteration_callback.h"
#include "ceres/solver.h"
#include "ifd/core/stopwatch.h"
#include "ifd/solvers/newton_lu.h"

namespace ifd {
namespace {

double Norm2(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return std::sqrt(s);
}

// Infinite where an entry is not finite.
double MaxNorm(const std::vector<double>& r) {
  double m = 0.0;
  for (double v : r) {
    if (!std::isfinite(v)) return std::numeric_limits<double>::infinity();
    m = std::max(m, std::abs(v));
  }
  return m;
}

// The loop's state: the system, the summary it fills and the residuals of
// the current iterate and of a trial step.
class NewtonLoop {
 public:
  NewtonLoop(const NewtonLuOptions& options, SquareNewtonSystem* system,
             ResidualMaxNormMonitor* monitor, TimePoint start,
             ceres::Solver::Summary* summary)
      : options_(options),
        system_(system),
        monitor_(monitor),
        start_(start),
        summary_(summary),
        n_(system->size()),
        r_(n_),
        r_trial_(n_),
        dx_(n_) {}

  void Run();

 private:
  // The summary's fields before the first evaluation.
  void StartSummary();
  // Evaluates into out (with the Jacobian if `jacobian`), timed and counted.
  bool TimedEvaluate(bool jacobian, double* out);
  // The Newton step dx = -J^{-1} r at the current iterate; false with the
  // message.
  bool NewtonStep();
  // Full step, halved until the residual norm decreases enough: true with
  // *alpha, *trial_norm and *trial_max of the accepted step; false (the
  // values restored) with the message.
  bool Backtrack(double* alpha, double* trial_norm, double* trial_max);
  // Records iterate k in the monitor (its convergence in the summary).
  void Record(int k, double alpha, double max_norm);

  const NewtonLuOptions& options_;
  SquareNewtonSystem* system_;
  ResidualMaxNormMonitor* monitor_;
  const TimePoint start_;
  ceres::Solver::Summary* summary_;
  const int n_;
  std::vector<double> r_, r_trial_, dx_;
  double norm_ = 0;  // |r|_2 of the current iterate
};

void NewtonLoop::StartSummary() {
  *summary_ = ceres::Solver::Summary();  // its times default to -1
  summary_->termination_type = ceres::FAILURE;
  summary_->preprocessor_time_in_seconds = SecondsSince(start_);
  summary_->residual_evaluation_time_in_seconds = 0;
  summary_->jacobian_evaluation_time_in_seconds = 0;
  summary_->linear_solver_time_in_seconds = 0;
  summary_->num_residual_evaluations = 0;
  summary_->num_jacobian_evaluations = 0;
  summary_->num_linear_solves = 0;
  summary_->num_residuals_reduced = n_;
  summary_->num_effective_parameters_reduced = n_;
}

bool NewtonLoop::TimedEvaluate(bool jacobian, double* out) {
  const auto t0 = Now();
  const bool ok = system_->Evaluate(jacobian, out);
  if (jacobian) {
    summary_->jacobian_evaluation_time_in_seconds += SecondsSince(t0);
    ++summary_->num_jacobian_evaluations;
  } else {
    summary_->residual_evaluation_time_in_seconds += SecondsSince(t0);
    ++summary_->num_residual_evaluations;
  }
  return ok;
}

bool NewtonLoop::NewtonStep() {
  if (!TimedEvaluate(true, r_.data())) {
    summary_->message = system_->name() + ": the Jacobian cannot be evaluated";
    return false;
  }
  const auto t0 = Now();
  for (int i = 0; i < n_; ++i) dx_[i] = -r_[i];
  std::string error;
  const bool solved = system_->Solve(dx_.data(), &error);
  summary_->linear_solver_time_in_seconds += SecondsSince(t0);
  ++summary_->num_linear_solves;
  if (!solved) {
    summary_->message = system_->name() + ": " + error;
    return false;
  }
  return true;
}

bool NewtonLoop::Backtrack(double* alpha, double* trial_norm,
                           double* trial_max) {
  system_->Save();
  *alpha = 1.0;
  for (int b = 0; b <= options_.max_backtracks; ++b, *alpha *= 0.5) {
    if (system_->Update(dx_.data(), *alpha) &&
        TimedEvaluate(false, r_trial_.data())) {
      *trial_norm = Norm2(r_trial_);
      *trial_max = MaxNorm(r_trial_);
      if (std::isfinite(*trial_norm) &&
          (*trial_norm <=
               (1.0 - options_.sufficient_decrease * *alpha) * norm_ ||
           *trial_max <= monitor_->tolerance())) {
        return true;
      }
    }
  }
  system_->Restore();
  summary_->message = system_->name() +
                      ": no decrease of the residual norm along "
                      "the Newton direction after " +
                      std::to_string(options_.max_backtracks) + " halvings";
  return false;
}

void NewtonLoop::Record(int k, double alpha, double max_norm) {
  ceres::IterationSummary iteration;
  iteration.iteration = k;
  iteration.cost = 0.5 * norm_ * norm_;
  if (k > 0) {
    double step = 0.0;
    for (double v : dx_) step += v * v;
    iteration.step_norm = alpha * std::sqrt(step);
    iteration.step_size = alpha;
  }
  iteration.step_is_successful = true;
  iteration.cumulative_time_in_seconds = SecondsSince(start_);
  if (monitor_->Record(iteration, max_norm) ==
      ceres::SOLVER_TERMINATE_SUCCESSFULLY) {
    summary_->termination_type = ceres::CONVERGENCE;
  }
}

void NewtonLoop::Run() {
  StartSummary();
  if (!TimedEvaluate(false, r_.data())) {
    summary_->message =
        system_->name() + ": the residuals cannot be evaluated at the start";
    summary_->total_time_in_seconds = SecondsSince(start_);
    return;
  }
  norm_ = Norm2(r_);
  Record(0, 0.0, MaxNorm(r_));
  for (int k = 1; k <= options_.max_iterations &&
                  summary_->termination_type != ceres::CONVERGENCE;
       ++k) {
    double alpha = 0, trial_norm = 0, trial_max = 0;
    if (!NewtonStep() || !Backtrack(&alpha, &trial_norm, &trial_max)) break;
    r_.swap(r_trial_);
    norm_ = trial_norm;
    Record(k, alpha, trial_max);
  }
  if (summary_->termination_type == ceres::CONVERGENCE) {
    summary_->message = system_->name() + ": converged";
  } else if (summary_->message.empty()) {
    summary_->termination_type = ceres::NO_CONVERGENCE;
    summary_->message =
        system_->name() + ": maximum number of iterations reached";
  }
  summary_->total_time_in_seconds = SecondsSince(start_);
}

}  // namespace

void SolveSquareNewton(const NewtonLuOptions& options,
                       SquareNewtonSystem* system,
                       ResidualMaxNormMonitor* monitor, TimePoint start,
                       ceres::Solver::Summary* summary) {
  NewtonLoop(options, system, monitor, start, summary).Run();
}

}  // namespace ifd
