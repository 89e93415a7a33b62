// Tests of the helicoidal roll of 360 deg (maneuvers/helicoidal_roll.h,
// docs/method.md section 5): the helix x(t) = ((p/T) t, R cos chi, R sin chi),
// chi = 2 pi t / T, with R = 50 ft, p = 7608 ft, T = 12 s, against its
// closed form and a central difference; the wing-normal direction e_0 =
// R(chi i_1) i_3 built independently with Eigen::AngleAxisd; the piloting
// condition e_2 . e_0 = 0; the steady reference flight (v rotates with chi
// about i_1 at constant speed, omega = (2 pi / T) i_1); and the constraint
// count (3 position + 1 attitude per node).
#include "ifd/maneuvers/helicoidal_roll.h"

#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "ifd/core/trajectory.h"
#include "ifd/inverse/inverse.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/tentative.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace helicoidal_roll_test {
namespace {

using test::EvaluateResidual;
using test::RandomUniform;

constexpr double kRadius = 15.24;     // 50 ft [m]
constexpr double kPitch = 2318.9184;  // 7608 ft [m]
constexpr double kPeriod = 12.0;      // [s]

// The paper's helix: the maneuver and its reference motion.
struct Helix {
  std::unique_ptr<Maneuver> maneuver =
      MakeHelicoidalRoll(HelicoidalRollMotion::kDefaultRadius,
                         HelicoidalRollMotion::kDefaultPitch, kPeriod);
  const HelicoidalRollMotion& motion =
      dynamic_cast<const HelicoidalRollMotion&>(maneuver->reference());
};

Eigen::Vector3d ClosedFormPosition(double t) {
  const double chi = 2 * kPi * t / kPeriod;
  return Eigen::Vector3d(kPitch / kPeriod * t, kRadius * std::cos(chi),
                         kRadius * std::sin(chi));
}

// e_0 = R(chi i_1) i_3 with Eigen.
Eigen::Vector3d EigenWingNormal(double t) {
  const double chi = 2 * kPi * t / kPeriod;
  return Eigen::AngleAxisd(chi, Eigen::Vector3d::UnitX()) *
         Eigen::Vector3d::UnitZ();
}

// The piloting residual, the same functor as the wing_axis constraint.
double AttitudeResidual(const Maneuver& helix, double t,
                        const Eigen::Vector4d& q) {
  std::unique_ptr<ceres::CostFunction> cost(
      helix.CreatePilotingResidual(t, test::A4DScales()));
  EXPECT_EQ(cost->num_residuals(), 1);
  return EvaluateResidual(*cost, {q.data()})[0];
}

TEST(HelicoidalRoll, Defaults) {
  EXPECT_EQ(HelicoidalRollMotion::kDefaultPeriod, 12.0);
  EXPECT_EQ(HelicoidalRollMotion::kDefaultElements, 101);
  EXPECT_NEAR(HelicoidalRollMotion::kDefaultRadius, kRadius, 1e-12);
  EXPECT_NEAR(HelicoidalRollMotion::kDefaultPitch, kPitch, 1e-9);
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  EXPECT_EQ(paper.maneuver->name(), "helicoidal_roll");
  EXPECT_EQ(paper.maneuver->period(), kPeriod);
}

TEST(HelicoidalRoll, PrescribedPositionIsTheHelix) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  for (double t : {0.0, 0.7, 3.0, 6.0, 9.0, 11.2, 12.0}) {
    const std::optional<Eigen::Vector3d> x = helix.Position(t);
    ASSERT_TRUE(x.has_value());
    EXPECT_LE((*x - ClosedFormPosition(t)).lpNorm<Eigen::Infinity>(), 1e-10)
        << "t = " << t;
    // Distance R from the i_1 axis.
    EXPECT_NEAR(x->tail<2>().norm(), kRadius, 1e-12);
  }
  // Landmarks: start at (0, R, 0), a quarter turn at (p/4, 0, R), one
  // period advances one pitch and returns to the same angular position.
  EXPECT_LE((*helix.Position(0.0) - Eigen::Vector3d(0, kRadius, 0)).norm(),
            1e-12);
  EXPECT_LE(
      (*helix.Position(kPeriod / 4) - Eigen::Vector3d(kPitch / 4, 0, kRadius))
          .norm(),
      1e-9);
  EXPECT_LE(
      (*helix.Position(kPeriod) - Eigen::Vector3d(kPitch, kRadius, 0)).norm(),
      1e-9);
}

