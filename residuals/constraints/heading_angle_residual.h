// Prescribed heading (piloting condition of a hover, where a zero-sideslip
// condition has no velocity to refer to): the 3-2-1 yaw angle of alpha
// equals psi_ref,
//   r = atan2(sin(psi - psi_ref), cos(psi - psi_ref))
//     = atan2(a21 cos psi_ref - a11 sin psi_ref, a11 cos psi_ref + a21 sin
//       psi_ref),
// with a21 = cos(theta) sin(psi), a11 = cos(theta) cos(psi) entries of
// alpha: wrap-safe and sign-invariant, as RollAngleResidual.
//
// Parameter blocks:
//   q (4) alpha, [w, x, y, z], body -> inertial
// Residuals (1) [rad].
#ifndef IFD_RESIDUALS_CONSTRAINTS_HEADING_ANGLE_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_HEADING_ANGLE_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class HeadingAngleResidual {
 public:
  HeadingAngleResidual(double psi_ref, const Scales& scales)
      : psi_ref_(psi_ref), inv_scale_(1.0 / scales.angle) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    residual[0] = WrappedAngleDifference(alpha(1, 0), alpha(0, 0), psi_ref_) *
                  T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double psi_ref, const Scales& scales) {
    CHECK_GT(scales.angle, 0.0);
    return new ceres::AutoDiffCostFunction<HeadingAngleResidual, 1, 4>(
        new HeadingAngleResidual(psi_ref, scales));
  }

 private:
  const double psi_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_HEADING_ANGLE_RESIDUAL_H_
