// Tests of maneuvers read from files (maneuvers/files/maneuver_file.h):
//   - the paper maneuvers as files (data/maneuvers/straight_roll.yaml,
//     helicoidal_roll.yaml) have the C++ maneuvers' reference motion and
//     give the same controls (to 1e-10) in the same Newton iterations;
//   - a path with an offset over the period (x(T) = x(0) + d) needs nothing
//     more: the solution's x_{n+1} - x_1 is d;
//   - a constraint type added as one row of the table (climb_rate) is
//     posed from a file as the others are: its steady climb flies as the
//     same climb posed by its altitude, its law of t is met at the element
//     mid-times;
//   - every bad specification is refused before any solve with the file,
//     line and key.
#include "ifd/maneuvers/files/maneuver_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace maneuver_file_test {
namespace {

const AircraftModel& A4D() { return test::A4DModelFromFile(); }

std::string Shipped(const std::string& name) {
  return std::string(IFD_SOURCE_DIR) + "/data/maneuvers/" + name + ".yaml";
}

std::unique_ptr<Maneuver> FromFile(const std::string& path,
                                   int* elements = nullptr) {
  std::string error;
  std::unique_ptr<ManeuverFile> file = ManeuverFile::Load(path, &error);
  EXPECT_NE(file, nullptr) << error;
  if (file == nullptr) return nullptr;
  if (elements != nullptr) *elements = file->elements();
  std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

class PaperManeuverFile : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperManeuverFile, SameReferenceMotionAsTheCppManeuver) {
  const ManeuverInfo* info = FindManeuver(GetParam());
  ASSERT_NE(info, nullptr);
  const std::unique_ptr<Maneuver> cpp = info->make(A4D(), info->default_period);
  const std::unique_ptr<Maneuver> file = FromFile(Shipped(GetParam()));
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(file->name(), cpp->name());
  EXPECT_EQ(file->period(), cpp->period());
  const ReferenceMotion& a = cpp->reference();
  const ReferenceMotion& b = file->reference();
  for (int k = 0; k <= 24; ++k) {
    const double t = cpp->period() * k / 24;
    EXPECT_LE((a.Velocity(t) - b.Velocity(t)).norm(), 1e-12) << t;
    EXPECT_LE((a.AngularVelocity(t) - b.AngularVelocity(t)).norm(), 1e-13) << t;
    EXPECT_NEAR(a.RollGuess(t), b.RollGuess(t), 1e-13) << t;
    ASSERT_EQ(a.Position(t).has_value(), b.Position(t).has_value());
    if (a.Position(t)) {
      EXPECT_LE((*a.Position(t) - *b.Position(t)).norm(), 1e-10) << t;
    }
  }
}

TEST_P(PaperManeuverFile, SameControlsAndIterationsAsTheCppManeuver) {
  const ManeuverInfo* info = FindManeuver(GetParam());
  const std::unique_ptr<Maneuver> cpp = info->make(A4D(), info->default_period);
  int elements = 0;
  const std::unique_ptr<Maneuver> file =
      FromFile(Shipped(GetParam()), &elements);
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(elements, info->default_elements);
  const int n = info->default_elements;
  InverseOptions options;
  options.print_iterations = false;
  InverseSolution a, b;
  std::string error;
  ASSERT_TRUE(SolveInverse(A4D(), *cpp, n, options, &a, &error)) << error;
  ASSERT_TRUE(SolveInverse(A4D(), *file, n, options, &b, &error)) << error;
  ASSERT_TRUE(a.converged && b.converged);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.tentative.trim_iterations_max, b.tentative.trim_iterations_max);
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    worst = std::max(
        worst, (a.trajectory.elements[i].segment<4>(ElementLayout::kDelta) -
                b.trajectory.elements[i].segment<4>(ElementLayout::kDelta))
                   .lpNorm<Eigen::Infinity>());
  }
  EXPECT_LE(worst, 1e-10);
  std::printf("%s: %d iterations both, max control difference %.3g\n",
              GetParam().c_str(), a.iterations, worst);
}

