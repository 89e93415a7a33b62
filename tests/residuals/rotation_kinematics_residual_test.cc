// Tests of the rotation kinematics, equation (d)
// (residuals/dynamics/rotation_kinematics_residual.h). Consistent states are
// built with Eigen::AngleAxisd, not with the project's exponential map.
#include "ifd/residuals/dynamics/rotation_kinematics_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace rotation_kinematics_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::Euclidean;
using test::EvaluateResidual;
using test::FromWxyz;
using test::MakeElement;
using test::Quaternion;
using test::RandomUnitQuaternion;
using test::RandomVector3;
using test::ToWxyz;

const std::vector<const ceres::Manifold*> kManifolds = {
    Euclidean(), Quaternion(), Quaternion()};

ElementBlock Element(const Eigen::Vector3d& omega, std::mt19937* rng) {
  return MakeElement(RandomVector3(250.0, rng), omega, RandomVector3(3e4, rng),
                     test::RandomVector(4, -0.1, 0.5, rng));
}

// q_{i+1} = AngleAxis(|omega| dt, omega/|omega|) * q_i, by Eigen.
Eigen::Vector4d Propagate(const Eigen::Vector3d& omega, double dt,
                          const Eigen::Vector4d& q_i) {
  const double angle = omega.norm() * dt;
  return ToWxyz(
      Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized())) *
      FromWxyz(q_i));
}

struct Case {
  ElementBlock element;
  Eigen::Vector4d q_i, q_next;
  std::vector<const double*> Parameters() const {
    return {element.data(), q_i.data(), q_next.data()};
  }
};

// 1. Exact propagation, small and large steps, either quaternion sign.
TEST(RotationKinematicsResidual, ZeroForExactPropagation) {
  std::mt19937 rng(300);
  for (double dt : {6.0 / 61.0, 0.5, 2.5}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RotationKinematicsResidual::Create(dt, Scales()));
    for (int trial = 0; trial < 10; ++trial) {
      Case c;
      const Eigen::Vector3d omega = RandomVector3(1.2, &rng);  // up to ~3 rad
      c.element = Element(omega, &rng);
      c.q_i = RandomUnitQuaternion(&rng);
      c.q_next = Propagate(omega, dt, c.q_i);
      EXPECT_LT(EvaluateResidual(*cost, c.Parameters()).norm(), 1e-15);
      for (double si : {1.0, -1.0}) {
        for (double sn : {1.0, -1.0}) {
          Case f = c;
          f.q_i *= si;
          f.q_next *= sn;
          EXPECT_LT(EvaluateResidual(*cost, f.Parameters()).norm(), 1e-15);
        }
      }
    }
  }
}

// A full 360 deg roll in one step returns the quaternion as -q_i: still a
// zero defect.
TEST(RotationKinematicsResidual, ZeroAfterFullTurnWithNegatedQuaternion) {
  const double dt = 6.0;
  std::unique_ptr<ceres::CostFunction> cost(
      RotationKinematicsResidual::Create(dt, Scales()));
  std::mt19937 rng(301);
  Case c;
  c.element = Element(Eigen::Vector3d(2.0 * kPi / dt, 0, 0), &rng);
  c.q_i = RandomUnitQuaternion(&rng);
  c.q_next = -c.q_i;
  EXPECT_LT(EvaluateResidual(*cost, c.Parameters()).norm(), 1e-14);
}

// The defect is the inertial rotation vector of the mismatch (to first
// order), divided by the angle scale.
TEST(RotationKinematicsResidual, ResidualIsTheInertialMismatchRotation) {
  const double dt = 0.2;
  Scales scales;
  scales.angle = 0.5;
  std::unique_ptr<ceres::CostFunction> cost(
      RotationKinematicsResidual::Create(dt, scales));
  std::mt19937 rng(302);
  const Eigen::Vector3d omega = RandomVector3(1.0, &rng);
  Case c;
  c.element = Element(omega, &rng);
  c.q_i = RandomUnitQuaternion(&rng);
  const Eigen::Vector3d eps = 1e-5 * Eigen::Vector3d(0.3, -0.7, 0.5);
  c.q_next = ToWxyz(
      Eigen::Quaterniond(Eigen::AngleAxisd(eps.norm(), eps.normalized())) *
      FromWxyz(Propagate(omega, dt, c.q_i)));
  EXPECT_LT((EvaluateResidual(*cost, c.Parameters()) - eps / 0.5).norm(),
            1e-14);
  // A finite mismatch: sin(theta) n exactly.
  const double theta = 0.8;
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, -2) / 3.0;
  c.q_next = ToWxyz(Eigen::Quaterniond(Eigen::AngleAxisd(theta, n)) *
                    FromWxyz(Propagate(omega, dt, c.q_i)));
  EXPECT_LT(
      (EvaluateResidual(*cost, c.Parameters()) - std::sin(theta) * n / 0.5)
          .norm(),
      1e-14);
}

