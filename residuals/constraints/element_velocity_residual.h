// Prescribed element velocity (maneuver constraint of the straight roll;
// docs/method.md section 5): v_i - v_ref = 0, divided by V_ref.
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only v_i [m/s] enters
// Residuals (3).
#ifndef IFD_RESIDUALS_CONSTRAINTS_ELEMENT_VELOCITY_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_ELEMENT_VELOCITY_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

class ElementVelocityResidual {
 public:
  ElementVelocityResidual(const Eigen::Vector3d& v_ref, const Scales& scales)
      : v_ref_(v_ref), inv_scale_(1.0 / scales.speed) {}

  template <typename T>
  bool operator()(const T* element, T* residual) const {
    for (int k = 0; k < 3; ++k) {
      residual[k] = (element[ElementLayout::kVelocity + k] - T(v_ref_[k])) *
                    T(inv_scale_);
    }
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& v_ref,
                                     const Scales& scales) {
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<ElementVelocityResidual, 3,
                                           ElementLayout::kSize>(
        new ElementVelocityResidual(v_ref, scales));
  }

 private:
  const Eigen::Vector3d v_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_ELEMENT_VELOCITY_RESIDUAL_H_
