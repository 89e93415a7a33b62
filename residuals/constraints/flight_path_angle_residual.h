// Prescribed flight-path angle of an element (maneuver constraint,
// docs/maneuvers.md): the climb angle of the element's velocity v_i, with
// i_3 down,
//   gamma(v) = asin(-v_3 / |v|) = atan2(-v_3, sqrt(v_1^2 + v_2^2)),
//   r = (gamma(v_i) - gamma_ref) / angle scale.
// The atan2 form is the same angle in [-pi/2, pi/2] and keeps its
// derivative near vertical flight, where asin's grows without bound. At
// vertical flight (v_1 = v_2 = 0) gamma is +-pi/2 and not differentiable
// (a cone point); at rest it is taken as 0. There the Jacobian is zero (the
// symmetric difference's value), so the system stays finite.
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only v_i [m/s] enters
// Residuals (1) [rad].
#ifndef IFD_RESIDUALS_CONSTRAINTS_FLIGHT_PATH_ANGLE_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_FLIGHT_PATH_ANGLE_RESIDUAL_H_

#include <cmath>

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

class FlightPathAngleResidual {
 public:
  FlightPathAngleResidual(double gamma_ref, const Scales& scales)
      : gamma_ref_(gamma_ref), inv_scale_(1.0 / scales.angle) {}

  // r = (atan2(-v_3, sqrt(v_1^2 + v_2^2)) - gamma_ref) / angle scale.
  template <typename T>
  bool operator()(const T* element, T* residual) const {
    using std::atan2;
    using std::sqrt;
    const T* v = element + ElementLayout::kVelocity;
    const T h2 = v[0] * v[0] + v[1] * v[1];
    const T up = -v[2];
    // Vertical flight: the horizontal speed without its (infinite)
    // derivative; atan2(up, 0) then has a zero one. At rest: gamma = 0.
    const T h = h2 > T(0) ? sqrt(h2) : T(0);
    const T gamma = (h2 > T(0) || up != T(0)) ? atan2(up, h) : T(0);
    residual[0] = (gamma - T(gamma_ref_)) * T(inv_scale_);
    return true;
  }

  static ceres::CostFunction* Create(double gamma_ref, const Scales& scales) {
    CHECK_GT(scales.angle, 0.0);
    return new ceres::AutoDiffCostFunction<FlightPathAngleResidual, 1,
                                           ElementLayout::kSize>(
        new FlightPathAngleResidual(gamma_ref, scales));
  }

 private:
  const double gamma_ref_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_FLIGHT_PATH_ANGLE_RESIDUAL_H_
