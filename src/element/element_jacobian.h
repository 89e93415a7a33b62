// The Jacobian of one time element's equations (a)-(e)
// (src/element/time_element.h, docs/method.md section 3) in the tangent spaces
// of its blocks, derived by hand, for the element-block Newton
// (src/solvers/newton_block.h). The residual values stay with the functors of
// residuals/ (the one place of each equation); only the derivatives are written
// here, and the tests check them against the functors' automatic derivatives.
//
// Notation (beyond src/core/notation.h): R_i = alpha_i, R_n = alpha_{i+1};
// [a]x the cross-product matrix; a tangent d of a node quaternion is the
// half-angle left perturbation of ceres::QuaternionManifold, so
// R(Plus(q, d)) = R(2 d) R(q) and dR = [2 d]x R. J_l(phi) is the left
// Jacobian of SO(3): R(phi + e) = R(J_l(phi) e) R(phi) to first order,
//   J_l(phi) = I + (1 - cos t)/t^2 [phi]x + (t - sin t)/t^3 [phi]x^2, t =
//   |phi|.
// With A = alpha_mid = R(omega dt/2) R_i, a perturbation
//   c = J_l(omega dt/2) dt/2 d_omega + 2 R(omega dt/2) d_i   gives dA = [c]x A,
// and d(A^T w) = A^T [w]x c. The derivatives (scales as the functors):
//   (a), (b)  through f = A F + m g i_3, m = A G with (F, G) the law at
//             y = (A^T v, A^T omega, A^T u, delta), u = (lb_n - lb_i)/(m dt)
//             - omega x v: df = A dF - [A F]x c (the law's Jacobian by
//             AircraftModel::BodyForcesJacobian)
//   (c)       constant
//   (d)       defect = vex(skew(D)), D = R_n (R(omega dt) R_i)^T; with
//             [a]x M + M^T [a]x = [(tr M I - M) a]x:
//             d/d(d_n) = tr D I - D, d/d(d_i) = -(tr D I - D^T) R(omega dt),
//             d/d(omega) = -1/2 (tr D I - D^T) J_l(omega dt) dt
//   (e)       d(R^T w)/d(d) = 2 R^T [w]x
#ifndef IFD_ELEMENT_ELEMENT_JACOBIAN_H_
#define IFD_ELEMENT_ELEMENT_JACOBIAN_H_

#include "ifd/element/time_element.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// The tangent columns of an element and its two nodes: the element block
// [v, omega, h, delta] (13), then node i and node i+1, each
// [attitude tangent (3), pb = (lb, hb) (6), x (3)].
struct ElementColumns {
  static constexpr int kElement = 0;
  static constexpr int kNode = 13;
  static constexpr int kNextNode = 25;
  static constexpr int kSize = 37;
  // Within a node.
  static constexpr int kAttitude = 0;
  static constexpr int kMomenta = 3;
  static constexpr int kPosition = 9;
  static constexpr int kNodeSize = 12;
};

// Rows of the element equations, in the order of AddElementEquations:
// (a)+(b) 12 (the momentum functor's order), (c) 3, (d) 3, (e) 3.
constexpr int kElementEquationRows = 21;

// Writes the 21 x 37 Jacobian of (a)-(e) of the element of length dt on
// `blocks` (every entry of it, zeros included) row-major with leading
// dimension ld >= 37 into *jacobian. Returns false where the force law
// cannot be evaluated (its functor's residual would fail too).
bool ElementEquationsJacobian(const AircraftModel& model, double dt,
                              const ElementBlocks& blocks, int ld,
                              double* jacobian);

// The left Jacobian J_l(phi) of SO(3) (Taylor series below |phi| = 1e-4).
Eigen::Matrix3d LeftJacobianSO3(const Eigen::Vector3d& phi);

}  // namespace ifd

#endif  // IFD_ELEMENT_ELEMENT_JACOBIAN_H_
