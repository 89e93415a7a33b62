// Tests of the straight roll of 360 deg (maneuvers/straight_roll.h,
// docs/method.md section 5): the roll law phi(t) = (2 pi/16)(cos(3 pi t/T) -
// 9 cos(pi t/T) + 8) against its closed-form end values and a central
// difference, the reference steady flight, and the constraints it adds (one
// roll angle per node, v_i = V i_1 per element: 3 + 1 = 4 equations per
// element and node, one per control).
#include "ifd/maneuvers/straight_roll.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/inverse/inverse.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/tentative.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace straight_roll_test {
namespace {

using test::EvaluateResidual;
using test::RandomUniform;

constexpr double kSpeed = 193.2432;  // [m/s]
constexpr double kPeriod = 6.0;      // [s]

// The maneuver and its reference motion.
struct Roll {
  std::unique_ptr<Maneuver> maneuver = MakeStraightRoll(kSpeed, kPeriod);
  const StraightRollMotion& motion =
      dynamic_cast<const StraightRollMotion&>(maneuver->reference());
};

// The piloting residual, the same functor as the roll_angle constraint.
double AttitudeResidual(const Maneuver& roll, double t,
                        const Eigen::Vector4d& q) {
  std::unique_ptr<ceres::CostFunction> cost(
      roll.CreatePilotingResidual(t, test::A4DScales()));
  EXPECT_EQ(cost->num_residuals(), 1);
  return EvaluateResidual(*cost, {q.data()})[0];
}

Eigen::Vector4d Euler(double phi, double theta, double psi) {
  Eigen::Vector4d q;
  Euler321ToQuaternion(phi, theta, psi, q.data());
  return q;
}

TEST(StraightRoll, Defaults) {
  EXPECT_EQ(StraightRollMotion::kDefaultPeriod, 6.0);
  EXPECT_EQ(StraightRollMotion::kDefaultElements, 61);
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  EXPECT_EQ(paper.maneuver->name(), "straight_roll");
  EXPECT_EQ(paper.maneuver->period(), kPeriod);
  EXPECT_FALSE(roll.Position(1.0).has_value());
}

// phi(0) = 0, phi(T/2) = pi, phi(T) = 2 pi, zero rate at both ends, peak
// rate (2 pi/16)(pi/T) 12 at T/2, and phi increases monotonically.
TEST(StraightRoll, RollLawEndValues) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  EXPECT_NEAR(roll.RollAngle(0.0), 0.0, 1e-14);
  EXPECT_NEAR(roll.RollAngle(kPeriod / 2), kPi, 1e-14);
  EXPECT_NEAR(roll.RollAngle(kPeriod), 2 * kPi, 1e-14);
  EXPECT_NEAR(roll.RollRate(0.0), 0.0, 1e-14);
  EXPECT_NEAR(roll.RollRate(kPeriod), 0.0, 1e-14);
  EXPECT_NEAR(roll.RollRate(kPeriod / 2),
              (2 * kPi / 16) * (kPi / kPeriod) * 12.0, 1e-13);
  double previous = roll.RollAngle(0.0);
  for (int k = 1; k <= 600; ++k) {
    const double t = kPeriod * k / 600;
    EXPECT_GE(roll.RollRate(t), -1e-14) << t;
    EXPECT_GT(roll.RollAngle(t), previous) << t;
    previous = roll.RollAngle(t);
  }
  // Another period scales time: phi_T'(t T'/T) = phi_T(t).
  const StraightRollMotion slow(kSpeed, 2 * kPeriod);
  EXPECT_NEAR(slow.RollAngle(2.0), roll.RollAngle(1.0), 1e-14);
  EXPECT_NEAR(slow.RollRate(2.0), 0.5 * roll.RollRate(1.0), 1e-14);
}

TEST(StraightRoll, RollRateIsTheDerivativeOfRollAngle) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  const double h = 1e-5;
  for (double t : {0.0, 0.3, 1.0, 2.2, 3.0, 4.1, 5.5, 6.0}) {
    const double fd = (roll.RollAngle(t + h) - roll.RollAngle(t - h)) / (2 * h);
    EXPECT_NEAR(roll.RollRate(t), fd, 1e-8) << "t = " << t;
  }
}

TEST(StraightRoll, ReferenceSteadyFlight) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  for (double t : {0.0, 1.3, 3.0, 6.0}) {
    EXPECT_EQ(roll.Velocity(t), Eigen::Vector3d(kSpeed, 0, 0));
    EXPECT_EQ(roll.AngularVelocity(t), Eigen::Vector3d(roll.RollRate(t), 0, 0));
    EXPECT_EQ(roll.RollGuess(t), roll.RollAngle(t));
    const SteadyCondition c = SteadyConditionOf(*paper.maneuver, t);
    EXPECT_EQ(c.v_i, roll.Velocity(t));
    EXPECT_EQ(c.omega_i, roll.AngularVelocity(t));
    EXPECT_NE(c.description.find("straight_roll"), std::string::npos);
    ASSERT_TRUE(c.make_piloting);
  }
}

