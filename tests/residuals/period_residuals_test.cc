// Tests of the element equations with the period an unknown
// (MomentumBalancePeriodResidual, PositionKinematicsPeriodResidual,
// RotationKinematicsPeriodResidual; docs/method.md section 4.3): at
// T s = dt each equals its fixed-dt residual, value and Jacobians; the
// derivative with respect to T against numeric differentiation and, for (c),
// its closed form; every entry written.
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/residuals/dynamics/momentum_balance_residual.h"
#include "ifd/residuals/dynamics/position_kinematics_residual.h"
#include "ifd/residuals/dynamics/rotation_kinematics_residual.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace period_residuals_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::Euclidean;
using test::EvaluateResidual;
using test::MakeElement;
using test::MakeMomenta;
using test::MomentumBlock;
using test::ProbeLaw;
using test::Quaternion;
using test::RandomUnitQuaternion;
using test::RandomVector3;

const test::JacobianTolerance kTolerance{1e-13, 1e-8};

struct State {
  ElementBlock element;
  Eigen::Vector4d q_i, q_next;
  MomentumBlock pb_i, pb_next;
  Eigen::Vector3d x_i, x_next;
};

State RandomState(std::mt19937* rng) {
  State s;
  s.element = MakeElement(Eigen::Vector3d(190, 0, 0) + RandomVector3(20.0, rng),
                          RandomVector3(1.0, rng), RandomVector3(3e4, rng),
                          test::RandomVector(4, -0.1, 0.5, rng));
  s.q_i = RandomUnitQuaternion(rng);
  s.q_next = RandomUnitQuaternion(rng);
  s.pb_i = MakeMomenta(RandomVector3(2e6, rng), RandomVector3(3e4, rng));
  s.pb_next = MakeMomenta(RandomVector3(2e6, rng), RandomVector3(3e4, rng));
  s.x_i = RandomVector3(5e3, rng);
  s.x_next = s.x_i + RandomVector3(30.0, rng);
  return s;
}

// The Jacobians of `with_period` with respect to its first blocks against
// those of `fixed` at the same point (both by automatic differentiation).
void ExpectSameAsFixed(const ceres::CostFunction& fixed,
                       const ceres::CostFunction& with_period,
                       std::vector<const double*> blocks, const double* T) {
  const int m = fixed.num_residuals();
  ASSERT_EQ(with_period.num_residuals(), m);
  const std::vector<int32_t>& sizes = fixed.parameter_block_sizes();
  std::vector<std::vector<double>> jf(sizes.size()), jp(sizes.size() + 1);
  std::vector<double*> jf_ptr, jp_ptr;
  for (size_t b = 0; b < sizes.size(); ++b) {
    jf[b].resize(m * sizes[b]);
    jp[b].resize(m * sizes[b]);
    jf_ptr.push_back(jf[b].data());
    jp_ptr.push_back(jp[b].data());
  }
  jp.back().resize(m);
  jp_ptr.push_back(jp.back().data());
  Eigen::VectorXd rf(m), rp(m);
  ASSERT_TRUE(fixed.Evaluate(blocks.data(), rf.data(), jf_ptr.data()));
  blocks.push_back(T);
  ASSERT_TRUE(with_period.Evaluate(blocks.data(), rp.data(), jp_ptr.data()));
  EXPECT_LT((rf - rp).lpNorm<Eigen::Infinity>(), 1e-15 * (1 + rf.norm()));
  for (size_t b = 0; b < sizes.size(); ++b) {
    for (size_t k = 0; k < jf[b].size(); ++k) {
      EXPECT_NEAR(jf[b][k], jp[b][k], 1e-14 * (1 + std::abs(jf[b][k])))
          << "block " << b << " entry " << k;
    }
  }
}

TEST(MomentumBalancePeriodResidual, EqualsFixedStepResidualAtTheSameDt) {
  const RigidBody body = test::A4DBody();
  const Scales scales = test::A4DScales();
  std::mt19937 rng(301);
  const double T = 6.0, fraction = 1.0 / 61.0;
  std::unique_ptr<ceres::CostFunction> fixed(
      MomentumBalanceResidual<ProbeLaw>::Create(ProbeLaw(), body, T * fraction,
                                                scales));
  std::unique_ptr<ceres::CostFunction> with_period(
      MomentumBalancePeriodResidual<ProbeLaw>::Create(ProbeLaw(), body,
                                                      fraction, scales));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = RandomState(&rng);
    ExpectSameAsFixed(
        *fixed, *with_period,
        {s.element.data(), s.q_i.data(), s.pb_i.data(), s.pb_next.data()}, &T);
  }
}

