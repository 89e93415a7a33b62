// Angular-momentum constitutive equation of time element i (docs/method.md
// section 3, eq. (e); paper eq. 3, omega = 1/2 J_i^{-1} [R^T(omega dt) + I] h
// with J_i = alpha_i J_bar alpha_i^T, rewritten without a matrix inverse):
//   J_bar (alpha_i^T omega_i) - 1/2 (alpha_i^T + alpha_{i+1}^T) h_i = 0,
// divided by scales.angular_momentum. Together with (a), (b), (d) it makes
// the nodal kinetic energy 1/2 hb_j . J_j^{-1} hb_j of a torque-free body
// exactly constant for any step size.
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; omega_i [rad/s] and
//                h_i [kg m^2/s] enter
//   q_i      (4) alpha_i, [w, x, y, z], body -> inertial
//   q_next   (4) alpha_{i+1}
// Residuals (3), body components.
#ifndef IFD_RESIDUALS_DYNAMICS_ANGULAR_MOMENTUM_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_ANGULAR_MOMENTUM_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class AngularMomentumResidual {
 public:
  AngularMomentumResidual(const Eigen::Matrix3d& inertia, const Scales& scales)
      : inertia_(inertia), inv_scale_(1.0 / scales.angular_momentum) {}

  template <typename T>
  bool operator()(const T* element, const T* q_i, const T* q_next,
                  T* residual) const {
    const Eigen::Map<const Vector3<T>> omega(element + ElementLayout::kOmega);
    const Eigen::Map<const Vector3<T>> h(element + ElementLayout::kH);
    const Matrix3<T> alpha_i = QuaternionToMatrix(q_i);
    const Matrix3<T> alpha_n = QuaternionToMatrix(q_next);
    const Vector3<T> r =
        inertia_.cast<T>() * (alpha_i.transpose() * omega) -
        T(0.5) * (alpha_i.transpose() * h + alpha_n.transpose() * h);
    for (int k = 0; k < 3; ++k) residual[k] = r[k] * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Matrix3d& inertia,
                                     const Scales& scales) {
    CHECK_GT(scales.angular_momentum, 0.0);
    return new ceres::AutoDiffCostFunction<AngularMomentumResidual, 3,
                                           ElementLayout::kSize, 4, 4>(
        new AngularMomentumResidual(inertia, scales));
  }

 private:
  const Eigen::Matrix3d inertia_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_ANGULAR_MOMENTUM_RESIDUAL_H_
