// Tests of the sideslip condition on a node's own velocity
// (residuals/constraints/sideslip_residual.h): r = (e_2 . lb - sin(beta) |lb|)
// / (m V), and its form at a prescribed velocity for the trims.
#include "ifd/residuals/constraints/sideslip_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace sideslip_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::EigenMatrix;
using test::Euclidean;
using test::EvaluateResidual;
using test::MakeMomenta;
using test::MomentumBlock;
using test::Quaternion;
using test::RandomUniform;
using test::RandomUnitQuaternion;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Quaternion(),
                                                        Euclidean()};
constexpr double kMass = 8000.0, kSpeed = 193.2432;

Scales TestScales() {
  Scales s;
  s.speed = kSpeed;
  s.linear_momentum = kMass * kSpeed;
  return s;
}

// The body velocity v_b with sideslip beta: (V cos b cos a, V sin b,
// V cos b sin a).
Eigen::Vector3d BodyVelocity(double V, double alpha, double beta) {
  return V * Eigen::Vector3d(std::cos(beta) * std::cos(alpha), std::sin(beta),
                             std::cos(beta) * std::sin(alpha));
}

// 1. Zero where the node's velocity has the sideslip prescribed, for q and
// -q; the trim form is zero at the same velocity.
TEST(SideslipResidual, ZeroAtThePrescribedSideslip) {
  std::mt19937 rng(1100);
  for (double beta_deg : {0.0, 4.0, -12.0}) {
    const double beta = beta_deg * kPi / 180;
    std::unique_ptr<ceres::CostFunction> cost(
        SideslipResidual::Create(beta, TestScales()));
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
      const Eigen::Vector4d minus_q = -q;
      const Eigen::Vector3d v_i =
          EigenMatrix(q) * BodyVelocity(RandomUniform(50, 250, &rng),
                                        RandomUniform(-0.2, 0.3, &rng), beta);
      const MomentumBlock pb =
          MakeMomenta(kMass * v_i, RandomVector3(3e4, &rng));
      EXPECT_LT(std::abs(EvaluateResidual(*cost, {q.data(), pb.data()})[0]),
                1e-15);
      EXPECT_LT(
          std::abs(EvaluateResidual(*cost, {minus_q.data(), pb.data()})[0]),
          1e-15);
      std::unique_ptr<ceres::CostFunction> trim(
          SideslipAtVelocityResidual::Create(v_i, beta, TestScales()));
      EXPECT_LT(std::abs(EvaluateResidual(*trim, {q.data()})[0]), 1e-15);
    }
  }
}

// The residual is (sin(beta_node) - sin(beta)) |v| / V_ref.
TEST(SideslipResidual, ResidualIsTheScaledSideVelocityDefect) {
  std::mt19937 rng(1101);
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  const double V = 180.0, beta_node = 0.1, beta = 0.03;
  const Eigen::Vector3d v_i = EigenMatrix(q) * BodyVelocity(V, 0.05, beta_node);
  const MomentumBlock pb = MakeMomenta(kMass * v_i, Eigen::Vector3d::Zero());
  const double expected = (std::sin(beta_node) - std::sin(beta)) * V / kSpeed;
  std::unique_ptr<ceres::CostFunction> cost(
      SideslipResidual::Create(beta, TestScales()));
  EXPECT_NEAR(EvaluateResidual(*cost, {q.data(), pb.data()})[0], expected,
              1e-14);
  std::unique_ptr<ceres::CostFunction> trim(
      SideslipAtVelocityResidual::Create(v_i, beta, TestScales()));
  EXPECT_NEAR(EvaluateResidual(*trim, {q.data()})[0], expected, 1e-14);
}

// 2. Jacobians at random points (both forms).
TEST(SideslipResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1102);
  for (double beta : {0.0, 0.2}) {
    std::unique_ptr<ceres::CostFunction> cost(
        SideslipResidual::Create(beta, TestScales()));
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
      const MomentumBlock pb =
          MakeMomenta(RandomVector3(2e6, &rng), RandomVector3(3e4, &rng));
      EXPECT_TRUE(CheckJacobians(*cost, {q.data(), pb.data()}, kManifolds,
                                 {1e-13, 1e-8}));
      std::unique_ptr<ceres::CostFunction> trim(
          SideslipAtVelocityResidual::Create(RandomVector3(250.0, &rng), beta,
                                             TestScales()));
      EXPECT_TRUE(CheckJacobians(*trim, {q.data()}, {Quaternion()}));
    }
  }
}

// 3. Degenerate: at rest (lb = 0) with beta = 0 the residual and its
// Jacobians are finite (|lb| is not formed); identity attitude and -q.
TEST(SideslipResidual, AtRestAndIdentityAttitude) {
  const Eigen::Vector4d identity(1, 0, 0, 0), minus_identity(-1, 0, 0, 0);
  std::unique_ptr<ceres::CostFunction> cost(
      SideslipResidual::Create(0.0, TestScales()));
  const MomentumBlock rest =
      MakeMomenta(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_EQ(EvaluateResidual(*cost, {identity.data(), rest.data()})[0], 0.0);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {identity.data(), rest.data()}));
  const MomentumBlock side =
      MakeMomenta(kMass * Eigen::Vector3d(190, 5, 0), Eigen::Vector3d::Zero());
  EXPECT_NEAR(EvaluateResidual(*cost, {identity.data(), side.data()})[0],
              5 / kSpeed, 1e-15);
  EXPECT_EQ(EvaluateResidual(*cost, {identity.data(), side.data()})[0],
            EvaluateResidual(*cost, {minus_identity.data(), side.data()})[0]);
  EXPECT_TRUE(CheckJacobians(*cost, {identity.data(), side.data()}, kManifolds,
                             {1e-13, 1e-8}));
}

// 4. Every entry written.
TEST(SideslipResidual, WritesEveryEntry) {
  std::mt19937 rng(1103);
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  const MomentumBlock pb =
      MakeMomenta(RandomVector3(2e6, &rng), RandomVector3(3e4, &rng));
  for (double beta : {0.0, -0.1}) {
    std::unique_ptr<ceres::CostFunction> cost(
        SideslipResidual::Create(beta, TestScales()));
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, {q.data(), pb.data()}));
    std::unique_ptr<ceres::CostFunction> trim(
        SideslipAtVelocityResidual::Create(Eigen::Vector3d(190, 3, -4), beta,
                                           TestScales()));
    EXPECT_TRUE(CheckAllEntriesWritten(*trim, {q.data()}));
  }
}

// The contract (src/testing/residual_contract.h): both forms, q on the
// quaternion manifold, the momenta of A-4D-like speeds and rates.
TEST(SideslipResidual, MeetsTheContract) {
  const auto momenta =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<MomentumBlock>{block} =
            MakeMomenta(RandomVector3(2e6, rng), RandomVector3(3e4, rng));
      });
  for (double beta : {0.0, 0.2}) {
    std::unique_ptr<ceres::CostFunction> cost(
        SideslipResidual::Create(beta, TestScales()));
    EXPECT_TRUE(CheckResidualContract(
        *cost, {ContractBlock::Attitude(), momenta}, {{1e-13, 1e-8}}));
    std::unique_ptr<ceres::CostFunction> trim(
        SideslipAtVelocityResidual::Create(Eigen::Vector3d(190, 3, -4), beta,
                                           TestScales()));
    EXPECT_TRUE(CheckResidualContract(*trim, {ContractBlock::Attitude()}));
  }
}

}  // namespace
}  // namespace sideslip_residual_test
}  // namespace ifd
