// Tests of maneuvers read from files (maneuvers/files/maneuver_file.h):
//   - the paper maneuvers as files (data/maneuvers/straight_roll.yaml,
//     helicoidal_roll.yaml) have the C++ maneuvers' reference motion and
//     give the same controls (to 1e-10) in the same Newton iterations;
//   - a path with an offset over the period (x(T) = x(0) + d) needs nothing
//     more: the solution's x_{n+1} - x_1 is d;
//   - every bad specification is refused before any solve with the file,
//     line and key (the constraint types' parameters:
//     maneuver_file_constraints_test.cc).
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
#include "tests/maneuvers/maneuver_file_checks.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace maneuver_file_test {
namespace {

const AircraftModel& A4D() { return test::A4DModelFromFile(); }
using test::Refusal;
using test::Replace;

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
