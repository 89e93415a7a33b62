// Bank angle about the flight path: a constraint type of this example
// project, not of ifd. The wing axis e_2 = alpha i_2, seen along the
// prescribed flight direction u = v_ref / |v_ref|, is banked by mu from the
// horizontal,
//   mu = atan2(e_2 . n, e_2 . h),   h = i_3 x u / |i_3 x u|,   n = u x h
// (h horizontal, to the right of the path; n normal to the path, downward;
// mu > 0 right wing down), and the residual is
//   r = atan2(sin(mu - mu_ref), cos(mu - mu_ref))
//     = atan2(s cos mu_ref - c sin mu_ref, c cos mu_ref + s sin mu_ref),
// s = e_2 . n, c = e_2 . h: wrap-safe, and sign-invariant (alpha is the same
// for q and -q). Unlike ifd's roll_angle (the 3-2-1 Euler roll, about the
// body's nose), this is the bank of the lift plane about the velocity: in a
// level turn at zero sideslip, tan(mu) = V Omega / g.
//
// Parameter blocks:
//   q (4) alpha, [w, x, y, z], body -> inertial
// Residuals (1) [rad], divided by the angle scale.
#ifndef IFD_EXAMPLES_FLIGHT_PATH_BANK_RESIDUAL_H_
#define IFD_EXAMPLES_FLIGHT_PATH_BANK_RESIDUAL_H_

#include "Eigen/Core"
#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace level_turn {

class FlightPathBankResidual {
 public:
  // h_i, n_i: the unit vectors h and n above (inertial); mu_ref [rad].
  FlightPathBankResidual(const Eigen::Vector3d& h_i, const Eigen::Vector3d& n_i,
                         double mu_ref, const ifd::Scales& scales)
      : h_i_(h_i), n_i_(n_i), mu_ref_(mu_ref), inv_scale_(1.0 / scales.angle) {}

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    const ifd::Matrix3<T> alpha = ifd::QuaternionToMatrix(q);
    const T s = alpha.col(1).dot(n_i_.cast<T>());
    const T c = alpha.col(1).dot(h_i_.cast<T>());
    residual[0] = ifd::WrappedAngleDifference(s, c, mu_ref_) * T(inv_scale_);
    return true;
  }

  // v_ref_i: the prescribed inertial velocity [m/s], not vertical.
  static ceres::CostFunction* Create(const Eigen::Vector3d& v_ref_i,
                                     double mu_ref, const ifd::Scales& scales) {
    CHECK_GT(scales.angle, 0.0);
    CHECK_GT(v_ref_i.norm(), 0.0);
    const Eigen::Vector3d u = v_ref_i.normalized();
    const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(u);
    CHECK_GT(side.norm(), 1e-6) << "a vertical flight path has no bank angle";
    const Eigen::Vector3d h = side.normalized();
    const Eigen::Vector3d n = u.cross(h);
    return new ceres::AutoDiffCostFunction<FlightPathBankResidual, 1, 4>(
        new FlightPathBankResidual(h, n, mu_ref, scales));
  }

 private:
  const Eigen::Vector3d h_i_;
  const Eigen::Vector3d n_i_;
  const double mu_ref_;
  const double inv_scale_;
};

}  // namespace level_turn

#endif  // IFD_EXAMPLES_FLIGHT_PATH_BANK_RESIDUAL_H_
