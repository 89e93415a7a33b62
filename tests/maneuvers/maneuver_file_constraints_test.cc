// Tests of the constraint types of maneuver files that pose a motion by
// its speed and angles instead of its path (maneuvers/files/, the rows of
// maneuvers/constraints/constraint_kinds.cc):
//   - airspeed and flight_path_angle: a steady climb posed by them flies the
//     prescribed speed and climb angle on every element, laws of t are met
//     at the element mid-times, and they default to the path's;
//   - climb_rate, a constraint type added as one row of the table: its
//     steady climb flies as the same climb posed by its altitude, its law
//     of t is met at the element mid-times;
//   - the phase condition needs an unknown period;
//   - every bad parameter or law is refused with the file, line and key.
#include <cmath>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "tests/maneuvers/maneuver_file_checks.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace maneuver_file_constraints_test {
namespace {

using test::Refusal;
using test::Replace;
using test::SolveFile;

// --- airspeed, flight_path_angle and phase ---------------------------------

// A steady climb posed by its speed and climb angle instead of its path:
// airspeed 1 + flight_path_angle 1 per element, heading 1 + roll_angle 1
// per node.
const char kClimb[] =
    "name: climb_test\n"                                     // 1
    "period_s: 10\n"                                         // 2
    "elements: 31\n"                                         // 3
    "speed_m_s: 190\n"                                       // 4
    "motion:\n"                                              // 5
    "  position:\n"                                          // 6
    "    - line: {velocity_m_s: [189.2770, 0, -16.5596]}\n"  // 7
    "  roll_deg:\n"                                          // 8
    "    - polynomial: {coefficients: [0]}\n"                // 9
    "  heading_deg:\n"                                       // 10
    "    - polynomial: {coefficients: [0]}\n"                // 11
    "constraints:\n"                                         // 12
    "  - {type: airspeed, speed_m_s: 190}\n"                 // 13
    "  - {type: flight_path_angle, gamma_deg: 5}\n"          // 14
    "  - type: heading\n"                                    // 15
    "  - type: roll_angle\n";                                // 16

// The solution flies the prescribed speed and climb angle on every element
// (recomputed from its element velocities), with the same controls on every
// element (the climb is steady).
TEST(ManeuverFileConstraints, SteadyClimbByAirspeedAndFlightPathAngle) {
  const int n = 31;
  const InverseSolution s = SolveFile(kClimb, n);
  ASSERT_TRUE(s.converged) << s.ceres_message;
  double speed = 0, gamma = 0, controls = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v =
        s.trajectory.elements[i].segment<3>(ElementLayout::kVelocity);
    speed = std::max(speed, std::abs(v.norm() - 190.0));
    gamma =
        std::max(gamma, std::abs(std::asin(-v[2] / v.norm()) / kDegree - 5.0));
    controls =
        std::max(controls, (s.trajectory.controls(i) - s.trajectory.controls(0))
                               .lpNorm<Eigen::Infinity>());
  }
  EXPECT_LE(speed, 1e-8);
  EXPECT_LE(gamma, 1e-8);
  EXPECT_LE(controls, 1e-8);
  std::printf(
      "climb_test: %d iterations, |V - 190| %.2g m/s, |gamma - 5| "
      "%.2g deg, control spread %.2g\n",
      s.iterations, speed, gamma, controls);
}

// Laws of t as terms, taken at the element mid-times: a speed that varies
// by +-3 m/s over the period and a climb angle that goes 0 -> 4 deg -> 0.
TEST(ManeuverFileConstraints, AirspeedAndFlightPathAngleLawsOfTime) {
  const std::string text =
      Replace(Replace(kClimb, "{type: airspeed, speed_m_s: 190}",
                      "{type: airspeed, speed_m_s: [{polynomial: "
                      "{coefficients: [190]}}, {sinusoid: {amplitude: 3, "
                      "cycles: 1}}]}"),
              "{type: flight_path_angle, gamma_deg: 5}",
              "{type: flight_path_angle, gamma_deg: [{cosine_bump: "
              "{amplitude: 4, start_s: 0, end_s: 10}}]}");
  const int n = 31;
  const InverseSolution s = SolveFile(text, n);
  ASSERT_TRUE(s.converged) << s.ceres_message;
  double speed = 0, gamma = 0;
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (s.trajectory.t[i] + s.trajectory.t[i + 1]);
    const Eigen::Vector3d v =
        s.trajectory.elements[i].segment<3>(ElementLayout::kVelocity);
    speed = std::max(
        speed, std::abs(v.norm() - 190.0 - 3.0 * std::sin(2 * kPi * tm / 10)));
    const double bump = 4.0 * 0.5 * (1 - std::cos(2 * kPi * tm / 10));
    gamma =
        std::max(gamma, std::abs(std::asin(-v[2] / v.norm()) / kDegree - bump));
  }
  EXPECT_LE(speed, 1e-8);
  EXPECT_LE(gamma, 1e-8);
}

