// Tests of the prescribed heading
// (residuals/constraints/heading_angle_residual.h): r = wrap(psi(alpha) -
// psi_ref), wrap-safe and sign-invariant. Attitudes are built with Eigen's
// AngleAxis products R3(psi) R2(theta) R1(phi).
#include "ifd/residuals/constraints/heading_angle_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace heading_angle_residual_test {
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

double Residual(double psi_ref, const Eigen::Vector4d& q) {
  std::unique_ptr<ceres::CostFunction> cost(
      HeadingAngleResidual::Create(psi_ref, Scales()));
  return EvaluateResidual(*cost, {q.data()})[0];
}

// 1. Zero at the prescribed heading (any roll, pitch, turn count, sign);
// otherwise the wrapped difference.
TEST(HeadingAngleResidual, ZeroAtPrescribedHeadingAndWrappedDifference) {
  std::mt19937 rng(1300);
  for (int trial = 0; trial < 20; ++trial) {
    const double phi = RandomUniform(-kPi, kPi, &rng);
    const double theta = RandomUniform(-1.4, 1.4, &rng);
    const double psi = RandomUniform(-kPi, kPi, &rng);
    const Eigen::Vector4d q = Attitude(phi, theta, psi);
    EXPECT_LT(std::abs(Residual(psi, q)), 1e-14);
    EXPECT_LT(std::abs(Residual(psi, -q)), 1e-14);
    EXPECT_LT(std::abs(Residual(psi + 2.0 * kPi, q)), 1e-13);
    EXPECT_NEAR(Residual(psi - 0.3, q), 0.3, 1e-13);
  }
  // Through +-180 deg: no jump.
  EXPECT_NEAR(Residual(kPi - 0.1, Attitude(0.2, 0.1, -kPi + 0.1)), 0.2, 1e-13);
}

// 2. Jacobians at random points.
TEST(HeadingAngleResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1301);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(
        HeadingAngleResidual::Create(RandomUniform(-kPi, kPi, &rng), Scales()));
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    EXPECT_TRUE(CheckJacobians(*cost, {q.data()}, kManifolds));
  }
}

// 3. Degenerate: identity attitude, its sign flip; heading 180 deg away
// (the wrap, where only the value is defined).
TEST(HeadingAngleResidual, IdentitySignFlipAndHalfTurn) {
  const Eigen::Vector4d identity(1, 0, 0, 0), minus_identity(-1, 0, 0, 0);
  for (double psi_ref : {0.0, 0.5, -2.5}) {
    std::unique_ptr<ceres::CostFunction> cost(
        HeadingAngleResidual::Create(psi_ref, Scales()));
    EXPECT_EQ(EvaluateResidual(*cost, {identity.data()})[0],
              EvaluateResidual(*cost, {minus_identity.data()})[0]);
    EXPECT_TRUE(CheckJacobians(*cost, {identity.data()}, kManifolds));
    EXPECT_TRUE(CheckJacobians(*cost, {minus_identity.data()}, kManifolds));
  }
  EXPECT_NEAR(std::abs(Residual(kPi, Attitude(0, 0, 0))), kPi, 1e-15);
}

// 4. Every residual entry written.
TEST(HeadingAngleResidual, WritesEveryEntry) {
  std::mt19937 rng(1302);
  std::unique_ptr<ceres::CostFunction> cost(
      HeadingAngleResidual::Create(0.7, Scales()));
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {q.data()}));
}

// The contract (src/testing/residual_contract.h): references of either
// sign, their wrap cut away from the identity.
TEST(HeadingAngleResidual, MeetsTheContract) {
  for (double psi_ref : {0.0, 0.5, -2.5}) {
    std::unique_ptr<ceres::CostFunction> cost(
        HeadingAngleResidual::Create(psi_ref, Scales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {ContractBlock::Attitude()}));
  }
}

}  // namespace
}  // namespace heading_angle_residual_test
}  // namespace ifd
