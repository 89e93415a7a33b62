// Tests of the rotation helpers (src/core/rotation.h) against independent
// routes: Eigen's quaternions and angle-axis, the closed-form Rodrigues formula
// and hand-written elementary rotations; Jet derivatives against Ridders
// central differences (tests/testing/test_util.h).
#include "ifd/core/rotation.h"

#include <cmath>
#include <random>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/jet.h"
#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace rotation_test {
namespace {

using test::AngleAxisWxyz;
using test::CheckJacobians;
using test::EigenMatrix;
using test::Euclidean;
using test::Quaternion;
using test::RandomUnitQuaternion;
using test::RandomVector3;
using test::Skew;

// Rodrigues: R(psi) = I + sin(t)/t K + (1 - cos t)/t^2 K^2, K = [psi]x.
Eigen::Matrix3d Rodrigues(const Eigen::Vector3d& psi) {
  const double t = psi.norm();
  const Eigen::Matrix3d K = Skew(psi);
  if (t == 0.0) return Eigen::Matrix3d::Identity();
  // (1 - cos t)/t^2 written as 2 sin^2(t/2)/t^2: no cancellation for tiny t.
  const double s = std::sin(0.5 * t) / t;
  return Eigen::Matrix3d::Identity() + std::sin(t) / t * K +
         2.0 * s * s * K * K;
}

// Elementary rotations (body -> inertial, active): R1 about x, ...
Eigen::Matrix3d R1(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d R2(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Eigen::Matrix3d R3(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

double MaxAbs(const Eigen::MatrixXd& m) { return m.lpNorm<Eigen::Infinity>(); }

Eigen::Matrix3d Matrix(const Eigen::Vector4d& q) {
  return QuaternionToMatrix(q.data());
}
Eigen::Matrix3d Exp(const Eigen::Vector3d& psi) {
  return ExpMatrix(psi.data());
}
Eigen::Vector4d ExpQ(const Eigen::Vector3d& psi) {
  Eigen::Vector4d q;
  ExpQuaternion(psi.data(), q.data());
  return q;
}
Eigen::Vector3d Defect(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return OrientationDefect(a.data(), b.data());
}
Eigen::Vector3d Euler(const Eigen::Vector4d& q) {
  return QuaternionToEuler321(q.data());
}
Eigen::Vector4d FromEuler(double phi, double theta, double psi) {
  Eigen::Vector4d q;
  Euler321ToQuaternion(phi, theta, psi, q.data());
  return q;
}
double Wrap(double a) {  // a in (-pi, pi] via the helper itself
  return WrappedAngleDifference(std::sin(a), std::cos(a), 0.0);
}

// --- QuaternionToMatrix ------------------------------------------------------

TEST(QuaternionToMatrix, MatchesEigenWithScalarFirstStorage) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    // Eigen's constructor takes (w, x, y, z); its storage is [x, y, z, w].
    const Eigen::Quaterniond eq(q[0], q[1], q[2], q[3]);
    EXPECT_LT(MaxAbs(Matrix(q) - eq.toRotationMatrix()), 1e-15);
  }
}

TEST(QuaternionToMatrix, KnownQuarterTurnAboutZ) {
  // 90 deg about i_3 maps e_1 to i_2: alpha * (1,0,0) = (0,1,0).
  const Eigen::Vector4d q(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
  EXPECT_LT(
      (Matrix(q) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(),
      1e-15);
}

TEST(QuaternionToMatrix, InvariantUnderSignFlipAndScaling) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const Eigen::Matrix3d R = Matrix(q);
    EXPECT_EQ(Matrix(-q), R);  // products of negated pairs: exact
    EXPECT_LT(MaxAbs(Matrix(3.7 * q) - R), 1e-15);
    EXPECT_LT(MaxAbs(Matrix(-0.02 * q) - R), 1e-15);
    EXPECT_LT(MaxAbs(R * R.transpose() - Eigen::Matrix3d::Identity()), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  }
}

// --- ExpQuaternion / ExpMatrix ----------------------------------------------

TEST(ExpMatrix, MatchesRodriguesAndEigenAtRandomRotations) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d psi = RandomVector3(2.5, &rng);
    EXPECT_LT(MaxAbs(Exp(psi) - Rodrigues(psi)), 1e-14);
    const Eigen::Vector4d expected =
        AngleAxisWxyz(psi.norm(), psi.normalized());
    EXPECT_LT((ExpQ(psi) - expected).norm(), 1e-15);
  }
}

TEST(ExpMatrix, ZeroRotationIsIdentity) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_EQ(ExpQ(zero), Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_EQ(Exp(zero), Eigen::Matrix3d::Identity());
}

TEST(ExpMatrix, SmallRotationMatchesFirstOrder) {
  const Eigen::Vector3d psi = 1e-9 * Eigen::Vector3d(0.3, -0.8, 0.52);
  // R = I + [psi]x + O(|psi|^2); Rodrigues in the cancellation-free form.
  EXPECT_LT(MaxAbs(Exp(psi) - Rodrigues(psi)), 1e-16);
  EXPECT_LT(MaxAbs(Exp(psi) - Eigen::Matrix3d::Identity() - Skew(psi)), 1e-17);
  const Eigen::Vector4d q = ExpQ(psi);
  EXPECT_LT((q - Eigen::Vector4d(1, psi[0] / 2, psi[1] / 2, psi[2] / 2)).norm(),
            1e-17);
}

TEST(ExpMatrix, NearAndAtHalfTurn) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, -2, 0.5).normalized();
  for (double angle : {kPi - 1e-6, kPi, kPi + 1e-6}) {
    const Eigen::Vector3d psi = angle * n;
    EXPECT_LT(MaxAbs(Exp(psi) - Rodrigues(psi)), 1e-14) << angle;
    // At pi: R = 2 n n^T - I.
    if (angle == kPi) {
      EXPECT_LT(MaxAbs(Exp(psi) -
                       (2.0 * n * n.transpose() - Eigen::Matrix3d::Identity())),
                1e-15);
    }
  }
}

