#include "ifd/element/element_jacobian.h"

#include <cmath>

#include "Eigen/Core"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"

namespace ifd {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using RowMajor = Eigen::Matrix<double, kElementEquationRows,
                               ElementColumns::kSize, Eigen::RowMajor>;

Mat3 Cross(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return m;
}

}  // namespace

Mat3 LeftJacobianSO3(const Vec3& phi) {
  const double t2 = phi.squaredNorm();
  double a, b;  // (1 - cos t)/t^2, (t - sin t)/t^3
  if (t2 < 1e-8) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    const double t = std::sqrt(t2);
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Mat3 k = Cross(phi);
  return Mat3::Identity() + a * k + b * k * k;
}

namespace {

using C = ElementColumns;
using L = ElementLayout;
// The columns of the generalized force's derivatives: w = [v (3),
// omega (3), delta (4), d_i (3), lb_i (3), lb_n (3)] (19).
enum { kV = 0, kW = 3, kD = 6, kQi = 10, kLi = 13, kLn = 16, kNw = 19 };
using ForceColumns = Eigen::Matrix<double, 3, kNw>;

// What the element's rows are made of: its blocks' values, the rotations
// R_i, R_n, R(omega dt / 2), R(omega dt) and alpha_mid = R(omega dt / 2) R_i.
struct ElementValues {
  ElementValues(double dt, const ElementBlocks& blocks)
      : dt(dt),
        v(blocks.element + L::kVelocity),
        omega(blocks.element + L::kOmega),
        h(blocks.element + L::kH),
        lb_i(blocks.pb_i + MomentumLayout::kLinear),
        lb_n(blocks.pb_next + MomentumLayout::kLinear),
        r_i(QuaternionToMatrix(blocks.q_i)),
        r_n(QuaternionToMatrix(blocks.q_next)),
        psi(0.5 * dt * omega),
        phi(dt * omega),
        half(ExpMatrix(psi.data())),
        step(ExpMatrix(phi.data())),
        a(half * r_i),
        delta(blocks.element + L::kDelta) {}
  const double dt;
  const Eigen::Map<const Vec3> v, omega, h, lb_i, lb_n;
  const Mat3 r_i, r_n;
  const Vec3 psi;  // half step
  const Vec3 phi;  // full step
  const Mat3 half, step, a;
  const Eigen::Map<const Eigen::Vector4d> delta;
};

// The derivatives of the inertial force f = A F + m g i_3 and moment
// m = A G over w, through the force law's Jacobian at the body-frame
// arguments y = alpha_mid^T [v, omega, u] and delta, u = (lb_n - lb_i) /
// (m dt) - omega x v; the rotation enters through c = c_omega d_omega +
// c_d d_i. False where the law cannot be evaluated.
bool ForceJacobians(const AircraftModel& model, const ElementValues& e,
                    ForceColumns* df, ForceColumns* dm) {
  const double mass = model.body().mass;
  const double dt = e.dt;
  const Mat3& a = e.a;
  const Vec3 u = (e.lb_n - e.lb_i) / (mass * dt) - e.omega.cross(e.v);
  Eigen::Matrix<double, 13, 1> y;
  y << a.transpose() * e.v, a.transpose() * e.omega, a.transpose() * u, e.delta;
  Eigen::Matrix<double, 6, 1> fg;
  Eigen::Matrix<double, 6, 13, Eigen::RowMajor> law;
  if (!model.BodyForcesJacobian(y.data(), y.data() + 3, y.data() + 6,
                                y.data() + 9, fg.data(), law.data())) {
    return false;
  }
  const Mat3 c_omega = LeftJacobianSO3(e.psi) * (0.5 * dt);
  const Mat3 c_d = 2.0 * e.half;
  const Mat3 at = a.transpose();
  Eigen::Matrix<double, 13, kNw> dy = Eigen::Matrix<double, 13, kNw>::Zero();
  const Mat3 dvb_dc = at * Cross(e.v);
  const Mat3 dwb_dc = at * Cross(e.omega);
  const Mat3 dub_dc = at * Cross(u);
  dy.block<3, 3>(0, kV) = at;
  dy.block<3, 3>(0, kW) = dvb_dc * c_omega;
  dy.block<3, 3>(0, kQi) = dvb_dc * c_d;
  dy.block<3, 3>(3, kW) = at + dwb_dc * c_omega;
  dy.block<3, 3>(3, kQi) = dwb_dc * c_d;
  dy.block<3, 3>(6, kV) = -at * Cross(e.omega);
  dy.block<3, 3>(6, kW) = at * Cross(e.v) + dub_dc * c_omega;
  dy.block<3, 3>(6, kQi) = dub_dc * c_d;
  dy.block<3, 3>(6, kLi) = -at / (mass * dt);
  dy.block<3, 3>(6, kLn) = at / (mass * dt);
  dy.block<4, 4>(9, kD).setIdentity();
  const Eigen::Matrix<double, 6, kNw> dfg_body = law * dy;
  const Mat3 f_cross = Cross(a * fg.head<3>());
  const Mat3 m_cross = Cross(a * fg.tail<3>());
  *df = a * dfg_body.topRows<3>();
  *dm = a * dfg_body.bottomRows<3>();
  df->block<3, 3>(0, kW) -= f_cross * c_omega;
  df->block<3, 3>(0, kQi) -= f_cross * c_d;
  dm->block<3, 3>(0, kW) -= m_cross * c_omega;
  dm->block<3, 3>(0, kQi) -= m_cross * c_d;
  return true;
}

// (a), (b): rows 0-2 (a) linear, 3-5 (a) angular, 6-8 (b) linear, 9-11
// (b) angular; each minus dt/2 times the force (or moment) derivative,
// plus the momentum terms (a) l - lb_i, h - hb_i; (b) lb_n - l, hb_n - h.
void MomentumBalanceRows(double dt, double mass, const Scales& scales,
                         const ForceColumns& df, const ForceColumns& dm,
                         RowMajor* j) {
  const Mat3 eye = Mat3::Identity();
  const double inv_l = 1.0 / scales.linear_momentum;
  const double inv_h = 1.0 / scales.angular_momentum;
  for (int part = 0; part < 4; ++part) {
    const int row = 3 * part;
    const bool linear = part % 2 == 0;
    const double inv = linear ? inv_l : inv_h;
    const ForceColumns d = -0.5 * dt * inv * (linear ? df : dm);
    j->block<3, 3>(row, C::kElement + L::kVelocity) = d.block<3, 3>(0, kV);
    j->block<3, 3>(row, C::kElement + L::kOmega) = d.block<3, 3>(0, kW);
    j->block<3, 4>(row, C::kElement + L::kDelta) = d.block<3, 4>(0, kD);
    j->block<3, 3>(row, C::kNode + C::kAttitude) = d.block<3, 3>(0, kQi);
    j->block<3, 3>(row, C::kNode + C::kMomenta + MomentumLayout::kLinear) =
        d.block<3, 3>(0, kLi);
    j->block<3, 3>(row, C::kNextNode + C::kMomenta + MomentumLayout::kLinear) =
        d.block<3, 3>(0, kLn);
  }
  j->block<3, 3>(0, C::kElement + L::kVelocity) += mass * inv_l * eye;
  j->block<3, 3>(0, C::kNode + C::kMomenta + MomentumLayout::kLinear) -=
      inv_l * eye;
  j->block<3, 3>(3, C::kElement + L::kH) += inv_h * eye;
  j->block<3, 3>(3, C::kNode + C::kMomenta + MomentumLayout::kAngular) -=
      inv_h * eye;
  j->block<3, 3>(6, C::kElement + L::kVelocity) -= mass * inv_l * eye;
  j->block<3, 3>(6, C::kNextNode + C::kMomenta + MomentumLayout::kLinear) +=
      inv_l * eye;
  j->block<3, 3>(9, C::kElement + L::kH) -= inv_h * eye;
  j->block<3, 3>(9, C::kNextNode + C::kMomenta + MomentumLayout::kAngular) +=
      inv_h * eye;
}

// (c) (x_n - x_i - dt v) / (V dt); (d) the defect of R_n against
// R(omega dt) R_i; (e) J_bar R_i^T omega - 1/2 (R_i^T + R_n^T) h.
void KinematicsRows(const ElementValues& e, const RigidBody& body,
                    const Scales& scales, RowMajor* j) {
  const Mat3 eye = Mat3::Identity();
  const double dt = e.dt;
  const double inv_x = 1.0 / (scales.speed * dt);
  j->block<3, 3>(12, C::kElement + L::kVelocity) = -dt * inv_x * eye;
  j->block<3, 3>(12, C::kNode + C::kPosition) = -inv_x * eye;
  j->block<3, 3>(12, C::kNextNode + C::kPosition) = inv_x * eye;

  const double inv_angle = 1.0 / scales.angle;
  const Mat3 d_mat = e.r_n * (e.step * e.r_i).transpose();
  const double trace = d_mat.trace();
  const Mat3 left = trace * eye - d_mat;
  const Mat3 right = trace * eye - d_mat.transpose();
  j->block<3, 3>(15, C::kNextNode + C::kAttitude) = inv_angle * left;
  j->block<3, 3>(15, C::kNode + C::kAttitude) = -inv_angle * right * e.step;
  j->block<3, 3>(15, C::kElement + L::kOmega) =
      (-0.5 * dt * inv_angle) * right * LeftJacobianSO3(e.phi);

  const double inv_h = 1.0 / scales.angular_momentum;
  const Mat3& inertia = body.inertia;
  j->block<3, 3>(18, C::kElement + L::kOmega) =
      inv_h * inertia * e.r_i.transpose();
  j->block<3, 3>(18, C::kElement + L::kH) =
      -0.5 * inv_h * (e.r_i.transpose() + e.r_n.transpose());
  j->block<3, 3>(18, C::kNode + C::kAttitude) =
      (2.0 * inv_h) * (inertia * e.r_i.transpose() * Cross(e.omega) -
                       0.5 * e.r_i.transpose() * Cross(e.h));
  j->block<3, 3>(18, C::kNextNode + C::kAttitude) =
      -inv_h * e.r_n.transpose() * Cross(e.h);
}

}  // namespace

bool ElementEquationsJacobian(const AircraftModel& model, double dt,
                              const ElementBlocks& blocks, int ld,
                              double* jacobian) {
  const ElementValues e(dt, blocks);
  ForceColumns df, dm;
  if (!ForceJacobians(model, e, &df, &dm)) return false;
  RowMajor j = RowMajor::Zero();
  MomentumBalanceRows(dt, model.body().mass, model.scales(), df, dm, &j);
  KinematicsRows(e, model.body(), model.scales(), &j);
  for (int r = 0; r < kElementEquationRows; ++r) {
    for (int c = 0; c < C::kSize; ++c) jacobian[r * ld + c] = j(r, c);
  }
  return true;
}

}  // namespace ifd
