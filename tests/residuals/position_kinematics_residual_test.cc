// Tests of the position kinematics, equation (c)
// (residuals/dynamics/position_kinematics_residual.h).
#include "ifd/residuals/dynamics/position_kinematics_residual.h"

#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace position_kinematics_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::ElementWithVelocity;
using test::Euclidean;
using test::EvaluateResidual;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {
    Euclidean(), Euclidean(), Euclidean()};

Scales TestScales() {
  Scales s;
  s.speed = 193.2432;
  return s;
}

// 1. x_{i+1} = x_i + dt v_i by construction (a straight segment).
TEST(PositionKinematicsResidual, ZeroOnStraightSegment) {
  std::mt19937 rng(200);
  for (double dt : {6.0 / 61.0, 0.25, 2.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        PositionKinematicsResidual::Create(dt, TestScales()));
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Vector3d v = RandomVector3(250.0, &rng);
      const ElementBlock e = ElementWithVelocity(v, &rng);
      const Eigen::Vector3d x_i = RandomVector3(5e3, &rng);
      const Eigen::Vector3d x_next = x_i + dt * v;
      EXPECT_LT(EvaluateResidual(*cost, {e.data(), x_i.data(), x_next.data()})
                    .lpNorm<Eigen::Infinity>(),
                1e-13);  // round-off of |x| ~ 5e3 m over V dt ~ 19 m
    }
  }
}

// The residual is the position defect divided by V_ref dt.
TEST(PositionKinematicsResidual, ResidualIsTheScaledDefect) {
  const double dt = 0.5;
  std::unique_ptr<ceres::CostFunction> cost(
      PositionKinematicsResidual::Create(dt, TestScales()));
  std::mt19937 rng(201);
  const Eigen::Vector3d v(190.0, -3.0, 4.0);
  const ElementBlock e = ElementWithVelocity(v, &rng);
  const Eigen::Vector3d x_i(100.0, 200.0, -300.0);
  const Eigen::Vector3d defect(0.5, -1.5, 2.0);
  const Eigen::Vector3d x_next = x_i + dt * v + defect;
  const Eigen::VectorXd r =
      EvaluateResidual(*cost, {e.data(), x_i.data(), x_next.data()});
  EXPECT_LT((r - defect / (193.2432 * dt)).norm(), 1e-15);
}

// 2. Jacobians at random points.
TEST(PositionKinematicsResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(202);
  std::unique_ptr<ceres::CostFunction> cost(
      PositionKinematicsResidual::Create(6.0 / 61.0, TestScales()));
  for (int trial = 0; trial < 5; ++trial) {
    const ElementBlock e =
        ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
    const Eigen::Vector3d x_i = RandomVector3(5e3, &rng);
    const Eigen::Vector3d x_next = RandomVector3(5e3, &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {e.data(), x_i.data(), x_next.data()},
                               kManifolds));
  }
}

// 3. Degenerate: at rest at the origin (exact zeros everywhere).
TEST(PositionKinematicsResidual, AtRestAtTheOrigin) {
  std::unique_ptr<ceres::CostFunction> cost(
      PositionKinematicsResidual::Create(6.0 / 61.0, TestScales()));
  const ElementBlock e = ElementBlock::Zero();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_EQ(EvaluateResidual(*cost, {e.data(), zero.data(), zero.data()})
                .lpNorm<Eigen::Infinity>(),
            0.0);
  EXPECT_TRUE(
      CheckJacobians(*cost, {e.data(), zero.data(), zero.data()}, kManifolds));
}

// 4. Every residual entry written.
TEST(PositionKinematicsResidual, WritesEveryEntry) {
  std::mt19937 rng(203);
  std::unique_ptr<ceres::CostFunction> cost(
      PositionKinematicsResidual::Create(0.1, TestScales()));
  const ElementBlock e = ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
  const Eigen::Vector3d x_i = RandomVector3(5e3, &rng);
  const Eigen::Vector3d x_next = RandomVector3(5e3, &rng);
  EXPECT_TRUE(
      CheckAllEntriesWritten(*cost, {e.data(), x_i.data(), x_next.data()}));
}

// The contract (src/testing/residual_contract.h): elements of 50-250 m/s,
// node positions within a few kilometres of the origin, short and long
// steps.
TEST(PositionKinematicsResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Map<ElementBlock>{block} = ElementWithVelocity(
            speed * RandomVector3(1.0, rng).normalized(), rng);
      });
  const auto position =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<Eigen::Vector3d>{block} = RandomVector3(5e3, rng);
      });
  for (double dt : {6.0 / 61.0, 2.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        PositionKinematicsResidual::Create(dt, TestScales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {element, position, position}));
  }
}

}  // namespace
}  // namespace position_kinematics_residual_test
}  // namespace ifd
