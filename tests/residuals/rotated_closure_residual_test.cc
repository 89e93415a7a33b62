// Tests of the closure of a periodic maneuver up to a heading change
// (residuals/dynamics/rotated_closure_residual.h): zero where node n+1 is
// node 1 turned about the vertical (attitude by Eigen's AngleAxis, momenta
// by its matrix), the scaled deviations otherwise, and the contract.
#include "ifd/residuals/dynamics/rotated_closure_residual.h"

#include <cmath>
#include <memory>
#include <random>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace rotated_closure_residual_test {
namespace {

using test::CheckResidualContract;
using test::ContractBlock;
using test::EvaluateResidual;
using test::RandomUniform;
using test::RandomUnitQuaternion;
using Momenta = Eigen::Matrix<double, 6, 1>;

Scales TestScales() {
  Scales s;
  s.angle = 1.0;
  s.linear_momentum = 2.0e6;
  s.angular_momentum = 3.0e4;
  return s;
}

// Node 1's state turned by dpsi about i_3.
void Turned(double dpsi, const Eigen::Vector4d& q1, const Momenta& pb1,
            Eigen::Vector4d* qn, Momenta* pbn) {
  const Eigen::AngleAxisd turn(dpsi, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(turn) * Eigen::Quaterniond(q1[0], q1[1], q1[2], q1[3]);
  *qn << q.w(), q.x(), q.y(), q.z();
  pbn->head<3>() = turn * pb1.head<3>();
  pbn->tail<3>() = turn * pb1.tail<3>();
}

TEST(RotatedClosureResidual, ZeroWhereNodeNPlus1IsNode1Turned) {
  std::mt19937 rng(81);
  for (double dpsi : {0.0, 0.5 * M_PI, -1.0, 3.0}) {
    const Eigen::Vector4d q1 = RandomUnitQuaternion(&rng);
    const Momenta pb1 = Momenta::Random() * 1e5;
    Eigen::Vector4d qn;
    Momenta pbn;
    Turned(dpsi, q1, pb1, &qn, &pbn);
    std::unique_ptr<ceres::CostFunction> cost(
        RotatedClosureResidual::Create(dpsi, TestScales()));
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector4d qs = sign * qn;
      EXPECT_LT(EvaluateResidual(*cost,
                                 {q1.data(), pb1.data(), qs.data(), pbn.data()})
                    .lpNorm<Eigen::Infinity>(),
                1e-12);
    }
    // A velocity off by 100 kg m/s along i_2 is 100 / s_l in row 4.
    Momenta off = pbn;
    off[1] += 100.0;
    const Eigen::VectorXd r =
        EvaluateResidual(*cost, {q1.data(), pb1.data(), qn.data(), off.data()});
    EXPECT_NEAR(r[4], 100.0 / TestScales().linear_momentum, 1e-15);
  }
}

TEST(RotatedClosureResidual, MeetsTheContract) {
  const auto momenta = ContractBlock::Euclidean([](std::mt19937* g, double* x) {
    for (int k = 0; k < 6; ++k) x[k] = RandomUniform(-1e5, 1e5, g);
  });
  for (double dpsi : {0.0, 1.3}) {
    std::unique_ptr<ceres::CostFunction> cost(
        RotatedClosureResidual::Create(dpsi, TestScales()));
    EXPECT_TRUE(
        CheckResidualContract(*cost, {ContractBlock::Attitude(), momenta,
                                      ContractBlock::Attitude(), momenta}));
  }
}

}  // namespace
}  // namespace rotated_closure_residual_test
}  // namespace ifd