// 2. Jacobians at random points and at consistent points.
TEST(RotationKinematicsResidual, JacobiansAtRandomAndConsistentPoints) {
  std::mt19937 rng(303);
  for (double dt : {6.0 / 61.0, 1.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RotationKinematicsResidual::Create(dt, Scales()));
    for (int trial = 0; trial < 5; ++trial) {
      Case c;
      const Eigen::Vector3d omega = RandomVector3(1.0, &rng);
      c.element = Element(omega, &rng);
      c.q_i = RandomUnitQuaternion(&rng);
      c.q_next = RandomUnitQuaternion(&rng);
      EXPECT_TRUE(CheckJacobians(*cost, c.Parameters(), kManifolds));
      c.q_next = Propagate(omega, dt, c.q_i);
      EXPECT_TRUE(CheckJacobians(*cost, c.Parameters(), kManifolds));
    }
  }
}

// 3. Degenerate: zero rate, identity attitude, sign flips.
TEST(RotationKinematicsResidual, ZeroRateIdentityAttitudeAndSignFlip) {
  const double dt = 6.0 / 61.0;
  std::unique_ptr<ceres::CostFunction> cost(
      RotationKinematicsResidual::Create(dt, Scales()));
  std::mt19937 rng(304);
  std::vector<Case> cases;
  Case c;
  c.element = Element(Eigen::Vector3d::Zero(), &rng);
  c.q_i = Eigen::Vector4d(1, 0, 0, 0);
  c.q_next = c.q_i;
  cases.push_back(c);  // omega = 0, identity, consistent
  c.q_next = RandomUnitQuaternion(&rng);
  cases.push_back(c);  // omega = 0, identity q_i, arbitrary q_next
  c.q_i = RandomUnitQuaternion(&rng);
  c.q_next = c.q_i;
  cases.push_back(c);  // omega = 0, consistent
  c.element = Element(Eigen::Vector3d(0.5, 0, 0), &rng);
  c.q_i = Eigen::Vector4d(1, 0, 0, 0);
  c.q_next = Propagate(Eigen::Vector3d(0.5, 0, 0), dt, c.q_i);
  cases.push_back(c);  // pure roll from identity
  for (const Case& base : cases) {
    const Eigen::VectorXd r = EvaluateResidual(*cost, base.Parameters());
    for (double si : {1.0, -1.0}) {
      for (double sn : {1.0, -1.0}) {
        Case f = base;
        f.q_i *= si;
        f.q_next *= sn;
        EXPECT_LT((EvaluateResidual(*cost, f.Parameters()) - r)
                      .lpNorm<Eigen::Infinity>(),
                  1e-15);
        EXPECT_TRUE(CheckJacobians(*cost, f.Parameters(), kManifolds));
      }
    }
  }
  EXPECT_EQ(EvaluateResidual(*cost, cases[0].Parameters()).norm(), 0.0);
  EXPECT_LT(EvaluateResidual(*cost, cases[2].Parameters()).norm(), 1e-15);
}

// 4. Every residual entry written.
TEST(RotationKinematicsResidual, WritesEveryEntry) {
  std::mt19937 rng(305);
  std::unique_ptr<ceres::CostFunction> cost(
      RotationKinematicsResidual::Create(0.1, Scales()));
  Case c;
  c.element = Element(RandomVector3(1.0, &rng), &rng);
  c.q_i = RandomUnitQuaternion(&rng);
  c.q_next = RandomUnitQuaternion(&rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, c.Parameters()));
  c.element = Element(Eigen::Vector3d::Zero(), &rng);
  c.q_i = Eigen::Vector4d(1, 0, 0, 0);
  c.q_next = c.q_i;
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, c.Parameters()));
}

// The contract (src/testing/residual_contract.h): elements of rates of
// about 1 rad/s, short and long steps.
TEST(RotationKinematicsResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<ElementBlock>{block} = Element(RandomVector3(1.0, rng), rng);
      });
  for (double dt : {6.0 / 61.0, 1.0}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RotationKinematicsResidual::Create(dt, Scales()));
    EXPECT_TRUE(CheckResidualContract(
        *cost,
        {element, ContractBlock::Attitude(), ContractBlock::Attitude()}));
  }
}

}  // namespace
}  // namespace rotation_kinematics_residual_test
}  // namespace ifd
