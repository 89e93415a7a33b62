#include "ifd/solvers/solver_util.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <utility>

#include "ceres/cost_function.h"
#include "ceres/types.h"
#include "glog/logging.h"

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

ResidualLookup LookupIn(const ceres::Problem& problem) {
  return [&problem](ceres::ResidualBlockId id, ResidualBlockView* view) {
    view->cost = problem.GetCostFunctionForResidualBlock(id);
    problem.GetParameterBlocksForResidualBlock(id, &view->parameters);
  };
}

ceres::ResidualBlockId ResidualList::Add(
    ceres::CostFunction* cost, const std::vector<double*>& parameters) {
  CHECK(cost != nullptr);
  CHECK_EQ(cost->parameter_block_sizes().size(), parameters.size());
  owned_.emplace_back(cost);
  blocks_.push_back({cost, parameters});
  return IdOf(blocks_.size() - 1);
}

ceres::ResidualBlockId ResidualList::IdOf(size_t index) const {
  CHECK_LT(index, blocks_.size());
  return reinterpret_cast<ceres::ResidualBlockId>(
      static_cast<std::uintptr_t>(index + 1));
}

const ResidualBlockView& ResidualList::Get(ceres::ResidualBlockId id) const {
  const std::uintptr_t index = reinterpret_cast<std::uintptr_t>(id);
  CHECK(index >= 1 && index <= blocks_.size())
      << "not an id of this residual list";
  return blocks_[index - 1];
}