TEST(HelicoidalRoll, ReferenceVelocityIsTheDerivativeOfPosition) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  const double h = 1e-4;
  for (double t : {0.0, 1.0, 2.5, 6.0, 8.3, 12.0}) {
    const Eigen::Vector3d fd =
        (*helix.Position(t + h) - *helix.Position(t - h)) / (2 * h);
    EXPECT_LE((helix.Velocity(t) - fd).lpNorm<Eigen::Infinity>(), 1e-6)
        << "t = " << t;
  }
}

TEST(HelicoidalRoll, WingNormalIsRotatedI3) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  for (double t : {0.0, 1.0, 3.0, 4.4, 6.0, 9.0, 12.0}) {
    const Eigen::Vector3d e0 = helix.WingNormal(t);
    EXPECT_NEAR(e0.norm(), 1.0, 1e-15);
    EXPECT_LE((e0 - EigenWingNormal(t)).lpNorm<Eigen::Infinity>(), 1e-15)
        << "t = " << t;
    EXPECT_NEAR(helix.Phase(t), 2 * kPi * t / kPeriod, 1e-15);
    // e_0 is normal to i_1 and parallel to the circular part (i_2, i_3) of
    // the velocity: R chi_dot (-sin chi, cos chi).
    EXPECT_NEAR(e0[0], 0.0, 1e-15);
    const Eigen::Vector3d v = helix.Velocity(t);
    EXPECT_NEAR(e0.tail<2>().dot(v.tail<2>()), v.tail<2>().norm(), 1e-12);
  }
  EXPECT_LE((helix.WingNormal(0.0) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LE((helix.WingNormal(kPeriod / 4) + Eigen::Vector3d::UnitY()).norm(),
            1e-15);
}

// Zero for an attitude whose e_2 is normal to e_0 (built here from an
// orthonormal frame); e_2 . e_0 for any attitude.
TEST(HelicoidalRoll, AttitudeConstraintIsWingDotE0) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  std::mt19937 rng(424242);
  for (int k = 0; k < 50; ++k) {
    const double t = RandomUniform(0.0, kPeriod, &rng);
    const Eigen::Vector3d e0 = EigenWingNormal(t);
    // e_2 normal to e_0, e_1 normal to e_2, e_3 = e_1 x e_2.
    const Eigen::Vector3d e2 =
        e0.cross(test::RandomVector3(1.0, &rng)).normalized();
    const Eigen::Vector3d e1 =
        e2.cross(test::RandomVector3(1.0, &rng)).normalized();
    Eigen::Matrix3d alpha;
    alpha.col(0) = e1;
    alpha.col(1) = e2;
    alpha.col(2) = e1.cross(e2);
    ASSERT_NEAR(alpha.determinant(), 1.0, 1e-12);
    const Eigen::Vector4d q = test::ToWxyz(Eigen::Quaterniond(alpha));
    EXPECT_NEAR(AttitudeResidual(*paper.maneuver, t, q), 0.0, 1e-14)
        << "t = " << t;
    EXPECT_NEAR(AttitudeResidual(*paper.maneuver, t, -q), 0.0, 1e-14)
        << "t = " << t;

    const Eigen::Vector4d q_any = test::RandomUnitQuaternion(&rng);
    const double expected = test::EigenMatrix(q_any).col(1).dot(e0);
    EXPECT_NEAR(AttitudeResidual(*paper.maneuver, t, q_any), expected, 1e-14);
  }
  // At t = 0 (e_0 = i_3): wings level (e_2 = i_2) gives 0; a roll of +90 deg
  // about i_1 puts e_2 = alpha i_2 on i_3 and gives 1.
  EXPECT_NEAR(
      AttitudeResidual(*paper.maneuver, 0.0, Eigen::Vector4d(1, 0, 0, 0)), 0.0,
      1e-15);
  EXPECT_NEAR(
      AttitudeResidual(*paper.maneuver, 0.0,
                       test::AngleAxisWxyz(kPi / 2, Eigen::Vector3d::UnitX())),
      1.0, 1e-15);
}

