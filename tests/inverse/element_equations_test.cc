// The element equations (a)-(e) recomputed on the solutions of the
// periodic inverse problem (src/inverse/inverse.h) from the generalized
// force of AircraftModel::ElementForce and Eigen::AngleAxisd
// (tests/inverse/inverse_checks.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/inverse/inverse.h"
#include "tests/inverse/inverse_checks.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace element_equations_test {
namespace {

using test::A4DModel;
using test::Cached;
using test::kHelixPeriod;
using test::kHelixRadius;
using test::kTwoPi;
using test::RotationAngle;
using test::SolveOutcome;

// ---------------------------------------------------------------------------
// The element equations (a)-(e), recomputed.

class ElementEquationsTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ElementEquationsTest, HoldOnEveryElement) {
  const std::string name = GetParam();
  const SolveOutcome& outcome = Cached(name, 31);
  ASSERT_CONVERGED(outcome);
  const Trajectory& traj = outcome.solution.trajectory;
  const AircraftModel& model = A4DModel();
  const double mass = model.body().mass;
  const Eigen::Matrix3d& inertia = model.body().inertia;
  const int n = traj.num_elements();

  // Defects are measured relative to the reference scales of the residual
  // blocks (docs/method.md section 3: m V_ref, J_ref V_ref / c_ref, V_ref dt,
  // one radian), in which the solve reached |r|_inf <= 1e-10.
  const Scales& scales = model.scales();
  double worst_l = 0, worst_h = 0, worst_x = 0, worst_q = 0, worst_e = 0;
  double worst_f = 0;
  std::vector<double> force(n);  // |f_i| [N]
  for (int i = 0; i < n; ++i) {
    const double dt = traj.dt(i);
    const ElementVector& e = traj.elements[i];
    const Eigen::Vector3d v = e.segment<3>(ElementLayout::kVelocity);
    const Eigen::Vector3d omega = e.segment<3>(ElementLayout::kOmega);
    const Eigen::Vector3d h = e.segment<3>(ElementLayout::kH);
    const NodeState& a = traj.nodes[i];
    const NodeState& b = traj.nodes[i + 1];
    const Eigen::Vector3d lb_a = a.pb.segment<3>(MomentumLayout::kLinear);
    const Eigen::Vector3d lb_b = b.pb.segment<3>(MomentumLayout::kLinear);
    const Eigen::Vector3d hb_a = a.pb.segment<3>(MomentumLayout::kAngular);
    const Eigen::Vector3d hb_b = b.pb.segment<3>(MomentumLayout::kAngular);
    Eigen::Vector3d f, m;
    ASSERT_TRUE(model.ElementForce(dt, e.data(), a.q.data(), a.pb.data(),
                                   b.pb.data(), &f, &m))
        << "element " << i;

    // (a) + (b): the momentum balance over the element, and (a) alone.
    const double dl = (lb_b - lb_a - dt * f).norm() / scales.linear_momentum;
    const double dh = (hb_b - hb_a - dt * m).norm() / scales.angular_momentum;
    const double dl_a =
        (mass * v - lb_a - 0.5 * dt * f).norm() / scales.linear_momentum;
    const double dh_a =
        (h - hb_a - 0.5 * dt * m).norm() / scales.angular_momentum;
    EXPECT_LE(dl, 1e-9) << "element " << i;
    EXPECT_LE(dh, 1e-9) << "element " << i;
    EXPECT_LE(dl_a, 1e-9) << "element " << i;
    EXPECT_LE(dh_a, 1e-9) << "element " << i;
    worst_l = std::max({worst_l, dl, dl_a});
    worst_h = std::max({worst_h, dh, dh_a});
    // The impulse is not trivially zero: |dt f| against the weight's.
    worst_f = std::max(worst_f, f.norm() / (mass * kStandardGravity));
    force[i] = f.norm();

    // (c) position kinematics, relative to |dt v|.
    const double dx = (b.x - a.x - dt * v).norm() / (dt * v.norm());
    EXPECT_LE(dx, 1e-9) << "element " << i;
    worst_x = std::max(worst_x, dx);

    // (d) alpha_{i+1} = R(omega dt) alpha_i, with Eigen's angle-axis [rad].
    const double angle = omega.norm() * dt;
    const Eigen::Quaterniond step =
        angle > 0
            ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized()))
            : Eigen::Quaterniond::Identity();
    const Eigen::Quaterniond predicted =
        step * test::FromWxyz(a.q).normalized();
    const double dq = RotationAngle(test::ToWxyz(predicted), b.q);
    EXPECT_LE(dq, 1e-9) << "element " << i;
    worst_q = std::max(worst_q, dq);

    // (e) J_bar alpha_i^T omega = 1/2 (alpha_i^T + alpha_{i+1}^T) h.
    const Eigen::Matrix3d alpha_a = test::EigenMatrix(a.q);
    const Eigen::Matrix3d alpha_b = test::EigenMatrix(b.q);
    const double de = (inertia * (alpha_a.transpose() * omega) -
                       0.5 * (alpha_a.transpose() + alpha_b.transpose()) * h)
                          .norm() /
                      scales.angular_momentum;
    EXPECT_LE(de, 1e-9) << "element " << i;
    worst_e = std::max(worst_e, de);
  }
  std::printf(
      "%s n = 31, worst scaled defects: (a)/(b) linear %.2e, "
      "angular %.2e; (c) %.2e; (d) %.2e rad; (e) %.2e; "
      "max |f| / mg %.3e\n",
      name.c_str(), worst_l, worst_h, worst_x, worst_q, worst_e, worst_f);
  if (name == "straight_roll") {
    // Straight level flight at constant velocity: the resultant of gravity,
    // aerodynamics and thrust vanishes on every element.
    EXPECT_LE(worst_f, 1e-6);
  } else {
    // On the helix it is the centripetal force m (2 pi / T)^2 R (the
    // discrete chord velocities turn by 2 pi / n per element).
    const double omega = kTwoPi / kHelixPeriod;
    const double centripetal = mass * omega * omega * kHelixRadius;
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(force[i] / centripetal, 1.0, 0.02) << "element " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Maneuvers, ElementEquationsTest,
                         ::testing::Values("straight_roll", "helicoidal_roll"));

}  // namespace
}  // namespace element_equations_test
}  // namespace ifd
