// Tests of the fixed control (residuals/constraints/fixed_control_residual.h):
// r = delta_i[k] - delta_ref.
#include "ifd/residuals/constraints/fixed_control_residual.h"

#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace fixed_control_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::Euclidean;
using test::EvaluateResidual;

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean()};

ElementBlock Element(const Eigen::Vector4d& delta, std::mt19937* rng) {
  return test::ElementWithControls(delta, rng);
}

// 1. Zero when the control has the value, whatever the rest of the block;
// otherwise the difference, of that control only.
TEST(FixedControlResidual, ZeroAtTheValueAndTheDifferenceElsewhere) {
  std::mt19937 rng(1100);
  const Eigen::Vector4d delta(0.02, -0.05, 0.01, 0.45);
  for (int k = 0; k < kNumControls; ++k) {
    std::unique_ptr<ceres::CostFunction> cost(
        FixedControlResidual::Create(k, delta[k]));
    const ElementBlock e = Element(delta, &rng);
    EXPECT_EQ(EvaluateResidual(*cost, {e.data()})[0], 0.0);
    Eigen::Vector4d other = delta;
    other[k] += 0.125;
    other[(k + 1) % kNumControls] += 1.0;  // another control: no effect
    const ElementBlock f = Element(other, &rng);
    EXPECT_NEAR(EvaluateResidual(*cost, {f.data()})[0], 0.125, 1e-15);
  }
}

// 2. Jacobians at random points: a unit entry in the control's column.
TEST(FixedControlResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1101);
  for (int k = 0; k < kNumControls; ++k) {
    std::unique_ptr<ceres::CostFunction> cost(
        FixedControlResidual::Create(k, 0.3));
    const ElementBlock e =
        Element(test::RandomVector(4, -0.5, 0.5, &rng), &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
  }
}

// 3. Degenerate: an all-zero block and a zero value.
TEST(FixedControlResidual, ZeroBlock) {
  std::unique_ptr<ceres::CostFunction> cost(
      FixedControlResidual::Create(3, 0.0));
  const ElementBlock e = ElementBlock::Zero();
  EXPECT_EQ(EvaluateResidual(*cost, {e.data()})[0], 0.0);
  EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
}

// 4. Every residual entry written.
TEST(FixedControlResidual, WritesEveryEntry) {
  std::mt19937 rng(1102);
  std::unique_ptr<ceres::CostFunction> cost(
      FixedControlResidual::Create(1, -0.02));
  const ElementBlock e = Element(Eigen::Vector4d(0, 0.1, 0, 0.5), &rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {e.data()}));
}

// The contract (src/testing/residual_contract.h): each control, the
// surfaces within a few tenths of a radian and the throttle in [0, 1].
TEST(FixedControlResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Vector4d delta = test::RandomVector(4, -0.3, 0.3, rng);
        delta[3] = test::RandomUniform(0.0, 1.0, rng);
        Eigen::Map<ElementBlock>{block} = Element(delta, rng);
      });
  for (int k = 0; k < kNumControls; ++k) {
    std::unique_ptr<ceres::CostFunction> cost(
        FixedControlResidual::Create(k, 0.1));
    EXPECT_TRUE(CheckResidualContract(*cost, {element}));
  }
}

}  // namespace
}  // namespace fixed_control_residual_test
}  // namespace ifd
