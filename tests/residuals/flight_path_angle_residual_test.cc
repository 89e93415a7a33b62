// Tests of the prescribed flight-path angle
// (residuals/constraints/flight_path_angle_residual.h): gamma = asin(-v_3 /
// |v|), i_3 down, r = (gamma - gamma_ref) / angle scale. Velocities are built
// from (speed, gamma, track chi) as V (cos g cos chi, cos g sin chi, -sin g),
// and the Jacobian is checked against the closed form of the gradient of
// asin(-v_3 / |v|).
#include "ifd/residuals/constraints/flight_path_angle_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace flight_path_angle_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ContractBlock;
using test::ElementBlock;
using test::ElementWithVelocity;
using test::Euclidean;
using test::EvaluateResidual;
using test::RandomUniform;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Euclidean()};

Eigen::Vector3d Velocity(double speed, double gamma, double chi) {
  return speed * Eigen::Vector3d(std::cos(gamma) * std::cos(chi),
                                 std::cos(gamma) * std::sin(chi),
                                 -std::sin(gamma));
}

double Residual(double gamma_ref, const ElementBlock& e,
                const Scales& scales = Scales()) {
  std::unique_ptr<ceres::CostFunction> cost(
      FlightPathAngleResidual::Create(gamma_ref, scales));
  return EvaluateResidual(*cost, {e.data()})[0];
}

// 1. Zero at the prescribed angle, whatever the speed and track (only v
// enters); otherwise the scaled angle difference.
TEST(FlightPathAngleResidual, ZeroAtPrescribedAngleAndScaledDifference) {
  std::mt19937 rng(1500);
  for (int trial = 0; trial < 20; ++trial) {
    const double gamma = RandomUniform(-1.5, 1.5, &rng);
    const ElementBlock e =
        ElementWithVelocity(Velocity(RandomUniform(1.0, 300.0, &rng), gamma,
                                     RandomUniform(-kPi, kPi, &rng)),
                            &rng);
    EXPECT_LT(std::abs(Residual(gamma, e)), 2e-15);
    EXPECT_NEAR(Residual(gamma - 0.1, e), 0.1, 2e-15);
    Scales s;
    s.angle = 0.5;
    EXPECT_NEAR(Residual(gamma - 0.1, e, s), 0.2, 4e-15);
  }
  // A 3-4-5 climb: sin(gamma) = 3/5 with v_3 = -3 (i_3 down).
  std::mt19937 rng2(1501);
  EXPECT_NEAR(Residual(std::asin(0.6),
                       ElementWithVelocity(Eigen::Vector3d(4, 0, -3), &rng2)),
              0.0, 1e-16);
  EXPECT_NEAR(
      Residual(0.0, ElementWithVelocity(Eigen::Vector3d(0, 2.4, 1.8), &rng2)),
      -std::asin(0.6), 1e-15);
}

// The closed-form gradient of asin(u), u = -v_3 / |v|, in the element
// block's layout: (-e_3 / |v| + v_3 v / |v|^3) / sqrt(1 - u^2), with
// sqrt(1 - u^2) = cos(gamma) = |v_h| / |v| (no cancellation near 90 deg).
Eigen::Matrix<double, 1, ElementLayout::kSize> ClosedFormGradient(
    const Eigen::Vector3d& v) {
  const double speed = v.norm();
  const double cos_gamma = std::hypot(v[0], v[1]) / speed;
  const Eigen::Vector3d du =
      -Eigen::Vector3d::UnitZ() / speed + v[2] * v / std::pow(speed, 3);
  Eigen::Matrix<double, 1, ElementLayout::kSize> g;
  g.setZero();
  g.segment<3>(ElementLayout::kVelocity) = du.transpose() / cos_gamma;
  return g;
}

Eigen::Matrix<double, 1, ElementLayout::kSize> Jacobian(
    const ceres::CostFunction& cost, const ElementBlock& e) {
  double r = 0;
  Eigen::Matrix<double, 1, ElementLayout::kSize, Eigen::RowMajor> jacobian;
  double* jacobians[] = {jacobian.data()};
  const double* parameters[] = {e.data()};
  EXPECT_TRUE(cost.Evaluate(parameters, &r, jacobians));
  return jacobian;
}

