// Tests of the angular-momentum equation (e)
// (residuals/dynamics/angular_momentum_residual.h):
//   J_bar (alpha_i^T omega) - 1/2 (alpha_i^T + alpha_{i+1}^T) h = 0.
// Consistent states solve this linear system for h with Eigen, with
// q_{i+1} = R(omega dt) q_i built by Eigen::AngleAxisd.
#include "ifd/residuals/dynamics/angular_momentum_residual.h"

#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace angular_momentum_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::EigenMatrix;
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

// Jacobian entries with respect to h are 1/scale ~ 6e-7: a tight absolute
// floor keeps them checked.
const test::JacobianTolerance kTolerance{1e-13, 1e-8};

struct Case {
  ElementBlock element;
  Eigen::Vector4d q_i, q_next;
  std::vector<const double*> Parameters() const {
    return {element.data(), q_i.data(), q_next.data()};
  }
};

Eigen::Vector4d Propagate(const Eigen::Vector3d& omega, double dt,
                          const Eigen::Vector4d& q_i) {
  const double angle = omega.norm() * dt;
  return ToWxyz(
      Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized())) *
      FromWxyz(q_i));
}

// h = 2 (alpha_i^T + alpha_{i+1}^T)^{-1} J_bar alpha_i^T omega.
Case Consistent(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& omega,
                double dt, const Eigen::Vector4d& q_i, std::mt19937* rng) {
  Case c;
  c.q_i = q_i;
  c.q_next = Propagate(omega, dt, q_i);
  const Eigen::Matrix3d ai = EigenMatrix(c.q_i), an = EigenMatrix(c.q_next);
  const Eigen::Vector3d h = 2.0 * (ai.transpose() + an.transpose())
                                      .fullPivLu()
                                      .solve(inertia * ai.transpose() * omega);
  c.element = MakeElement(RandomVector3(250.0, rng), omega, h,
                          test::RandomVector(4, -0.1, 0.5, rng));
  return c;
}

// 1. Zero on the solved h, for several steps and both quaternion signs.
TEST(AngularMomentumResidual, ZeroOnSolvedMomentum) {
  const RigidBody body = test::A4DBody();
  const Scales scales = test::A4DScales();
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, scales));
  std::mt19937 rng(400);
  for (double dt : {6.0 / 61.0, 0.5, 2.0}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Case c = Consistent(body.inertia, RandomVector3(1.0, &rng), dt,
                                RandomUnitQuaternion(&rng), &rng);
      for (double si : {1.0, -1.0}) {
        for (double sn : {1.0, -1.0}) {
          Case f = c;
          f.q_i *= si;
          f.q_next *= sn;
          EXPECT_LT(EvaluateResidual(*cost, f.Parameters()).norm(), 1e-14)
              << "dt " << dt;
        }
      }
    }
  }
}

// With alpha_{i+1} = alpha_i the equation is h = J_i omega,
// J_i = alpha_i J_bar alpha_i^T (the continuous relation).
TEST(AngularMomentumResidual, ZeroForInertialMomentumWhenNotRotated) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, test::A4DScales()));
  std::mt19937 rng(401);
  for (int trial = 0; trial < 10; ++trial) {
    Case c;
    c.q_i = RandomUnitQuaternion(&rng);
    c.q_next = c.q_i;
    const Eigen::Vector3d omega = RandomVector3(1.0, &rng);
    const Eigen::Matrix3d a = EigenMatrix(c.q_i);
    c.element = MakeElement(RandomVector3(250.0, &rng), omega,
                            a * body.inertia * a.transpose() * omega,
                            Eigen::Vector4d::Zero());
    EXPECT_LT(EvaluateResidual(*cost, c.Parameters()).norm(), 1e-14);
  }
}

// Scaled value: with h = 0 the residual is J_bar alpha^T omega / scale.
TEST(AngularMomentumResidual, ResidualIsTheScaledDefect) {
  const RigidBody body = test::A4DBody();
  Scales scales;
  scales.angular_momentum = 3.0e4;
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, scales));
  std::mt19937 rng(402);
  Case c;
  c.q_i = RandomUnitQuaternion(&rng);
  c.q_next = RandomUnitQuaternion(&rng);
  const Eigen::Vector3d omega(0.3, -0.2, 0.1);
  c.element = MakeElement(Eigen::Vector3d::Zero(), omega,
                          Eigen::Vector3d::Zero(), Eigen::Vector4d::Zero());
  const Eigen::Vector3d expected =
      body.inertia * EigenMatrix(c.q_i).transpose() * omega / 3.0e4;
  EXPECT_LT((EvaluateResidual(*cost, c.Parameters()) - expected).norm(), 1e-14);
}

