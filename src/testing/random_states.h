// Test helpers (installed): seeded random numbers, unit quaternions and
// vectors, conversions between our [w, x, y, z] storage and Eigen::Quaterniond,
// and the parameter blocks of src/core/notation.h filled from physical
// quantities.
#ifndef IFD_TESTING_RANDOM_STATES_H_
#define IFD_TESTING_RANDOM_STATES_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ifd/core/notation.h"

namespace ifd {
namespace test {

// ---------------------------------------------------------------------------
// Random numbers (seeded by the caller; reproducible on one standard library).

inline double RandomUniform(double lo, double hi, std::mt19937* rng) {
  return std::uniform_real_distribution<double>(lo, hi)(*rng);
}

// Entries uniform in [lo, hi].
inline Eigen::VectorXd RandomVector(int n, double lo, double hi,
                                    std::mt19937* rng) {
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = RandomUniform(lo, hi, rng);
  return v;
}

// Entries uniform in [-scale, scale].
inline Eigen::Vector3d RandomVector3(double scale, std::mt19937* rng) {
  return RandomVector(3, -scale, scale, rng);
}

// Unit quaternion [w, x, y, z], uniform on SO(3) (normalized Gaussian).
inline Eigen::Vector4d RandomUnitQuaternion(std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector4d q;
  do {
    for (int k = 0; k < 4; ++k) q[k] = normal(*rng);
  } while (q.norm() < 1e-3);
  return q.normalized();
}

// ---------------------------------------------------------------------------
// Eigen <-> [w, x, y, z].

inline Eigen::Vector4d ToWxyz(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}
inline Eigen::Quaterniond FromWxyz(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
// Quaternion of angle `angle` about the unit vector `axis`, [w, x, y, z].
inline Eigen::Vector4d AngleAxisWxyz(double angle,
                                     const Eigen::Vector3d& axis) {
  return ToWxyz(Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)));
}
// Attitude of 3-2-1 Euler angles built with Eigen alone (an independent
// route to src/core/rotation.h): R3(psi) R2(theta) R1(phi), [w, x, y, z].
inline Eigen::Vector4d Euler321Wxyz(double phi, double theta, double psi) {
  return ToWxyz(
      Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX())));
}
// Quaternion of a rotation vector psi built with Eigen alone.
inline Eigen::Vector4d RotationVectorWxyz(const Eigen::Vector3d& psi) {
  const double angle = psi.norm();
  if (angle == 0.0) return Eigen::Vector4d(1, 0, 0, 0);
  return AngleAxisWxyz(angle, psi / angle);
}
// Rotation matrix of [w, x, y, z] computed by Eigen.
inline Eigen::Matrix3d EigenMatrix(const Eigen::Vector4d& q) {
  return FromWxyz(q).normalized().toRotationMatrix();
}

// Skew matrix [v]x, [v]x a = v x a.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return s;
}

// ---------------------------------------------------------------------------
// Parameter blocks (layouts of src/core/notation.h).

using ElementBlock = Eigen::Matrix<double, ElementLayout::kSize, 1>;
using MomentumBlock = Eigen::Matrix<double, MomentumLayout::kSize, 1>;

inline ElementBlock MakeElement(const Eigen::Vector3d& v,
                                const Eigen::Vector3d& omega,
                                const Eigen::Vector3d& h,
                                const Eigen::Vector4d& delta) {
  ElementBlock e;
  e.segment<3>(ElementLayout::kVelocity) = v;
  e.segment<3>(ElementLayout::kOmega) = omega;
  e.segment<3>(ElementLayout::kH) = h;
  e.segment<4>(ElementLayout::kDelta) = delta;
  return e;
}

// An element block with the velocity `v` and random omega, h and controls
// of A-4D-like magnitudes (for functors of the velocity alone).
inline ElementBlock ElementWithVelocity(const Eigen::Vector3d& v,
                                        std::mt19937* rng) {
  return MakeElement(v, RandomVector3(1.0, rng), RandomVector3(3e4, rng),
                     RandomVector(4, -0.1, 0.5, rng));
}

// An element block with the controls `delta` and random v, omega, h of
// A-4D-like magnitudes (for functors of the controls alone).
inline ElementBlock ElementWithControls(const Eigen::Vector4d& delta,
                                        std::mt19937* rng) {
  return MakeElement(RandomVector3(250.0, rng), RandomVector3(1.0, rng),
                     RandomVector3(3e4, rng), delta);
}

inline MomentumBlock MakeMomenta(const Eigen::Vector3d& lb,
                                 const Eigen::Vector3d& hb) {
  MomentumBlock p;
  p.segment<3>(MomentumLayout::kLinear) = lb;
  p.segment<3>(MomentumLayout::kAngular) = hb;
  return p;
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTING_RANDOM_STATES_H_
