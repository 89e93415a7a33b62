// Tests of the prescribed roll angle
// (residuals/constraints/roll_angle_residual.h): r = wrap(phi(alpha) -
// phi_ref), wrap-safe and sign-invariant. Attitudes are built with Eigen's
// AngleAxis products R3(psi) R2(theta) R1(phi).
#include "ifd/residuals/constraints/roll_angle_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace roll_angle_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::EvaluateResidual;
using test::Quaternion;
using test::RandomUniform;
using test::RandomUnitQuaternion;

const std::vector<const ceres::Manifold*> kManifolds = {Quaternion()};

Eigen::Vector4d Attitude(double phi, double theta, double psi) {
  return test::Euler321Wxyz(phi, theta, psi);
}

double Residual(double phi_ref, const Eigen::Vector4d& q,
                const Scales& scales = Scales()) {
  std::unique_ptr<ceres::CostFunction> cost(
      RollAngleResidual::Create(phi_ref, scales));
  return EvaluateResidual(*cost, {q.data()})[0];
}

// 1. Zero at the prescribed roll, any pitch and yaw, any turn count, either
// quaternion sign.
TEST(RollAngleResidual, ZeroAtPrescribedRoll) {
  std::mt19937 rng(600);
  for (int trial = 0; trial < 20; ++trial) {
    const double phi = RandomUniform(-kPi, kPi, &rng);
    const double theta = RandomUniform(-1.4, 1.4, &rng);
    const double psi = RandomUniform(-kPi, kPi, &rng);
    const Eigen::Vector4d q = Attitude(phi, theta, psi);
    EXPECT_LT(std::abs(Residual(phi, q)), 1e-14);
    EXPECT_LT(std::abs(Residual(phi, -q)), 1e-14);
    EXPECT_LT(std::abs(Residual(phi + 2.0 * kPi, q)), 1e-14);
    EXPECT_LT(std::abs(Residual(phi - 4.0 * kPi, -q)), 1e-13);
  }
}

// A 360 deg roll: the reference phi(t) of the straight roll runs from 0 to
// 2 pi; the residual stays zero along it (no jump at 180 deg).
TEST(RollAngleResidual, ZeroAlongAFullRoll) {
  for (int k = 0; k <= 36; ++k) {
    const double phi = 2.0 * kPi * k / 36.0;
    const Eigen::Vector4d q = Attitude(phi, 0.05, 0.02);
    EXPECT_LT(std::abs(Residual(phi, q)), 1e-14) << k;
  }
}

TEST(RollAngleResidual, ResidualIsTheWrappedScaledDifference) {
  Scales scales;
  scales.angle = 0.25;
  const Eigen::Vector4d q = Attitude(0.6, 0.1, -0.3);
  EXPECT_NEAR(Residual(0.5, q, scales), 0.1 / 0.25, 1e-14);
  EXPECT_NEAR(Residual(0.7, q, scales), -0.1 / 0.25, 1e-14);
  // Across the +-180 deg cut: roll 179 deg against -179 deg is -2 deg.
  const Eigen::Vector4d q179 = Attitude(179.0 * kDegree, 0.1, -0.3);
  EXPECT_NEAR(Residual(-179.0 * kDegree, q179), -2.0 * kDegree, 1e-14);
  EXPECT_NEAR(Residual(-179.0 * kDegree, -q179), -2.0 * kDegree, 1e-14);
  const Eigen::Vector4d qm179 = Attitude(-179.0 * kDegree, 0.1, -0.3);
  EXPECT_NEAR(Residual(179.0 * kDegree, qm179), 2.0 * kDegree, 1e-14);
}

// 2. Jacobians at random points (reference within 1 rad of the roll, away
// from the residual's own +-pi cut).
TEST(RollAngleResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(601);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const double phi = QuaternionToEuler321(q.data())[0];
    if (std::abs(QuaternionToEuler321(q.data())[1]) > 1.3) continue;
    std::unique_ptr<ceres::CostFunction> cost(RollAngleResidual::Create(
        phi + RandomUniform(-1.0, 1.0, &rng), Scales()));
    EXPECT_TRUE(CheckJacobians(*cost, {q.data()}, kManifolds));
  }
}

// The tangent derivative is the roll rate response: a left (inertial)
// rotation by 2 d about i_1 at wings-level, zero pitch and yaw rolls by 2 d.
TEST(RollAngleResidual, TangentJacobianAtIdentity) {
  std::unique_ptr<ceres::CostFunction> cost(
      RollAngleResidual::Create(0.0, Scales()));
  const Eigen::Vector4d q(1, 0, 0, 0);
  double jac[4], r[1], plus[12];
  double* jacobians[1] = {jac};
  const double* params[1] = {q.data()};
  ASSERT_TRUE(cost->Evaluate(params, r, jacobians));
  ASSERT_TRUE(Quaternion()->PlusJacobian(q.data(), plus));
  const Eigen::Map<const Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> P(plus);
  const Eigen::RowVector3d tangent =
      Eigen::Map<const Eigen::RowVector4d>(jac) * P;
  EXPECT_LT((tangent - Eigen::RowVector3d(2, 0, 0)).norm(), 1e-15);
}

// 3. Degenerate: identity attitude, sign flip, at and across +-180 deg.
TEST(RollAngleResidual, IdentitySignFlipAndHalfTurn) {
  struct Point {
    double phi, phi_ref;
  };
  for (const Point& p :
       {Point{0.0, 0.0}, Point{0.0, 0.3}, Point{kPi, kPi},
        Point{kPi - 1e-4, -kPi + 1e-4}, Point{-kPi + 1e-4, kPi - 1e-4},
        Point{kPi, -kPi + 0.2}}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RollAngleResidual::Create(p.phi_ref, Scales()));
    for (const Eigen::Vector4d& q :
         {Attitude(p.phi, 0.0, 0.0), Attitude(p.phi, 0.08, -0.4)}) {
      const Eigen::Vector4d minus_q = -q;
      EXPECT_EQ(EvaluateResidual(*cost, {q.data()})[0],
                EvaluateResidual(*cost, {minus_q.data()})[0]);
      EXPECT_TRUE(CheckJacobians(*cost, {q.data()}, kManifolds));
      EXPECT_TRUE(CheckJacobians(*cost, {minus_q.data()}, kManifolds));
    }
  }
  const Eigen::Vector4d identity(1, 0, 0, 0);
  EXPECT_EQ(Residual(0.0, identity), 0.0);
}

// 4. Every residual entry written.
TEST(RollAngleResidual, WritesEveryEntry) {
  std::mt19937 rng(602);
  std::unique_ptr<ceres::CostFunction> cost(
      RollAngleResidual::Create(1.0, Scales()));
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  const Eigen::Vector4d identity(1, 0, 0, 0);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {q.data()}));
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {identity.data()}));
}

// The contract (src/testing/residual_contract.h): wings-level and banked
// references, their wrap cut away from the identity.
TEST(RollAngleResidual, MeetsTheContract) {
  for (double phi_ref : {0.0, 1.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RollAngleResidual::Create(phi_ref, Scales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {ContractBlock::Attitude()}));
  }
}

}  // namespace
}  // namespace roll_angle_residual_test
}  // namespace ifd
