// Tests of the prescribed pitch angle
// (residuals/constraints/pitch_angle_residual.h): r = wrap(theta(alpha) -
// theta_ref), sign-invariant. Attitudes are built with Eigen's AngleAxis
// products R3(psi) R2(theta) R1(phi), an independent route to the 3-2-1 angles.
#include "ifd/residuals/constraints/pitch_angle_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace pitch_angle_residual_test {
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

double Residual(double theta_ref, const Eigen::Vector4d& q) {
  std::unique_ptr<ceres::CostFunction> cost(
      PitchAngleResidual::Create(theta_ref, Scales()));
  return EvaluateResidual(*cost, {q.data()})[0];
}

// 1. Zero at the prescribed pitch (any roll and heading, either sign of q);
// otherwise the difference; divided by the angle scale.
TEST(PitchAngleResidual, ZeroAtPrescribedPitchAndDifference) {
  std::mt19937 rng(1500);
  for (int trial = 0; trial < 20; ++trial) {
    const double phi = RandomUniform(-kPi, kPi, &rng);
    const double theta = RandomUniform(-1.4, 1.4, &rng);
    const double psi = RandomUniform(-kPi, kPi, &rng);
    const Eigen::Vector4d q = Attitude(phi, theta, psi);
    EXPECT_LT(std::abs(Residual(theta, q)), 1e-14);
    EXPECT_LT(std::abs(Residual(theta, -q)), 1e-14);
    EXPECT_NEAR(Residual(theta - 0.1, q), 0.1, 1e-13);
  }
  Scales scales;
  scales.angle = 0.5;
  std::unique_ptr<ceres::CostFunction> cost(
      PitchAngleResidual::Create(0.0, scales));
  const Eigen::Vector4d q = Attitude(0.3, 0.2, -1.0);
  EXPECT_NEAR(EvaluateResidual(*cost, {q.data()})[0], 0.4, 1e-14);
}

// 2. Jacobians at random points away from the gimbal lock.
TEST(PitchAngleResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1501);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(
        PitchAngleResidual::Create(RandomUniform(-1.0, 1.0, &rng), Scales()));
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    EXPECT_TRUE(CheckJacobians(*cost, {q.data()}, kManifolds));
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, {q.data()}));
  }
}

// 3. Degenerate: identity and its sign flip; a pure roll or yaw leaves the
// pitch at zero.
TEST(PitchAngleResidual, IdentitySignFlipAndPureRollOrYaw) {
  const Eigen::Vector4d identity(1, 0, 0, 0), minus_identity(-1, 0, 0, 0);
  for (double theta_ref : {0.0, 0.5, -1.2}) {
    std::unique_ptr<ceres::CostFunction> cost(
        PitchAngleResidual::Create(theta_ref, Scales()));
    EXPECT_EQ(EvaluateResidual(*cost, {identity.data()})[0],
              EvaluateResidual(*cost, {minus_identity.data()})[0]);
    EXPECT_TRUE(CheckJacobians(*cost, {identity.data()}, kManifolds));
    EXPECT_NEAR(Residual(theta_ref, Attitude(2.5, 0, 0)), -theta_ref, 1e-14);
    EXPECT_NEAR(Residual(theta_ref, Attitude(0, 0, -3.0)), -theta_ref, 1e-14);
  }
}

// The contract (src/testing/residual_contract.h): level and nose-up
// references.
TEST(PitchAngleResidual, MeetsTheContract) {
  for (double theta_ref : {0.0, 0.5}) {
    std::unique_ptr<ceres::CostFunction> cost(
        PitchAngleResidual::Create(theta_ref, Scales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {ContractBlock::Attitude()}));
  }
}

}  // namespace
}  // namespace pitch_angle_residual_test
}  // namespace ifd