INSTANTIATE_TEST_SUITE_P(Files, PaperManeuverFile,
                         ::testing::Values("straight_roll", "helicoidal_roll"));

// --- Refusals ---------------------------------------------------------------

// A valid maneuver: a wings-level climb of 100 m (quintic) at constant
// speed, with the offset it makes over the period.
const char kValid[] =
    "name: popup_test\n"                                                  // 1
    "period_s: 20\n"                                                      // 2
    "elements: 31\n"                                                      // 3
    "speed_m_s: aircraft\n"                                               // 4
    "offset_m: [3864.864, 0, -100]\n"                                     // 5
    "motion:\n"                                                           // 6
    "  position:\n"                                                       // 7
    "    - line: {velocity_m_s: [193.2432, 0, 0]}\n"                      // 8
    "    - quintic: {axis: z, amplitude: -100, start_s: 2, end_s: 18}\n"  // 9
    "  roll_deg:\n"                                                       // 10
    "    - polynomial: {coefficients: [0]}\n"                             // 11
    "constraints:\n"                                                      // 12
    "  - type: path\n"                                                    // 13
    "  - type: roll_angle\n";                                             // 14

std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  const size_t at = text.find(from);
  CHECK(at != std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The error of loading and making `text` ("" if none).
std::string Refusal(const std::string& text, const std::string& dir = "") {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", dir, &error);
  if (file == nullptr) return error;
  if (file->Make(A4D(), 0, &error) == nullptr) return error;
  return "";
}

#define EXPECT_REFUSED(text, message)                                 \
  do {                                                                \
    const std::string refusal_ = Refusal(text);                       \
    EXPECT_NE(refusal_.find(message), std::string::npos) << refusal_; \
  } while (0)

TEST(ManeuverFileRefusal, TheValidFileIsAccepted) {
  EXPECT_EQ(Refusal(kValid), "");
}

TEST(ManeuverFileRefusal, UnknownKeys) {
  EXPECT_REFUSED(Replace(kValid, "elements: 31\n", "elements: 31\nperiod: 3\n"),
                 "test.yaml:4: period: unknown key (expected one of: name,");
  EXPECT_REFUSED(Replace(kValid, "  roll_deg:", "  roll:"),
                 "test.yaml:10: motion.roll: unknown key");
  EXPECT_REFUSED(
      Replace(kValid, "start_s: 2", "begin_s: 2"),
      "test.yaml:9: motion.position[1].quintic.begin_s: unknown key");
  EXPECT_REFUSED(Replace(kValid, "- line:", "- straight:"),
                 "test.yaml:8: motion.position[0].straight: unknown key");
  EXPECT_REFUSED(
      Replace(kValid, "  - type: path\n", "  - type: path\n    value: 3\n"),
      "test.yaml:14: constraints[0].value: is not a parameter of path");
}

TEST(ManeuverFileRefusal, UnknownConstraintTypeAndControl) {
  EXPECT_REFUSED(Replace(kValid, "type: path", "type: trajectory"),
                 "test.yaml:13: constraints[0].type: unknown constraint type "
                 "'trajectory' (known: roll_angle, wing_axis,");
  EXPECT_REFUSED(
      Replace(kValid, "  - type: roll_angle\n",
              "  - {type: fixed_control, control: flaps, value: 0}\n"),
      "test.yaml:14: constraints[1].control: unknown control 'flaps' of");
  EXPECT_REFUSED(
      Replace(kValid, "  roll_deg:\n    - polynomial: {coefficients: [0]}\n",
              ""),
      "test.yaml:12: constraints[1].type: roll_angle needs the law "
      "motion.roll_deg");
}

TEST(ManeuverFileRefusal, ConstraintCountThatDoesNotMatchTheControls) {
  EXPECT_REFUSED(Replace(kValid, "  - type: roll_angle\n",
                         "  - type: roll_angle\n  - type: element_velocity\n"),
                 "test.yaml:12: constraints: the constraints give path 3 + "
                 "roll_angle 1 + element_velocity 3 = 7 equations per element "
                 "and node; a periodic problem needs 4, one per control "
                 "(aileron, elevator, rudder, throttle)");
  EXPECT_REFUSED(Replace(kValid, "  - type: path\n", ""),
                 "roll_angle 1 = 1 equations per element and node; a periodic "
                 "problem needs 4");
  // Four equations but no piloting condition for the trims.
  EXPECT_REFUSED(
      Replace(kValid, "  - type: roll_angle\n",
              "  - {type: fixed_control, control: throttle, value: 0.5}\n"),
      "test.yaml:12: constraints: no constraint gives the trims a piloting "
      "condition");
}

TEST(ManeuverFileRefusal, MotionThatIsNotPeriodic) {
  // The roll angle does not return modulo 360 deg.
  EXPECT_REFUSED(Replace(kValid, "coefficients: [0]}",
                         "coefficients: [0]}\n"
                         "    - ramp: {change: 90}"),
                 "test.yaml:10: motion.roll_deg: changes by 90 deg over the "
                 "period, not a multiple of 360 deg: the attitude does not "
                 "close");
  // A full roll closes; one with a rate that does not return is refused.
  EXPECT_EQ(Refusal(Replace(kValid, "coefficients: [0]}",
                            "coefficients: [0]}\n    - ramp: {change: 360}")),
            "");
  EXPECT_REFUSED(
      Replace(kValid, "coefficients: [0]}", "coefficients: [0, 0, 0.9]}"),
      "test.yaml:10: motion.roll_deg: the rate is not periodic");
  // The velocity does not return (a climb that ends climbing).
  EXPECT_REFUSED(
      Replace(kValid,
              "- quintic: {axis: z, amplitude: -100, start_s: 2, end_s: 18}",
              "- polynomial: {axis: z, coefficients: [0, 0, -0.25]}"),
      "test.yaml:7: motion.position: the velocity is not periodic: "
      "x_dot(0) = (193.2432, 0, 0) m/s, x_dot(T) = (193.2432, 0, "
      "-10) m/s (T = 20 s)");
  // The offset does not match the path.
  EXPECT_REFUSED(Replace(kValid, "-100]", "-150]"),
                 "test.yaml:5: offset_m: the path moves by x(T) - x(0) = "
                 "(3864.864, 0, -100) m over the period, not by the offset "
                 "(3864.864, 0, -150) m");
  // A given angular velocity that does not close the attitude.
  EXPECT_REFUSED(Replace(kValid, "constraints:",
                         "  angular_velocity:\n"
                         "    - expression: {axis: x, value: \"pi/T\"}\n"
                         "constraints:"),
                 "test.yaml:12: motion.angular_velocity: turns the attitude by "
                 "180 deg over the period");
}

TEST(ManeuverFileRefusal, ExpressionsThatDoNotParse) {
  EXPECT_REFUSED(Replace(kValid, "- polynomial: {coefficients: [0]}",
                         "- expression: {value: \"360*t/T +\"}"),
                 "test.yaml:11: motion.roll_deg[0].expression.value: position");
  EXPECT_REFUSED(
      Replace(kValid, "- polynomial: {coefficients: [0]}",
              "- expression: {value: \"2*q\"}"),
      "test.yaml:11: motion.roll_deg[0].expression.value: position 3 "
      "of the expression '2*q': Unexpected token \"q\"");
}

TEST(ManeuverFileRefusal, TablesWithNonIncreasingTimes) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("ifd_maneuver_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bank.csv") << "t,value\n0,0\n5,30\n5,40\n20,0\n";
  std::ofstream(dir / "good.csv") << "t,value\n0,0\n20,0\n";
  const std::string with_table = Replace(
      kValid, "- polynomial: {coefficients: [0]}", "- table: {file: bank.csv}");
  const std::string refusal = Refusal(with_table, dir.string());
  EXPECT_NE(refusal.find("test.yaml:11: motion.roll_deg[0].table.file: "),
            std::string::npos)
      << refusal;
  EXPECT_NE(refusal.find("bank.csv:4: t: the times must increase, got 5 "
                         "after 5"),
            std::string::npos)
      << refusal;
  EXPECT_EQ(Refusal(Replace(with_table, "bank.csv", "good.csv"), dir.string()),
            "");
  std::filesystem::remove_all(dir);
}