// d/dpsi (R(psi) v) at psi = 0 is -[v]x, and the Jet through the Taylor
// branch of ceres::AngleAxisToQuaternion must give exactly that.
TEST(ExpMatrix, JetDerivativeAtZeroIsMinusSkew) {
  using J3 = ceres::Jet<double, 3>;
  const Eigen::Vector3d v(0.7, -1.3, 2.1);
  const J3 psi[3] = {J3(0.0, 0), J3(0.0, 1), J3(0.0, 2)};
  const Matrix3<J3> R = ExpMatrix(psi);
  const Vector3<J3> Rv = R * v.cast<J3>();
  Eigen::Matrix3d d;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Rv[i].a, v[i]);
    d.row(i) = Rv[i].v.transpose();
  }
  EXPECT_LT(MaxAbs(d + Skew(v)), 1e-15);
}

TEST(ExpMatrix, JetDerivativeAtSmallRotationIsMinusSkew) {
  using J3 = ceres::Jet<double, 3>;
  const Eigen::Vector3d v(0.7, -1.3, 2.1);
  const Eigen::Vector3d p0 = 1e-9 * Eigen::Vector3d(-0.4, 0.9, 0.2);
  const J3 psi[3] = {J3(p0[0], 0), J3(p0[1], 1), J3(p0[2], 2)};
  const Vector3<J3> Rv = ExpMatrix(psi) * v.cast<J3>();
  Eigen::Matrix3d d;
  for (int i = 0; i < 3; ++i) d.row(i) = Rv[i].v.transpose();
  // The derivative is -[v]x + O(|psi|): 1e-9 away from the origin.
  EXPECT_LT(MaxAbs(d + Skew(v)), 1e-8);
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(std::isfinite(d.data()[i]));
}

