// Tests of the prescribed climb rate
// (residuals/constraints/climb_rate_residual.h): r = (-v_3 - hdot_ref) /
// V_s, i_3 down. The closed forms: a velocity climbing at hdot_ref in any
// horizontal direction and at any horizontal speed gives zero; the
// Jacobian is -1 / V_s on v_3 and zero in every other entry of the block.
#include "ifd/residuals/constraints/climb_rate_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace climb_rate_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::ElementWithVelocity;
using test::Euclidean;
using test::EvaluateResidual;
using test::RandomUniform;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean()};
constexpr double kSpeedScale = 193.2432;

Scales TestScales() {
  Scales s;
  s.speed = kSpeedScale;
  return s;
}

double Residual(double climb_rate_ref, const ElementBlock& e) {
  std::unique_ptr<ceres::CostFunction> cost(
      ClimbRateResidual::Create(climb_rate_ref, TestScales()));
  return EvaluateResidual(*cost, {e.data()})[0];
}

// 1. Zero at the prescribed climb rate whatever the horizontal velocity
// (only v_3 enters, climbing up: v_3 < 0); otherwise the scaled defect.
TEST(ClimbRateResidual, ZeroAtThePrescribedClimbRate) {
  std::mt19937 rng(1700);
  for (int trial = 0; trial < 20; ++trial) {
    const double climb = RandomUniform(-30.0, 30.0, &rng);
    const Eigen::Vector3d v(RandomUniform(-250.0, 250.0, &rng),
                            RandomUniform(-50.0, 50.0, &rng), -climb);
    const ElementBlock e = ElementWithVelocity(v, &rng);
    EXPECT_LT(std::abs(Residual(climb, e)), 1e-15);
    EXPECT_NEAR(Residual(climb - 2.5, e), 2.5 / kSpeedScale, 1e-15);
  }
  // Climbing at 10 m/s is v_3 = -10 m/s, not +10.
  std::mt19937 rng2(1701);
  EXPECT_EQ(
      Residual(10.0, ElementWithVelocity(Eigen::Vector3d(190, 0, -10), &rng2)),
      0.0);
  EXPECT_NEAR(
      Residual(10.0, ElementWithVelocity(Eigen::Vector3d(190, 0, 10), &rng2)),
      -20.0 / kSpeedScale, 1e-15);
}

// 2. Jacobians at random points, and the closed form: -1 / V_s on v_3.
TEST(ClimbRateResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1702);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(ClimbRateResidual::Create(
        RandomUniform(-30.0, 30.0, &rng), TestScales()));
    const ElementBlock e =
        ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
    double r = 0;
    Eigen::Matrix<double, 1, ElementLayout::kSize, Eigen::RowMajor> jacobian;
    double* jacobians[] = {jacobian.data()};
    const double* parameters[] = {e.data()};
    ASSERT_TRUE(cost->Evaluate(parameters, &r, jacobians));
    Eigen::Matrix<double, 1, ElementLayout::kSize> expected;
    expected.setZero();
    expected[ElementLayout::kVelocity + 2] = -1.0 / kSpeedScale;
    EXPECT_LT((jacobian - expected).lpNorm<Eigen::Infinity>(), 1e-18);
  }
}

// 3. The contract (src/testing/residual_contract.h) on element blocks of
// A-4D-like speeds, climbing and diving.
TEST(ClimbRateResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<ElementBlock>{block} =
            ElementWithVelocity(RandomVector3(250.0, rng), rng);
      });
  for (double climb : {0.0, 15.0, -40.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        ClimbRateResidual::Create(climb, TestScales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {element}));
  }
}

// 4. Degenerate points of the other velocity residuals are none here: at
// rest the value is -hdot_ref / V_s with the same Jacobian, at vertical
// flight the climb rate is the speed, and a tiny velocity is no special
// case.
TEST(ClimbRateResidual, RestVerticalFlightAndTinyVelocity) {
  const ElementBlock rest = ElementBlock::Zero();
  for (double climb : {0.0, 12.5}) {
    std::unique_ptr<ceres::CostFunction> cost(
        ClimbRateResidual::Create(climb, TestScales()));
    EXPECT_EQ(EvaluateResidual(*cost, {rest.data()})[0], -climb / kSpeedScale);
    EXPECT_TRUE(CheckJacobians(*cost, {rest.data()}, kManifolds));
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, {rest.data()}));
  }
  std::mt19937 rng(1703);
  const ElementBlock up =
      ElementWithVelocity(Eigen::Vector3d(0, 0, -60.0), &rng);
  EXPECT_EQ(Residual(60.0, up), 0.0);
  const ElementBlock tiny =
      ElementWithVelocity(Eigen::Vector3d(1e-150, 0, -1e-150), &rng);
  std::unique_ptr<ceres::CostFunction> cost(
      ClimbRateResidual::Create(0.0, TestScales()));
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {tiny.data()}));
  EXPECT_TRUE(CheckJacobians(*cost, {tiny.data()}, kManifolds));
  EXPECT_GT(EvaluateResidual(*cost, {tiny.data()})[0], 0.0);
}

// 5. Every residual entry written.
TEST(ClimbRateResidual, WritesEveryEntry) {
  std::mt19937 rng(1704);
  std::unique_ptr<ceres::CostFunction> cost(
      ClimbRateResidual::Create(-5.0, TestScales()));
  const ElementBlock e = ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {e.data()}));
}

}  // namespace
}  // namespace climb_rate_residual_test
}  // namespace ifd
