// Tests of the prescribed element velocity
// (residuals/constraints/element_velocity_residual.h): r = (v_i - v_ref) /
// V_ref.
#include "ifd/residuals/constraints/element_velocity_residual.h"

#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace element_velocity_residual_test {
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

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean()};

Scales TestScales() {
  Scales s;
  s.speed = 193.2432;
  return s;
}

// 1. Zero at the reference; only v enters (the rest of the block is noise).
TEST(ElementVelocityResidual, ZeroAtReference) {
  std::mt19937 rng(900);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d v_ref = RandomVector3(250.0, &rng);
    std::unique_ptr<ceres::CostFunction> cost(
        ElementVelocityResidual::Create(v_ref, TestScales()));
    const ElementBlock e = ElementWithVelocity(v_ref, &rng);
    EXPECT_EQ(EvaluateResidual(*cost, {e.data()}).norm(), 0.0);
  }
}

TEST(ElementVelocityResidual, ResidualIsTheScaledDefect) {
  const Eigen::Vector3d v_ref(193.2432, 0, 0), dv(1.0, -2.0, 0.5);
  std::unique_ptr<ceres::CostFunction> cost(
      ElementVelocityResidual::Create(v_ref, TestScales()));
  std::mt19937 rng(901);
  const ElementBlock e = ElementWithVelocity(v_ref + dv, &rng);
  EXPECT_LT((EvaluateResidual(*cost, {e.data()}) - dv / 193.2432).norm(),
            1e-15);
}

// 2. Jacobians at random points.
TEST(ElementVelocityResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(902);
  for (int trial = 0; trial < 5; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(ElementVelocityResidual::Create(
        RandomVector3(250.0, &rng), TestScales()));
    const ElementBlock e =
        ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
  }
}

// 3. Degenerate: zero velocity and zero reference, all-zero block.
TEST(ElementVelocityResidual, ZeroVelocity) {
  std::unique_ptr<ceres::CostFunction> cost(
      ElementVelocityResidual::Create(Eigen::Vector3d::Zero(), TestScales()));
  const ElementBlock e = ElementBlock::Zero();
  EXPECT_EQ(EvaluateResidual(*cost, {e.data()}).norm(), 0.0);
  EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
}

// 4. Every residual entry written.
TEST(ElementVelocityResidual, WritesEveryEntry) {
  std::mt19937 rng(903);
  std::unique_ptr<ceres::CostFunction> cost(ElementVelocityResidual::Create(
      Eigen::Vector3d(193.2432, 0, 0), TestScales()));
  const ElementBlock e = ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {e.data()}));
}

// The contract (src/testing/residual_contract.h): element velocities of
// 50-250 m/s in any direction against a reference of the same range.
TEST(ElementVelocityResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Map<ElementBlock>{block} = ElementWithVelocity(
            speed * RandomVector3(1.0, rng).normalized(), rng);
      });
  std::unique_ptr<ceres::CostFunction> cost(ElementVelocityResidual::Create(
      Eigen::Vector3d(193.2432, 5.0, -10.0), TestScales()));
  EXPECT_TRUE(CheckResidualContract(*cost, {element}));
}

}  // namespace
}  // namespace element_velocity_residual_test
}  // namespace ifd
