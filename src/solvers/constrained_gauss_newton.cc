#include "ifd/solvers/constrained_gauss_newton.h"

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

// Newton's Hessian of the Lagrangian is used once |F|_inf is below this.
constexpr double kNewtonBelow = 1e-6;
// Newton steps tried per iteration (each with a larger shift) before
// Gauss-Newton's, and the smallest nonzero shift.
constexpr int kNewtonAttempts = 4;
constexpr double kMinShift = 1e-4;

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

// The values saved back into the blocks.
void Restore(const std::vector<std::vector<double>>& saved,
             const std::vector<double*>& parameters) {
  for (size_t b = 0; b < parameters.size(); ++b) {
    std::copy(saved[b].begin(), saved[b].end(), parameters[b]);
  }
}

// The gradient of the Lagrangian in scaled tangent coordinates (no scaling
// where s is empty), J_s^T r_s + J_F^T mu (without the second term when mu
// does not match the rows of F), at the current values; false where a
// residual cannot be evaluated.
bool LagrangianGradientAt(ceres::Problem* problem,
                          const std::vector<ceres::ResidualBlockId>& hard,
                          const std::vector<ceres::ResidualBlockId>& soft,
                          const std::vector<double*>& parameters,
                          const Eigen::VectorXd& s, const Eigen::VectorXd& mu,
                          Eigen::VectorXd* g) {
  Eigen::VectorXd f, rs;
  SparseMatrix jf, js;
  if (!EvaluateBlocks(problem, hard, parameters, s, &f, &jf) ||
      !EvaluateBlocks(problem, soft, parameters, s, &rs, &js)) {
    return false;
  }
  *g = js.transpose() * rs;
  if (mu.size() == jf.rows()) *g += jf.transpose() * mu;
  return g->allFinite();
}

// The Hessian of the Lagrangian 1/2 |r_s|^2 + mu^T F in scaled tangent
// coordinates at the saved point, by forward differences of its gradient
// (step h) over groups of columns that share no row of the pattern of
// J^T J (J = [J_s; J_F], a greedy distance-2 colouring: each group's
// difference gives each of its columns' entries without overlap),
// symmetrized. At a perturbed point the tangent spaces of the quaternions
// are that point's; the difference this makes is proportional to the
// gradient, which vanishes at the solution. Restores the saved values.
bool LagrangianHessian(ceres::Problem* problem,
                       const std::vector<ceres::ResidualBlockId>& hard,
                       const std::vector<ceres::ResidualBlockId>& soft,
                       const std::vector<double*>& parameters,
                       const std::vector<std::vector<double>>& saved,
                       const Eigen::VectorXd& s, const SparseMatrix& js,
                       const SparseMatrix& jf, const Eigen::VectorXd& mu,
                       const Eigen::VectorXd& g0, SparseMatrix* hessian) {
  const int n = static_cast<int>(s.size());
  // The pattern P of J^T J (symmetric), column-major.
  SparseMatrix j(js.rows() + jf.rows(), n);
  {
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < js.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(js, k); it; ++it) {
        t.emplace_back(it.row(), it.col(), 1.0);
      }
    }
    for (int k = 0; k < jf.outerSize(); ++k) {
      for (SparseMatrix::InnerIterator it(jf, k); it; ++it) {
        t.emplace_back(js.rows() + it.row(), it.col(), 1.0);
      }
    }
    j.setFromTriplets(t.begin(), t.end());
  }
  SparseMatrix pattern = (j.transpose() * j).pruned();
  pattern.makeCompressed();
  // Greedy colouring: columns a and b conflict if some row i has P(i, a)
  // and P(i, b) nonzero.
  std::vector<int> color(n, -1), mark;
  int colors = 0;
  for (int a = 0; a < n; ++a) {
    mark.assign(colors + 1, -1);
    for (SparseMatrix::InnerIterator i(pattern, a); i; ++i) {
      for (SparseMatrix::InnerIterator b(pattern, i.row()); b; ++b) {
        if (color[b.row()] >= 0) mark[color[b.row()]] = a;
      }
    }
    int c = 0;
    while (c < colors && mark[c] == a) ++c;
    color[a] = c;
    colors = std::max(colors, c + 1);
  }
  constexpr double kStep = 1e-6;  // scaled tangent units
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(pattern.nonZeros());
  bool ok = true;
  for (int c = 0; c < colors && ok; ++c) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    for (int a = 0; a < n; ++a) {
      if (color[a] == c) d[a] = kStep;
    }
    StepFrom(saved, parameters, s, d, problem);
    Eigen::VectorXd g;
    ok = LagrangianGradientAt(problem, hard, soft, parameters, s, mu, &g);
    if (!ok) break;
    const Eigen::VectorXd column = (g - g0) / kStep;
    for (int a = 0; a < n; ++a) {
      if (color[a] != c) continue;
      for (SparseMatrix::InnerIterator i(pattern, a); i; ++i) {
        entries.emplace_back(i.row(), a, column[i.row()]);
      }
    }
  }
  Restore(saved, parameters);
  if (!ok) return false;
  SparseMatrix h(n, n);
  h.setFromTriplets(entries.begin(), entries.end());
  *hessian = 0.5 * (SparseMatrix(h.transpose()) + h);
  return true;
}