// The path's speed and climb angle when no law is given.
TEST(ManeuverFileConstraints, LawsDefaultToThePathsSpeedAndClimbAngle) {
  const InverseSolution s =
      SolveFile(Replace(Replace(kClimb, "{type: airspeed, speed_m_s: 190}",
                                "{type: airspeed}"),
                        "{type: flight_path_angle, gamma_deg: 5}",
                        "{type: flight_path_angle}"),
                31);
  ASSERT_TRUE(s.converged) << s.ceres_message;
  const Eigen::Vector3d path(189.2770, 0, -16.5596);
  for (int i = 0; i < 31; ++i) {
    const Eigen::Vector3d v =
        s.trajectory.elements[i].segment<3>(ElementLayout::kVelocity);
    EXPECT_NEAR(v.norm(), path.norm(), 1e-8);
    EXPECT_NEAR(v[2] / v.norm(), path[2] / path.norm(), 1e-10);
  }
}

TEST(ManeuverFileRefusal, NewConstraintParametersAndLaws) {
  EXPECT_EQ(Refusal(kClimb), "");
  EXPECT_REFUSED(Replace(kClimb, "{type: airspeed, speed_m_s: 190}",
                         "{type: airspeed, gamma_deg: 190}"),
                 "test.yaml:13: constraints[0].gamma_deg: is not a parameter "
                 "of airspeed (its parameters: speed_m_s)");
  EXPECT_REFUSED(
      Replace(kClimb, "  - type: heading\n", "  - {type: heading, node: 1}\n"),
      "test.yaml:15: constraints[2].node: is not a parameter of "
      "heading (it has none)");
  EXPECT_REFUSED(
      Replace(kClimb, "speed_m_s: 190}", "speed_m_s: fast}"),
      "test.yaml:13: constraints[0].speed_m_s: value 'fast' is not a "
      "number (a number, or a list of terms)");
  EXPECT_REFUSED(Replace(kClimb, "gamma_deg: 5}", "gamma_deg: 95}"),
                 "test.yaml:14: constraints[1].gamma_deg: flight_path_angle "
                 "95 deg at t = 0 s is outside [-90, 90] deg");
  EXPECT_REFUSED(Replace(kClimb, "speed_m_s: 190}", "speed_m_s: 0}"),
                 "test.yaml:13: constraints[0].speed_m_s: airspeed 0 m/s at "
                 "t = 0 s is outside [");
  EXPECT_REFUSED(
      Replace(kClimb, "speed_m_s: 190}",
              "speed_m_s: [{polynomial: {coefficients: [190]}}, "
              "{ramp: {change: 10}}]}"),
      "test.yaml:13: constraints[0].speed_m_s: the airspeed law is not "
      "periodic: 190 m/s at 0, 200 m/s at T = 10 s");
  EXPECT_REFUSED(Replace(kClimb, "gamma_deg: 5}",
                         "gamma_deg: [{expression: {value: \"5*\"}}]}"),
                 "test.yaml:14: constraints[1].gamma_deg[0].expression.value: "
                 "position");
  // A velocity constraint too many: the count names them.
  EXPECT_REFUSED(Replace(kClimb, "  - type: heading\n", ""),
                 "the constraints give airspeed 1 + flight_path_angle 1 + "
                 "roll_angle 1 = 3 equations per element and node; a periodic "
                 "problem needs 4");
}

// The phase condition: one equation in all, which a problem with a given
// period cannot balance; its node and heading are checked.
TEST(ManeuverFileRefusal, PhaseConditionNeedsAnUnknownPeriod) {
  EXPECT_REFUSED(Replace(kClimb, "  - type: roll_angle\n",
                         "  - type: roll_angle\n  - type: phase\n"),
                 "test.yaml:12: constraints: the constraints give phase 1 = 1 "
                 "equations in all besides those per element and node; a "
                 "problem with a given period (period_s) has no unknown more "
                 "to balance them");
  EXPECT_REFUSED(Replace(kClimb, "  - type: roll_angle\n",
                         "  - type: roll_angle\n  - {type: phase, node: 0}\n"),
                 "test.yaml:17: constraints[4].node: must be a whole number in "
                 "[1, n], got 0 (node 1 is the first)");
  EXPECT_REFUSED(
      Replace(kClimb, "  - type: roll_angle\n",
              "  - type: roll_angle\n  - {type: phase, heading_deg: x}\n"),
      "test.yaml:17: constraints[4].heading_deg");
  // The per-node count is reported without the phase's.
  EXPECT_REFUSED(Replace(kClimb, "  - type: roll_angle\n",
                         "  - {type: phase, node: 3, heading_deg: 10}\n"),
                 "the constraints give airspeed 1 + flight_path_angle 1 + "
                 "heading 1 = 3 equations per element and node");
}