// --- OrientationDefect -------------------------------------------------------

TEST(OrientationDefect, ZeroForIdenticalRotationsOfEitherSign) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    EXPECT_LT(Defect(q, q).norm(), 1e-15);
    EXPECT_LT(Defect(q, -q).norm(), 1e-15);
    EXPECT_LT(Defect(-q, q).norm(), 1e-15);
    EXPECT_LT(Defect(2.0 * q, -0.5 * q).norm(), 1e-15);
  }
}

TEST(OrientationDefect, EqualsSinThetaTimesInertialAxis) {
  std::mt19937 rng(5);
  for (double theta : {1e-3, 0.3, 1.0, 2.0, 3.0}) {
    const Eigen::Vector3d n = RandomVector3(1.0, &rng).normalized();
    const Eigen::Vector4d q_b = RandomUnitQuaternion(&rng);
    // q_a = R(theta n) q_b: the rotation from b to a, applied on the left.
    const Eigen::Vector4d q_a = test::ToWxyz(
        Eigen::Quaterniond(Eigen::AngleAxisd(theta, n)) * test::FromWxyz(q_b));
    const Eigen::Vector3d expected = std::sin(theta) * n;
    for (double sa : {1.0, -1.0}) {
      for (double sb : {1.0, -1.0}) {
        EXPECT_LT((Defect(sa * q_a, sb * q_b) - expected).norm(), 1e-15)
            << "theta " << theta;
      }
    }
    // The axial vector of the skew part of R_a R_b^T, by another route.
    const Eigen::Matrix3d S = EigenMatrix(q_a) * EigenMatrix(q_b).transpose();
    const Eigen::Matrix3d A = 0.5 * (S - S.transpose());
    EXPECT_LT(
        (Defect(q_a, q_b) - Eigen::Vector3d(A(2, 1), A(0, 2), A(1, 0))).norm(),
        1e-15);
  }
}

TEST(OrientationDefect, FirstOrderEqualsRotationVector) {
  std::mt19937 rng(6);
  const Eigen::Vector4d q_b = RandomUnitQuaternion(&rng);
  const Eigen::Vector3d direction = RandomVector3(1.0, &rng).normalized();
  for (double eps : {1e-2, 1e-4, 1e-6}) {
    const Eigen::Vector3d psi = eps * direction;
    Eigen::Vector4d q_a;
    const Eigen::Vector4d q_step = ExpQ(psi);
    ComposeQuaternions(q_step.data(), q_b.data(), q_a.data());
    // sin(t) n - t n = O(t^3).
    EXPECT_LT((Defect(q_a, q_b) - psi).norm(), eps * eps * eps / 6.0 + 1e-16);
  }
}

// --- Euler angles 3-2-1 -----------------------------------------------------

TEST(Euler321, MatrixIsR3R2R1) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const double phi = test::RandomUniform(-kPi, kPi, &rng);
    const double theta = test::RandomUniform(-1.4, 1.4, &rng);
    const double psi = test::RandomUniform(-kPi, kPi, &rng);
    const Eigen::Matrix3d expected = R3(psi) * R2(theta) * R1(phi);
    EXPECT_LT(MaxAbs(Matrix(FromEuler(phi, theta, psi)) - expected), 1e-15);
    const Eigen::Matrix3d eigen =
        (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LT(MaxAbs(expected - eigen), 1e-15);
  }
}

TEST(Euler321, RoundTrip) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d e(test::RandomUniform(-kPi, kPi, &rng),
                            test::RandomUniform(-1.5, 1.5, &rng),
                            test::RandomUniform(-kPi, kPi, &rng));
    const Eigen::Vector4d q = FromEuler(e[0], e[1], e[2]);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((Euler(q) - e).norm(), 1e-13);
    EXPECT_LT((Euler(-q) - e).norm(), 1e-13);
    EXPECT_LT((Euler(4.0 * q) - e).norm(), 1e-13);
    // And the other way round from a random rotation.
    const Eigen::Vector4d r = RandomUnitQuaternion(&rng);
    const Eigen::Vector3d er = Euler(r);
    EXPECT_LT(MaxAbs(Matrix(FromEuler(er[0], er[1], er[2])) - Matrix(r)),
              1e-14);
  }
}