// The KKT matrix [H + shift I, J_F^T; J_F 0] of n unknowns and the rows of
// J_F.
SparseMatrix KktMatrix(const SparseMatrix& h, double shift,
                       const SparseMatrix& jf, int n) {
  const int m = static_cast<int>(jf.rows());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(h.nonZeros() + 2 * jf.nonZeros() + n);
  for (int k = 0; k < h.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(h, k); it; ++it) {
      t.emplace_back(it.row(), it.col(), it.value());
    }
  }
  if (shift > 0) {
    for (int k = 0; k < n; ++k) t.emplace_back(k, k, shift);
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
  return kkt;
}

// The iteration of SolveConstrainedGaussNewton, its state between steps.
class ConstrainedGaussNewton {
 public:
  ConstrainedGaussNewton(const ConstrainedGaussNewtonOptions& options,
                         const std::vector<ceres::ResidualBlockId>& hard,
                         const std::vector<ceres::ResidualBlockId>& soft,
                         ceres::Problem* problem,
                         ConstrainedGaussNewtonResult* result)
      : options_(options),
        hard_(hard),
        soft_(soft),
        problem_(problem),
        result_(result) {}

  // The unknowns: the non-constant blocks, their tangent columns scaled.
  void SetUnknowns(const std::vector<BlockScales>& scales);
  void Run();

 private:
  // The linearization at the current values; false (with the message) where
  // a residual cannot be evaluated.
  bool Linearize();
  // The stop after `iteration` steps: converged, or out of iterations.
  bool Stopped(int iteration);
  // Newton's Hessian of the Lagrangian at the saved values, where it is
  // used (see Run); false where Gauss-Newton's is.
  bool NewtonHessian(int iteration, SparseMatrix* hessian);
  // One step with the Hessian h (Newton's, or Gauss-Newton's when !newton):
  // the KKT solve and the line search. kRetry: a Newton step that is not a
  // good descent step (try again with a larger shift); kFailed: the message
  // is set.
  enum class Outcome { kTaken, kRetry, kFailed };
  Outcome Step(bool newton, const SparseMatrix& newton_h);
  // Backtracking on the exact-penalty merit from the saved values along dz,
  // with a second-order correction before the first halving; the step taken
  // in *taken, the halvings as the return value.
  int LineSearch(const Eigen::VectorXd& dz, double rho_try,
                 const Eigen::SparseLU<SparseMatrix>& lu);
  // The merit 1/2 |r_s|^2 + rho |F|_1 at saved + d (scaled tangent
  // coordinates); *f_new the hard residuals there.
  double Merit(const Eigen::VectorXd& d, double rho, Eigen::VectorXd* f_new);

