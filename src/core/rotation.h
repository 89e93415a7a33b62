// Templated, Jet-safe rotation helpers (see notation.h for conventions).
//
// Quaternions are [w, x, y, z], body -> inertial. All functions accept a
// quaternion of any non-zero norm and treat it as the rotation it represents
// (formulas are homogeneous in q), so they are exactly invariant to q -> -q
// and insensitive to round-off drift of the norm.
#ifndef IFD_CORE_ROTATION_H_
#define IFD_CORE_ROTATION_H_

#include <cmath>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/jet.h"
#include "ceres/rotation.h"

namespace ifd {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

// Rotation matrix alpha of q (body -> inertial), homogeneous form
// alpha = [ (w^2+x^2-y^2-z^2)  2(xy-wz)  2(xz+wy) ; ... ] / |q|^2.
template <typename T>
Matrix3<T> QuaternionToMatrix(const T* q) {
  const T& w = q[0];
  const T& x = q[1];
  const T& y = q[2];
  const T& z = q[3];
  const T ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  const T inv = T(1.0) / (ww + xx + yy + zz);
  Matrix3<T> R;
  R(0, 0) = (ww + xx - yy - zz) * inv;
  R(0, 1) = T(2.0) * (x * y - w * z) * inv;
  R(0, 2) = T(2.0) * (x * z + w * y) * inv;
  R(1, 0) = T(2.0) * (x * y + w * z) * inv;
  R(1, 1) = (ww - xx + yy - zz) * inv;
  R(1, 2) = T(2.0) * (y * z - w * x) * inv;
  R(2, 0) = T(2.0) * (x * z - w * y) * inv;
  R(2, 1) = T(2.0) * (y * z + w * x) * inv;
  R(2, 2) = (ww - xx - yy + zz) * inv;
  return R;
}

// Exponential map: unit quaternion of the rotation vector psi (angle |psi|
// about psi/|psi|). Uses ceres::AngleAxisToQuaternion, whose Taylor branch
// at psi = 0 has the exact derivative (the audited guard of the project).
template <typename T>
void ExpQuaternion(const T* psi, T* q) {
  ceres::AngleAxisToQuaternion(psi, q);
}

// R(psi) as a matrix.
template <typename T>
Matrix3<T> ExpMatrix(const T* psi) {
  T q[4];
  ExpQuaternion(psi, q);
  return QuaternionToMatrix(q);
}

// Quaternion product z = a * b (rotation b first, then a).
template <typename T>
void ComposeQuaternions(const T* a, const T* b, T* z) {
  ceres::QuaternionProduct(a, b, z);
}

// Sign-invariant SO(3) defect of q_a against q_b:
//   d = q_a * conj(q_b),   defect = 2 d_w d_vec / |d|^2 = sin(theta) n,
// the axial vector of the skew part of R_a R_b^T, in inertial components
// (theta, n: angle and axis of the rotation from b to a). It equals the
// rotation vector to first order, is smooth, and is unchanged by q_a -> -q_a
// or q_b -> -q_b. At theta = pi it vanishes (sin pi = 0): a half-turn
// mismatch is not seen, so it must only be used where the two orientations
// are already within a quarter turn (consecutive nodes of a time grid, a trim
// continued from its neighbour), as everywhere in this project.
template <typename T>
Vector3<T> OrientationDefect(const T* q_a, const T* q_b) {
  const T qb_conj[4] = {q_b[0], -q_b[1], -q_b[2], -q_b[3]};
  T d[4];
  ceres::QuaternionProduct(q_a, qb_conj, d);
  const T scale =
      T(2.0) * d[0] / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
  return Vector3<T>(scale * d[1], scale * d[2], scale * d[3]);
}

// Aerospace 3-2-1 Euler angles (psi, theta, phi) of q. Returned as
// (phi, theta, psi) = (roll, pitch, yaw) in e[0], e[1], e[2].
// theta = asin(-alpha_31) is singular at +/-90 deg (gimbal lock); the
// maneuvers of this project stay far from it.
template <typename T>
Vector3<T> QuaternionToEuler321(const T* q) {
  using std::asin;
  using std::atan2;
  const Matrix3<T> R = QuaternionToMatrix(q);
  Vector3<T> e;
  e[0] = atan2(R(2, 1), R(2, 2));  // phi
  e[1] = asin(-R(2, 0));           // theta
  e[2] = atan2(R(1, 0), R(0, 0));  // psi
  return e;
}

// Quaternion of 3-2-1 Euler angles: q = q3(psi) * q2(theta) * q1(phi).
template <typename T>
void Euler321ToQuaternion(const T& phi, const T& theta, const T& psi, T* q) {
  using std::cos;
  using std::sin;
  const T cr = cos(phi / T(2.0)), sr = sin(phi / T(2.0));
  const T cp = cos(theta / T(2.0)), sp = sin(theta / T(2.0));
  const T cy = cos(psi / T(2.0)), sy = sin(psi / T(2.0));
  q[0] = cy * cp * cr + sy * sp * sr;
  q[1] = cy * cp * sr - sy * sp * cr;
  q[2] = cy * sp * cr + sy * cp * sr;
  q[3] = sy * cp * cr - cy * sp * sr;
}

// Wrap-safe angle difference a - b in (-pi, pi], written from the sines and
// cosines: atan2(sin a cos b - cos a sin b, cos a cos b + sin a sin b).
template <typename T>
T WrappedAngleDifference(const T& sin_a, const T& cos_a, double b) {
  using std::atan2;
  const double cb = std::cos(b), sb = std::sin(b);
  return atan2(sin_a * cb - cos_a * sb, cos_a * cb + sin_a * sb);
}

// Logarithm of a rotation (double only; for building guesses and reports):
// the rotation vector of q, with |psi| <= pi whichever sign q has.
inline Eigen::Vector3d LogQuaternion(const Eigen::Vector4d& q_in) {
  Eigen::Vector4d q = q_in.normalized();
  if (q[0] < 0.0) q = -q;
  Eigen::Vector3d psi;
  ceres::QuaternionToAngleAxis(q.data(), psi.data());
  return psi;
}

}  // namespace ifd

#endif  // IFD_CORE_ROTATION_H_
