// Wing axis normal to a prescribed inertial direction (piloting condition of
// the helicoidal roll; docs/method.md section 5):
//   r = e_2 . e_0 = (alpha i_2) . e_0,   e_0 = R(chi i_1) i_3 for the
// helicoidal roll (passed in as the unit vector e_0). Dimensionless.
//
// Parameter blocks:
//   q (4) alpha, [w, x, y, z], body -> inertial
// Residuals (1).
#ifndef IFD_RESIDUALS_CONSTRAINTS_WING_AXIS_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_WING_AXIS_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rotation.h"

namespace ifd {

class WingAxisResidual {
 public:
  explicit WingAxisResidual(const Eigen::Vector3d& e0_i) : e0_i_(e0_i) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    residual[0] = alpha.col(1).dot(e0_i_.cast<T>());
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& e0_i) {
    CHECK_NEAR(e0_i.norm(), 1.0, 1e-12);
    return new ceres::AutoDiffCostFunction<WingAxisResidual, 1, 4>(
        new WingAxisResidual(e0_i));
  }

 private:
  const Eigen::Vector3d e0_i_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_WING_AXIS_RESIDUAL_H_