TEST(Euler321, ClosedFormsOfSingleAxisRotations) {
  const double a = 0.7;
  const Eigen::Vector4d roll(std::cos(a / 2), std::sin(a / 2), 0, 0);
  const Eigen::Vector4d pitch(std::cos(a / 2), 0, std::sin(a / 2), 0);
  const Eigen::Vector4d yaw(std::cos(a / 2), 0, 0, std::sin(a / 2));
  EXPECT_LT((FromEuler(a, 0, 0) - roll).norm(), 1e-16);
  EXPECT_LT((FromEuler(0, a, 0) - pitch).norm(), 1e-16);
  EXPECT_LT((FromEuler(0, 0, a) - yaw).norm(), 1e-16);
  EXPECT_LT((Euler(roll) - Eigen::Vector3d(a, 0, 0)).norm(), 1e-15);
  EXPECT_LT((Euler(pitch) - Eigen::Vector3d(0, a, 0)).norm(), 1e-15);
  EXPECT_LT((Euler(yaw) - Eigen::Vector3d(0, 0, a)).norm(), 1e-15);
  EXPECT_LT(MaxAbs(Matrix(roll) - R1(a)), 1e-15);
  EXPECT_LT(MaxAbs(Matrix(pitch) - R2(a)), 1e-15);
  EXPECT_LT(MaxAbs(Matrix(yaw) - R3(a)), 1e-15);
  // Right wing down is positive roll: e_2 = alpha i_2 gets a +i_3 component.
  EXPECT_GT((Matrix(roll) * Eigen::Vector3d::UnitY())[2], 0.0);
  // Nose up is positive pitch: e_1 gets a -i_3 (up) component.
  EXPECT_LT((Matrix(pitch) * Eigen::Vector3d::UnitX())[2], 0.0);
}

TEST(Euler321, RollBeyondQuarterTurnAndNearHalfTurn) {
  const double theta = 0.1, psi = -0.4;
  for (double phi_deg : {100.0, 135.0, 179.0, 179.9999, 180.0, -179.9999,
                         -150.0, 200.0, 270.0, 359.0}) {
    const double phi = phi_deg * kDegree;
    const Eigen::Vector3d e = Euler(FromEuler(phi, theta, psi));
    // Roll comes back in (-pi, pi]; compare as angles.
    EXPECT_LT(std::abs(Wrap(e[0] - phi)), 1e-13) << phi_deg;
    EXPECT_GT(e[0], -kPi - 1e-15);
    EXPECT_LE(e[0], kPi + 1e-15);
    EXPECT_NEAR(e[1], theta, 1e-13) << phi_deg;
    EXPECT_NEAR(e[2], psi, 1e-13) << phi_deg;
  }
  // 200 deg of roll is reported as -160 deg.
  EXPECT_NEAR(Euler(FromEuler(200.0 * kDegree, theta, psi))[0],
              -160.0 * kDegree, 1e-13);
}

TEST(WrappedAngleDifference, AcrossThePlusMinusPiCut) {
  const double a = kPi - 0.01, b = -kPi + 0.01;
  EXPECT_NEAR(WrappedAngleDifference(std::sin(a), std::cos(a), b), -0.02,
              1e-14);
  EXPECT_NEAR(WrappedAngleDifference(std::sin(b), std::cos(b), a), 0.02, 1e-14);
  EXPECT_NEAR(WrappedAngleDifference(std::sin(0.3), std::cos(0.3), -0.2), 0.5,
              1e-15);
  EXPECT_NEAR(
      std::abs(WrappedAngleDifference(std::sin(kPi), std::cos(kPi), 0.0)), kPi,
      1e-15);
  // Homogeneous in (sin a, cos a): a positive scale does not matter.
  EXPECT_NEAR(WrappedAngleDifference(0.3 * std::sin(a), 0.3 * std::cos(a), b),
              -0.02, 1e-14);
  // Jet: d/da (a - b) = 1 across the cut.
  using J1 = ceres::Jet<double, 1>;
  const J1 ja(a, 0);
  const J1 d = WrappedAngleDifference(sin(ja), cos(ja), b);
  EXPECT_NEAR(d.a, -0.02, 1e-14);
  EXPECT_NEAR(d.v[0], 1.0, 1e-14);
}