TEST(MomentumBalancePeriodResidual, JacobiansIncludingThePeriod) {
  const RigidBody body = test::A4DBody();
  std::mt19937 rng(302);
  std::unique_ptr<ceres::CostFunction> cost(
      MomentumBalancePeriodResidual<ProbeLaw>::Create(ProbeLaw(), body, 0.1,
                                                      test::A4DScales()));
  for (double T : {0.8, 6.0}) {
    const State s = RandomState(&rng);
    const std::vector<const double*> p = {s.element.data(), s.q_i.data(),
                                          s.pb_i.data(), s.pb_next.data(), &T};
    EXPECT_TRUE(CheckJacobians(
        *cost, p,
        {Euclidean(), Quaternion(), Euclidean(), Euclidean(), Euclidean()},
        kTolerance));
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, p));
  }
}

TEST(PositionKinematicsPeriodResidual, EqualsFixedAndDerivativeIsClosedForm) {
  const Scales scales = test::A4DScales();
  std::mt19937 rng(303);
  const double T = 6.0, fraction = 1.0 / 61.0, dt = T * fraction;
  std::unique_ptr<ceres::CostFunction> fixed(
      PositionKinematicsResidual::Create(dt, scales));
  std::unique_ptr<ceres::CostFunction> with_period(
      PositionKinematicsPeriodResidual::Create(fraction, dt, scales));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = RandomState(&rng);
    ExpectSameAsFixed(*fixed, *with_period,
                      {s.element.data(), s.x_i.data(), s.x_next.data()}, &T);
    // dr/dT = -s v / (V_ref dt_0), and the scale stays that of dt_0 when T
    // moves.
    const std::vector<const double*> p = {s.element.data(), s.x_i.data(),
                                          s.x_next.data(), &T};
    double jacobian_T[3];
    double* jacobians[4] = {nullptr, nullptr, nullptr, jacobian_T};
    double r[3];
    ASSERT_TRUE(with_period->Evaluate(p.data(), r, jacobians));
    for (int k = 0; k < 3; ++k) {
      const double expected = -fraction *
                              s.element[ElementLayout::kVelocity + k] /
                              (scales.speed * dt);
      EXPECT_NEAR(jacobian_T[k], expected, 1e-15 * (1 + std::abs(expected)));
    }
    EXPECT_TRUE(CheckJacobians(
        *with_period, p, {Euclidean(), Euclidean(), Euclidean(), Euclidean()},
        kTolerance));
    EXPECT_TRUE(CheckAllEntriesWritten(*with_period, p));
  }
}

TEST(RotationKinematicsPeriodResidual, EqualsFixedAndJacobians) {
  const Scales scales = test::A4DScales();
  std::mt19937 rng(304);
  const double T = 12.0, fraction = 1.0 / 101.0;
  std::unique_ptr<ceres::CostFunction> fixed(
      RotationKinematicsResidual::Create(T * fraction, scales));
  std::unique_ptr<ceres::CostFunction> with_period(
      RotationKinematicsPeriodResidual::Create(fraction, scales));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = RandomState(&rng);
    ExpectSameAsFixed(*fixed, *with_period,
                      {s.element.data(), s.q_i.data(), s.q_next.data()}, &T);
    const std::vector<const double*> p = {s.element.data(), s.q_i.data(),
                                          s.q_next.data(), &T};
    EXPECT_TRUE(CheckJacobians(
        *with_period, p, {Euclidean(), Quaternion(), Quaternion(), Euclidean()},
        kTolerance));
    EXPECT_TRUE(CheckAllEntriesWritten(*with_period, p));
  }
}

