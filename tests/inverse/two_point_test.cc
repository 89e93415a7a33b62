// End-to-end tests of maneuvers between two trims (docs/method.md
// section 11) on the shipped two-point files: each converges in a few
// Newton iterations, its controls flown from its first node by the
// continuous 6-DOF equations (ValidateByFlying, an independent integrator)
// deviate from the solved nodes by an amount that falls at second order,
// node 1 is trim A and node n+1 tends to trim B; the initial-value form's
// start defects grow where the zero dynamics are unstable and the split
// form's do not; a periodic maneuver posed between two equal trims gives
// the periodic solution to O(dt^2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/files.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace two_point_test {
namespace {

const AircraftModel& Bo105() { return test::Bo105ModelFromFile(); }

// The options of the tests' solves: no console output.
InverseOptions Quiet() {
  InverseOptions options;
  options.print_iterations = false;
  return options;
}

std::string ShippedText(const std::string& name) {
  std::string text, error;
  CHECK(ReadTextFile(
      std::string(IFD_SOURCE_DIR) + "/data/maneuvers/" + name + ".yaml",
      "maneuver file", &text, &error))
      << error;
  return text;
}

// The maneuver of a file's text for its aircraft (*model).
std::unique_ptr<Maneuver> Make(const std::string& text,
                               const AircraftModel** model) {
  std::string error;
  std::unique_ptr<ManeuverFile> file =
      ManeuverFile::Parse(text, "test.yaml", "", &error);
  EXPECT_NE(file, nullptr) << error;
  if (file == nullptr) return nullptr;
  *model = file->aircraft() == "bo105" ? &Bo105() : &test::A4DModelFromFile();
  std::unique_ptr<Maneuver> m = file->Make(**model, 0, &error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

InverseSolution Solve(const AircraftModel& model, const Maneuver& m, int n) {
  InverseSolution solution;
  std::string error;
  EXPECT_TRUE(SolveInverse(model, m, n, Quiet(), &solution, &error)) << error;
  return solution;
}

double Flown(const AircraftModel& model, const InverseSolution& s) {
  ValidationReport report;
  std::string error;
  EXPECT_TRUE(ValidateByFlying(model, s.trajectory, &report, &error)) << error;
  EXPECT_LE(report.direct.max_position, 1e-4);
  return report.continuous.max_position;
}

class ShippedTwoPoint : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedTwoPoint, FliesAtSecondOrderFromTrimAToTrimB) {
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> m = Make(ShippedText(GetParam()), &model);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->boundary(), BoundaryForm::kSplit);
  double previous = 0;
  std::vector<EndDeviation> ends;
  for (int n : {61, 121, 241}) {
    const InverseSolution s = Solve(*model, *m, n);
    ASSERT_TRUE(s.converged) << s.ceres_message;
    EXPECT_LE(s.iterations, 6);
    EXPECT_TRUE(s.split_measured);
    // Node 1 is trim A: x, lb and the free attitude by the boundary
    // conditions, the rest by the constraints at t = 0.
    EXPECT_LE(s.start_deviation.attitude_deg, 1e-8);
    EXPECT_LE(s.start_deviation.velocity_m_s, 1e-8);
    const double d = Flown(*model, s);
    std::printf(
        "%s n = %d: %d iterations, %d unstable directions, flown %.4e m%s; "
        "end from trim B %.3e deg, %.3e m/s, %.3e deg/s\n",
        GetParam(), n, s.iterations,
        static_cast<int>(s.unstable_directions.rows()), d,
        previous > 0 ? (", ratio " + std::to_string(previous / d)).c_str() : "",
        s.end_deviation.attitude_deg, s.end_deviation.velocity_m_s,
        s.end_deviation.rate_deg_s);
    if (previous > 0) {
      EXPECT_GE(previous / d, 3.5);
    }
    previous = d;
    ends.push_back(s.end_deviation);
    EXPECT_LE(s.end_deviation.attitude_deg, 0.2);
    EXPECT_LE(s.end_deviation.velocity_m_s, 0.05);
    EXPECT_LE(s.end_deviation.rate_deg_s, 0.2);
  }
  // Node n+1 converges as dt falls, in attitude (to trim B's where the
  // split conditions it; else where the stable zero dynamics have come by
  // T) and velocity (the path's): each change at most half the one before.
  // (Its rates converge too, to the boundary layer of a saddle's end
  // condition, or to the stable modes' transient; not asserted.)
  const auto converging = [](double a, double b, double c) {
    return std::abs(c - b) <= 0.5 * std::abs(b - a) + 1e-9;
  };
  EXPECT_TRUE(converging(ends[0].attitude_deg, ends[1].attitude_deg,
                         ends[2].attitude_deg));
  EXPECT_TRUE(converging(ends[0].velocity_m_s, ends[1].velocity_m_s,
                         ends[2].velocity_m_s));
}

INSTANTIATE_TEST_SUITE_P(Files, ShippedTwoPoint,
                         ::testing::Values("level_acceleration", "climb_entry",
                                           "bo105_transition",
                                           "bo105_acceleration_deceleration"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           return std::string(p.param);
                         });

// The soft form between two trims: both end states held whole, the path
// and roll in least squares. The level acceleration's laws meet both trims,
// so the closest feasible transition flies them to a few micrometres, and
// its controls fly as the nominal solution's do.
TEST(TwoPoint, SoftFormHoldsBothEndStates) {
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> m =
      Make(ShippedText("level_acceleration") + "form: soft\n", &model);
  ASSERT_NE(m, nullptr);
  const InverseSolution s = Solve(*model, *m, 61);
  ASSERT_TRUE(s.converged) << s.ceres_message;
  EXPECT_TRUE(s.soft);
  EXPECT_LE(s.start_deviation.attitude_deg, 1e-10);
  EXPECT_LE(s.start_deviation.rate_deg_s, 1e-10);
  EXPECT_LE(s.end_deviation.attitude_deg, 1e-10);
  EXPECT_LE(s.end_deviation.velocity_m_s, 1e-10);
  EXPECT_LE(s.end_deviation.rate_deg_s, 1e-10);
  ASSERT_FALSE(s.outputs.empty());
  EXPECT_LE(s.outputs[0].max, 1e-4);  // the path [m]
  EXPECT_LE(Flown(*model, s), 0.1);   // the nominal form's 7.8e-2 m
}

// The A-4D on a path with a roll law has two saddles in its zero dynamics
// (pitch by the elevator's lift, yaw by the rudder's side force): the
// initial-value form's start defects grow (at the rate of the unstable
// eigenvalue as dt -> 0) and it does not converge over 30 s; the split
// form conditions both directions at the end and its defects decay. The
// Bo105 on a path with a heading law has none unstable: the split is the
// initial-value form.
TEST(TwoPoint, SplitConditionsTheUnstableZeroDynamicsAtTheEnd) {
  const AircraftModel* a4d = nullptr;
  const std::unique_ptr<Maneuver> m =
      Make(ShippedText("level_acceleration"), &a4d);
  ASSERT_NE(m, nullptr);
  InverseOptions options = Quiet();
  InverseSolution s;
  std::string error;
  ASSERT_TRUE(BuildTentativeSolution(*a4d, *m, UniformGrid(m->period(), 121),
                                     TrimOptions(), &s.tentative, &error))
      << error;
  ASSERT_TRUE(MeasureTwoPoint(*a4d, *m, options, &s, &error)) << error;
  ASSERT_TRUE(s.split_measured);
  EXPECT_EQ(s.unstable_directions.rows(), 2);
  EXPECT_GT(s.initial_value_growth.rate, 5.0);
  EXPECT_GT(s.initial_value_growth.log10_factor, 50.0);
  EXPECT_LT(s.growth.rate, 0.0);
  // The initial-value form of the same maneuver does not converge.
  m->set_boundary(BoundaryForm::kInitialValue);
  const InverseSolution iv = [&] {
    InverseSolution r;
    std::string e;
    EXPECT_TRUE(SolveInverse(*a4d, *m, 121, options, &r, &e)) << e;
    return r;
  }();
  EXPECT_FALSE(iv.converged);

  const AircraftModel* bo105 = nullptr;
  const std::unique_ptr<Maneuver> h =
      Make(ShippedText("bo105_transition"), &bo105);
  ASSERT_NE(h, nullptr);
  InverseSolution hs;
  ASSERT_TRUE(BuildTentativeSolution(*bo105, *h, UniformGrid(h->period(), 61),
                                     TrimOptions(), &hs.tentative, &error))
      << error;
  ASSERT_TRUE(MeasureTwoPoint(*bo105, *h, options, &hs, &error)) << error;
  EXPECT_EQ(hs.unstable_directions.rows(), 0);
  EXPECT_LT(hs.initial_value_growth.rate, 0.0);
}

// The straight roll starts and ends in the same trim, and posed between
// trim A and trim B = A (boundary: split) it flies the same path (the
// element velocities are prescribed). Its attitudes differ from the
// periodic solution's by a difference that does not fall with dt: the two
// are different continuous problems. The periodic solution's node 1 is not
// trim A (its zero dynamics run on a periodic orbit that passes the trim's
// attitude by about 0.013 deg), and the two-point form puts node 1 on trim
// A and node n+1 on trim B. The difference converges (second order) to
// that distance.
TEST(TwoPoint, PeriodicManeuverBetweenEqualTrimsDiffersByThePeriodicOrbit) {
  const std::string periodic_text = ShippedText("straight_roll");
  const std::string two_point_text = periodic_text + "boundary: split\n";
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> periodic = Make(periodic_text, &model);
  const std::unique_ptr<Maneuver> two_point = Make(two_point_text, &model);
  ASSERT_NE(periodic, nullptr);
  ASSERT_NE(two_point, nullptr);
  ASSERT_FALSE(two_point->periodic());
  std::vector<double> differences;
  for (int n : {61, 121, 241}) {
    const InverseSolution p = Solve(*model, *periodic, n);
    const InverseSolution q = Solve(*model, *two_point, n);
    ASSERT_TRUE(p.converged && q.converged);
    const Deviation d = CompareNodes(p.trajectory.nodes, q.trajectory.nodes);
    const double orbit_deg =
        EndStateDeviation(model->body(), p.trajectory.nodes[0],
                          p.tentative.trajectory.nodes[0])
            .attitude_deg;
    const double difference_deg = d.max_attitude * 180 / M_PI;
    std::printf(
        "straight roll n = %d: two-point - periodic max %.4e m, %.6e deg; "
        "periodic node 1 from trim A %.6e deg\n",
        n, d.max_position, difference_deg, orbit_deg);
    EXPECT_LE(d.max_position, 1e-9);
    EXPECT_GT(difference_deg, 0.5 * orbit_deg);
    EXPECT_LT(difference_deg, 2.0 * orbit_deg);
    differences.push_back(difference_deg);
  }
  // Converging: the change halves (or better) as dt halves.
  EXPECT_LE(std::abs(differences[2] - differences[1]),
            0.5 * std::abs(differences[1] - differences[0]));
}

// The 90 deg heading change posed periodic up to the turn
// (heading_change_deg, docs/method.md section 11.6): node n+1 is node 1
// turned by 90 deg about the vertical in attitude and velocity, and it
// flies as the two-point form of the same turn does (both conditions are
// met by the straight legs' trims).
TEST(TwoPoint, HeadingChangeClosesInTheTurnedFrame) {
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> periodic =
      Make(ShippedText("heading_change_90_periodic"), &model);
  const std::unique_ptr<Maneuver> two_point =
      Make(ShippedText("heading_change_90"), &model);
  ASSERT_NE(periodic, nullptr);
  ASSERT_NE(two_point, nullptr);
  EXPECT_TRUE(periodic->periodic());
  EXPECT_FALSE(periodic->closes_on_itself());
  EXPECT_NEAR(periodic->heading_change(), M_PI / 2, 1e-15);
  const int n = 241;
  const InverseSolution p = Solve(*model, *periodic, n);
  const InverseSolution q = Solve(*model, *two_point, n);
  ASSERT_TRUE(p.converged && q.converged);
  EXPECT_LE(p.iterations, 4);
  const NodeState& first = p.trajectory.nodes[0];
  const NodeState& last = p.trajectory.nodes[n];
  const Eigen::AngleAxisd turn(M_PI / 2, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond q1(first.q[0], first.q[1], first.q[2], first.q[3]);
  const Eigen::Quaterniond qn(last.q[0], last.q[1], last.q[2], last.q[3]);
  EXPECT_LE(qn.angularDistance(Eigen::Quaterniond(turn) * q1), 1e-9);
  EXPECT_LE((last.pb.head<3>() - turn * first.pb.head<3>()).norm(),
            1e-6 * first.pb.head<3>().norm());
  const double dp = Flown(*model, p), dq = Flown(*model, q);
  EXPECT_NEAR(dp, dq, 0.01 * dq);
}

// Solvers and grids: newton_block refuses a two-point problem by name; an
// even number of elements is a valid two-point grid.
TEST(TwoPoint, SolversAndGrids) {
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> m =
      Make(ShippedText("level_acceleration"), &model);
  ASSERT_NE(m, nullptr);
  InverseOptions options = Quiet();
  options.solver = "newton_block";
  InverseSolution s;
  std::string error;
  EXPECT_FALSE(SolveInverse(*model, *m, 61, options, &s, &error));
  EXPECT_NE(error.find("--solver=newton_block: maneuver level_acceleration "
                       "is a two-point problem (boundary: split), which only"),
            std::string::npos)
      << error;
  options.solver = "newton_lu";
  ASSERT_TRUE(SolveInverse(*model, *m, 60, options, &s, &error)) << error;
  EXPECT_TRUE(s.converged);
  EXPECT_LE(s.iterations, 6);
  // A start trim that does not exist is named.
  const std::unique_ptr<Maneuver> hover = Make(
      "name: h\nperiod_s: 20\nelements: 31\nspeed_m_s: 100\nboundary: split\n"
      "start: {hover: true}\nmotion:\n  position:\n    - polynomial: {axis: "
      "x, coefficients: [0, 0, 0, 0, 0.015625, -0.0009375, 1.5625e-5]}\n"
      "  roll_deg:\n    - polynomial: {coefficients: [0]}\nconstraints:\n"
      "  - type: path\n  - type: roll_angle\n",
      &model);
  ASSERT_NE(hover, nullptr);
  options.solver = "ceres";
  EXPECT_FALSE(SolveInverse(*model, *hover, 31, options, &s, &error));
  EXPECT_NE(error.find("node 1 (the start trim (trim A, t = 0))"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace two_point_test
}  // namespace ifd
