// Prescribed altitude of a node (maneuver constraint, docs/maneuvers.md):
// the height above the origin, -x_j,3 (i_3 points down), equals h_ref(t_j):
//   r = (-x_j,3 - h_ref) / L,
// L a length scale (V_ref dt, the scale of the position kinematics).
//
// Parameter blocks:
//   x (3) position of node j, inertial [m]; only x_3 enters
// Residuals (1).
#ifndef IFD_RESIDUALS_CONSTRAINTS_ALTITUDE_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_ALTITUDE_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"

namespace ifd {

class AltitudeResidual {
 public:
  AltitudeResidual(double h_ref, double length_scale)
      : h_ref_(h_ref), inv_scale_(1.0 / length_scale) {}

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    residual[0] = (-x[2] - T(h_ref_)) * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double h_ref, double length_scale) {
    CHECK_GT(length_scale, 0.0);
    return new ceres::AutoDiffCostFunction<AltitudeResidual, 1, 3>(
        new AltitudeResidual(h_ref, length_scale));
  }

 private:
  const double h_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_ALTITUDE_RESIDUAL_H_
