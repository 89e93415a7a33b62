// Position kinematics of time element i (docs/method.md section 3, eq. (c)):
//   x_{i+1} - x_i - dt v_i = 0,
// divided by V_ref dt (so the residual is a relative speed defect).
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only v_i [m/s] enters
//   x_i      (3) position of node i, inertial [m]
//   x_next   (3) position of node i+1, inertial [m]
// Residuals (3).
#ifndef IFD_RESIDUALS_POSITION_KINEMATICS_RESIDUAL_H_
#define IFD_RESIDUALS_POSITION_KINEMATICS_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "src/notation.h"
#include "src/rigid_body.h"

namespace ifd {

class PositionKinematicsResidual {
 public:
  PositionKinematicsResidual(double dt, const Scales& scales)
      : dt_(dt), inv_scale_(1.0 / (scales.speed * dt)) {}

  template <typename T>
  bool operator()(const T* element, const T* x_i, const T* x_next,
                  T* residual) const {
    const T* v = element + ElementLayout::kVelocity;
    for (int k = 0; k < 3; ++k) {
      residual[k] = (x_next[k] - x_i[k] - T(dt_) * v[k]) * T(inv_scale_);
    }
    return true;
  }

  static ceres::CostFunction* Create(double dt, const Scales& scales) {
    CHECK_GT(dt, 0.0);
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<PositionKinematicsResidual, 3,
                                           ElementLayout::kSize, 3, 3>(
        new PositionKinematicsResidual(dt, scales));
  }

 private:
  const double dt_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_POSITION_KINEMATICS_RESIDUAL_H_
