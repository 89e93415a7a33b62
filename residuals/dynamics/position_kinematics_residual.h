// Position kinematics of time element i (docs/method.md section 3, eq. (c)):
//   x_{i+1} - x_i - dt v_i = 0,
// divided by V_ref dt (so the residual is a relative speed defect).
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only v_i [m/s] enters
//   x_i      (3) position of node i, inertial [m]
//   x_next   (3) position of node i+1, inertial [m]
// Residuals (3).
#ifndef IFD_RESIDUALS_DYNAMICS_POSITION_KINEMATICS_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_POSITION_KINEMATICS_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

class PositionKinematicsResidual {
 public:
  PositionKinematicsResidual(double dt, const Scales& scales)
      : dt_(dt), inv_scale_(1.0 / (scales.speed * dt)) {}

  template <typename T>
  bool operator()(const T* element, const T* x_i, const T* x_next,
                  T* residual) const {
    return Evaluate(T(dt_), element, x_i, x_next, residual);
  }

  // The residual at an element length dt of the caller's (the unknown-period
  // form below); the scale stays that of the constructor's dt.
  template <typename T>
  bool Evaluate(const T& dt, const T* element, const T* x_i, const T* x_next,
                T* residual) const {
    const T* v = element + ElementLayout::kVelocity;
    for (int k = 0; k < 3; ++k) {
      residual[k] = (x_next[k] - x_i[k] - dt * v[k]) * T(inv_scale_);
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

// (c) with the period T an unknown (docs/method.md section 4.3): dt = s T
// with the element's fixed fraction s of the period, divided by V_ref dt_0
// (dt_0 = s T_0 at the start: a fixed scale).
//
// Parameter blocks: element, x_i, x_next as above; period (1) T [s].
// Residuals (3).
class PositionKinematicsPeriodResidual {
 public:
  PositionKinematicsPeriodResidual(double fraction, double dt0,
                                   const Scales& scales)
      : kinematics_(dt0, scales), fraction_(fraction) {}

  template <typename T>
  bool operator()(const T* element, const T* x_i, const T* x_next,
                  const T* period, T* residual) const {
    return kinematics_.Evaluate(period[0] * T(fraction_), element, x_i, x_next,
                                residual);
  }

  static ceres::CostFunction* Create(double fraction, double dt0,
                                     const Scales& scales) {
    CHECK(fraction > 0.0 && fraction <= 1.0) << fraction;
    CHECK_GT(dt0, 0.0);
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<PositionKinematicsPeriodResidual, 3,
                                           ElementLayout::kSize, 3, 3, 1>(
        new PositionKinematicsPeriodResidual(fraction, dt0, scales));
  }

 private:
  const PositionKinematicsResidual kinematics_;
  const double fraction_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_POSITION_KINEMATICS_RESIDUAL_H_