// --- climb_rate -------------------------------------------------------------

// kClimb with its climb angle replaced by `constraint`.
std::string ClimbBy(const std::string& constraint) {
  return Replace(kClimb, "{type: flight_path_angle, gamma_deg: 5}", constraint);
}

// The steady climb of kClimb posed by its climb rate (airspeed 1 +
// climb_rate 1 per element, heading 1 + roll_angle 1 per node), the rate by
// default the path's -z_dot, and by its altitude (-x_j,3 = h(t_j) on the
// node positions, 1 per node), an independent route through the position
// kinematics: the same controls, and the elements climb at the path's
// 16.5596 m/s.
TEST(ManeuverFileConstraints, SteadyClimbRateFliesAsTheAltitudeRoute) {
  const int n = 31;
  const InverseSolution rate = SolveFile(ClimbBy("{type: climb_rate}"), n);
  const InverseSolution altitude = SolveFile(ClimbBy("{type: altitude}"), n);
  ASSERT_TRUE(rate.converged) << rate.ceres_message;
  ASSERT_TRUE(altitude.converged) << altitude.ceres_message;
  double controls = 0, climb = 0;
  for (int i = 0; i < n; ++i) {
    controls = std::max(controls, (rate.trajectory.controls(i) -
                                   altitude.trajectory.controls(i))
                                      .lpNorm<Eigen::Infinity>());
    const Eigen::Vector3d v =
        rate.trajectory.elements[i].segment<3>(ElementLayout::kVelocity);
    climb = std::max(climb, std::abs(-v[2] - 16.5596));
  }
  EXPECT_LE(controls, 1e-8);
  EXPECT_LE(climb, 1e-8);
  std::printf(
      "climb_rate: %d iterations (altitude: %d), control difference %.2g, "
      "|-v_3 - 16.5596| %.2g m/s\n",
      rate.iterations, altitude.iterations, controls, climb);
}

// A climb-rate law of t (terms), taken at the element mid-times: the
// solution's elements climb at it (-v_3, i_3 down) at the given speed.
TEST(ManeuverFileConstraints, ClimbRateLawOfTime) {
  const int n = 31;
  const InverseSolution s = SolveFile(
      ClimbBy("{type: climb_rate, climb_rate_m_s: [{polynomial: "
              "{coefficients: [10]}}, {sinusoid: {amplitude: 3, cycles: "
              "1}}]}"),
      n);
  ASSERT_TRUE(s.converged) << s.ceres_message;
  double climb = 0, speed = 0;
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (s.trajectory.t[i] + s.trajectory.t[i + 1]);
    const Eigen::Vector3d v =
        s.trajectory.elements[i].segment<3>(ElementLayout::kVelocity);
    climb = std::max(
        climb, std::abs(-v[2] - 10.0 - 3.0 * std::sin(2 * kPi * tm / 10)));
    speed = std::max(speed, std::abs(v.norm() - 190.0));
  }
  EXPECT_LE(climb, 1e-8);
  EXPECT_LE(speed, 1e-8);
}

TEST(ManeuverFileRefusal, ClimbRateParameterAndLaw) {
  EXPECT_EQ(Refusal(ClimbBy("{type: climb_rate, climb_rate_m_s: -4}")), "");
  EXPECT_REFUSED(ClimbBy("{type: climb_rate, speed_m_s: 3}"),
                 "test.yaml:14: constraints[1].speed_m_s: is not a parameter "
                 "of climb_rate (its parameters: climb_rate_m_s)");
  EXPECT_REFUSED(ClimbBy("{type: climb_rate, climb_rate_m_s: 2e4}"),
                 "test.yaml:14: constraints[1].climb_rate_m_s: climb_rate "
                 "20000 m/s at t = 0 s is outside [-10000, 10000] m/s");
  EXPECT_REFUSED(
      ClimbBy("{type: climb_rate, climb_rate_m_s: [{ramp: {change: 5}}]}"),
      "test.yaml:14: constraints[1].climb_rate_m_s: the climb_rate law is "
      "not periodic: 0 m/s at 0, 5 m/s at T = 10 s");
  EXPECT_REFUSED(ClimbBy("{type: climb_rate, reference: 0}"),
                 "test.yaml:14: constraints[1].reference: must be a positive "
                 "number (in m/s), got 0");
}

}  // namespace
}  // namespace maneuver_file_constraints_test
}  // namespace ifd
