// Tests of the control-rate regularization
// (residuals/soft/control_rate_residual.h): r = (delta_b[k] - delta_a[k]) /
// (dt rate_ref), of two element blocks.
#include "ifd/residuals/soft/control_rate_residual.h"

#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace control_rate_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::Euclidean;
using test::EvaluateResidual;

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean(),
                                                        Euclidean()};

ElementBlock Element(const Eigen::Vector4d& delta, std::mt19937* rng) {
  return test::ElementWithControls(delta, rng);
}

// 1. The finite-difference rate of control k in units of the reference;
// zero for equal controls, whatever the rest of the blocks; blind to the
// other controls.
TEST(ControlRateResidual, TheRateOfItsControlInUnitsOfTheReference) {
  std::mt19937 rng(1600);
  const Eigen::Vector4d a(0.02, -0.05, 0.01, 0.45);
  for (int k = 0; k < kNumControls; ++k) {
    std::unique_ptr<ceres::CostFunction> cost(
        ControlRateResidual::Create(k, 0.1, 0.5));
    const ElementBlock ea = Element(a, &rng), same = Element(a, &rng);
    EXPECT_EQ(EvaluateResidual(*cost, {ea.data(), same.data()})[0], 0.0);
    Eigen::Vector4d b = a;
    b[k] += 0.125;
    b[(k + 1) % kNumControls] += 1.0;  // another control: no effect
    const ElementBlock eb = Element(b, &rng);
    // 0.125 over 0.1 s is 1.25 /s, in units of 0.5 /s: 2.5.
    EXPECT_NEAR(EvaluateResidual(*cost, {ea.data(), eb.data()})[0], 2.5, 1e-14);
    EXPECT_NEAR(EvaluateResidual(*cost, {eb.data(), ea.data()})[0], -2.5,
                1e-14);
  }
}

// 2. Jacobians at random points (+-1 / (dt rate_ref) in the two control
// columns), every entry written.
TEST(ControlRateResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1601);
  for (int k = 0; k < kNumControls; ++k) {
    std::unique_ptr<ceres::CostFunction> cost(
        ControlRateResidual::Create(k, 0.05, 2.0));
    const ElementBlock a =
        Element(test::RandomVector(4, -0.5, 0.5, &rng), &rng);
    const ElementBlock b =
        Element(test::RandomVector(4, -0.5, 0.5, &rng), &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {a.data(), b.data()}, kManifolds));
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, {a.data(), b.data()}));
  }
}

// The contract (src/testing/residual_contract.h): each control, the
// surfaces within a few tenths of a radian and the throttle in [0, 1], on
// both elements.
TEST(ControlRateResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Vector4d delta = test::RandomVector(4, -0.3, 0.3, rng);
        delta[3] = test::RandomUniform(0.0, 1.0, rng);
        Eigen::Map<ElementBlock>{block} = Element(delta, rng);
      });
  for (int k = 0; k < kNumControls; ++k) {
    std::unique_ptr<ceres::CostFunction> cost(
        ControlRateResidual::Create(k, 0.1, 0.5));
    EXPECT_TRUE(CheckResidualContract(*cost, {element, element}));
  }
}

}  // namespace
}  // namespace control_rate_residual_test
}  // namespace ifd
