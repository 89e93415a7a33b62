// Rotation kinematics of time element i (docs/method.md section 3, eq. (d)):
//   alpha_{i+1} = R(omega_i dt) alpha_i,
// written as the sign-invariant SO(3) defect (rotation.h)
//   r = OrientationDefect(q_{i+1}, exp(omega_i dt) * q_i) / angle_scale,
// which is the inertial rotation vector of the mismatch to first order and is
// unchanged by q_i -> -q_i or q_{i+1} -> -q_{i+1} (a 360 deg roll returns the
// quaternion as -q).
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only omega_i [rad/s] enters
//   q_i      (4) alpha_i, [w, x, y, z], body -> inertial
//   q_next   (4) alpha_{i+1}
// Residuals (3) [rad].
#ifndef IFD_RESIDUALS_ROTATION_KINEMATICS_RESIDUAL_H_
#define IFD_RESIDUALS_ROTATION_KINEMATICS_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "src/notation.h"
#include "src/rigid_body.h"
#include "src/rotation.h"

namespace ifd {

class RotationKinematicsResidual {
 public:
  RotationKinematicsResidual(double dt, const Scales& scales)
      : dt_(dt), inv_scale_(1.0 / scales.angle) {}

  template <typename T>
  bool operator()(const T* element, const T* q_i, const T* q_next,
                  T* residual) const {
    const T* omega = element + ElementLayout::kOmega;
    const T rotation[3] = {omega[0] * T(dt_), omega[1] * T(dt_),
                           omega[2] * T(dt_)};
    T q_step[4], q_pred[4];
    ExpQuaternion(rotation, q_step);
    ComposeQuaternions(q_step, q_i, q_pred);
    const Vector3<T> d = OrientationDefect(q_next, q_pred);
    for (int k = 0; k < 3; ++k) residual[k] = d[k] * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double dt, const Scales& scales) {
    CHECK_GT(dt, 0.0);
    CHECK_GT(scales.angle, 0.0);
    return new ceres::AutoDiffCostFunction<RotationKinematicsResidual, 3,
                                           ElementLayout::kSize, 4, 4>(
        new RotationKinematicsResidual(dt, scales));
  }

 private:
  const double dt_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_ROTATION_KINEMATICS_RESIDUAL_H_
