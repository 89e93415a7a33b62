// Momentum balance of time element i, the half-impulse equations (a), (b)
// of the energy-preserving scheme (Borri, Bottasso & Montelaghi 1997, eqs.
// 1-2; docs/method.md section 3):
//   (a)  l_i - lb_i - dt/2 f_i = 0          h_i - hb_i - dt/2 m_i = 0
//   (b)  lb_{i+1} - l_i - dt/2 f_i = 0      hb_{i+1} - h_i - dt/2 m_i = 0
// with l_i = m v_i and the generalized force, constant on the element,
//   f_i = m g i_3 + alpha_mid A_bar,   m_i = alpha_mid G_bar,
//   alpha_mid = R(omega_i dt/2) alpha_i,
//   v_bar = alpha_mid^T v_i,  omega_bar = alpha_mid^T omega_i (= alpha_i^T
//   omega_i: omega_i is the rotation axis on the element),
//   v_bar_dot = alpha_mid^T [(lb_{i+1} - lb_i)/(m dt) - omega_i x v_i].
//
// Parameter blocks:
//   element  (13) [v_i, omega_i, h_i, delta_i], inertial; units [m/s],
//                 [rad/s], [kg m^2/s], controls [rad, rad, rad, -]
//   q_i       (4) alpha_i, quaternion [w, x, y, z], body -> inertial
//   pb_i      (6) [lb_i, hb_i] inertial [kg m/s, kg m^2/s]
//   pb_next   (6) [lb_{i+1}, hb_{i+1}]
// Residuals (12): (a) linear, (a) angular, (b) linear, (b) angular; linear
// parts divided by scales.linear_momentum, angular by scales.angular_momentum.
#ifndef IFD_RESIDUALS_DYNAMICS_MOMENTUM_BALANCE_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_MOMENTUM_BALANCE_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

// Mid-element attitude alpha_mid = R(omega dt/2) alpha_i, where the force
// law is evaluated (also used by the element reports, io.cc).
template <typename T>
Matrix3<T> MidElementAttitude(const T* omega, const T& dt, const T* q_i) {
  const T half_dt = T(0.5) * dt;
  const T half_rotation[3] = {omega[0] * half_dt, omega[1] * half_dt,
                              omega[2] * half_dt};
  T q_half[4], q_mid[4];
  ExpQuaternion(half_rotation, q_half);
  ComposeQuaternions(q_half, q_i, q_mid);
  return QuaternionToMatrix(q_mid);
}

// The element's generalized force (f_i, m_i), inertial components, shared by
// the residual and by the double-precision reports.
template <typename Law, typename T>
bool ElementGeneralizedForce(const Law& law, const RigidBody& body, const T& dt,
                             const T* element, const T* q_i, const T* pb_i,
                             const T* pb_next, Vector3<T>* f, Vector3<T>* m) {
  using L = ElementLayout;
  const Eigen::Map<const Vector3<T>> v(element + L::kVelocity);
  const Eigen::Map<const Vector3<T>> omega(element + L::kOmega);
  const Matrix3<T> alpha_mid = MidElementAttitude(omega.data(), dt, q_i);
  const Eigen::Map<const Vector3<T>> lb_i(pb_i + MomentumLayout::kLinear);
  const Eigen::Map<const Vector3<T>> lb_next(pb_next + MomentumLayout::kLinear);
  const Vector3<T> v_dot_i =
      (lb_next - lb_i) / (T(body.mass) * dt) - omega.cross(v);
  const Vector3<T> v_b = alpha_mid.transpose() * v;
  const Vector3<T> omega_b = alpha_mid.transpose() * omega;
  const Vector3<T> vdot_b = alpha_mid.transpose() * v_dot_i;
  Vector3<T> force_b, moment_b;
  if (!law(v_b.data(), omega_b.data(), vdot_b.data(), element + L::kDelta,
           force_b.data(), moment_b.data())) {
    return false;
  }
  *f = alpha_mid * force_b;
  (*f)[2] += T(body.mass * body.gravity);
  *m = alpha_mid * moment_b;
  return true;
}

template <typename Law>
class MomentumBalanceResidual {
 public:
  MomentumBalanceResidual(const Law& law, const RigidBody& body, double dt,
                          const Scales& scales)
      : law_(law), body_(body), dt_(dt), scales_(scales) {}

