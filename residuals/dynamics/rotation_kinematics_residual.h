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
#ifndef IFD_RESIDUALS_DYNAMICS_ROTATION_KINEMATICS_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_ROTATION_KINEMATICS_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class RotationKinematicsResidual {
 public:
  RotationKinematicsResidual(double dt, const Scales& scales)
      : dt_(dt), inv_scale_(1.0 / scales.angle) {}

  template <typename T>
  bool operator()(const T* element, const T* q_i, const T* q_next,
                  T* residual) const {
    return Evaluate(T(dt_), element, q_i, q_next, residual);
  }

  // The residual at an element length dt of the caller's (the unknown-period
  // form below).
  template <typename T>
  bool Evaluate(const T& dt, const T* element, const T* q_i, const T* q_next,
                T* residual) const {
    const T* omega = element + ElementLayout::kOmega;
    const T rotation[3] = {omega[0] * dt, omega[1] * dt, omega[2] * dt};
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

// (d) with the period T an unknown (docs/method.md section 4.3): dt = s T
// with the element's fixed fraction s of the period.
//
// Parameter blocks: element, q_i, q_next as above; period (1) T [s].
// Residuals (3) [rad].
class RotationKinematicsPeriodResidual {
 public:
  RotationKinematicsPeriodResidual(double fraction, const Scales& scales)
      : kinematics_(fraction, scales), fraction_(fraction) {}

  template <typename T>
  bool operator()(const T* element, const T* q_i, const T* q_next,
                  const T* period, T* residual) const {
    return kinematics_.Evaluate(period[0] * T(fraction_), element, q_i, q_next,
                                residual);
  }

  static ceres::CostFunction* Create(double fraction, const Scales& scales) {
    CHECK(fraction > 0.0 && fraction <= 1.0) << fraction;
    CHECK_GT(scales.angle, 0.0);
    return new ceres::AutoDiffCostFunction<RotationKinematicsPeriodResidual, 3,
                                           ElementLayout::kSize, 4, 4, 1>(
        new RotationKinematicsPeriodResidual(fraction, scales));
  }

 private:
  const RotationKinematicsResidual kinematics_;
  const double fraction_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_ROTATION_KINEMATICS_RESIDUAL_H_