  const ConstrainedGaussNewtonOptions& options_;
  const std::vector<ceres::ResidualBlockId>& hard_;
  const std::vector<ceres::ResidualBlockId>& soft_;
  ceres::Problem* problem_;
  ConstrainedGaussNewtonResult* result_;
  std::vector<double*> parameters_;
  Eigen::VectorXd s_;  // the column scales
  int n_ = 0;
  // The linearization: F, r_s and their scaled Jacobians.
  Eigen::VectorXd f_, rs_;
  SparseMatrix jf_, js_;
  std::vector<std::vector<double>> saved_;  // the values stepped from
  Eigen::VectorXd taken_;                   // the last step taken
  double rho_ = 0;
  // Levenberg-Marquardt damping of the step within the linearized
  // constraints: lambda I added to J_s^T J_s. 0 while full steps are
  // accepted; a step that needs halving multiplies it by 4 (from 1e-6), a
  // full or corrected one divides it by 4. Damping shortens the step along
  // the constraints, where the Gauss-Newton model of the cost is poor far
  // from the solution (measured: the helicoidal roll with the throttle held
  // stalled at |F| = 1.9e-4 undamped), not the step onto them.
  double lambda_ = 0;
  // The shift delta I added to Newton's Hessian where it is not positive on
  // the constraints' tangent space (a step that is not a good descent
  // step): x10 per failure, /4 per success.
  double newton_shift_ = 0;
};

void ConstrainedGaussNewton::SetUnknowns(
    const std::vector<BlockScales>& scales) {
  std::map<const double*, const BlockScales*> by_block;
  for (const BlockScales& s : scales) by_block[s.block] = &s;
  std::vector<double*> all;
  problem_->GetParameterBlocks(&all);
  std::vector<double> column_scale;
  for (double* block : all) {
    if (problem_->IsParameterBlockConstant(block)) continue;
    const auto it = by_block.find(block);
    CHECK(it != by_block.end()) << "no scales for a variable block";
    CHECK_EQ(static_cast<int>(it->second->tangent.size()),
             problem_->ParameterBlockTangentSize(block));
    parameters_.push_back(block);
    column_scale.insert(column_scale.end(), it->second->tangent.begin(),
                        it->second->tangent.end());
  }
  s_ = Eigen::Map<Eigen::VectorXd>(column_scale.data(), column_scale.size());
  n_ = static_cast<int>(s_.size());
}

bool ConstrainedGaussNewton::Linearize() {
  if (!EvaluateBlocks(problem_, hard_, parameters_, s_, &f_, &jf_) ||
      !EvaluateBlocks(problem_, soft_, parameters_, s_, &rs_, &js_)) {
    result_->message = "a residual cannot be evaluated at the iterate";
    return false;
  }
  result_->cost = 0.5 * rs_.squaredNorm();
  result_->hard_max_norm = MaxNorm(f_);
  return true;
}

bool ConstrainedGaussNewton::Stopped(int iteration) {
  if (iteration > 0 && result_->hard_max_norm <= options_.hard_tolerance &&
      result_->last_step <= options_.step_tolerance) {
    result_->converged = true;
    result_->message = "converged";
    return true;
  }
  if (iteration == options_.max_iterations) {
    result_->message =
        "the constrained Gauss-Newton iteration did not "
        "converge in " +
        std::to_string(options_.max_iterations) + " iterations";
    return true;
  }
  return false;
}

