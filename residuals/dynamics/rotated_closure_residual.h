// The closure of a periodic maneuver up to a heading change
// (docs/method.md section 11.6): node n+1 is node 1 turned about the
// vertical i_3 by dpsi, in attitude and boundary momenta,
//   r = [ d(alpha_{n+1}, R alpha_1) / s_angle ;
//         (lb_{n+1} - R lb_1) / s_l ;
//         (hb_{n+1} - R hb_1) / s_h ],
// R = R_3(dpsi) the inertial rotation (its quaternion q_R = (cos dpsi/2,
// 0, 0, sin dpsi/2) on the left of q_1), d the orientation defect of
// src/core/rotation.h. The positions are not closed: the path gives
// x_{n+1}.
//
// Parameter blocks:
//   q_1 (4), pb_1 (6), q_{n+1} (4), pb_{n+1} (6)   ([w, x, y, z]; [lb, hb])
// Residuals (9), dimensionless.
#ifndef IFD_RESIDUALS_DYNAMICS_ROTATED_CLOSURE_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_ROTATED_CLOSURE_RESIDUAL_H_

#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "ceres/rotation.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class RotatedClosureResidual {
 public:
  RotatedClosureResidual(double dpsi, const Scales& scales)
      : c_(std::cos(dpsi)),
        s_(std::sin(dpsi)),
        half_c_(std::cos(0.5 * dpsi)),
        half_s_(std::sin(0.5 * dpsi)),
        inv_angle_(1.0 / scales.angle),
        inv_l_(1.0 / scales.linear_momentum),
        inv_h_(1.0 / scales.angular_momentum) {}

  template <typename T>
  bool operator()(const T* q1, const T* pb1, const T* qn, const T* pbn,
                  T* residual) const {
    const T q_r[4] = {T(half_c_), T(0.0), T(0.0), T(half_s_)};
    T turned[4];
    ceres::QuaternionProduct(q_r, q1, turned);
    const Vector3<T> d = OrientationDefect(qn, turned);
    for (int k = 0; k < 3; ++k) residual[k] = d[k] * T(inv_angle_);
    for (int part = 0; part < 2; ++part) {
      const T* a = pb1 + 3 * part;
      const T* b = pbn + 3 * part;
      const T scale(part == 0 ? inv_l_ : inv_h_);
      residual[3 + 3 * part] = (b[0] - (T(c_) * a[0] - T(s_) * a[1])) * scale;
      residual[4 + 3 * part] = (b[1] - (T(s_) * a[0] + T(c_) * a[1])) * scale;
      residual[5 + 3 * part] = (b[2] - a[2]) * scale;
    }
    return true;
  }

  static ceres::CostFunction* Create(double dpsi, const Scales& scales) {
    CHECK(scales.angle > 0 && scales.linear_momentum > 0 &&
          scales.angular_momentum > 0);
    return new ceres::AutoDiffCostFunction<RotatedClosureResidual, 9, 4, 6, 4,
                                           6>(
        new RotatedClosureResidual(dpsi, scales));
  }

 private:
  const double c_, s_, half_c_, half_s_;
  const double inv_angle_, inv_l_, inv_h_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_ROTATED_CLOSURE_RESIDUAL_H_