// 2. Jacobians at random points (steep ones included), and against the
// closed-form gradient.
TEST(FlightPathAngleResidual, JacobiansAtRandomPoints) {
  std::mt19937 rng(1502);
  for (int trial = 0; trial < 10; ++trial) {
    std::unique_ptr<ceres::CostFunction> cost(FlightPathAngleResidual::Create(
        RandomUniform(-1.5, 1.5, &rng), Scales()));
    const Eigen::Vector3d v = Velocity(RandomUniform(10.0, 300.0, &rng),
                                       RandomUniform(-1.55, 1.55, &rng),
                                       RandomUniform(-kPi, kPi, &rng));
    const ElementBlock e = ElementWithVelocity(v, &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {e.data()}, kManifolds));
    const auto expected = ClosedFormGradient(v);
    EXPECT_LT((Jacobian(*cost, e) - expected).lpNorm<Eigen::Infinity>(),
              1e-12 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
  }
}

// 3. Degenerate: vertical flight up and down (gamma = +-90 deg, a cone
// point: zero Jacobian, the symmetric difference's value), rest (gamma
// taken as 0, zero Jacobian; gamma jumps there, so no difference quotient
// exists), level flight, 85 deg, and 1e-4 deg from vertical (where the
// gradient is ~1 / (V 1.7e-6) and steps of the numeric check would cross
// the vertical: the closed form instead).
TEST(FlightPathAngleResidual, VerticalRestLevelAndNearlyVertical) {
  std::mt19937 rng(1503);
  std::unique_ptr<ceres::CostFunction> cost(
      FlightPathAngleResidual::Create(0.3, Scales()));
  const ElementBlock up =
      ElementWithVelocity(Eigen::Vector3d(0, 0, -150), &rng);
  const ElementBlock down =
      ElementWithVelocity(Eigen::Vector3d(0, 0, 150), &rng);
  const ElementBlock rest = ElementBlock::Zero();
  const ElementBlock level =
      ElementWithVelocity(Eigen::Vector3d(0, -190, 0), &rng);
  EXPECT_NEAR(EvaluateResidual(*cost, {up.data()})[0], kPi / 2 - 0.3, 1e-15);
  EXPECT_NEAR(EvaluateResidual(*cost, {down.data()})[0], -kPi / 2 - 0.3, 1e-15);
  EXPECT_EQ(EvaluateResidual(*cost, {rest.data()})[0], -0.3);
  EXPECT_NEAR(EvaluateResidual(*cost, {level.data()})[0], -0.3, 1e-16);
  for (const ElementBlock* e : {&up, &down, &rest, &level}) {
    if (e != &rest) {
      EXPECT_TRUE(CheckJacobians(*cost, {e->data()}, kManifolds));
    }
    EXPECT_TRUE(CheckAllEntriesWritten(*cost, {e->data()}));
  }
  for (const ElementBlock* e : {&up, &down, &rest}) {
    EXPECT_EQ(Jacobian(*cost, *e).norm(), 0.0);
  }
  const ElementBlock steep =
      ElementWithVelocity(Velocity(190.0, 85 * kDegree, 2.0), &rng);
  EXPECT_TRUE(CheckJacobians(*cost, {steep.data()}, kManifolds));
  const double gamma = kPi / 2 - 1e-4 * kDegree;
  const Eigen::Vector3d v = Velocity(190.0, gamma, 0.7);
  const ElementBlock nearly = ElementWithVelocity(v, &rng);
  EXPECT_NEAR(EvaluateResidual(*cost, {nearly.data()})[0], gamma - 0.3, 1e-12);
  const auto expected = ClosedFormGradient(v);
  EXPECT_LT((Jacobian(*cost, nearly) - expected).lpNorm<Eigen::Infinity>(),
            1e-8 * expected.lpNorm<Eigen::Infinity>());
}

// 4. Every residual entry written.
TEST(FlightPathAngleResidual, WritesEveryEntry) {
  std::mt19937 rng(1504);
  std::unique_ptr<ceres::CostFunction> cost(
      FlightPathAngleResidual::Create(0.1, Scales()));
  const ElementBlock e = ElementWithVelocity(RandomVector3(250.0, &rng), &rng);
  EXPECT_TRUE(CheckAllEntriesWritten(*cost, {e.data()}));
}

// The contract (src/testing/residual_contract.h): speeds of 50-250 m/s in
// any direction, level and climbing references.
TEST(FlightPathAngleResidual, MeetsTheContract) {
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = RandomUniform(50.0, 250.0, rng);
        Eigen::Map<ElementBlock>{block} = ElementWithVelocity(
            speed * RandomVector3(1.0, rng).normalized(), rng);
      });
  for (double gamma_ref : {0.0, 0.3}) {
    std::unique_ptr<ceres::CostFunction> cost(
        FlightPathAngleResidual::Create(gamma_ref, Scales()));
    EXPECT_TRUE(CheckResidualContract(*cost, {element}));
  }
}

}  // namespace
}  // namespace flight_path_angle_residual_test
}  // namespace ifd
