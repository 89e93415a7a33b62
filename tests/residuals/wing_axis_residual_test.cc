// Tests of the wing-axis condition
// (residuals/constraints/wing_axis_residual.h): r = e_2 . e_0 with e_2 = alpha
// i_2; for the helicoidal roll e_0 = R(chi i_1) i_3.
#include "ifd/residuals/constraints/wing_axis_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace wing_axis_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::EvaluateResidual;
using test::Quaternion;
using test::RandomUniform;
using test::RandomUnitQuaternion;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Quaternion()};

Eigen::Quaterniond About(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

Eigen::Vector3d E0(double chi) {
  return About(chi, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
}

// 1. alpha = R1(chi) R3(psi) R2(theta) keeps e_2 = R1(chi) R3(psi) i_2 in
// the plane normal to R1(chi) i_3: zero for any psi, theta, either sign.
TEST(WingAxisResidual, ZeroOnHelicoidalAttitudes) {
  std::mt19937 rng(700);
  for (int trial = 0; trial < 20; ++trial) {
    const double chi = RandomUniform(-kPi, 3.0 * kPi, &rng);
    const double psi = RandomUniform(-0.3, 0.3, &rng);
    const double theta = RandomUniform(-0.3, 0.3, &rng);
    std::unique_ptr<ceres::CostFunction> cost(
        WingAxisResidual::Create(E0(chi)));
    const Eigen::Vector4d q =
        test::ToWxyz(About(chi, Eigen::Vector3d::UnitX()) *
                     About(psi, Eigen::Vector3d::UnitZ()) *
                     About(theta, Eigen::Vector3d::UnitY()));
    const Eigen::Vector4d minus_q = -q;
    EXPECT_LT(std::abs(EvaluateResidual(*cost, {q.data()})[0]), 1e-15);
    EXPECT_LT(std::abs(EvaluateResidual(*cost, {minus_q.data()})[0]), 1e-15);
  }
}

// A roll error epsilon about i_1 gives r = sin(epsilon).
TEST(WingAxisResidual, RollErrorGivesItsSine) {
  const double chi = 0.9;
  std::unique_ptr<ceres::CostFunction> cost(WingAxisResidual::Create(E0(chi)));
  for (double eps : {1e-6, 0.1, -0.5, 1.2}) {
    const Eigen::Vector4d q =
        test::ToWxyz(About(chi + eps, Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(EvaluateResidual(*cost, {q.data()})[0], std::sin(eps), 1e-15);
  }
}

// 2. Jacobians at random points.
TEST(WingAxisResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(701);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(
        WingAxisResidual::Create(RandomVector3(1.0, &rng).normalized()));
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    EXPECT_TRUE(CheckJacobians(*cost, {q.data()}, kManifolds));
  }
}

// 3. Degenerate: identity attitude with e_0 = i_3 (chi = 0), sign flip, and
// e_0 along e_2 (the residual's maximum, zero gradient).
TEST(WingAxisResidual, IdentitySignFlipAndExtremum) {
  const Eigen::Vector4d identity(1, 0, 0, 0), minus_identity(-1, 0, 0, 0);
  for (const Eigen::Vector3d& e0 :
       {Eigen::Vector3d(Eigen::Vector3d::UnitZ()),
        Eigen::Vector3d(Eigen::Vector3d::UnitY()), E0(kPi / 2)}) {
    std::unique_ptr<ceres::CostFunction> cost(WingAxisResidual::Create(e0));
    EXPECT_EQ(EvaluateResidual(*cost, {identity.data()})[0],
              EvaluateResidual(*cost, {minus_identity.data()})[0]);
    EXPECT_NEAR(EvaluateResidual(*cost, {identity.data()})[0], e0[1], 1e-16);
    EXPECT_TRUE(CheckJacobians(*cost, {identity.data()}, kManifolds));
    EXPECT_TRUE(CheckJacobians(*cost, {minus_identity.data()}, kManifolds));
  }
  std::mt19937 rng(702);
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng), minus_q = -q;
  std::unique_ptr<ceres::CostFunction> cost(WingAxisResidual::Create(E0(1.0)));
  EXPECT_EQ(EvaluateResidual(*cost, {q.data()})[0],
            EvaluateResidual(*cost, {minus_q.data()})[0]);
  EXPECT_TRUE(CheckJacobians(*cost, {minus_q.data()}, kManifolds));
}

// 4. Every residual entry written.
TEST(WingAxisResidual, WritesEveryEntry) {
  std::mt19937 rng(703);
  std::unique_ptr<ceres::CostFunction> cost(WingAxisResidual::Create(E0(0.4)));
  const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
  const Eigen::Vector4d identity(1, 0, 0, 0);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {q.data()}));
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {identity.data()}));
}

// The contract (src/testing/residual_contract.h): the helicoidal roll's
// e_0 at the start and a quarter turn in.
TEST(WingAxisResidual, MeetsTheContract) {
  for (double chi : {0.0, 0.9, kPi / 2}) {
    std::unique_ptr<ceres::CostFunction> cost(
        WingAxisResidual::Create(E0(chi)));
    EXPECT_TRUE(CheckResidualContract(*cost, {ContractBlock::Attitude()}));
  }
}

}  // namespace
}  // namespace wing_axis_residual_test
}  // namespace ifd
