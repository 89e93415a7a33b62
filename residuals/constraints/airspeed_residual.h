// Prescribed airspeed of an element (maneuver constraint,
// docs/maneuvers.md). With no wind the airspeed is the inertial speed of
// the element's velocity v_i, so
//   r = (|v_i| - V_ref) / V_s,
// V_s the speed scale. |v| has no derivative at v = 0: there the residual is
// -V_ref / V_s with a zero Jacobian (the symmetric difference's value), so
// that a solver that passes through rest sees a finite system.
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only v_i [m/s] enters
// Residuals (1).
#ifndef IFD_RESIDUALS_CONSTRAINTS_AIRSPEED_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_AIRSPEED_RESIDUAL_H_

#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

class AirspeedResidual {
 public:
  AirspeedResidual(double speed_ref, const Scales& scales)
      : speed_ref_(speed_ref), inv_scale_(1.0 / scales.speed) {}

  // r = (|v_i| - V_ref) / V_s.
  template <typename T>
  bool operator()(const T* element, T* residual) const {
    using std::sqrt;
    const T* v = element + ElementLayout::kVelocity;
    const T v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    // At rest: the value with no derivative (sqrt's is infinite at 0).
    const T speed = v2 > T(0) ? sqrt(v2) : T(0);
    residual[0] = (speed - T(speed_ref_)) * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double speed_ref, const Scales& scales) {
    CHECK_GT(scales.speed, 0.0);
    return new ceres::AutoDiffCostFunction<AirspeedResidual, 1,
                                           ElementLayout::kSize>(
        new AirspeedResidual(speed_ref, scales));
  }

 private:
  const double speed_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_AIRSPEED_RESIDUAL_H_