// --- LogQuaternion -----------------------------------------------------------

TEST(LogQuaternion, InverseOfExpForBothSigns) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector3d psi = RandomVector3(1.8, &rng);
    if (psi.norm() > kPi - 1e-3) psi *= (kPi - 1e-3) / psi.norm();
    const Eigen::Vector4d q = ExpQ(psi);
    EXPECT_LT((LogQuaternion(q) - psi).norm(), 1e-14);
    EXPECT_LT((LogQuaternion(-q) - psi).norm(), 1e-14);
    EXPECT_LT((LogQuaternion(2.5 * q) - psi).norm(), 1e-14);
  }
  EXPECT_EQ(LogQuaternion(Eigen::Vector4d(1, 0, 0, 0)),
            Eigen::Vector3d::Zero());
  EXPECT_EQ(LogQuaternion(Eigen::Vector4d(-1, 0, 0, 0)),
            Eigen::Vector3d::Zero());
}

TEST(LogQuaternion, ReturnsTheShortRotation) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, 0.9, -0.3).normalized();
  for (double angle : {kPi - 1e-4, kPi + 0.5, 1.5 * kPi, 2.0 * kPi - 0.1}) {
    const Eigen::Vector3d psi = LogQuaternion(ExpQ(angle * n));
    EXPECT_LE(psi.norm(), kPi + 1e-12);
    // Same rotation.
    EXPECT_LT(MaxAbs(Exp(psi) - Exp(angle * n)), 1e-12) << angle;
    const double short_angle = angle <= kPi ? angle : 2.0 * kPi - angle;
    EXPECT_NEAR(psi.norm(), short_angle, 1e-10) << angle;
  }
  // Exactly pi: either +pi n or -pi n is the same rotation.
  const Eigen::Vector3d psi =
      LogQuaternion(Eigen::Vector4d(0, n[0], n[1], n[2]));
  EXPECT_NEAR(psi.norm(), kPi, 1e-14);
  EXPECT_NEAR(std::abs(psi.normalized().dot(n)), 1.0, 1e-14);
}

// --- Jet derivatives of the helpers against numeric differentiation --------

struct MatrixOfQuaternion {
  template <typename T>
  bool operator()(const T* q, T* r) const {
    const Matrix3<T> R = QuaternionToMatrix(q);
    for (int k = 0; k < 9; ++k) r[k] = R.data()[k];
    return true;
  }
};
struct ExpMatrixOfVector {
  template <typename T>
  bool operator()(const T* psi, T* r) const {
    const Matrix3<T> R = ExpMatrix(psi);
    for (int k = 0; k < 9; ++k) r[k] = R.data()[k];
    return true;
  }
};
struct ExpQuaternionOfVector {
  template <typename T>
  bool operator()(const T* psi, T* r) const {
    ExpQuaternion(psi, r);
    return true;
  }
};
struct DefectOfPair {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const Vector3<T> d = OrientationDefect(a, b);
    for (int k = 0; k < 3; ++k) r[k] = d[k];
    return true;
  }
};
struct EulerOfQuaternion {
  template <typename T>
  bool operator()(const T* q, T* r) const {
    const Vector3<T> e = QuaternionToEuler321(q);
    for (int k = 0; k < 3; ++k) r[k] = e[k];
    return true;
  }
};
struct QuaternionOfEuler {
  template <typename T>
  bool operator()(const T* e, T* q) const {
    Euler321ToQuaternion(e[0], e[1], e[2], q);
    return true;
  }
};
struct WrappedDifferenceOfAngle {
  double b;
  template <typename T>
  bool operator()(const T* a, T* r) const {
    using std::cos;
    using std::sin;
    r[0] = WrappedAngleDifference(sin(a[0]), cos(a[0]), b);
    return true;
  }
};

