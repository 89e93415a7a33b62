// Equilibrium of a steady (helicoidal) maneuver (paper eqs. 14-17,
// docs/method.md section 6). With prescribed inertial velocity v and angular
// velocity omega, body components v_bar = alpha^T v, omega_bar = alpha^T omega,
// and v_bar_dot = 0 (steady in the body frame):
//   m omega_bar x v_bar - A_bar - m alpha^T (g i_3) = 0      (3, / m g0)
//   omega_bar x (J_bar omega_bar) - G_bar = 0                 (3, / m g0 c)
//
// Parameter blocks:
//   q      (4) alpha, [w, x, y, z], body -> inertial
//   delta  (4) aileron, elevator, rudder [rad], throttle [-]
// Residuals (6).
#ifndef IFD_RESIDUALS_DYNAMICS_TRIM_EQUILIBRIUM_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_TRIM_EQUILIBRIUM_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

template <typename Law>
class TrimEquilibriumResidual {
 public:
  TrimEquilibriumResidual(const Law& law, const RigidBody& body,
                          const Eigen::Vector3d& v_i,
                          const Eigen::Vector3d& omega_i, const Scales& scales)
      : law_(law), body_(body), v_i_(v_i), omega_i_(omega_i), scales_(scales) {}

  template <typename T>
  bool operator()(const T* q, const T* delta, T* residual) const {
    const Matrix3<T> alpha = QuaternionToMatrix(q);
    const Vector3<T> v_b = alpha.transpose() * v_i_.cast<T>();
    const Vector3<T> omega_b = alpha.transpose() * omega_i_.cast<T>();
    const Vector3<T> vdot_b = Vector3<T>::Zero();
    Vector3<T> force_b, moment_b;
    if (!law_(v_b.data(), omega_b.data(), vdot_b.data(), delta, force_b.data(),
              moment_b.data())) {
      return false;
    }
    const Vector3<T> gravity_b =
        alpha.transpose().col(2) * T(body_.mass * body_.gravity);
    const Matrix3<T> J = body_.inertia.cast<T>();
    const Vector3<T> rf =
        T(body_.mass) * omega_b.cross(v_b) - force_b - gravity_b;
    const Vector3<T> rm = omega_b.cross(J * omega_b) - moment_b;
    for (int k = 0; k < 3; ++k) {
      residual[k] = rf[k] / T(scales_.force);
      residual[3 + k] = rm[k] / T(scales_.moment);
    }
    return true;
  }

  static ceres::CostFunction* Create(const Law& law, const RigidBody& body,
                                     const Eigen::Vector3d& v_i,
                                     const Eigen::Vector3d& omega_i,
                                     const Scales& scales) {
    CHECK_GT(body.mass, 0.0);
    // v_i = 0 (hover) is allowed: nothing here divides by the speed; a
    // law that cannot be evaluated there returns false.
    CHECK(v_i.allFinite());
    CHECK_GT(scales.force, 0.0);
    CHECK_GT(scales.moment, 0.0);
    return new ceres::AutoDiffCostFunction<TrimEquilibriumResidual, 6, 4, 4>(
        new TrimEquilibriumResidual(law, body, v_i, omega_i, scales));
  }

 private:
  const Law law_;
  const RigidBody body_;
  const Eigen::Vector3d v_i_;
  const Eigen::Vector3d omega_i_;
  const Scales scales_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_TRIM_EQUILIBRIUM_RESIDUAL_H_