// Zero residual where the fixed-dt residual is zero: q_next = exp(omega s T)
// q_i exactly.
TEST(RotationKinematicsPeriodResidual, ZeroOnTheExactRotation) {
  const Scales scales = test::A4DScales();
  std::mt19937 rng(305);
  const double T = 7.5, fraction = 0.2;
  std::unique_ptr<ceres::CostFunction> cost(
      RotationKinematicsPeriodResidual::Create(fraction, scales));
  for (int trial = 0; trial < 5; ++trial) {
    State s = RandomState(&rng);
    const Eigen::Vector3d rotation =
        s.element.segment<3>(ElementLayout::kOmega) * (fraction * T);
    Eigen::Vector4d q_step;
    ExpQuaternion(rotation.data(), q_step.data());
    ComposeQuaternions(q_step.data(), s.q_i.data(), s.q_next.data());
    EXPECT_LT(EvaluateResidual(
                  *cost, {s.element.data(), s.q_i.data(), s.q_next.data(), &T})
                  .lpNorm<Eigen::Infinity>(),
              1e-12);
  }
}

// Samplers of the contract (src/testing/residual_contract.h): elements of
// 50-250 m/s in any direction, rates of about 1 rad/s, controls of a few
// tenths; periods of 0.8-12 s.
ContractBlock ContractElement() {
  return ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
    const double speed = test::RandomUniform(50.0, 250.0, rng);
    Eigen::Map<ElementBlock>{block} = MakeElement(
        speed * RandomVector3(1.0, rng).normalized(), RandomVector3(1.0, rng),
        RandomVector3(4e4, rng), test::RandomVector(4, -0.1, 0.5, rng));
  });
}
ContractBlock ContractPeriod() {
  return ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
    block[0] = test::RandomUniform(0.8, 12.0, rng);
  });
}

// The contract (src/testing/residual_contract.h) of (a), (b) with the
// period an unknown, probe law: the samplers above, nodal momenta of the
// A-4D's mass and inertia.
// The momenta are drawn independently of the element's velocity, so the
// residual's entries are of order 1 and the central differences' rounding
// is about eps |r| / h = 3e-13 (Ridders' own error estimate at the worst
// entry: 2.5e-13, measured): the absolute tolerance is 1e-12 here instead
// of the file's 1e-13 (a long-double central difference agrees with the
// analytic entry to 3e-15 at that point).
TEST(MomentumBalancePeriodResidual, MeetsTheContract) {
  const RigidBody body = test::A4DBody();
  const auto momenta =
      ContractBlock::Euclidean([&body](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Map<MomentumBlock>{block} = MakeMomenta(
            body.mass * speed * RandomVector3(1.0, rng).normalized(),
            RandomVector3(4e4, rng));
      });
  for (double fraction : {1.0 / 61.0, 0.1}) {
    std::unique_ptr<ceres::CostFunction> cost(
        MomentumBalancePeriodResidual<ProbeLaw>::Create(
            ProbeLaw(), body, fraction, test::A4DScales()));
    EXPECT_TRUE(
        CheckResidualContract(*cost,
                              {ContractElement(), ContractBlock::Attitude(),
                               momenta, momenta, ContractPeriod()},
                              {{1e-12, 1e-8}}));
  }
}

// The contract of (c) with the period an unknown: the samplers above, node
// positions within a few kilometres of the origin.
TEST(PositionKinematicsPeriodResidual, MeetsTheContract) {
  const auto position =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<Eigen::Vector3d>{block} = RandomVector3(5e3, rng);
      });
  const double T0 = 6.0, fraction = 1.0 / 61.0;
  std::unique_ptr<ceres::CostFunction> cost(
      PositionKinematicsPeriodResidual::Create(fraction, T0 * fraction,
                                               test::A4DScales()));
  EXPECT_TRUE(CheckResidualContract(
      *cost, {ContractElement(), position, position, ContractPeriod()},
      {kTolerance}));
}

// The contract of (d) with the period an unknown: the samplers above.
TEST(RotationKinematicsPeriodResidual, MeetsTheContract) {
  for (double fraction : {1.0 / 101.0, 0.2}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RotationKinematicsPeriodResidual::Create(fraction, test::A4DScales()));
    EXPECT_TRUE(
        CheckResidualContract(*cost,
                              {ContractElement(), ContractBlock::Attitude(),
                               ContractBlock::Attitude(), ContractPeriod()},
                              {kTolerance}));
  }
}

}  // namespace
}  // namespace period_residuals_test
}  // namespace ifd