TEST(HelicoidalRoll, ReferenceAngularVelocity) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  for (double t : {0.0, 2.0, 6.0, 12.0}) {
    EXPECT_LE(
        (helix.AngularVelocity(t) - Eigen::Vector3d(2 * kPi / kPeriod, 0, 0))
            .norm(),
        1e-15);
  }
}

// The steady condition at t: v rotates with chi about i_1 (|v| constant),
// omega = (2 pi / T) i_1, so that v_bar is constant for a body turning with
// it; the piloting functor is the attitude constraint.
TEST(HelicoidalRoll, SteadyConditionRotatesWithChi) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  const Eigen::Vector3d v0 = helix.Velocity(0.0);
  const double speed =
      std::hypot(kPitch / kPeriod, kRadius * 2 * kPi / kPeriod);
  EXPECT_NEAR(v0.norm(), speed, 1e-12);
  EXPECT_LE(
      (v0 - Eigen::Vector3d(kPitch / kPeriod, 0, kRadius * 2 * kPi / kPeriod))
          .norm(),
      1e-12);
  std::mt19937 rng(99);
  const Eigen::Vector4d q = test::RandomUnitQuaternion(&rng);
  for (double t : {0.0, 1.5, 3.0, 7.7, 12.0}) {
    const SteadyCondition c = SteadyConditionOf(*paper.maneuver, t);
    const double chi = 2 * kPi * t / kPeriod;
    const Eigen::Vector3d rotated =
        Eigen::AngleAxisd(chi, Eigen::Vector3d::UnitX()) * v0;
    EXPECT_LE((c.v_i - rotated).norm(), 1e-10) << "t = " << t;
    EXPECT_NEAR(c.v_i.norm(), speed, 1e-12);
    EXPECT_EQ(c.v_i, helix.Velocity(t));
    EXPECT_EQ(c.omega_i, helix.AngularVelocity(t));
    EXPECT_NE(c.description.find("helicoidal_roll"), std::string::npos);
    EXPECT_EQ(c.roll_guess, chi);
    ASSERT_TRUE(c.make_piloting);
    std::unique_ptr<ceres::CostFunction> piloting(
        c.make_piloting(test::A4DScales()));
    EXPECT_NEAR(EvaluateResidual(*piloting, {q.data()})[0],
                AttitudeResidual(*paper.maneuver, t, q), 1e-15);
  }
}

// 3 position equations (nodes 2..n+1) + 1 attitude equation per node, no
// element constraint: kNumControls per element and node; the assembled
// periodic problem has 21 + 4 = 25 equations per element and node.
TEST(HelicoidalRoll, FourConstraintsPerElementAndNode) {
  const Helix paper;
  [[maybe_unused]] const HelicoidalRollMotion& helix = paper.motion;
  const Scales scales = test::A4DScales();
  test::ConstraintHarness harness(*paper.maneuver, 9, scales);
  EXPECT_TRUE(harness.CostsOn(harness.trajectory().elements[0].data()).empty());
  const std::vector<const ceres::CostFunction*> attitude =
      harness.CostsOn(harness.trajectory().nodes[1].q.data());
  const std::vector<const ceres::CostFunction*> position =
      harness.CostsOn(harness.trajectory().nodes[1].x.data());
  ASSERT_EQ(attitude.size(), 1u);
  ASSERT_EQ(position.size(), 1u);
  EXPECT_EQ(attitude[0]->num_residuals() + position[0]->num_residuals(),
            kNumControls);
  // Node 1 (the gauge) has no position constraint; node n+1 has one.
  EXPECT_TRUE(harness.CostsOn(harness.trajectory().nodes[0].x.data()).empty());
  EXPECT_EQ(harness.CostsOn(harness.trajectory().nodes[9].x.data()).size(), 1u);
  EXPECT_EQ(harness.equations(), kNumControls * 9);

  const auto model = MakeLinearAircraftModel(test::A4DAircraftData());
  const int n = 9;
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
}  // namespace helicoidal_roll_test
}  // namespace ifd
