// Prescribed pitch angle (an output of a recorded trajectory, --trajectory):
// the 3-2-1 pitch angle of alpha equals theta_ref,
//   r = atan2(sin(theta - theta_ref), cos(theta - theta_ref))
//     = atan2(-a31 cos theta_ref - c sin theta_ref,
//             c cos theta_ref - a31 sin theta_ref),
// with sin(theta) = -a31 and cos(theta) = c = sqrt(a11^2 + a21^2) >= 0,
// entries of alpha: sign-invariant in q, smooth everywhere but at the
// gimbal lock theta = +/-90 deg (c = 0), where the pitch angle itself is.
//
// Parameter blocks:
//   q (4) alpha, [w, x, y, z], body -> inertial
// Residuals (1) [rad].
#ifndef IFD_RESIDUALS_CONSTRAINTS_PITCH_ANGLE_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_PITCH_ANGLE_RESIDUAL_H_

#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class PitchAngleResidual {
 public:
  PitchAngleResidual(double theta_ref, const Scales& scales)
      : theta_ref_(theta_ref), inv_scale_(1.0 / scales.angle) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    using std::sqrt;
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    const T cos_theta =
        sqrt(alpha(0, 0) * alpha(0, 0) + alpha(1, 0) * alpha(1, 0));
    residual[0] = WrappedAngleDifference(-alpha(2, 0), cos_theta, theta_ref_) *
                  T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double theta_ref, const Scales& scales) {
    CHECK_GT(scales.angle, 0.0);
    return new ceres::AutoDiffCostFunction<PitchAngleResidual, 1, 4>(
        new PitchAngleResidual(theta_ref, scales));
  }

 private:
  const double theta_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_PITCH_ANGLE_RESIDUAL_H_