TEST(RotationJets, QuaternionToMatrixAmbientAndTangent) {
  ceres::AutoDiffCostFunction<MatrixOfQuaternion, 9, 4> cost(
      new MatrixOfQuaternion);
  std::mt19937 rng(10);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const Eigen::Vector4d q_scaled = 1.7 * q;
    EXPECT_TRUE(CheckJacobians(cost, {q.data()}, {Quaternion()}));
    EXPECT_TRUE(CheckJacobians(cost, {q_scaled.data()}, {Euclidean()}));
  }
  const Eigen::Vector4d identity(1, 0, 0, 0), minus_identity(-1, 0, 0, 0);
  EXPECT_TRUE(CheckJacobians(cost, {identity.data()}, {Quaternion()}));
  EXPECT_TRUE(CheckJacobians(cost, {minus_identity.data()}, {Quaternion()}));
  EXPECT_TRUE(CheckJacobians(cost, {identity.data()}, {Euclidean()}));
}

// Homogeneous of degree 0 in q: the Jet derivative along q itself vanishes.
TEST(RotationJets, NoDerivativeAlongTheQuaternion) {
  using J1 = ceres::Jet<double, 1>;
  std::mt19937 rng(11);
  const Eigen::Vector4d q = 1.3 * RandomUnitQuaternion(&rng);
  const Eigen::Vector4d other = RandomUnitQuaternion(&rng);
  J1 qj[4], oj[4];
  for (int k = 0; k < 4; ++k) {
    qj[k] = J1(q[k]);
    qj[k].v[0] = q[k];  // direction d q = q
    oj[k] = J1(other[k]);
  }
  const Matrix3<J1> R = QuaternionToMatrix(qj);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(R.data()[k].v[0], 0.0, 1e-14);
  const Vector3<J1> d = OrientationDefect(qj, oj);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d[k].v[0], 0.0, 1e-14);
  const Vector3<J1> e = QuaternionToEuler321(qj);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k].v[0], 0.0, 1e-14);
}

TEST(RotationJets, ExpAtRandomZeroSmallAndHalfTurn) {
  ceres::AutoDiffCostFunction<ExpMatrixOfVector, 9, 3> mat(
      new ExpMatrixOfVector);
  ceres::AutoDiffCostFunction<ExpQuaternionOfVector, 4, 3> quat(
      new ExpQuaternionOfVector);
  std::mt19937 rng(12);
  std::vector<Eigen::Vector3d> points = {
      Eigen::Vector3d::Zero(), 1e-9 * Eigen::Vector3d(0.3, -0.8, 0.5),
      (kPi - 1e-6) * Eigen::Vector3d(1, 2, -2) / 3.0,
      kPi * Eigen::Vector3d(0, 0, 1)};
  for (int trial = 0; trial < 5; ++trial) {
    points.push_back(RandomVector3(2.0, &rng));
  }
  for (const Eigen::Vector3d& psi : points) {
    EXPECT_TRUE(CheckJacobians(mat, {psi.data()}, {Euclidean()}))
        << psi.transpose();
    EXPECT_TRUE(CheckJacobians(quat, {psi.data()}, {Euclidean()}))
        << psi.transpose();
  }
}

