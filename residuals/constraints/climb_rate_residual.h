// Prescribed climb rate of an element (maneuver constraint,
// docs/maneuvers.md): the vertical speed of the element's velocity v_i,
// with i_3 down, so that climbing is -v_3 > 0,
//   r = (-v_3 - hdot_ref) / V_s,
// V_s the speed scale. Linear in v_i, with the constant Jacobian -1 / V_s
// on v_3: no point is degenerate (at rest r = -hdot_ref / V_s, and at
// vertical flight the climb rate is the speed).
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only v_i [m/s], inertial
//   (i_3 down), enters
// Residuals (1).
#ifndef IFD_RESIDUALS_CONSTRAINTS_CLIMB_RATE_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_CLIMB_RATE_RESIDUAL_H_

#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

class ClimbRateResidual {
 public:
  // `climb_rate_ref`: hdot_ref [m/s], positive climbing.
  ClimbRateResidual(double climb_rate_ref, const Scales& scales)
      : climb_rate_ref_(climb_rate_ref), inv_scale_(1.0 / scales.speed) {}

  // r = (-v_3 - hdot_ref) / V_s.
  template <typename T>
  bool operator()(const T* element, T* residual) const {
    const T* v = element + ElementLayout::kVelocity;
    residual[0] = (-v[2] - T(climb_rate_ref_)) * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double climb_rate_ref,
                                     const Scales& scales) {
    CHECK(std::isfinite(climb_rate_ref)) << climb_rate_ref;
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<ClimbRateResidual, 1,
                                           ElementLayout::kSize>(
        new ClimbRateResidual(climb_rate_ref, scales));
  }

 private:
  const double climb_rate_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_CLIMB_RATE_RESIDUAL_H_
