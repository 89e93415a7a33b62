// Sideslip at a node from the unknowns (docs/maneuvers.md, constraint type
// `sideslip`): with the nodal body velocity v_bar = alpha^T lb / m
// (docs/method.md section 2),
//   r = (e_2 . lb - sin(beta) |lb|) / (m V_ref) = (sin(beta_j) - sin(beta))
//       |v_j| / V_ref,   e_2 = alpha i_2 (the body's right wing),
// (m V_ref = scales.linear_momentum)
// so r = 0 where the node's aerodynamic sideslip (no wind) is beta; for
// beta = 0 it is zero sideslip on the node's own velocity, unlike
// SymmetricFlightResidual, which takes a prescribed inertial velocity.
//
// Parameter blocks:
//   q  (4) alpha_j, [w, x, y, z], body -> inertial
//   pb (6) [lb_j, hb_j] inertial [kg m/s, kg m^2/s]; only lb_j enters
// Residuals (1).
//
// SideslipAtVelocityResidual is the same condition at a prescribed inertial
// velocity v (the trims' piloting condition, whose velocity is given):
//   r = (e_2 . v - sin(beta) |v|) / V_ref       (blocks: q; 1 residual).
#ifndef IFD_RESIDUALS_CONSTRAINTS_SIDESLIP_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_SIDESLIP_RESIDUAL_H_

#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class SideslipResidual {
 public:
  SideslipResidual(double beta, const Scales& scales)
      : sin_beta_(std::sin(beta)), inv_scale_(1.0 / scales.linear_momentum) {}

  template <typename T>
  bool operator()(const T* q, const T* pb, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    const Eigen::Map<const Vector3<T>> lb(pb + MomentumLayout::kLinear);
    // |lb| only where beta != 0 (its derivative is singular at rest).
    T r = alpha.col(1).dot(lb);
    if (sin_beta_ != 0.0) r -= T(sin_beta_) * lb.norm();
    residual[0] = r * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double beta, const Scales& scales) {
    CHECK(std::abs(beta) <= 0.5 * kPi) << beta;
    CHECK_GT(scales.linear_momentum, 0.0);
    return new ceres::AutoDiffCostFunction<SideslipResidual, 1, 4,
                                           MomentumLayout::kSize>(
        new SideslipResidual(beta, scales));
  }

 private:
  const double sin_beta_;
  const double inv_scale_;
};

class SideslipAtVelocityResidual {
 public:
  SideslipAtVelocityResidual(const Eigen::Vector3d& v_i, double beta,
                             const Scales& scales)
      : v_i_(v_i),
        sin_beta_speed_(std::sin(beta) * v_i.norm()),
        inv_scale_(1.0 / scales.speed) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    residual[0] =
        (alpha.col(1).dot(v_i_.cast<T>()) - T(sin_beta_speed_)) * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& v_i, double beta,
                                     const Scales& scales) {
    CHECK(std::abs(beta) <= 0.5 * kPi) << beta;
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<SideslipAtVelocityResidual, 1, 4>(
        new SideslipAtVelocityResidual(v_i, beta, scales));
  }

 private:
  const Eigen::Vector3d v_i_;
  const double sin_beta_speed_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_SIDESLIP_RESIDUAL_H_
