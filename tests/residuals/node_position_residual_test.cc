// Tests of the prescribed node position
// (residuals/constraints/node_position_residual.h): r = (x_j - x_ref) /
// length_scale.
#include "ifd/residuals/constraints/node_position_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace node_position_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::Euclidean;
using test::EvaluateResidual;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean()};

// The helicoidal roll path x(t) = ((p/T) t, R cos chi, R sin chi).
Eigen::Vector3d Helix(double t) {
  const double T = 12.0, R = 15.24, p = 2318.9184;
  const double chi = 2.0 * kPi * t / T;
  return Eigen::Vector3d(p / T * t, R * std::cos(chi), R * std::sin(chi));
}

// 1. Zero at the reference, along the helicoidal path.
TEST(NodePositionResidual, ZeroOnReferencePath) {
  const double length_scale = 193.2432 * 12.0 / 101.0;  // V_ref dt
  for (int j = 0; j <= 101; ++j) {
    const Eigen::Vector3d x = Helix(12.0 * j / 101.0);
    std::unique_ptr<ceres::CostFunction> cost(
        NodePositionResidual::Create(x, length_scale));
    EXPECT_EQ(EvaluateResidual(*cost, {x.data()}).norm(), 0.0);
  }
}

TEST(NodePositionResidual, ResidualIsTheScaledDefect) {
  const Eigen::Vector3d x_ref = Helix(3.0), dx(0.2, -0.4, 1.0);
  std::unique_ptr<ceres::CostFunction> cost(
      NodePositionResidual::Create(x_ref, 20.0));
  const Eigen::Vector3d x = x_ref + dx;
  EXPECT_LT((EvaluateResidual(*cost, {x.data()}) - dx / 20.0).norm(), 1e-14);
}

// 2. Jacobians at random points.
TEST(NodePositionResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1000);
  for (int trial = 0; trial < 5; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(
        NodePositionResidual::Create(RandomVector3(3e3, &rng), 23.0));
    const Eigen::Vector3d x = RandomVector3(3e3, &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {x.data()}, kManifolds));
  }
}

// 3. Degenerate: at the origin, reference at the origin.
TEST(NodePositionResidual, AtTheOrigin) {
  std::unique_ptr<ceres::CostFunction> cost(
      NodePositionResidual::Create(Eigen::Vector3d::Zero(), 23.0));
  const Eigen::Vector3d x = Eigen::Vector3d::Zero();
  EXPECT_EQ(EvaluateResidual(*cost, {x.data()}).norm(), 0.0);
  EXPECT_TRUE(CheckJacobians(*cost, {x.data()}, kManifolds));
}

// 4. Every residual entry written.
TEST(NodePositionResidual, WritesEveryEntry) {
  std::unique_ptr<ceres::CostFunction> cost(
      NodePositionResidual::Create(Helix(1.0), 23.0));
  const Eigen::Vector3d x = Helix(1.1);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {x.data()}));
}

// The contract (src/testing/residual_contract.h): node positions within a
// few kilometres of the origin against a point of the helicoidal path.
TEST(NodePositionResidual, MeetsTheContract) {
  const auto position =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<Eigen::Vector3d>{block} = RandomVector3(3e3, rng);
      });
  std::unique_ptr<ceres::CostFunction> cost(
      NodePositionResidual::Create(Helix(3.0), 23.0));
  EXPECT_TRUE(CheckResidualContract(*cost, {position}));
}

}  // namespace
}  // namespace node_position_residual_test
}  // namespace ifd