TEST(ManeuverFileRefusal, BadHeaderAndTerms) {
  EXPECT_REFUSED(Replace(kValid, "elements: 31", "elements: 30"),
                 "test.yaml:3: elements: must be an odd whole number");
  EXPECT_REFUSED(Replace(kValid, "period_s: 20", "period_s: -1"),
                 "test.yaml:2: period_s: must be >= 0.1");
  EXPECT_REFUSED(Replace(kValid, "end_s: 18", "end_s: 30"),
                 "test.yaml:9: motion.position[1].quintic: needs 0 <= start_s "
                 "< end_s <= T = 20 s");
  EXPECT_REFUSED(
      Replace(kValid, "axis: z", "axis: w"),
      "test.yaml:9: motion.position[1].quintic.axis: must be x, y or z");
  EXPECT_REFUSED(Replace(kValid, "velocity_m_s: [193.2432, 0, 0]",
                         "velocity_m_s: [193.2432, 0]"),
                 "test.yaml:8: motion.position[0].line.velocity_m_s: must be a "
                 "sequence of 3 numbers");
}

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

InverseSolution SolveFile(const std::string& text, int n) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", "", &error);
  EXPECT_NE(file, nullptr) << error;
  InverseSolution solution;
  if (file == nullptr) return solution;
  const std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  EXPECT_NE(m, nullptr) << error;
  if (m == nullptr) return solution;
  InverseOptions options;
  options.print_iterations = false;
  EXPECT_TRUE(SolveInverse(A4D(), *m, n, options, &solution, &error)) << error;
  return solution;
}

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