  template <typename T>
  bool operator()(const T* element, const T* q_i, const T* pb_i,
                  const T* pb_next, T* residual) const {
    return Evaluate(T(dt_), element, q_i, pb_i, pb_next, residual);
  }

  // The residual at an element length dt of the caller's (the unknown-period
  // form below).
  template <typename T>
  bool Evaluate(const T& dt, const T* element, const T* q_i, const T* pb_i,
                const T* pb_next, T* residual) const {
    using L = ElementLayout;
    Vector3<T> f, m;
    if (!ElementGeneralizedForce(law_, body_, dt, element, q_i, pb_i, pb_next,
                                 &f, &m)) {
      return false;
    }
    const Eigen::Map<const Vector3<T>> v(element + L::kVelocity);
    const Eigen::Map<const Vector3<T>> h(element + L::kH);
    const Eigen::Map<const Vector3<T>> lb_i(pb_i + MomentumLayout::kLinear);
    const Eigen::Map<const Vector3<T>> hb_i(pb_i + MomentumLayout::kAngular);
    const Eigen::Map<const Vector3<T>> lb_n(pb_next + MomentumLayout::kLinear);
    const Eigen::Map<const Vector3<T>> hb_n(pb_next + MomentumLayout::kAngular);
    const Vector3<T> l = T(body_.mass) * v;
    const T half_dt = T(0.5) * dt;
    const Vector3<T> half_f = half_dt * f;
    const Vector3<T> half_m = half_dt * m;
    const T inv_l = T(1.0 / scales_.linear_momentum);
    const T inv_h = T(1.0 / scales_.angular_momentum);
    Eigen::Map<Eigen::Matrix<T, 12, 1>> r(residual);
    r.template segment<3>(0) = (l - lb_i - half_f) * inv_l;
    r.template segment<3>(3) = (h - hb_i - half_m) * inv_h;
    r.template segment<3>(6) = (lb_n - l - half_f) * inv_l;
    r.template segment<3>(9) = (hb_n - h - half_m) * inv_h;
    return true;
  }

  static ceres::CostFunction* Create(const Law& law, const RigidBody& body,
                                     double dt, const Scales& scales) {
    CHECK_GT(dt, 0.0);
    CHECK_GT(body.mass, 0.0);
    return new ceres::AutoDiffCostFunction<
        MomentumBalanceResidual, 12, ElementLayout::kSize, 4,
        MomentumLayout::kSize, MomentumLayout::kSize>(
        new MomentumBalanceResidual(law, body, dt, scales));
  }

 private:
  const Law law_;
  const RigidBody body_;
  const double dt_;
  const Scales scales_;
};

// (a), (b) with the period T an unknown (docs/method.md section 4.3): the
// element length is dt = s T with the element's fixed fraction s of the
// period, and T is a parameter block of its own.
//
// Parameter blocks: element, q_i, pb_i, pb_next as above; period (1) T [s].
// Residuals (12) as above.
template <typename Law>
class MomentumBalancePeriodResidual {
 public:
  MomentumBalancePeriodResidual(const Law& law, const RigidBody& body,
                                double fraction, const Scales& scales)
      : balance_(law, body, fraction, scales), fraction_(fraction) {}

  template <typename T>
  bool operator()(const T* element, const T* q_i, const T* pb_i,
                  const T* pb_next, const T* period, T* residual) const {
    return balance_.Evaluate(period[0] * T(fraction_), element, q_i, pb_i,
                             pb_next, residual);
  }

  static ceres::CostFunction* Create(const Law& law, const RigidBody& body,
                                     double fraction, const Scales& scales) {
    CHECK(fraction > 0.0 && fraction <= 1.0) << fraction;
    CHECK_GT(body.mass, 0.0);
    return new ceres::AutoDiffCostFunction<
        MomentumBalancePeriodResidual, 12, ElementLayout::kSize, 4,
        MomentumLayout::kSize, MomentumLayout::kSize, 1>(
        new MomentumBalancePeriodResidual(law, body, fraction, scales));
  }

 private:
  const MomentumBalanceResidual<Law> balance_;
  const double fraction_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_MOMENTUM_BALANCE_RESIDUAL_H_
