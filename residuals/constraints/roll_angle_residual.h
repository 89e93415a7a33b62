// Prescribed roll angle (piloting condition; docs/method.md section 5): the
// 3-2-1 roll angle of alpha equals phi_ref,
//   r = atan2(sin(phi - phi_ref), cos(phi - phi_ref))
//     = atan2(a32 cos phi_ref - a33 sin phi_ref, a33 cos phi_ref + a32 sin
//       phi_ref),
// with a32 = cos(theta) sin(phi), a33 = cos(theta) cos(phi) entries of alpha:
// wrap-safe (a roll through 180 deg gives no jump) and sign-invariant.
//
// Parameter blocks:
//   q (4) alpha, [w, x, y, z], body -> inertial
// Residuals (1) [rad].
#ifndef IFD_RESIDUALS_CONSTRAINTS_ROLL_ANGLE_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_ROLL_ANGLE_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class RollAngleResidual {
 public:
  RollAngleResidual(double phi_ref, const Scales& scales)
      : phi_ref_(phi_ref), inv_scale_(1.0 / scales.angle) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    residual[0] = WrappedAngleDifference(alpha(2, 1), alpha(2, 2), phi_ref_) *
                  T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double phi_ref, const Scales& scales) {
    CHECK_GT(scales.angle, 0.0);
    return new ceres::AutoDiffCostFunction<RollAngleResidual, 1, 4>(
        new RollAngleResidual(phi_ref, scales));
  }

 private:
  const double phi_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_ROLL_ANGLE_RESIDUAL_H_