// Newton's Hessian of the Lagrangian once the element equations nearly hold
// and multipliers are known (then the iteration is SQP and converges
// quadratically where Gauss-Newton, which drops the residuals' and the
// constraints' curvature, is only linear on a problem whose outputs give
// way); Gauss-Newton before, and instead whenever the Newton step is not a
// good descent step (its line search halves more than twice: the Hessian is
// not positive on the constraints' tangent space there), for good after 3
// such failures.
bool ConstrainedGaussNewton::NewtonHessian(int iteration,
                                           SparseMatrix* hessian) {
  const int m = static_cast<int>(f_.size());
  const bool try_newton = options_.newton_hessian && iteration > 0 &&
                          result_->hard_max_norm <= kNewtonBelow &&
                          static_cast<int>(result_->multipliers.size()) == m;
  if (!try_newton) return false;
  const Eigen::VectorXd mu =
      Eigen::Map<const Eigen::VectorXd>(result_->multipliers.data(), m);
  const Eigen::VectorXd g0 = js_.transpose() * rs_ + jf_.transpose() * mu;
  return LagrangianHessian(problem_, hard_, soft_, parameters_, saved_, s_, js_,
                           jf_, mu, g0, hessian);
}

double ConstrainedGaussNewton::Merit(const Eigen::VectorXd& d, double rho,
                                     Eigen::VectorXd* f_new) {
  StepFrom(saved_, parameters_, s_, d, problem_);
  Eigen::VectorXd rs_new;
  const bool ok =
      EvaluateBlocks(problem_, hard_, parameters_, s_, f_new, nullptr) &&
      EvaluateBlocks(problem_, soft_, parameters_, s_, &rs_new, nullptr);
  return ok ? 0.5 * rs_new.squaredNorm() + rho * f_new->lpNorm<1>()
            : std::numeric_limits<double>::infinity();
}

int ConstrainedGaussNewton::LineSearch(
    const Eigen::VectorXd& dz, double rho_try,
    const Eigen::SparseLU<SparseMatrix>& lu) {
  const int m = static_cast<int>(f_.size());
  const double phi0 = result_->cost + rho_try * f_.lpNorm<1>();
  double step = 1.0;
  int halvings = 0;
  for (;; ++halvings) {
    Eigen::VectorXd f_new;
    taken_ = step * dz;
    const double phi = Merit(taken_, rho_try, &f_new);
    if (phi < phi0 || halvings == 30) break;
    if (halvings == 0 && f_new.allFinite()) {
      // A second-order correction (Nocedal & Wright, section 18.3): the
      // full step's rejection may be the constraints' curvature alone (the
      // Maratos effect). The same KKT matrix with the right-hand side
      // [0; -F(x + dz)] gives the least-change step back onto the
      // linearized constraints; try x + dz + dz_c before halving.
      Eigen::VectorXd rhs_c = Eigen::VectorXd::Zero(n_ + m);
      rhs_c.tail(m) = -f_new;
      const Eigen::VectorXd correction = lu.solve(rhs_c);
      if (correction.allFinite()) {
        Eigen::VectorXd f_c;
        const Eigen::VectorXd corrected = dz + correction.head(n_);
        if (Merit(corrected, rho_try, &f_c) < phi0) {
          taken_ = corrected;
          break;
        }
      }
    }
    step *= 0.5;
  }
  return halvings;
}

