// Tests of a two-point problem's boundary condition
// (residuals/dynamics/boundary_state_residual.h):
// r = P [d(alpha, alpha_ref) / s_angle; (lb - lb_ref) / s_l;
// (hb - hb_ref) / s_h], zero at the reference state, linear in the momenta,
// and on the attitude the inertial rotation vector for small rotations.
#include "ifd/residuals/dynamics/boundary_state_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace boundary_state_residual_test {
namespace {

using test::CheckResidualContract;
using test::ContractBlock;
using test::EvaluateResidual;
using test::RandomUniform;
using test::RandomUnitQuaternion;
using Rows = BoundaryStateResidual::Rows;
using Momenta = Eigen::Matrix<double, 6, 1>;

Scales TestScales() {
  Scales s;
  s.angle = 1.0;
  s.linear_momentum = 2.0e6;
  s.angular_momentum = 3.0e4;
  return s;
}

Rows RandomRows(int rows, std::mt19937* rng) {
  Rows p(rows, 9);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < 9; ++c) p(r, c) = RandomUniform(-1, 1, rng);
  }
  return p;
}

Eigen::VectorXd Residual(const Rows& p, const Eigen::Vector4d& q_ref,
                         const Momenta& pb_ref, const Eigen::Vector4d& q,
                         const Momenta& pb) {
  std::unique_ptr<ceres::CostFunction> cost(
      BoundaryStateResidual::Create(q_ref, pb_ref, p, TestScales()));
  return EvaluateResidual(*cost, {q.data(), pb.data()});
}

// 1. Zero at the reference state, either quaternion sign.
TEST(BoundaryStateResidual, ZeroAtTheReference) {
  std::mt19937 rng(71);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const Momenta pb = Momenta::Random() * 1e5;
    const Rows p = RandomRows(1 + trial % 9, &rng);
    for (double sign : {1.0, -1.0}) {
      EXPECT_LT(Residual(p, q, pb, sign * q, pb).lpNorm<Eigen::Infinity>(),
                1e-14);
    }
  }
}

// 2. The momenta columns: (lb - lb_ref) / s_l and (hb - hb_ref) / s_h
// exactly; the attitude columns: a small rotation exp(theta a) alpha_ref
// gives theta a (to O(theta^3)), in the inertial frame.
TEST(BoundaryStateResidual, ColumnsAreTheScaledDeviations) {
  std::mt19937 rng(72);
  const Eigen::Vector4d q_ref = RandomUnitQuaternion(&rng);
  const Momenta pb_ref = Momenta::Random() * 1e5;
  const Scales s = TestScales();
  for (int c = 0; c < 9; ++c) {
    Rows p = Rows::Zero(1, 9);
    p(0, c) = 1.0;
    Eigen::Vector4d q = q_ref;
    Momenta pb = pb_ref;
    double expected = 0;
    if (c < 3) {
      const double theta = 1e-4;
      const Eigen::Quaterniond turn(
          Eigen::AngleAxisd(theta, Eigen::Vector3d::Unit(c)));
      const Eigen::Quaterniond ref(q_ref[0], q_ref[1], q_ref[2], q_ref[3]);
      const Eigen::Quaterniond moved = turn * ref;
      q << moved.w(), moved.x(), moved.y(), moved.z();
      expected = theta / s.angle;
    } else {
      pb[c - 3] += 123.0;
      expected = 123.0 / (c < 6 ? s.linear_momentum : s.angular_momentum);
    }
    EXPECT_NEAR(Residual(p, q_ref, pb_ref, q, pb)[0], expected,
                1e-11 + 1e-8 * std::abs(expected))
        << "column " << c;
  }
}

TEST(BoundaryStateResidual, MeetsTheContract) {
  std::mt19937 rng(73);
  for (int rows : {1, 4, 9}) {
    const Eigen::Vector4d q_ref = RandomUnitQuaternion(&rng);
    const Momenta pb_ref = Momenta::Random() * 1e5;
    std::unique_ptr<ceres::CostFunction> cost(BoundaryStateResidual::Create(
        q_ref, pb_ref, RandomRows(rows, &rng), TestScales()));
    EXPECT_TRUE(CheckResidualContract(
        *cost, {ContractBlock::Attitude(),
                ContractBlock::Euclidean([](std::mt19937* g, double* x) {
                  for (int k = 0; k < 6; ++k)
                    x[k] = RandomUniform(-1e5, 1e5, g);
                })}));
  }
}

}  // namespace
}  // namespace boundary_state_residual_test
}  // namespace ifd
