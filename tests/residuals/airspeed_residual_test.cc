// Tests of the prescribed airspeed (residuals/constraints/airspeed_residual.h):
// r = (|v_i| - V_ref) / V_s, no wind. The closed forms: a velocity of
// speed V_ref in any direction gives zero; the gradient of |v| is v / |v|.
#include "ifd/residuals/constraints/airspeed_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace airspeed_residual_test {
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
constexpr double kSpeedScale = 193.2432;

Scales TestScales() {
  Scales s;
  s.speed = kSpeedScale;
  return s;
}

double Residual(double speed_ref, const ElementBlock& e) {
  std::unique_ptr<ceres::CostFunction> cost(
      AirspeedResidual::Create(speed_ref, TestScales()));
  return EvaluateResidual(*cost, {e.data()})[0];
}

// 1. Zero at the prescribed speed in any direction (only v enters);
// otherwise the scaled speed defect.
TEST(AirspeedResidual, ZeroAtPrescribedSpeedInAnyDirection) {
  std::mt19937 rng(1400);
  for (int trial = 0; trial < 20; ++trial) {
    const double speed = test::RandomUniform(50.0, 300.0, &rng);
    const Eigen::Vector3d v = speed * RandomVector3(1.0, &rng).normalized();
    const ElementBlock e = ElementWithVelocity(v, &rng);
    EXPECT_LT(std::abs(Residual(speed, e)), 1e-15);
    EXPECT_NEAR(Residual(speed - 2.5, e), 2.5 / kSpeedScale, 1e-15);
  }
  // A 3-4-12 velocity has speed 13 exactly.
  std::mt19937 rng2(1401);
  EXPECT_EQ(
      Residual(13.0, ElementWithVelocity(Eigen::Vector3d(3, -4, 12), &rng2)),
      0.0);
}

// 2. Jacobians at random points, and against the closed-form gradient
// d|v|/dv = v^T / |v| (zero in every other entry of the block).
TEST(AirspeedResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1402);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(AirspeedResidual::Create(
        test::RandomUniform(50.0, 300.0, &rng), TestScales()));
    const Eigen::Vector3d v = RandomVector3(250.0, &rng);
    const ElementBlock e = ElementWithVelocity(v, &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
    double r = 0;
    Eigen::Matrix<double, 1, ElementLayout::kSize, Eigen::RowMajor> jacobian;
    double* jacobians[] = {jacobian.data()};
    const double* parameters[] = {e.data()};
    ASSERT_TRUE(cost->Evaluate(parameters, &r, jacobians));
    Eigen::Matrix<double, 1, ElementLayout::kSize> expected;
    expected.setZero();
    expected.segment<3>(ElementLayout::kVelocity) =
        v.transpose() / v.norm() / kSpeedScale;
    EXPECT_LT((jacobian - expected).lpNorm<Eigen::Infinity>(), 1e-15);
  }
}

// 3. Degenerate: at rest (the norm's cone point: value -V_ref / V_s, zero
// Jacobian, what the symmetric difference gives), a zero reference, a tiny
// velocity.
TEST(AirspeedResidual, RestZeroReferenceAndTinyVelocity) {
  const ElementBlock rest = ElementBlock::Zero();
  for (double speed_ref : {0.0, 193.2432}) {
    std::unique_ptr<ceres::CostFunction> cost(
        AirspeedResidual::Create(speed_ref, TestScales()));
    EXPECT_EQ(EvaluateResidual(*cost, {rest.data()})[0],
              -speed_ref / kSpeedScale);
    EXPECT_TRUE(CheckJacobians(*cost, {rest.data()}, kManifolds));
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, {rest.data()}));
  }
  std::mt19937 rng(1403);
  const ElementBlock tiny =
      ElementWithVelocity(Eigen::Vector3d(1e-150, -1e-150, 0), &rng);
  std::unique_ptr<ceres::CostFunction> cost(
      AirspeedResidual::Create(0.0, TestScales()));
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {tiny.data()}));
  EXPECT_GE(EvaluateResidual(*cost, {tiny.data()})[0], 0.0);
}

// 4. Every residual entry written.
TEST(AirspeedResidual, WritesEveryEntry) {
  std::mt19937 rng(1404);
  std::unique_ptr<ceres::CostFunction> cost(
      AirspeedResidual::Create(193.2432, TestScales()));
  const ElementBlock e = ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {e.data()}));
}

// The contract (src/testing/residual_contract.h): speeds of 50-250 m/s in
// any direction, references from rest to above the speed range.
TEST(AirspeedResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Map<ElementBlock>{block} = ElementWithVelocity(
            speed * RandomVector3(1.0, rng).normalized(), rng);
      });
  for (double speed_ref : {0.0, 193.2432, 300.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        AirspeedResidual::Create(speed_ref, TestScales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {element}));
  }
}

}  // namespace
}  // namespace airspeed_residual_test
}  // namespace ifd
