// Prescribed node position (maneuver constraint of the helicoidal roll;
// docs/method.md section 5): x_j - x_ref(t_j) = 0, divided by a length scale
// (V_ref dt, the same scale as the position kinematics).
//
// Parameter blocks:
//   x (3) position of node j, inertial [m]
// Residuals (3).
#ifndef IFD_RESIDUALS_CONSTRAINTS_NODE_POSITION_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_NODE_POSITION_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"

namespace ifd {

class NodePositionResidual {
 public:
  NodePositionResidual(const Eigen::Vector3d& x_ref, double length_scale)
      : x_ref_(x_ref), inv_scale_(1.0 / length_scale) {}

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    for (int k = 0; k < 3; ++k) {
      residual[k] = (x[k] - T(x_ref_[k])) * T(inv_scale_);
    }
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& x_ref,
                                     double length_scale) {
    CHECK_GT(length_scale, 0.0);
    return new ceres::AutoDiffCostFunction<NodePositionResidual, 3, 3>(
        new NodePositionResidual(x_ref, length_scale));
  }

 private:
  const Eigen::Vector3d x_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_NODE_POSITION_RESIDUAL_H_
