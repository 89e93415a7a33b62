#include "src/solver_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ceres/cost_function.h"
#include "ceres/types.h"

namespace ifd {

std::vector<ResidualBlockView> ListResidualBlocks(
    const ceres::Problem& problem) {
  std::vector<ceres::ResidualBlockId> ids;
  problem.GetResidualBlocks(&ids);
  std::vector<ResidualBlockView> blocks(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    blocks[k].cost = problem.GetCostFunctionForResidualBlock(ids[k]);
    problem.GetParameterBlocksForResidualBlock(ids[k], &blocks[k].parameters);
  }
  return blocks;
}

double ResidualMaxNorm(const std::vector<ResidualBlockView>& blocks) {
  double max_norm = 0.0;
  std::vector<double> r;
  for (const ResidualBlockView& block : blocks) {
    r.resize(block.cost->num_residuals());
    if (!block.cost->Evaluate(block.parameters.data(), r.data(), nullptr)) {
      return std::numeric_limits<double>::infinity();
    }
    for (double value : r) {
      if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
      max_norm = std::max(max_norm, std::abs(value));
    }
  }
  return max_norm;
}

double ResidualMaxNorm(const ceres::Problem& problem) {
  return ResidualMaxNorm(ListResidualBlocks(problem));
}

ResidualMaxNormMonitor::ResidualMaxNormMonitor(const ceres::Problem& problem,
                                               double tolerance,
                                               bool print_table)
    : blocks_(ListResidualBlocks(problem)),
      tolerance_(tolerance),
      print_table_(print_table) {}

ceres::CallbackReturnType ResidualMaxNormMonitor::operator()(
    const ceres::IterationSummary& summary) {
  IterationRecord record;
  record.iteration = summary.iteration;
  record.cost = summary.cost;
  record.step_norm = summary.step_norm;
  record.seconds = summary.cumulative_time_in_seconds;
  record.step_accepted = summary.step_is_successful;
  record.residual_max_norm = ResidualMaxNorm(blocks_);
  last_max_norm_ = record.residual_max_norm;
  history_.push_back(record);
  if (print_table_) {
    if (summary.iteration == 0) {
      std::printf("%4s  %12s  %12s  %12s  %9s\n", "iter", "cost", "|r|_inf",
                  "|step|", "time [s]");
    }
    std::printf("%4d  %12.4e  %12.4e  %12.4e  %9.4f%s\n", record.iteration,
                record.cost, record.residual_max_norm, record.step_norm,
                record.seconds, record.step_accepted ? "" : "  (rejected)");
    std::fflush(stdout);
  }
  if (record.residual_max_norm <= tolerance_) {
    converged_ = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  return ceres::SOLVER_CONTINUE;
}

int ResidualMaxNormMonitor::iterations() const {
  int accepted = 0;
  for (const IterationRecord& r : history_) {
    if (r.iteration > 0 && r.step_accepted) ++accepted;
  }
  return accepted;
}

void SetNewtonOptions(int max_iterations, ceres::Solver::Options* options) {
  options->max_num_iterations = max_iterations;
  options->initial_trust_region_radius = 1e16;
  options->max_trust_region_radius = 1e32;
  options->function_tolerance = 0.0;
  options->gradient_tolerance = 0.0;
  options->parameter_tolerance = 0.0;
  options->update_state_every_iteration = true;
  // The unknowns are in SI units (momenta of order 1e6 kg m/s) and the
  // residuals are scaled to order 1, so some Jacobian columns have squared
  // norms of order 1e-12; Ceres' Jacobi scaling 1/(1 + |column|) leaves such
  // columns as they are. With the default floor min_lm_diagonal = 1e-6 on
  // diag(J^T J), dogleg's Gauss-Newton step is then damped by about 1% along
  // exactly those directions (the slow spurious mode of the periodic
  // problem) and converges sublinearly. A floor far below every column norm
  // restores the Newton step; it changes nothing for LM with a 1e16 radius.
  options->min_lm_diagonal = 1e-20;
  options->minimizer_progress_to_stdout = false;
  options->logging_type = ceres::SILENT;
}

std::string SolveSmallProblem(int max_iterations, ceres::Problem* problem,
                              ResidualMaxNormMonitor* monitor) {
  ceres::Solver::Options options;
  SetNewtonOptions(max_iterations, &options);
  options.linear_solver_type = ceres::DENSE_QR;
  options.callbacks.push_back(monitor);
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  return summary.message;
}

}  // namespace ifd
