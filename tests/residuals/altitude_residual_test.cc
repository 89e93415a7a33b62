// Tests of the prescribed altitude (residuals/constraints/altitude_residual.h):
// r = (-x_3 - h_ref) / L.
#include "ifd/residuals/constraints/altitude_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace altitude_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::Euclidean;
using test::EvaluateResidual;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean()};
constexpr double kLength = 193.2432 * 6.0 / 61.0;  // V_ref dt [m]

// 1. Zero on a hurdle-hop path h(t) = 30 (1 - cos(2 pi t / T)) (z = -h),
// whatever x_1 and x_2; otherwise the scaled height defect.
TEST(AltitudeResidual, ZeroOnThePathAndTheScaledDefect) {
  std::mt19937 rng(1200);
  for (int j = 0; j <= 20; ++j) {
    const double h = 30.0 * (1.0 - std::cos(2.0 * 3.141592653589793 * j / 20));
    Eigen::Vector3d x = RandomVector3(1e4, &rng);
    x[2] = -h;
    std::unique_ptr<ceres::CostFunction> cost(
        AltitudeResidual::Create(h, kLength));
    EXPECT_EQ(EvaluateResidual(*cost, {x.data()})[0], 0.0);
    x[2] -= 2.5;  // 2.5 m higher
    EXPECT_NEAR(EvaluateResidual(*cost, {x.data()})[0], 2.5 / kLength, 1e-12);
  }
}

// 2. Jacobians at random points.
TEST(AltitudeResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1201);
  for (int trial = 0; trial < 5; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(
        AltitudeResidual::Create(100.0 * trial, kLength));
    const Eigen::Vector3d x = RandomVector3(2e3, &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {x.data()}, kManifolds));
  }
}

// 3. Degenerate: the origin and a zero reference.
TEST(AltitudeResidual, Origin) {
  std::unique_ptr<ceres::CostFunction> cost(
      AltitudeResidual::Create(0.0, kLength));
  const Eigen::Vector3d x = Eigen::Vector3d::Zero();
  EXPECT_EQ(EvaluateResidual(*cost, {x.data()})[0], 0.0);
  EXPECT_TRUE(CheckJacobians(*cost, {x.data()}, kManifolds));
}

// 4. Every residual entry written.
TEST(AltitudeResidual, WritesEveryEntry) {
  std::unique_ptr<ceres::CostFunction> cost(
      AltitudeResidual::Create(50.0, kLength));
  const Eigen::Vector3d x(10, -20, -45);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {x.data()}));
}

// The contract (src/testing/residual_contract.h): node positions within a
// few kilometres of the origin, references on the ground and aloft.
TEST(AltitudeResidual, MeetsTheContract) {
  const auto position =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<Eigen::Vector3d>{block} = RandomVector3(5e3, rng);
      });
  for (double h_ref : {0.0, 4572.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        AltitudeResidual::Create(h_ref, kLength));
    EXPECT_TRUE(CheckResidualContract(*cost, {position}));
  }
}

}  // namespace
}  // namespace altitude_residual_test
}  // namespace ifd
