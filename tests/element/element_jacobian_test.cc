// Tests of the hand-derived Jacobian of the element equations
// (src/element/element_jacobian.h): against the functors' automatic derivatives
// (residuals/, through ceres::QuaternionManifold's PlusJacobian, an
// independent route) at random states, at the degenerate points (zero rate,
// identity attitude, a quaternion sign flip), with every entry written; and
// the left Jacobian of SO(3) against differences of the exponential map.
#include "ifd/element/element_jacobian.h"

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "Eigen/Core"
#include "ceres/manifold.h"
#include "gtest/gtest.h"
#include "ifd/core/rotation.h"
#include "ifd/model/force_laws.h"
#include "ifd/residuals/dynamics/angular_momentum_residual.h"
#include "ifd/residuals/dynamics/position_kinematics_residual.h"
#include "ifd/residuals/dynamics/rotation_kinematics_residual.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace element_jacobian_test {
namespace {

using Jacobian = Eigen::Matrix<double, kElementEquationRows,
                               ElementColumns::kSize, Eigen::RowMajor>;

struct ElementState {
  ElementVector element;
  NodeState node, next;
  ElementBlocks Blocks() {
    ElementBlocks b;
    b.element = element.data();
    b.q_i = node.q.data();
    b.q_next = next.q.data();
    b.x_i = node.x.data();
    b.x_next = next.x.data();
    b.pb_i = node.pb.data();
    b.pb_next = next.pb.data();
    return b;
  }
};

// A flight-like state: v about 190 m/s, body rates up to `rate`, the next
// attitude near R(omega dt) alpha_i.
ElementState RandomState(double rate, double dt, std::mt19937* rng) {
  ElementState s;
  const Eigen::Vector3d omega = test::RandomVector3(rate, rng);
  s.element << Eigen::Vector3d(190.0, 0.0, 0.0) + test::RandomVector3(10, rng),
      omega, test::RandomVector3(2e4, rng),
      test::RandomVector(4, -0.05, 0.05, rng);
  s.node.q = test::RandomUnitQuaternion(rng);
  const Eigen::Vector3d step = omega * dt + test::RandomVector3(0.01, rng);
  Eigen::Vector4d q_step;
  ExpQuaternion(step.data(), q_step.data());
  ComposeQuaternions(q_step.data(), s.node.q.data(), s.next.q.data());
  const double mass = test::A4DBody().mass;
  for (NodeState* node : {&s.node, &s.next}) {
    node->x = test::RandomVector3(100.0, rng);
    node->pb << mass * (Eigen::Vector3d(190.0, 0, 0) +
                        test::RandomVector3(10, rng)),
        test::RandomVector3(2e4, rng);
  }
  return s;
}

// The reference: the four functors of AddElementEquations by automatic
// differentiation, ambient Jacobians times the manifold's PlusJacobian.
Jacobian AutoDiffJacobian(const AircraftModel& model, double dt,
                          ElementState* s) {
  const ElementBlocks b = s->Blocks();
  struct Term {
    std::unique_ptr<ceres::CostFunction> cost;
    std::vector<double*> blocks;
    std::vector<int> columns;  // tangent column of each block (-1: none)
  };
  using C = ElementColumns;
  std::vector<Term> terms;
  terms.push_back(
      {std::unique_ptr<ceres::CostFunction>(model.CreateMomentumBalance(dt)),
       {b.element, b.q_i, b.pb_i, b.pb_next},
       {C::kElement, C::kNode + C::kAttitude, C::kNode + C::kMomenta,
        C::kNextNode + C::kMomenta}});
  terms.push_back(
      {std::unique_ptr<ceres::CostFunction>(
           PositionKinematicsResidual::Create(dt, model.scales())),
       {b.element, b.x_i, b.x_next},
       {C::kElement, C::kNode + C::kPosition, C::kNextNode + C::kPosition}});
  terms.push_back(
      {std::unique_ptr<ceres::CostFunction>(
           RotationKinematicsResidual::Create(dt, model.scales())),
       {b.element, b.q_i, b.q_next},
       {C::kElement, C::kNode + C::kAttitude, C::kNextNode + C::kAttitude}});
  terms.push_back(
      {std::unique_ptr<ceres::CostFunction>(AngularMomentumResidual::Create(
           model.body().inertia, model.scales())),
       {b.element, b.q_i, b.q_next},
       {C::kElement, C::kNode + C::kAttitude, C::kNextNode + C::kAttitude}});
  const ceres::QuaternionManifold quaternion;
  Jacobian j = Jacobian::Zero();
  int row = 0;
  for (Term& t : terms) {
    const int m = t.cost->num_residuals();
    std::vector<Eigen::MatrixXd> ambient;
    std::vector<double*> jacobians;
    for (size_t p = 0; p < t.blocks.size(); ++p) {
      ambient.emplace_back(m, t.cost->parameter_block_sizes()[p]);
    }
    std::vector<
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        row_major;
    for (size_t p = 0; p < t.blocks.size(); ++p) {
      row_major.emplace_back(m, t.cost->parameter_block_sizes()[p]);
      jacobians.push_back(row_major.back().data());
    }
    std::vector<double> r(m);
    EXPECT_TRUE(t.cost->Evaluate(t.blocks.data(), r.data(), jacobians.data()));
    for (size_t p = 0; p < t.blocks.size(); ++p) {
      Eigen::MatrixXd tangent = row_major[p];
      if (row_major[p].cols() == 4) {
        Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus;
        quaternion.PlusJacobian(t.blocks[p], plus.data());
        tangent = row_major[p] * plus;
      }
      j.block(row, t.columns[p], m, tangent.cols()) += tangent;
    }
    row += m;
  }
  return j;
}

void ExpectSameJacobian(const AircraftModel& model, double dt,
                        ElementState* s) {
  const Jacobian reference = AutoDiffJacobian(model, dt, s);
  // Every entry written: fill with NaN first.
  Jacobian j;
  j.setConstant(std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(ElementEquationsJacobian(model, dt, s->Blocks(),
                                       ElementColumns::kSize, j.data()));
  ASSERT_TRUE(j.allFinite());
  // Absolute plus relative (per column: the columns have SI units).
  for (int c = 0; c < ElementColumns::kSize; ++c) {
    const double scale = reference.col(c).cwiseAbs().maxCoeff();
    for (int r = 0; r < kElementEquationRows; ++r) {
      EXPECT_NEAR(j(r, c), reference(r, c), 1e-12 + 1e-10 * scale)
          << "row " << r << " column " << c;
    }
  }
}

class ElementJacobianTest : public ::testing::Test {
 protected:
  ElementJacobianTest()
      : model_(MakeLinearAircraftModel(test::A4DAircraftData())) {}
  std::unique_ptr<AircraftModel> model_;
};

TEST_F(ElementJacobianTest, MatchesTheFunctorsAutomaticDerivatives) {
  std::mt19937 rng(15);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    const double dt = trial % 2 == 0 ? 0.1 : 0.0006;
    ElementState s = RandomState(2.5, dt, &rng);
    ExpectSameJacobian(*model_, dt, &s);
  }
}

TEST_F(ElementJacobianTest, DegeneratePoints) {
  std::mt19937 rng(16);
  ElementState s = RandomState(1.0, 0.1, &rng);
  {
    SCOPED_TRACE("zero rate");
    ElementState z = s;
    z.element.segment<3>(ElementLayout::kOmega).setZero();
    ExpectSameJacobian(*model_, 0.1, &z);
  }
  {
    SCOPED_TRACE("identity attitudes");
    ElementState z = s;
    z.node.q << 1, 0, 0, 0;
    z.next.q << 1, 0, 0, 0;
    ExpectSameJacobian(*model_, 0.1, &z);
  }
  {
    SCOPED_TRACE("quaternion sign flip");
    ElementState z = s;
    z.next.q = -z.next.q;
    ExpectSameJacobian(*model_, 0.1, &z);
    z.node.q = -z.node.q;
    ExpectSameJacobian(*model_, 0.1, &z);
  }
}

TEST(LeftJacobianSO3Test, MatchesDifferencesOfTheExponential) {
  // R(phi + e) R(phi)^T = R(J_l(phi) e) to first order: central differences
  // of the axial vector, on both branches (above and below |phi| = 1e-4).
  std::mt19937 rng(17);
  for (double size : {1.5, 0.3, 1e-3, 5e-5, 0.0}) {
    SCOPED_TRACE(size);
    const Eigen::Vector3d phi =
        size * test::RandomVector3(1.0, &rng).normalized();
    const Eigen::Matrix3d j = LeftJacobianSO3(phi);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d plus = phi, minus = phi;
      plus[k] += h;
      minus[k] -= h;
      const Eigen::Matrix3d d =
          ExpMatrix(plus.data()) * ExpMatrix(minus.data()).transpose();
      const Eigen::Vector3d axial =
          0.5 * Eigen::Vector3d(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0),
                                d(1, 0) - d(0, 1));
      EXPECT_LT((axial / (2 * h) - j.col(k)).norm(), 1e-8) << k;
    }
  }
}

}  // namespace
}  // namespace element_jacobian_test
}  // namespace ifd