// Zero at Euler321ToQuaternion(phi(t), theta, psi) for any pitch and yaw and
// either quaternion sign; equals the roll offset otherwise.
TEST(StraightRoll, AttitudeConstraintZeroAtPrescribedRoll) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  std::mt19937 rng(20240611);
  for (int k = 0; k < 50; ++k) {
    const double t = RandomUniform(0.0, kPeriod, &rng);
    const double theta = RandomUniform(-80.0, 80.0, &rng) * kDegree;
    const double psi = RandomUniform(-kPi, kPi, &rng);
    const double phi = roll.RollAngle(t);
    const Eigen::Vector4d q = Euler(phi, theta, psi);
    EXPECT_NEAR(AttitudeResidual(*paper.maneuver, t, q), 0.0, 1e-12)
        << "t = " << t;
    EXPECT_NEAR(AttitudeResidual(*paper.maneuver, t, -q), 0.0, 1e-12)
        << "t = " << t;
    const double offset = RandomUniform(-0.5, 0.5, &rng);
    EXPECT_NEAR(
        AttitudeResidual(*paper.maneuver, t, Euler(phi + offset, theta, psi)),
        offset, 1e-12)
        << "t = " << t;
  }
}

// Near phi = pi (t = T/2) the residual has no 2 pi jump: the same offset
// whether the quaternion's roll is written near +pi or near -pi.
TEST(StraightRoll, AttitudeConstraintWrapSafeNearPi) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  const double theta = 0.2, psi = -0.7;
  for (double dt : {-1e-3, 0.0, 1e-3}) {
    const double t = kPeriod / 2 + dt;
    const double phi = roll.RollAngle(t);
    for (double offset : {-0.02, -1e-6, 0.0, 1e-6, 0.02}) {
      SCOPED_TRACE("dt = " + std::to_string(dt) +
                   ", offset = " + std::to_string(offset));
      EXPECT_NEAR(
          AttitudeResidual(*paper.maneuver, t, Euler(phi + offset, theta, psi)),
          offset, 1e-12);
      EXPECT_NEAR(AttitudeResidual(*paper.maneuver, t,
                                   Euler(phi + offset - 2 * kPi, theta, psi)),
                  offset, 1e-12);
    }
  }
  // At the end of the roll phi(T) = 2 pi is the same attitude as phi = 0.
  EXPECT_NEAR(
      AttitudeResidual(*paper.maneuver, kPeriod, Euler(0.0, theta, psi)), 0.0,
      1e-12);
}

TEST(StraightRoll, ElementConstraintZeroAtLevelVelocity) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  const Scales scales = test::A4DScales();
  test::ConstraintHarness harness(*paper.maneuver, 61, scales);
  const std::vector<const ceres::CostFunction*> costs = harness.CostsOn(
      harness.trajectory().elements[10].data());  // [t_11, t_12]
  ASSERT_EQ(costs.size(), 1u);
  const ceres::CostFunction* cost = costs[0];
  ASSERT_EQ(cost->num_residuals(), 3);
  ASSERT_EQ(cost->parameter_block_sizes().size(), 1u);
  EXPECT_EQ(cost->parameter_block_sizes()[0], ElementLayout::kSize);
  std::mt19937 rng(7);
  const test::ElementBlock level = test::MakeElement(
      Eigen::Vector3d(kSpeed, 0, 0), test::RandomVector3(1, &rng),
      test::RandomVector3(1e4, &rng), Eigen::Vector4d(0.01, -0.02, 0.03, 0.4));
  EXPECT_LE(EvaluateResidual(*cost, {level.data()}).lpNorm<Eigen::Infinity>(),
            1e-15);
  // Off the path: (v - V i_1) / V_ref.
  const Eigen::Vector3d dv(1.5, -2.0, 0.25);
  test::ElementBlock off = level;
  off.segment<3>(ElementLayout::kVelocity) += dv;
  const Eigen::VectorXd r = EvaluateResidual(*cost, {off.data()});
  EXPECT_LE((r - dv / kSpeed).lpNorm<Eigen::Infinity>(), 1e-15);
}

// 3 (element) + 1 (node) = 4 = kNumControls constraint equations per element
// and node, no position constraints; and the assembled periodic problem has
// 21 + 4 = 25 equations per element and node.
TEST(StraightRoll, FourConstraintsPerElementAndNode) {
  const Roll paper;
  [[maybe_unused]] const StraightRollMotion& roll = paper.motion;
  const Scales scales = test::A4DScales();
  test::ConstraintHarness harness(*paper.maneuver, 7, scales);
  const std::vector<const ceres::CostFunction*> element =
      harness.CostsOn(harness.trajectory().elements[0].data());
  const std::vector<const ceres::CostFunction*> attitude =
      harness.CostsOn(harness.trajectory().nodes[1].q.data());
  ASSERT_EQ(element.size(), 1u);
  ASSERT_EQ(attitude.size(), 1u);
  EXPECT_EQ(element[0]->num_residuals() + attitude[0]->num_residuals(),
            kNumControls);
  EXPECT_EQ(attitude[0]->num_residuals(), 1);
  EXPECT_EQ(harness.equations(), kNumControls * 7);
  EXPECT_FALSE(roll.Position(0.1).has_value());

  const auto model = MakeLinearAircraftModel(test::A4DAircraftData());
  const int n = 7;
  Trajectory trajectory;  // values do not matter for the count
  trajectory.t = UniformGrid(kPeriod, n);
  trajectory.nodes.resize(n + 1);
  trajectory.elements.assign(n, ElementVector::Zero());
  std::string error;
  std::unique_ptr<PeriodicProblem> periodic =
      PeriodicProblem::Create(*model, *paper.maneuver, &trajectory, &error);
  ASSERT_NE(periodic, nullptr) << error;
  EXPECT_EQ(periodic->problem().NumResiduals(), 25 * n);
}

}  // namespace
}  // namespace straight_roll_test
}  // namespace ifd
