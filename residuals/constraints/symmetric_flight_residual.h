// Symmetric (zero-sideslip) flight at a prescribed inertial velocity
// (piloting condition of coordinated trims; docs/method.md section 6):
//   r = (v . e_2) / V_ref = (alpha^T v)_2 / V_ref = sin(beta) |v| / V_ref.
//
// Parameter blocks:
//   q (4) alpha, [w, x, y, z], body -> inertial
// Residuals (1).
#ifndef IFD_RESIDUALS_CONSTRAINTS_SYMMETRIC_FLIGHT_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_SYMMETRIC_FLIGHT_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class SymmetricFlightResidual {
 public:
  SymmetricFlightResidual(const Eigen::Vector3d& v_i, const Scales& scales)
      : v_i_(v_i), inv_scale_(1.0 / scales.speed) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    residual[0] = alpha.col(1).dot(v_i_.cast<T>()) * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& v_i,
                                     const Scales& scales) {
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<SymmetricFlightResidual, 1, 4>(
        new SymmetricFlightResidual(v_i, scales));
  }

 private:
  const Eigen::Vector3d v_i_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_SYMMETRIC_FLIGHT_RESIDUAL_H_