// 2. Jacobians at random and consistent points.
TEST(AngularMomentumResidual, JacobiansAtRandomAndConsistentPoints) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, test::A4DScales()));
  std::mt19937 rng(403);
  for (int trial = 0; trial < 5; ++trial) {
    Case c;
    c.q_i = RandomUnitQuaternion(&rng);
    c.q_next = RandomUnitQuaternion(&rng);
    c.element = MakeElement(RandomVector3(250.0, &rng),
                            RandomVector3(1.0, &rng), RandomVector3(4e4, &rng),
                            test::RandomVector(4, -0.1, 0.5, &rng));
    EXPECT_TRUE(CheckJacobians(*cost, c.Parameters(), kManifolds, kTolerance));
    const Case s = Consistent(body.inertia, RandomVector3(1.0, &rng), 0.5,
                              RandomUnitQuaternion(&rng), &rng);
    EXPECT_TRUE(CheckJacobians(*cost, s.Parameters(), kManifolds, kTolerance));
  }
}

// 3. Degenerate: zero rate (then h = 0), identity attitude, sign flips.
TEST(AngularMomentumResidual, ZeroRateIdentityAttitudeAndSignFlip) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, test::A4DScales()));
  std::mt19937 rng(404);
  std::vector<Case> cases;
  Case c;
  c.q_i = Eigen::Vector4d(1, 0, 0, 0);
  c.q_next = c.q_i;
  c.element = ElementBlock::Zero();
  cases.push_back(c);  // all zero, identity
  c.q_i = RandomUnitQuaternion(&rng);
  c.q_next = c.q_i;
  cases.push_back(c);  // zero rate and momentum, random attitude
  cases.push_back(Consistent(body.inertia, Eigen::Vector3d(0.6, 0, 0),
                             6.0 / 61.0, Eigen::Vector4d(1, 0, 0, 0), &rng));
  for (const Case& base : cases) {
    const Eigen::VectorXd r = EvaluateResidual(*cost, base.Parameters());
    EXPECT_LT(r.norm(), 1e-14);
    for (double si : {1.0, -1.0}) {
      for (double sn : {1.0, -1.0}) {
        Case f = base;
        f.q_i *= si;
        f.q_next *= sn;
        EXPECT_LT((EvaluateResidual(*cost, f.Parameters()) - r)
                      .lpNorm<Eigen::Infinity>(),
                  1e-15);
        EXPECT_TRUE(
            CheckJacobians(*cost, f.Parameters(), kManifolds, kTolerance));
      }
    }
  }
}

// 4. Every residual entry written.
TEST(AngularMomentumResidual, WritesEveryEntry) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, test::A4DScales()));
  std::mt19937 rng(405);
  Case c;
  c.q_i = RandomUnitQuaternion(&rng);
  c.q_next = RandomUnitQuaternion(&rng);
  c.element = MakeElement(RandomVector3(250.0, &rng), RandomVector3(1.0, &rng),
                          RandomVector3(4e4, &rng), Eigen::Vector4d::Zero());
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, c.Parameters()));
  c.q_i = Eigen::Vector4d(1, 0, 0, 0);
  c.q_next = c.q_i;
  c.element = ElementBlock::Zero();
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, c.Parameters()));
}

// The contract (src/testing/residual_contract.h): the A-4D's inertia,
// elements of 50-250 m/s, rates of about 1 rad/s and momenta of its size.
TEST(AngularMomentumResidual, MeetsTheContract) {
  const RigidBody body = test::A4DBody();
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Map<ElementBlock>{block} =
            MakeElement(speed * RandomVector3(1.0, rng).normalized(),
                        RandomVector3(1.0, rng), RandomVector3(4e4, rng),
                        test::RandomVector(4, -0.1, 0.5, rng));
      });
  std::unique_ptr<ceres::CostFunction> cost(
      AngularMomentumResidual::Create(body.inertia, test::A4DScales()));
  EXPECT_TRUE(CheckResidualContract(
      *cost, {element, ContractBlock::Attitude(), ContractBlock::Attitude()},
      {kTolerance}));
}

}  // namespace
}  // namespace angular_momentum_residual_test
}  // namespace ifd
