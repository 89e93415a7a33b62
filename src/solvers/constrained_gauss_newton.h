// Gauss-Newton for equality-constrained least squares (the soft form,
// docs/method.md section 10):
//
//   min 1/2 |r_s(x)|^2   subject to   F(x) = 0,
//
// r_s the weighted soft residuals, F the hard ones (the element equations),
// both residual blocks of one Ceres problem, x its non-constant parameter
// blocks (on their manifolds). Each step solves the KKT system of the
// linearized problem,
//
//   [ J_s^T J_s   J_F^T ] [ dz ]   [ -J_s^T r_s ]
//   [ J_F         0     ] [ mu ] = [ -F         ],
//
// in the scaled tangent coordinates z (x = Plus(x, s dz), s the unknowns'
// reference scales), by a sparse LU (Eigen::SparseLU). F = 0 is kept to
// Newton accuracy at every iterate once reached (no penalty weight, no
// ill-conditioning from one), and mu are the Lagrange multipliers of the
// element equations. Globalization: backtracking on the exact-penalty merit
// 1/2 |r_s|^2 + rho |F|_1, a second-order correction of a rejected full
// step (the Maratos effect), and a Levenberg-Marquardt damping lambda I of
// J_s^T J_s that grows while steps need halving and shrinks when full ones
// are taken (docs/method.md section 10).
#ifndef IFD_SOLVERS_CONSTRAINED_GAUSS_NEWTON_H_
#define IFD_SOLVERS_CONSTRAINED_GAUSS_NEWTON_H_

#include <string>
#include <vector>

#include "ceres/problem.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

struct ConstrainedGaussNewtonOptions {
  int max_iterations = 50;
  // Converged when |F|_inf <= hard_tolerance and the scaled step's
  // max-norm <= step_tolerance.
  double hard_tolerance = 1e-10;
  double step_tolerance = 1e-9;
  bool print_iterations = false;
  // Newton's Hessian of the Lagrangian (by differences of its gradient)
  // near the solution instead of Gauss-Newton's J_s^T J_s: SQP.
  bool newton_hessian = true;
};

struct ConstrainedGaussNewtonResult {
  bool converged = false;
  int iterations = 0;
  double cost = 0;                  // 1/2 |r_s|^2
  double hard_max_norm = 0;         // |F|_inf
  double last_step = 0;             // scaled max-norm
  std::vector<double> multipliers;  // mu, by the rows of `hard`
  std::string message;
};

// `scales` must cover every non-constant parameter block (tangent sizes).
void SolveConstrainedGaussNewton(
    const ConstrainedGaussNewtonOptions& options,
    const std::vector<ceres::ResidualBlockId>& hard,
    const std::vector<ceres::ResidualBlockId>& soft,
    const std::vector<BlockScales>& scales, ceres::Problem* problem,
    ConstrainedGaussNewtonResult* result);

// g = J_s^T r_s + J_F^T mu with respect to the ambient coordinates of
// `blocks` (which must have no manifold): the gradient of the Lagrangian,
// whose components on held variables are their multipliers.
std::vector<double> LagrangianGradient(
    ceres::Problem* problem, const std::vector<ceres::ResidualBlockId>& hard,
    const std::vector<ceres::ResidualBlockId>& soft,
    const std::vector<double>& multipliers, const std::vector<double*>& blocks);

}  // namespace ifd

#endif  // IFD_SOLVERS_CONSTRAINED_GAUSS_NEWTON_H_
