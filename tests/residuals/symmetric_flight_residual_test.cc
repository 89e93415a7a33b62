// Tests of the zero-sideslip condition
// (residuals/constraints/symmetric_flight_residual.h): r = (alpha^T v)_2 /
// V_ref.
#include "ifd/residuals/constraints/symmetric_flight_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace symmetric_flight_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::EigenMatrix;
using test::EvaluateResidual;
using test::Quaternion;
using test::RandomUniform;
using test::RandomUnitQuaternion;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Quaternion()};

Scales TestScales() {
  Scales s;
  s.speed = 193.2432;
  return s;
}

// 1. v in the body symmetry plane: v = alpha (u, 0, w).
TEST(SymmetricFlightResidual, ZeroForVelocityInSymmetryPlane) {
  std::mt19937 rng(800);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const Eigen::Vector4d minus_q = -q;
    const Eigen::Vector3d v_b(RandomUniform(100, 250, &rng), 0,
                              RandomUniform(-30, 30, &rng));
    std::unique_ptr<ceres::CostFunction> cost(
        SymmetricFlightResidual::Create(EigenMatrix(q) * v_b, TestScales()));
    EXPECT_LT(std::abs(EvaluateResidual(*cost, {q.data()})[0]), 1e-15);
    EXPECT_LT(std::abs(EvaluateResidual(*cost, {minus_q.data()})[0]), 1e-15);
  }
}

// The residual is the body side velocity over V_ref = sin(beta) V / V_ref.
TEST(SymmetricFlightResidual, ResidualIsTheScaledSideVelocity) {
  std::mt19937 rng(801);
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  const Eigen::Vector3d v_b(190.0, 7.5, 12.0);
  std::unique_ptr<ceres::CostFunction> cost(
      SymmetricFlightResidual::Create(EigenMatrix(q) * v_b, TestScales()));
  EXPECT_NEAR(EvaluateResidual(*cost, {q.data()})[0], 7.5 / 193.2432, 1e-14);
  const double beta = std::asin(7.5 / v_b.norm());
  EXPECT_NEAR(EvaluateResidual(*cost, {q.data()})[0],
              std::sin(beta) * v_b.norm() / 193.2432, 1e-14);
}

// 2. Jacobians at random points.
TEST(SymmetricFlightResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(802);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(SymmetricFlightResidual::Create(
        RandomVector3(250.0, &rng), TestScales()));
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    EXPECT_TRUE(CheckJacobians(*cost, {q.data()}, kManifolds));
  }
}

// 3. Degenerate: identity attitude along i_1, sign flip, zero velocity.
TEST(SymmetricFlightResidual, IdentitySignFlipAndZeroVelocity) {
  const Eigen::Vector4d identity(1, 0, 0, 0), minus_identity(-1, 0, 0, 0);
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(193.2432, 0, 0), Eigen::Vector3d(0, 0, 0),
        Eigen::Vector3d(0, 193.2432, 0)}) {
    std::unique_ptr<ceres::CostFunction> cost(
        SymmetricFlightResidual::Create(v, TestScales()));
    EXPECT_EQ(EvaluateResidual(*cost, {identity.data()})[0],
              EvaluateResidual(*cost, {minus_identity.data()})[0]);
    EXPECT_NEAR(EvaluateResidual(*cost, {identity.data()})[0], v[1] / 193.2432,
                1e-16);
    EXPECT_TRUE(CheckJacobians(*cost, {identity.data()}, kManifolds));
    EXPECT_TRUE(CheckJacobians(*cost, {minus_identity.data()}, kManifolds));
  }
}

// 4. Every residual entry written.
TEST(SymmetricFlightResidual, WritesEveryEntry) {
  std::mt19937 rng(803);
  std::unique_ptr<ceres::CostFunction> cost(SymmetricFlightResidual::Create(
      Eigen::Vector3d(190, 3, -4), TestScales()));
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  const Eigen::Vector4d identity(1, 0, 0, 0);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {q.data()}));
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {identity.data()}));
}

// The contract (src/testing/residual_contract.h): an A-4D-like prescribed
// velocity with some side and vertical speed.
TEST(SymmetricFlightResidual, MeetsTheContract) {
  std::unique_ptr<ceres::CostFunction> cost(SymmetricFlightResidual::Create(
      Eigen::Vector3d(190, 3, -4), TestScales()));
  EXPECT_TRUE(CheckResidualContract(*cost, {ContractBlock::Attitude()}));
}

}  // namespace
}  // namespace symmetric_flight_residual_test
}  // namespace ifd
