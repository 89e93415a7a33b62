#include "src/constrained_gauss_newton.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "Eigen/Sparse"
#include "Eigen/SparseLU"
#include "ceres/crs_matrix.h"
#include "ceres/manifold.h"
#include "glog/logging.h"

namespace ifd {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The merit's smallest penalty on |F|_1: from the trims the multipliers and
// the model's cost change are near zero while the step's second-order cost
// is not, so a merit weighted by them alone rejects the Newton step.
constexpr double kMinPenalty = 1e3;

// The residuals and Jacobian of `blocks` with respect to `parameters`
// (tangent columns), the columns multiplied by `column_scale`.
bool EvaluateBlocks(ceres::Problem* problem,
                    const std::vector<ceres::ResidualBlockId>& blocks,
                    const std::vector<double*>& parameters,
                    const Eigen::VectorXd& column_scale, Eigen::VectorXd* r,
                    SparseMatrix* jacobian) {
  ceres::Problem::EvaluateOptions options;
  options.residual_blocks = blocks;
  options.parameter_blocks = parameters;
  options.apply_loss_function = false;
  double cost = 0;
  std::vector<double> residuals;
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(options, &cost, &residuals, nullptr,
                         jacobian != nullptr ? &crs : nullptr)) {
    return false;
  }
  *r = Eigen::Map<Eigen::VectorXd>(residuals.data(), residuals.size());
  if (!r->allFinite()) return false;
  if (jacobian != nullptr) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(crs.values.size());
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k) {
        const int col = crs.cols[k];
        const double scale = column_scale.size() ? column_scale[col] : 1.0;
        triplets.emplace_back(row, col, crs.values[k] * scale);
      }
    }
    jacobian->resize(crs.num_rows, crs.num_cols);
    jacobian->setFromTriplets(triplets.begin(), triplets.end());
  }
  return true;
}

double MaxNorm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

// x = Plus(x0, s dz), block by block, from the saved values x0.
void StepFrom(const std::vector<std::vector<double>>& saved,
              const std::vector<double*>& parameters, const Eigen::VectorXd& s,
              const Eigen::VectorXd& dz, ceres::Problem* problem) {
  int offset = 0;
  std::vector<double> moved;
  for (size_t b = 0; b < parameters.size(); ++b) {
    double* block = parameters[b];
    const int size = static_cast<int>(saved[b].size());
    const int tangent = problem->ParameterBlockTangentSize(block);
    const Eigen::VectorXd delta = (dz.segment(offset, tangent).array() *
                                   s.segment(offset, tangent).array())
                                      .matrix();
    const ceres::Manifold* manifold = problem->GetManifold(block);
    moved.assign(size, 0.0);
    if (manifold != nullptr) {
      CHECK(manifold->Plus(saved[b].data(), delta.data(), moved.data()));
    } else {
      for (int k = 0; k < size; ++k) moved[k] = saved[b][k] + delta[k];
    }
    std::copy(moved.begin(), moved.end(), block);
    offset += tangent;
  }
}

}  // namespace