ResidualLookup ResidualList::Lookup() const {
  return [this](ceres::ResidualBlockId id, ResidualBlockView* view) {
    *view = Get(id);
  };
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
    : problem_(&problem),
      tolerance_(tolerance),
      print_table_(print_table),
      last_max_norm_(std::numeric_limits<double>::infinity()) {}

ResidualMaxNormMonitor::ResidualMaxNormMonitor(
    const std::vector<ResidualBlockView>* blocks, double tolerance,
    bool print_table)
    : listed_(blocks),
      tolerance_(tolerance),
      print_table_(print_table),
      last_max_norm_(std::numeric_limits<double>::infinity()) {
  CHECK(blocks != nullptr);
}

const std::vector<ResidualBlockView>& ResidualMaxNormMonitor::Blocks() const {
  if (listed_ != nullptr) return *listed_;
  if (blocks_.empty()) blocks_ = ListResidualBlocks(*problem_);
  return blocks_;
}

double ResidualMaxNormMonitor::last_max_norm() const {
  // Before any record, the start's (the parameters have not moved): listed
  // and evaluated only when asked, since a solver that records its own
  // max-norms (SolveSquareNewton) never needs the list (its memory and one
  // evaluation of every residual, measured at 0.2 s and 60 MB for
  // n = 100001).
  if (!start_evaluated_ && history_.empty()) {
    last_max_norm_ = listed_ != nullptr
                         ? ResidualMaxNorm(*listed_)
                         : ResidualMaxNorm(ListResidualBlocks(*problem_));
    start_evaluated_ = true;
  }
  return last_max_norm_;
}

std::string ResidualMaxNormMonitor::DescribeStop() const {
  char buffer[160];
  if (history_.empty() && !std::isfinite(last_max_norm())) {
    return "the starting point cannot be evaluated (a residual is not finite "
           "there, or the force law cannot be evaluated, e.g. at zero "
           "airspeed)";
  }
  std::snprintf(buffer, sizeof(buffer),
                "scaled residual max-norm %g > tolerance %g after %d "
                "iterations",
                last_max_norm_, tolerance_, iterations());
  return buffer;
}

void ResidualMaxNormMonitor::EnableStepTest(
    const std::vector<BlockScales>& scales, double step_tolerance) {
  CHECK(problem_ != nullptr)
      << "a monitor on listed blocks needs their parameter blocks";
  std::vector<double*> parameter_blocks;
  problem_->GetParameterBlocks(&parameter_blocks);
  std::vector<ParameterBlockInfo> blocks(parameter_blocks.size());
  for (size_t k = 0; k < blocks.size(); ++k) {
    ParameterBlockInfo& b = blocks[k];
    b.values = parameter_blocks[k];
    b.constant = problem_->IsParameterBlockConstant(b.values);
    if (b.constant) continue;
    b.manifold = problem_->GetManifold(b.values);
    b.size = b.manifold != nullptr ? b.manifold->AmbientSize()
                                   : problem_->ParameterBlockSize(b.values);
  }
  EnableStepTest(scales, blocks, step_tolerance);
}

void ResidualMaxNormMonitor::EnableStepTest(
    const std::vector<BlockScales>& scales,
    const std::vector<ParameterBlockInfo>& blocks, double step_tolerance) {
  CHECK_GT(step_tolerance, 0.0);
  step_tolerance_ = step_tolerance;
  scaled_blocks_.clear();
  inverse_scales_.clear();
  previous_.clear();
  // Each block's scales: in one pass where they come in the blocks' order
  // (PeriodicStepScales and the problems built from a trajectory), else by
  // address, sorted (no hashing, no lookup in a problem per scale).
  std::vector<const BlockScales*> scale_of(blocks.size(), nullptr);
  size_t in_order = 0;
  for (size_t k = 0; k < blocks.size() && in_order < scales.size(); ++k) {
    if (scales[in_order].block != blocks[k].values) break;
    scale_of[k] = &scales[in_order++];
  }
  if (in_order != scales.size()) {
    std::vector<std::pair<const double*, const BlockScales*>> by_block;
    by_block.reserve(scales.size());
    for (const BlockScales& s : scales) by_block.emplace_back(s.block, &s);
    std::sort(by_block.begin(), by_block.end());
    for (size_t k = 1; k < by_block.size(); ++k) {
      CHECK(by_block[k].first != by_block[k - 1].first) << "block scaled twice";
    }
    size_t matched = 0;
    for (size_t k = 0; k < blocks.size(); ++k) {
      const auto it =
          std::lower_bound(by_block.begin(), by_block.end(),
                           std::pair<const double*, const BlockScales*>(
                               blocks[k].values, nullptr));
      const bool scaled = it != by_block.end() && it->first == blocks[k].values;
      scale_of[k] = scaled ? it->second : nullptr;
      matched += scaled ? 1 : 0;
    }
    CHECK_EQ(matched, scales.size())
        << "step scales for a block that is not in the problem";
  }
  size_t ambient = 0;
  for (const ParameterBlockInfo& b : blocks) ambient += b.size;
  scaled_blocks_.reserve(blocks.size());
  previous_.reserve(ambient);
  // The inverse scales stored once per distinct vector (a trajectory's
  // blocks share a few: one per kind of unknown).
  std::vector<std::pair<size_t, size_t>> distinct;  // offset, size
  for (size_t k = 0; k < blocks.size(); ++k) {
    const ParameterBlockInfo& info = blocks[k];
    if (info.constant) continue;
    CHECK(scale_of[k] != nullptr) << "no step scales for a variable block";
    const std::vector<double>& tangent = scale_of[k]->tangent;
    ScaledBlock block;
    block.values = info.values;
    block.manifold = info.manifold;
    block.size = info.size;
    block.tangent_size =
        block.manifold != nullptr ? block.manifold->TangentSize() : block.size;
    CHECK_EQ(static_cast<int>(tangent.size()), block.tangent_size);
    for (double s : tangent) {
      CHECK(s > 0.0 && std::isfinite(s)) << "scale " << s;
    }
    auto same = [&](const std::pair<size_t, size_t>& d) {
      if (d.second != tangent.size()) return false;
      for (size_t c = 0; c < d.second; ++c) {
        if (inverse_scales_[d.first + c] != 1.0 / tangent[c]) return false;
      }
      return true;
    };
    const auto found = std::find_if(distinct.rbegin(), distinct.rend(), same);
    if (found != distinct.rend()) {
      block.inverse_scale = found->first;
    } else {
      block.inverse_scale = inverse_scales_.size();
      for (double s : tangent) inverse_scales_.push_back(1.0 / s);
      distinct.emplace_back(block.inverse_scale, tangent.size());
      if (distinct.size() > 8) distinct.erase(distinct.begin());
    }
    block.previous = previous_.size();
    previous_.insert(previous_.end(), info.values, info.values + block.size);
    scaled_blocks_.push_back(block);
  }
  last_scaled_step_ = std::numeric_limits<double>::infinity();
  error_estimate_ = std::numeric_limits<double>::infinity();
}

double ResidualMaxNormMonitor::TakeScaledStep() {
  double max_norm = 0.0;
  std::vector<double> delta;
  for (const ScaledBlock& block : scaled_blocks_) {
    double* previous = previous_.data() + block.previous;
    const double* inverse_scale = inverse_scales_.data() + block.inverse_scale;
    delta.resize(block.tangent_size);
    if (block.manifold != nullptr) {
      if (!block.manifold->Minus(block.values, previous, delta.data())) {
        max_norm = std::numeric_limits<double>::infinity();
      }
    } else {
      for (int k = 0; k < block.size; ++k) {
        delta[k] = block.values[k] - previous[k];
      }
    }
    for (int k = 0; k < block.tangent_size; ++k) {
      const double scaled = std::abs(delta[k]) * inverse_scale[k];
      max_norm = std::isfinite(scaled)
                     ? std::max(max_norm, scaled)
                     : std::numeric_limits<double>::infinity();
    }
    std::copy(block.values, block.values + block.size, previous);
  }
  return max_norm;
}

ceres::CallbackReturnType ResidualMaxNormMonitor::operator()(
    const ceres::IterationSummary& summary) {
  return Record(summary, ResidualMaxNorm(Blocks()));
}

ceres::CallbackReturnType ResidualMaxNormMonitor::Record(
    const ceres::IterationSummary& summary, double residual_max_norm) {
  IterationRecord record;
  record.iteration = summary.iteration;
  record.cost = summary.cost;
  record.step_norm = summary.step_norm;
  record.seconds = summary.cumulative_time_in_seconds;
  record.step_accepted = summary.step_is_successful;
  record.residual_max_norm = residual_max_norm;
  last_max_norm_ = record.residual_max_norm;
  if (step_tolerance_ > 0.0) {
    // A rejected step leaves the parameters unchanged (the difference is 0)
    // and the last accepted step stands.
    const double step = TakeScaledStep();
    record.scaled_step_max_norm = summary.iteration > 0 ? step : 0.0;
    if (summary.iteration > 0 && summary.step_is_successful) {
      const double previous = last_scaled_step_;
      last_scaled_step_ = step;
      if (!std::isfinite(previous)) {
        error_estimate_ = step;  // the first step: no rate yet
      } else {
        const double theta = step / previous;
        error_estimate_ = theta < 1.0 ? theta / (1.0 - theta) * step
                                      : std::numeric_limits<double>::infinity();
      }
    }
    record.error_estimate = error_estimate_;
  }
  history_.push_back(record);
  if (print_table_) {
    if (summary.iteration == 0) {
      std::printf("%4s  %12s  %12s  %12s  %9s  %9s  %9s\n", "iter", "cost",
                  "|r|_inf", "|step|", "|step|_s", "error_s", "time [s]");
    }
    std::printf("%4d  %12.4e  %12.4e  %12.4e  %9.2e  %9.2e  %9.4f%s\n",
                record.iteration, record.cost, record.residual_max_norm,
                record.step_norm, record.scaled_step_max_norm,
                record.error_estimate, record.seconds,
                record.step_accepted ? "" : "  (rejected)");
    std::fflush(stdout);
  }
  const bool residual_small = record.residual_max_norm <= tolerance_;
  const bool step_small =
      step_tolerance_ <= 0.0 || error_estimate_ <= step_tolerance_;
  if (residual_small && step_small) {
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
  // Once the residual is at the floor of what the linear solver resolves,
  // a Newton step cannot decrease the cost measurably and a monotone trust
  // region rejects it, although the step test of the stop needs it (at
  // n = 10001 ten steps in a row were rejected). A non-monotone acceptance
  // measures the decrease from the cost of a few iterations back instead.
  options->use_nonmonotonic_steps = true;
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