// --- An unknown period -----------------------------------------------------

const char kTurn[] =
    "name: turn_test\n"                         // 1
    "period_s: unknown\n"                       // 2
    "period_guess_s: 65\n"                      // 3
    "elements: 31\n"                            // 4
    "speed_m_s: aircraft\n"                     // 5
    "motion:\n"                                 // 6
    "  position:\n"                             // 7
    "    - circle: {direction: right}\n"        // 8
    "  roll_deg:\n"                             // 9
    "    - polynomial: {coefficients: [60]}\n"  // 10
    "constraints:\n"                            // 11
    "  - type: sideslip\n"                      // 12
    "  - type: roll_angle\n"                    // 13
    "  - type: altitude\n"                      // 14
    "  - type: airspeed\n"                      // 15
    "  - type: phase\n";                        // 16

TEST(ManeuverFile, UnknownPeriodIsReadWithItsGuess) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(kTurn, "test.yaml", "", &error);
  ASSERT_NE(file, nullptr) << error;
  EXPECT_TRUE(file->period_unknown());
  EXPECT_EQ(file->period(), 65.0);
  const std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_TRUE(m->period_unknown());
  EXPECT_EQ(m->period(), 65.0);
  // --period overrides the guess.
  const std::unique_ptr<Maneuver> m70 = file->Make(A4D(), 70, &error);
  ASSERT_NE(m70, nullptr) << error;
  EXPECT_EQ(m70->period(), 70.0);
  EXPECT_TRUE(m70->period_unknown());
}