void SolveConstrainedGaussNewton(
    const ConstrainedGaussNewtonOptions& options,
    const std::vector<ceres::ResidualBlockId>& hard,
    const std::vector<ceres::ResidualBlockId>& soft,
    const std::vector<BlockScales>& scales, ceres::Problem* problem,
    ConstrainedGaussNewtonResult* result) {
  *result = ConstrainedGaussNewtonResult();
  // The unknowns: the non-constant blocks, their tangent columns scaled.
  std::map<const double*, const BlockScales*> by_block;
  for (const BlockScales& s : scales) by_block[s.block] = &s;
  std::vector<double*> all, parameters;
  problem->GetParameterBlocks(&all);
  std::vector<double> column_scale;
  for (double* block : all) {
    if (problem->IsParameterBlockConstant(block)) continue;
    const auto it = by_block.find(block);
    CHECK(it != by_block.end()) << "no scales for a variable block";
    CHECK_EQ(static_cast<int>(it->second->tangent.size()),
             problem->ParameterBlockTangentSize(block));
    parameters.push_back(block);
    column_scale.insert(column_scale.end(), it->second->tangent.begin(),
                        it->second->tangent.end());
  }
  const Eigen::VectorXd s =
      Eigen::Map<Eigen::VectorXd>(column_scale.data(), column_scale.size());
  const int n = static_cast<int>(s.size());
  if (options.print_iterations) {
    std::printf("%4s  %12s  %12s  %12s   (constrained Gauss-Newton)\n", "iter",
                "cost", "|F|_inf", "|step|_s");
  }
  double rho = 0;
  for (int iteration = 0;; ++iteration) {
    Eigen::VectorXd f, rs;
    SparseMatrix jf, js;
    if (!EvaluateBlocks(problem, hard, parameters, s, &f, &jf) ||
        !EvaluateBlocks(problem, soft, parameters, s, &rs, &js)) {
      result->message = "a residual cannot be evaluated at the iterate";
      return;
    }
    result->cost = 0.5 * rs.squaredNorm();
    result->hard_max_norm = MaxNorm(f);
    if (options.print_iterations) {
      std::printf("%4d  %12.4e  %12.4e  %12.4e\n", iteration, result->cost,
                  result->hard_max_norm, result->last_step);
    }
    if (iteration > 0 && result->hard_max_norm <= options.hard_tolerance &&
        result->last_step <= options.step_tolerance) {
      result->converged = true;
      result->message = "converged";
      return;
    }
    if (iteration == options.max_iterations) {
      result->message =
          "the constrained Gauss-Newton iteration did not "
          "converge in " +
          std::to_string(options.max_iterations) + " iterations";
      return;
    }
    // The KKT matrix [H J_F^T; J_F 0].
    const int m = static_cast<int>(f.size());
    const SparseMatrix h = (js.transpose() * js).pruned();
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(h.nonZeros() + 2 * jf.nonZeros());
    for (int k = 0; k < h.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(h, k); it; ++it) {
        t.emplace_back(it.row(), it.col(), it.value());
      }
    }
    for (int k = 0; k < jf.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(jf, k); it; ++it) {
        t.emplace_back(n + it.row(), it.col(), it.value());
        t.emplace_back(it.col(), n + it.row(), it.value());
      }
    }
    SparseMatrix kkt(n + m, n + m);
    kkt.setFromTriplets(t.begin(), t.end());
    kkt.makeCompressed();
    Eigen::VectorXd rhs(n + m);
    rhs.head(n) = -(js.transpose() * rs);
    rhs.tail(m) = -f;
    Eigen::SparseLU<SparseMatrix> lu;
    lu.compute(kkt);
    if (lu.info() != Eigen::Success) {
      result->message = "the KKT matrix is singular (" + lu.lastErrorMessage() +
                        "): too few outputs for the controls (regularize)";
      return;
    }
    const Eigen::VectorXd solution = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !solution.allFinite()) {
      result->message = "the KKT system cannot be solved";
      return;
    }
    const Eigen::VectorXd dz = solution.head(n);
    result->multipliers.assign(solution.data() + n, solution.data() + n + m);
    // Globalization: backtracking on the exact-penalty merit function
    // phi = 1/2 |r_s|^2 + rho |F|_1, rho above the multipliers' max-norm
    // (then dz is a descent direction of phi); the full step is taken
    // whenever it decreases phi.
    // Also above the quadratic model's ratio (Nocedal & Wright, Numerical
    // Optimization, eq. 18.36 with sigma = 1/2), so that the full step of a
    // nearly linear problem is accepted.
    const Eigen::VectorXd jdz = js * dz;
    const double model_change = rs.dot(jdz) + 0.5 * jdz.squaredNorm();
    const double f1 = f.lpNorm<1>();
    rho = std::max({rho, 2.0 * MaxNorm(solution.tail(m)), kMinPenalty});
    if (f1 > 0.0) rho = std::max(rho, 1.01 * model_change / (0.5 * f1));
    const double phi0 = result->cost + rho * f1;
    std::vector<std::vector<double>> saved;
    for (double* block : parameters) {
      saved.emplace_back(block, block + problem->ParameterBlockSize(block));
    }
    double step = 1.0;
    for (int halving = 0;; ++halving) {
      StepFrom(saved, parameters, s, step * dz, problem);
      Eigen::VectorXd f_new, rs_new;
      const bool ok =
          EvaluateBlocks(problem, hard, parameters, s, &f_new, nullptr) &&
          EvaluateBlocks(problem, soft, parameters, s, &rs_new, nullptr);
      const double phi =
          ok ? 0.5 * rs_new.squaredNorm() + rho * f_new.lpNorm<1>()
             : std::numeric_limits<double>::infinity();
      if (phi < phi0 || halving == 30) break;
      step *= 0.5;
    }
    result->last_step = step * MaxNorm(dz);
    result->iterations = iteration + 1;
  }
}

std::vector<double> LagrangianGradient(
    ceres::Problem* problem, const std::vector<ceres::ResidualBlockId>& hard,
    const std::vector<ceres::ResidualBlockId>& soft,
    const std::vector<double>& multipliers,
    const std::vector<double*>& blocks) {
  Eigen::VectorXd f, rs;
  SparseMatrix jf, js;
  const Eigen::VectorXd none;
  CHECK(EvaluateBlocks(problem, hard, blocks, none, &f, &jf));
  CHECK(EvaluateBlocks(problem, soft, blocks, none, &rs, &js));
  Eigen::VectorXd g = js.transpose() * rs;
  if (static_cast<int>(multipliers.size()) == jf.rows()) {
    g += jf.transpose() * Eigen::Map<const Eigen::VectorXd>(multipliers.data(),
                                                            multipliers.size());
  }
  return std::vector<double>(g.data(), g.data() + g.size());
}

}  // namespace ifd