ConstrainedGaussNewton::Outcome ConstrainedGaussNewton::Step(
    bool newton, const SparseMatrix& newton_h) {
  const int m = static_cast<int>(f_.size());
  const SparseMatrix h =
      newton ? newton_h : SparseMatrix((js_.transpose() * js_).pruned());
  const SparseMatrix kkt =
      KktMatrix(h, newton ? newton_shift_ : lambda_, jf_, n_);
  Eigen::VectorXd rhs(n_ + m);
  rhs.head(n_) = -(js_.transpose() * rs_);
  rhs.tail(m) = -f_;
  Eigen::SparseLU<SparseMatrix> lu;
  lu.compute(kkt);
  if (lu.info() != Eigen::Success) {
    if (newton) {
      newton_shift_ = std::max(kMinShift, 10 * newton_shift_);
      return Outcome::kRetry;
    }
    result_->message = "the KKT matrix is singular (" + lu.lastErrorMessage() +
                       "): too few outputs for the controls (regularize)";
    return Outcome::kFailed;
  }
  const Eigen::VectorXd solution = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !solution.allFinite()) {
    if (newton) {
      newton_shift_ = std::max(kMinShift, 10 * newton_shift_);
      return Outcome::kRetry;
    }
    result_->message = "the KKT system cannot be solved";
    return Outcome::kFailed;
  }
  const Eigen::VectorXd dz = solution.head(n_);
  const std::vector<double> multipliers(solution.data() + n_,
                                        solution.data() + n_ + m);
  // Globalization: backtracking on the exact-penalty merit function
  // phi = 1/2 |r_s|^2 + rho |F|_1, rho above the multipliers' max-norm
  // (then dz is a descent direction of phi); the full step is taken
  // whenever it decreases phi.
  // Also above the quadratic model's ratio (Nocedal & Wright, Numerical
  // Optimization, eq. 18.36 with sigma = 1/2), so that the full step of
  // a nearly linear problem is accepted.
  const Eigen::VectorXd jdz = js_ * dz;
  const double model_change = rs_.dot(jdz) + 0.5 * jdz.squaredNorm();
  const double f1 = f_.lpNorm<1>();
  double rho_try =
      std::max({rho_, 2.0 * MaxNorm(solution.tail(m)), kMinPenalty});
  if (f1 > 0.0) {
    rho_try = std::max(rho_try, 1.01 * model_change / (0.5 * f1));
  }
  const int halvings = LineSearch(dz, rho_try, lu);
  if (newton && halvings > 2) {
    newton_shift_ = std::max(kMinShift, 10 * newton_shift_);
    Restore(saved_, parameters_);
    return Outcome::kRetry;
  }
  rho_ = rho_try;
  result_->multipliers = multipliers;
  if (newton) {
    newton_shift_ = newton_shift_ / 4 < kMinShift ? 0.0 : newton_shift_ / 4;
  } else {
    lambda_ = halvings == 0 ? lambda_ / 4 : std::max(4 * lambda_, 1e-6);
  }
  return Outcome::kTaken;
}

void ConstrainedGaussNewton::Run() {
  if (options_.print_iterations) {
    std::printf("%4s  %12s  %12s  %12s   (constrained Gauss-Newton)\n", "iter",
                "cost", "|F|_inf", "|step|_s");
  }
  for (int iteration = 0;; ++iteration) {
    if (!Linearize()) return;
    if (options_.print_iterations) {
      std::printf("%4d  %12.4e  %12.4e  %12.4e\n", iteration, result_->cost,
                  result_->hard_max_norm, result_->last_step);
    }
    if (Stopped(iteration)) return;
    saved_.clear();
    for (double* block : parameters_) {
      saved_.emplace_back(block, block + problem_->ParameterBlockSize(block));
    }
    SparseMatrix newton_h;
    const bool have_newton = NewtonHessian(iteration, &newton_h);
    taken_ = Eigen::VectorXd();
    for (int attempt = have_newton ? 0 : kNewtonAttempts;
         attempt <= kNewtonAttempts; ++attempt) {
      const Outcome outcome = Step(attempt < kNewtonAttempts, newton_h);
      if (outcome == Outcome::kFailed) return;
      if (outcome == Outcome::kTaken) break;
    }
    result_->last_step = MaxNorm(taken_);
    result_->iterations = iteration + 1;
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
  ConstrainedGaussNewton iteration(options, hard, soft, problem, result);
  iteration.SetUnknowns(scales);
  iteration.Run();
}

std::vector<double> LagrangianGradient(
    ceres::Problem* problem, const std::vector<ceres::ResidualBlockId>& hard,
    const std::vector<ceres::ResidualBlockId>& soft,
    const std::vector<double>& multipliers,
    const std::vector<double*>& blocks) {
  Eigen::VectorXd g;
  CHECK(LagrangianGradientAt(
      problem, hard, soft, blocks, Eigen::VectorXd(),
      Eigen::Map<const Eigen::VectorXd>(multipliers.data(), multipliers.size()),
      &g));
  return std::vector<double>(g.data(), g.data() + g.size());
}

}  // namespace ifd