TEST(RotationJets, OrientationDefect) {
  ceres::AutoDiffCostFunction<DefectOfPair, 3, 4, 4> cost(new DefectOfPair);
  std::mt19937 rng(13);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector4d a = RandomUnitQuaternion(&rng);
    const Eigen::Vector4d b = RandomUnitQuaternion(&rng);
    const Eigen::Vector4d minus_a = -a;
    EXPECT_TRUE(CheckJacobians(cost, {a.data(), b.data()},
                               {Quaternion(), Quaternion()}));
    EXPECT_TRUE(
        CheckJacobians(cost, {a.data(), b.data()}, {Euclidean(), Euclidean()}));
    // At the solution, of either sign: tangent Jacobians are +-I (the
    // half-angle tangent of the manifold doubles them: d defect / d delta
    // = 2 I for q_a, -2 I for q_b).
    EXPECT_TRUE(CheckJacobians(cost, {a.data(), a.data()},
                               {Quaternion(), Quaternion()}));
    EXPECT_TRUE(CheckJacobians(cost, {a.data(), minus_a.data()},
                               {Quaternion(), Quaternion()}));
  }
  // The value of the tangent Jacobian at the solution, explicitly.
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  double ja[12], jb[12], r[3];
  double* jac[2] = {ja, jb};
  const double* params[2] = {q.data(), q.data()};
  ASSERT_TRUE(cost.Evaluate(params, r, jac));
  double plus[12];
  ASSERT_TRUE(Quaternion()->PlusJacobian(q.data(), plus));
  const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> Ja(ja);
  const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> Jb(jb);
  const Eigen::Map<const Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> P(plus);
  EXPECT_LT(MaxAbs(Ja * P - 2.0 * Eigen::Matrix3d::Identity()), 1e-14);
  EXPECT_LT(MaxAbs(Jb * P + 2.0 * Eigen::Matrix3d::Identity()), 1e-14);
}

TEST(RotationJets, EulerAngles) {
  ceres::AutoDiffCostFunction<EulerOfQuaternion, 3, 4> to_euler(
      new EulerOfQuaternion);
  ceres::AutoDiffCostFunction<QuaternionOfEuler, 4, 3> from_euler(
      new QuaternionOfEuler);
  std::mt19937 rng(14);
  for (int trial = 0; trial < 5; ++trial) {
    // Away from gimbal lock and from the +-180 deg cut of roll and yaw.
    const Eigen::Vector3d e(test::RandomUniform(-3.0, 3.0, &rng),
                            test::RandomUniform(-1.2, 1.2, &rng),
                            test::RandomUniform(-3.0, 3.0, &rng));
    const Eigen::Vector4d q = FromEuler(e[0], e[1], e[2]);
    EXPECT_TRUE(CheckJacobians(to_euler, {q.data()}, {Quaternion()}));
    EXPECT_TRUE(CheckJacobians(to_euler, {q.data()}, {Euclidean()}));
    EXPECT_TRUE(CheckJacobians(from_euler, {e.data()}, {Euclidean()}));
  }
  const Eigen::Vector4d identity(1, 0, 0, 0);
  EXPECT_TRUE(CheckJacobians(to_euler, {identity.data()}, {Quaternion()}));
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_TRUE(CheckJacobians(from_euler, {zero.data()}, {Euclidean()}));
}

TEST(RotationJets, WrappedAngleDifferenceAcrossTheCut) {
  for (double b : {-kPi + 0.01, 0.0, 2.0}) {
    ceres::AutoDiffCostFunction<WrappedDifferenceOfAngle, 1, 1> cost(
        new WrappedDifferenceOfAngle{b});
    // Keep a - b away from the cut at +-pi so that central differences stay
    // on one branch; a itself sits at +-pi - 0.01.
    for (double a : {kPi - 0.01, -kPi + 0.02, 0.4}) {
      if (std::abs(Wrap(a - b)) > kPi - 0.1) continue;
      EXPECT_TRUE(CheckJacobians(cost, {&a}, {Euclidean()})) << a << " " << b;
    }
  }
}

}  // namespace
}  // namespace rotation_test
}  // namespace ifd