TEST(ManeuverFileRefusal, UnknownPeriodNeedsItsGuessAndItsPhaseCondition) {
  EXPECT_REFUSED(Replace(kTurn, "period_guess_s: 65\n", ""),
                 "test.yaml:2: period_s: an unknown period needs a first "
                 "guess, period_guess_s");
  EXPECT_REFUSED(Replace(kTurn, "period_s: unknown\n", "period_s: 70\n"),
                 "test.yaml:3: period_guess_s: a first guess is for an unknown "
                 "period (period_s: unknown)");
  EXPECT_REFUSED(Replace(kTurn, "period_guess_s: 65\n", "period_guess_s: -1\n"),
                 "period_guess_s");
  EXPECT_REFUSED(Replace(kTurn, "  - type: phase\n", ""),
                 "test.yaml:11: constraints: the constraints give no equation "
                 "in all besides those per element and node; an unknown period "
                 "(period_s: unknown) needs exactly 1, a phase condition");
  EXPECT_REFUSED(Replace(kTurn, "  - type: phase\n",
                         "  - type: phase\n  - {type: phase, node: 2}\n"),
                 "the constraints give phase 1 + phase 1 = 2 equations in all");
  EXPECT_REFUSED(Replace(kTurn, "  - type: sideslip\n",
                         "  - {type: sideslip, speed_m_s: 3}\n"),
                 "test.yaml:12: constraints[0].speed_m_s: is not a parameter "
                 "of sideslip (its parameters: beta_deg)");
}

// The optional aircraft: key names a shipped aircraft file
// (data/aircraft/<name>.yaml, found as the loaders find the data); a path
// or an unknown name is refused with the line.
TEST(ManeuverFileRefusal, AircraftKey) {
  std::string error;
  const std::unique_ptr<ManeuverFile> file = ManeuverFile::Parse(
      Replace(kValid, "period_s: 20\n", "period_s: 20\naircraft: bo105\n"),
      "test.yaml", "", &error);
  ASSERT_NE(file, nullptr) << error;
  EXPECT_EQ(file->aircraft(), "bo105");
  EXPECT_EQ(std::filesystem::path(file->aircraft_path()).filename(),
            "bo105.yaml");
  EXPECT_TRUE(std::filesystem::is_regular_file(file->aircraft_path()));
  EXPECT_EQ(
      ManeuverFile::Parse(kValid, "test.yaml", "", &error)->aircraft_path(),
      "");
  EXPECT_REFUSED(
      Replace(kValid, "period_s: 20\n", "period_s: 20\naircraft: ../a4d\n"),
      "test.yaml:3: aircraft: must be the name of a shipped aircraft file");
  EXPECT_REFUSED(
      Replace(kValid, "period_s: 20\n", "period_s: 20\naircraft: cessna\n"),
      "test.yaml:3: aircraft: no shipped aircraft 'cessna'");
}

// --- The offset needs nothing more of the periodic problem ----------------

TEST(ManeuverFile, OffsetOverThePeriodIsTheSolutionsDisplacement) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(kValid, "popup_test", "", &error);
  ASSERT_NE(file, nullptr) << error;
  const std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  ASSERT_NE(m, nullptr) << error;
  const int n = 31;
  InverseOptions options;
  options.print_iterations = false;
  InverseSolution solution;
  ASSERT_TRUE(SolveInverse(A4D(), *m, n, options, &solution, &error)) << error;
  ASSERT_TRUE(solution.converged) << solution.ceres_message;
  const Trajectory& traj = solution.trajectory;
  EXPECT_LE(
      (traj.nodes[n].x - traj.nodes[0].x - Eigen::Vector3d(3864.864, 0, -100))
          .norm(),
      1e-8);
  // Periodic in attitude and momenta.
  EXPECT_NEAR(std::abs(traj.nodes[0].q.dot(traj.nodes[n].q)), 1.0, 1e-12);
  std::printf("popup_test: %d iterations\n", solution.iterations);
}

}  // namespace
}  // namespace maneuver_file_test
}  // namespace ifd
