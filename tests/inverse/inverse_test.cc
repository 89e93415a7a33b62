// End-to-end tests of the periodic inverse problem (src/inverse/inverse.h) on
// the two reference maneuvers of docs/method.md section 5, at small n. Every
// result of SolveInverse is checked by an independent route:
//   - the scaled residual re-evaluated on a fresh PeriodicProblem assembled
//     over a copy of the solution;
//   - the maneuver constraints recomputed from their closed forms (the roll
//     law phi(t), the helix x(t) and e_0(t) written out here, not taken from
//     the maneuver classes), attitudes through Eigen;
//   - the element equations (a)-(e) recomputed from the generalized force
//     of AircraftModel::ElementForce and Eigen::AngleAxisd;
//   - the controls flown by the direct problem and by the continuous 6-DOF
//     equations (src/direct/validation.h), the latter showing the O(dt^2)
//     discretization error;
//   - the controls converging under grid refinement, mesh sequencing and
//     other Ceres strategies giving the same solution.
#include "ifd/inverse/inverse.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/direct/validation.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/solvers/solver_util.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace {

using ::testing::HasSubstr;

// The reference maneuvers of docs/method.md section 5, written out here.
constexpr double kRollPeriod = 6.0;             // T [s]
constexpr double kRollSpeed = 634.0 * kFoot;    // V [m/s]
constexpr double kHelixPeriod = 12.0;           // T [s]
constexpr double kHelixRadius = 50.0 * kFoot;   // R [m]
constexpr double kHelixPitch = 7608.0 * kFoot;  // p [m]
constexpr double kTwoPi = 2.0 * kPi;

// phi(t) = (2 pi / 16) (cos(3 pi t / T) - 9 cos(pi t / T) + 8).
double RollLaw(double t) {
  const double a = kPi * t / kRollPeriod;
  return kTwoPi / 16.0 * (std::cos(3.0 * a) - 9.0 * std::cos(a) + 8.0);
}

// x(t) = ((p / T) t, R cos chi, R sin chi), chi = 2 pi t / T.
Eigen::Vector3d HelixPosition(double t) {
  const double chi = kTwoPi * t / kHelixPeriod;
  return Eigen::Vector3d(kHelixPitch / kHelixPeriod * t,
                         kHelixRadius * std::cos(chi),
                         kHelixRadius * std::sin(chi));
}

// e_0 = R(chi i_1) i_3, by Eigen.
Eigen::Vector3d HelixWingNormal(double t) {
  const double chi = kTwoPi * t / kHelixPeriod;
  return Eigen::AngleAxisd(chi, Eigen::Vector3d::UnitX()) *
         Eigen::Vector3d::UnitZ();
}

// Sign-invariant rotation angle between two [w, x, y, z] quaternions (Eigen).
double RotationAngle(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return test::FromWxyz(a).normalized().angularDistance(
      test::FromWxyz(b).normalized());
}

// Wrapped difference a - b in [-pi, pi].
double AngleDifference(double a, double b) {
  return std::remainder(a - b, kTwoPi);
}

const AircraftModel& A4DModel() {
  static const std::unique_ptr<AircraftModel> model =
      MakeLinearAircraftModel(test::A4DAircraftData());
  return *model;
}

std::unique_ptr<Maneuver> MakeManeuver(const std::string& name) {
  const ManeuverInfo* info = FindManeuver(name);
  CHECK(info != nullptr) << name;
  const double period = name == "straight_roll" ? kRollPeriod : kHelixPeriod;
  return info->make(A4DModel(), period);
}

InverseOptions QuietOptions() {
  InverseOptions options;
  options.print_iterations = false;
  return options;
}

struct SolveOutcome {
  bool ok = false;
  std::string error;
  InverseSolution solution;
};

SolveOutcome Solve(const std::string& maneuver_name, int n,
                   const InverseOptions& options) {
  SolveOutcome outcome;
  const std::unique_ptr<Maneuver> maneuver = MakeManeuver(maneuver_name);
  outcome.ok = SolveInverse(A4DModel(), *maneuver, n, options,
                            &outcome.solution, &outcome.error);
  return outcome;
}

// Solutions with the default (quiet) options, solved once per test binary.
const SolveOutcome& Cached(const std::string& maneuver_name, int n) {
  static std::map<std::pair<std::string, int>, SolveOutcome> cache;
  const auto key = std::make_pair(maneuver_name, n);
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache.emplace(key, Solve(maneuver_name, n, QuietOptions())).first;
  }
  return it->second;
}

// The iteration history, for failure messages.
std::string HistoryString(const InverseSolution& solution) {
  std::string out = "\n  iter         cost      |r|_inf       |step| accepted";
  char line[120];
  for (const IterationRecord& r : solution.history) {
    std::snprintf(line, sizeof(line), "\n  %4d %12.4e %12.4e %12.4e %d",
                  r.iteration, r.cost, r.residual_max_norm, r.step_norm,
                  r.step_accepted ? 1 : 0);
    out += line;
  }
  return out;
}

#define ASSERT_CONVERGED(outcome)                           \
  do {                                                      \
    ASSERT_TRUE((outcome).ok) << (outcome).error;           \
    ASSERT_TRUE((outcome).solution.converged)               \
        << (outcome).solution.ceres_message << ", |r|_inf " \
        << (outcome).solution.final_residual_max_norm       \
        << HistoryString((outcome).solution);               \
  } while (0)

// Scaled residual max-norm of a trajectory, on a freshly assembled problem.
double IndependentResidual(const std::string& maneuver_name,
                           const Trajectory& trajectory) {
  Trajectory copy = trajectory;
  const std::unique_ptr<Maneuver> maneuver = MakeManeuver(maneuver_name);
  std::string error;
  std::unique_ptr<PeriodicProblem> problem =
      PeriodicProblem::Create(A4DModel(), *maneuver, &copy, &error);
  CHECK(problem != nullptr) << error;
  return ResidualMaxNorm(problem->problem());
}

// Max |a - b| over the controls (aileron, elevator, rudder, throttle) and
// the node positions of two trajectories on the same grid.
double MaxControlDifference(const Trajectory& a, const Trajectory& b) {
  double d = 0;
  for (int i = 0; i < a.num_elements(); ++i) {
    d = std::max(d, (a.controls(i) - b.controls(i)).lpNorm<Eigen::Infinity>());
  }
  return d;
}
double MaxPositionDifference(const Trajectory& a, const Trajectory& b) {
  double d = 0;
  for (size_t j = 0; j < a.nodes.size(); ++j) {
    d = std::max(d, (a.nodes[j].x - b.nodes[j].x).lpNorm<Eigen::Infinity>());
  }
  return d;
}

// ---------------------------------------------------------------------------
// Convergence and the residual.

class ConvergenceTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ConvergenceTest, NewtonConvergesFromTheTrimsAtN31) {
  const std::string name = GetParam();
  const SolveOutcome& outcome = Cached(name, 31);
  ASSERT_CONVERGED(outcome);
  const InverseSolution& s = outcome.solution;
  EXPECT_LE(s.iterations, 6);
  EXPECT_GE(s.iterations, 1);
  EXPECT_LE(s.final_residual_max_norm, 1e-10);
  EXPECT_TRUE(s.sequence.empty());
  // The start was the trimmed solution, far from satisfying (a)-(e).
  const double start = IndependentResidual(name, s.tentative.trajectory);
  const double final_residual = IndependentResidual(name, s.trajectory);
  std::printf(
      "%s n = 31: %d iterations, |r|_inf tentative %.3e, reported "
      "%.3e, recomputed %.3e\n",
      name.c_str(), s.iterations, start, s.final_residual_max_norm,
      final_residual);
  EXPECT_GT(start, 1e-6);
  EXPECT_LE(final_residual, 1e-10);
  // The history ends at the reported residual.
  ASSERT_FALSE(s.history.empty());
  EXPECT_DOUBLE_EQ(s.history.back().residual_max_norm,
                   s.final_residual_max_norm);
}

TEST_P(ConvergenceTest, SolutionIsPeriodic) {
  const std::string name = GetParam();
  const SolveOutcome& outcome = Cached(name, 31);
  ASSERT_CONVERGED(outcome);
  const Trajectory& traj = outcome.solution.trajectory;
  const int n = traj.num_elements();
  ASSERT_EQ(static_cast<int>(traj.nodes.size()), n + 1);
  const NodeState& first = traj.nodes[0];
  const NodeState& last = traj.nodes[n];
  EXPECT_NEAR(std::abs(last.q.normalized().dot(first.q.normalized())), 1.0,
              1e-12);
  EXPECT_LE((last.pb - first.pb).lpNorm<Eigen::Infinity>(),
            1e-12 * first.pb.lpNorm<Eigen::Infinity>());
  // The stored sequence is continuous, so after the 360 deg roll the
  // quaternion comes back as -q (both maneuvers roll once).
  for (int j = 1; j <= n; ++j) {
    EXPECT_GT(traj.nodes[j].q.dot(traj.nodes[j - 1].q), 0.0) << "node " << j;
  }
  EXPECT_NEAR(last.q.normalized().dot(first.q.normalized()), -1.0, 1e-12);
  // Position is not periodic: the aircraft has flown on.
  EXPECT_GT((last.x - first.x).norm(), 1000.0);
}

INSTANTIATE_TEST_SUITE_P(Maneuvers, ConvergenceTest,
                         ::testing::Values("straight_roll", "helicoidal_roll"));

// ---------------------------------------------------------------------------
// Maneuver constraints at every node and element.

TEST(InverseStraightRollTest, RollAngleAndVelocityFollowTheManeuver) {
  const SolveOutcome& outcome = Cached("straight_roll", 31);
  ASSERT_CONVERGED(outcome);
  const Trajectory& traj = outcome.solution.trajectory;
  double worst_roll = 0, worst_v = 0;
  for (size_t j = 0; j < traj.nodes.size(); ++j) {
    const Eigen::Vector3d euler = QuaternionToEuler321(traj.nodes[j].q.data());
    // Independent of QuaternionToEuler321: phi from Eigen's matrix.
    const Eigen::Matrix3d alpha = test::EigenMatrix(traj.nodes[j].q);
    const double phi_eigen = std::atan2(alpha(2, 1), alpha(2, 2));
    const double d = AngleDifference(euler[0], RollLaw(traj.t[j]));
    worst_roll = std::max(worst_roll, std::abs(d));
    EXPECT_LE(std::abs(d), 1e-9) << "node " << j;
    EXPECT_LE(std::abs(AngleDifference(phi_eigen, RollLaw(traj.t[j]))), 1e-9)
        << "node " << j;
  }
  const Eigen::Vector3d v_ref(kRollSpeed, 0, 0);
  for (int i = 0; i < traj.num_elements(); ++i) {
    const Eigen::Vector3d v =
        traj.elements[i].segment<3>(ElementLayout::kVelocity);
    worst_v = std::max(worst_v, (v - v_ref).norm());
    EXPECT_LE((v - v_ref).norm(), 1e-9 * kRollSpeed) << "element " << i;
  }
  std::printf(
      "straight roll n = 31: max roll defect %.3e rad, max velocity "
      "defect %.3e m/s\n",
      worst_roll, worst_v);
  // The roll is a real 360 deg roll: the trajectory passes inverted.
  const Eigen::Vector3d mid =
      QuaternionToEuler321(traj.nodes[traj.num_elements() / 2].q.data());
  EXPECT_GT(std::abs(mid[0]), 0.8 * kPi);
}

TEST(InverseHelicoidalRollTest, PositionAndWingAxisFollowTheHelix) {
  const SolveOutcome& outcome = Cached("helicoidal_roll", 31);
  ASSERT_CONVERGED(outcome);
  const Trajectory& traj = outcome.solution.trajectory;
  const double dt = traj.dt(0);
  double worst_x = 0, worst_wing = 0;
  for (size_t j = 0; j < traj.nodes.size(); ++j) {
    const double dx = (traj.nodes[j].x - HelixPosition(traj.t[j])).norm();
    worst_x = std::max(worst_x, dx);
    // 1e-9 of the position scale V dt of the residual.
    EXPECT_LE(dx, 1e-9 * kRollSpeed * dt) << "node " << j;
    const Eigen::Matrix3d alpha = test::EigenMatrix(traj.nodes[j].q);
    const double wing = alpha.col(1).dot(HelixWingNormal(traj.t[j]));
    worst_wing = std::max(worst_wing, std::abs(wing));
    EXPECT_LE(std::abs(wing), 1e-10) << "node " << j;
  }
  std::printf(
      "helicoidal roll n = 31: max position defect %.3e m, max "
      "|e_2 . e_0| %.3e\n",
      worst_x, worst_wing);
}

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

// ---------------------------------------------------------------------------
// Validation by flying the controls.

TEST(InverseValidationTest, DirectProblemReproducesTheSolution) {
  for (const char* name : {"straight_roll", "helicoidal_roll"}) {
    SCOPED_TRACE(name);
    const SolveOutcome& outcome = Cached(name, 31);
    ASSERT_CONVERGED(outcome);
    ValidationReport report;
    std::string error;
    ASSERT_TRUE(ValidateByFlying(A4DModel(), outcome.solution.trajectory,
                                 &report, &error))
        << error;
    std::printf(
        "%s n = 31: direct deviation %.3e m, %.3e rad; continuous "
        "%.3e m, %.3e rad\n",
        name, report.direct.max_position, report.direct.max_attitude,
        report.continuous.max_position, report.continuous.max_attitude);
    EXPECT_LE(report.direct.max_position, 1e-6);
    EXPECT_LE(report.direct.max_attitude, 1e-6);
    // The continuous equations differ by the discretization error: visible,
    // but small against the 1.2-2.3 km flown.
    EXPECT_GT(report.continuous.max_position, report.direct.max_position);
    EXPECT_LT(report.continuous.max_position, 50.0);
  }
}

TEST(InverseValidationTest, ContinuousDeviationIsSecondOrder) {
  const std::vector<int> grids = {31, 61, 121};
  std::vector<double> deviation;
  std::printf(
      "straight roll: continuous 6-DOF deviation of the flown "
      "controls\n%6s %10s %14s %14s %8s %8s\n",
      "n", "dt [s]", "position [m]", "attitude [rad]", "ratio", "dt^2");
  for (size_t k = 0; k < grids.size(); ++k) {
    const int n = grids[k];
    const SolveOutcome& outcome = Cached("straight_roll", n);
    ASSERT_CONVERGED(outcome);
    ValidationReport report;
    std::string error;
    ASSERT_TRUE(ValidateByFlying(A4DModel(), outcome.solution.trajectory,
                                 &report, &error))
        << error;
    deviation.push_back(report.continuous.max_position);
    const double ratio = k == 0 ? 0 : deviation[k - 1] / deviation[k];
    const double dt_ratio2 =
        k == 0 ? 0 : std::pow(static_cast<double>(n) / grids[k - 1], 2.0);
    std::printf("%6d %10.5f %14.6e %14.6e %8.3f %8.3f\n", n, kRollPeriod / n,
                report.continuous.max_position, report.continuous.max_attitude,
                ratio, dt_ratio2);
    EXPECT_LE(report.direct.max_position, 1e-6) << "n = " << n;
  }
  for (size_t k = 1; k < deviation.size(); ++k) {
    const double ratio = deviation[k - 1] / deviation[k];
    EXPECT_GE(ratio, 3.3) << grids[k - 1] << " -> " << grids[k];
    EXPECT_LE(ratio, 4.7) << grids[k - 1] << " -> " << grids[k];
  }
}

// ---------------------------------------------------------------------------
// Refinement of the controls.

// Control history (aileron, elevator, rudder) of `fine` at time tm,
// linear between the fine element mid-times.
Eigen::Vector3d ControlsAt(const Trajectory& fine, double tm) {
  const int n = fine.num_elements();
  auto mid = [&](int i) { return 0.5 * (fine.t[i] + fine.t[i + 1]); };
  CHECK_GE(tm, mid(0));
  CHECK_LE(tm, mid(n - 1));
  int i = 0;
  while (i < n - 2 && tm > mid(i + 1)) ++i;
  const double s = (tm - mid(i)) / (mid(i + 1) - mid(i));
  return ((1 - s) * fine.controls(i) + s * fine.controls(i + 1)).head<3>();
}

TEST(InverseRefinementTest, ControlsConvergeUnderRefinement) {
  const std::vector<int> grids = {15, 31, 63, 127};
  std::vector<double> differences;
  std::printf(
      "straight roll: max |controls(n) - controls(2n+1)| at the "
      "mid-times of n [deg]\n%6s %6s %14s %8s\n",
      "n", "2n+1", "difference", "ratio");
  for (size_t k = 0; k + 1 < grids.size(); ++k) {
    const SolveOutcome& coarse = Cached("straight_roll", grids[k]);
    const SolveOutcome& fine = Cached("straight_roll", grids[k + 1]);
    ASSERT_CONVERGED(coarse);
    ASSERT_CONVERGED(fine);
    ASSERT_EQ(grids[k + 1], 2 * grids[k] + 1);
    const Trajectory& c = coarse.solution.trajectory;
    double d = 0;
    for (int i = 0; i < c.num_elements(); ++i) {
      const double tm = 0.5 * (c.t[i] + c.t[i + 1]);
      d = std::max(d, (c.controls(i).head<3>() -
                       ControlsAt(fine.solution.trajectory, tm))
                          .lpNorm<Eigen::Infinity>());
    }
    differences.push_back(d);
    std::printf("%6d %6d %14.6e %8.3f\n", grids[k], grids[k + 1], d / kDegree,
                k == 0 ? 0.0 : differences[k - 1] / differences[k]);
  }
  for (size_t k = 1; k < differences.size(); ++k) {
    EXPECT_LT(differences[k], differences[k - 1]) << "n = " << grids[k];
  }
  // Second order in dt (dt ratio about 2, difference ratio about 4).
  for (size_t k = 1; k < differences.size(); ++k) {
    EXPECT_GT(differences[k - 1] / differences[k], 3.0) << "n = " << grids[k];
  }
}

// ---------------------------------------------------------------------------
// Bad grids.

TEST(CheckPeriodicGridTest, EvenNumberOfElementsIsRejected) {
  std::string error;
  EXPECT_FALSE(CheckPeriodicGrid(60, 6.0, &error));
  EXPECT_THAT(error, HasSubstr("odd"));
  EXPECT_THAT(error, HasSubstr("spurious"));
  EXPECT_THAT(error, HasSubstr("59"));
  EXPECT_THAT(error, HasSubstr("61"));
  for (int n : {3, 31, 61, 1001}) {
    std::string ok_error;
    EXPECT_TRUE(CheckPeriodicGrid(n, 6.0, &ok_error)) << n << ": " << ok_error;
  }
  EXPECT_FALSE(CheckPeriodicGrid(1, 6.0, &error));
  EXPECT_FALSE(CheckPeriodicGrid(2, 6.0, &error));
}

TEST(CheckPeriodicGridTest, NonPositivePeriodIsRejected) {
  for (double period : {0.0, -1.0, std::nan("")}) {
    std::string error;
    EXPECT_FALSE(CheckPeriodicGrid(31, period, &error)) << period;
    EXPECT_THAT(error, HasSubstr("period")) << period;
  }
}

TEST(SolveInverseTest, EvenNumberOfElementsIsRejectedBeforeAnySolve) {
  const std::unique_ptr<Maneuver> maneuver = MakeManeuver("straight_roll");
  InverseSolution solution;
  std::string error;
  EXPECT_FALSE(SolveInverse(A4DModel(), *maneuver, 60, QuietOptions(),
                            &solution, &error));
  EXPECT_THAT(error, HasSubstr("odd"));
  EXPECT_THAT(error, HasSubstr("spurious"));
  EXPECT_THAT(error, HasSubstr("59"));
  EXPECT_THAT(error, HasSubstr("61"));
  // No trim and no Newton iteration took place.
  EXPECT_TRUE(solution.tentative.trims.empty());
  EXPECT_TRUE(solution.tentative.trajectory.t.empty());
  EXPECT_TRUE(solution.history.empty());
  EXPECT_FALSE(solution.converged);
}

// ---------------------------------------------------------------------------
// Mesh sequencing and interpolation.

TEST(MeshSequencingTest, GivesTheSameSolutionAsTheTrimmedStart) {
  InverseOptions trimmed_start = QuietOptions();
  trimmed_start.sequencing_above = 0;
  const SolveOutcome without = Solve("straight_roll", 63, trimmed_start);
  ASSERT_CONVERGED(without);
  EXPECT_TRUE(without.solution.sequence.empty());
  struct Level {
    int sequencing_above;
    std::vector<int> sequence;  // expected, coarsest first
  };
  // coarsening 2: 63 -> 31 (not above 31), and 63 -> 31 -> 15.
  for (const Level& level : {Level{31, {31}}, Level{15, {15, 31}}}) {
    SCOPED_TRACE("sequencing_above = " +
                 std::to_string(level.sequencing_above));
    InverseOptions sequenced = QuietOptions();
    sequenced.sequencing_above = level.sequencing_above;
    sequenced.coarsening = 2;
    const SolveOutcome with = Solve("straight_roll", 63, sequenced);
    ASSERT_CONVERGED(with);
    EXPECT_EQ(with.solution.sequence, level.sequence);
    const double dc = MaxControlDifference(with.solution.trajectory,
                                           without.solution.trajectory);
    const double dx = MaxPositionDifference(with.solution.trajectory,
                                            without.solution.trajectory);
    std::printf(
        "n = 63, sequencing above %d: %d iterations (trimmed start "
        "%d); differences controls %.3e rad, positions %.3e m\n",
        level.sequencing_above, with.solution.iterations,
        without.solution.iterations, dc, dx);
    EXPECT_LE(dc, 1e-8);
    EXPECT_LE(dx, 1e-8);
    // From the interpolated start Newton needs no more iterations.
    EXPECT_LE(with.solution.iterations, without.solution.iterations);
    EXPECT_LE(IndependentResidual("straight_roll", with.solution.trajectory),
              1e-10);
  }
}

TEST(InterpolatePeriodicTest, OntoItsOwnGridReturnsTheSolution) {
  for (const char* name : {"straight_roll", "helicoidal_roll"}) {
    SCOPED_TRACE(name);
    const SolveOutcome& outcome = Cached(name, 31);
    ASSERT_CONVERGED(outcome);
    const Trajectory& s = outcome.solution.trajectory;
    const Trajectory r = InterpolatePeriodic(s, s.t, A4DModel().body().inertia);
    ASSERT_EQ(r.t, s.t);
    ASSERT_EQ(r.nodes.size(), s.nodes.size());
    ASSERT_EQ(r.elements.size(), s.elements.size());
    double worst_q = 0, worst_omega = 0, worst_h = 0;
    for (size_t j = 0; j < s.nodes.size(); ++j) {
      const double dq = RotationAngle(r.nodes[j].q, s.nodes[j].q);
      worst_q = std::max(worst_q, dq);
      EXPECT_LE(dq, 1e-12) << "node " << j;
      EXPECT_LE((r.nodes[j].x - s.nodes[j].x).norm(),
                1e-12 * (1 + s.nodes[j].x.norm()))
          << "node " << j;
      EXPECT_LE((r.nodes[j].pb - s.nodes[j].pb).norm(),
                1e-12 * s.nodes[j].pb.norm())
          << "node " << j;
    }
    for (int i = 0; i < s.num_elements(); ++i) {
      const ElementVector& a = r.elements[i];
      const ElementVector& b = s.elements[i];
      EXPECT_LE((a.segment<4>(ElementLayout::kDelta) -
                 b.segment<4>(ElementLayout::kDelta))
                    .norm(),
                1e-12)
          << "element " << i;
      EXPECT_LE((a.segment<3>(ElementLayout::kVelocity) -
                 b.segment<3>(ElementLayout::kVelocity))
                    .norm(),
                1e-12 * b.segment<3>(ElementLayout::kVelocity).norm())
          << "element " << i;
      // omega and h are recomputed from (d) and (e), which the solution
      // satisfies: they match to the solve's precision.
      const double domega = (a.segment<3>(ElementLayout::kOmega) -
                             b.segment<3>(ElementLayout::kOmega))
                                .norm() *
                            s.dt(i);
      const double dh =
          (a.segment<3>(ElementLayout::kH) - b.segment<3>(ElementLayout::kH))
              .norm() /
          A4DModel().scales().angular_momentum;
      worst_omega = std::max(worst_omega, domega);
      worst_h = std::max(worst_h, dh);
      EXPECT_LE(domega, 1e-9) << "element " << i;
      EXPECT_LE(dh, 1e-9) << "element " << i;
    }
    std::printf(
        "%s: InterpolatePeriodic onto its own grid: attitude %.2e "
        "rad, omega dt %.2e rad, h %.2e (scaled)\n",
        name, worst_q, worst_omega, worst_h);
    EXPECT_LE(IndependentResidual(name, r), 1e-9);
  }
}

// The elements' interpolation is linear in the mid-times, periodically: a
// control that is linear in the coarse mid-times is reproduced exactly
// between them, and across the period's end it runs linearly from the last
// coarse mid-time to the first one a period later.
TEST(InterpolatePeriodicTest, ControlsAreLinearInTheMidTimes) {
  const SolveOutcome& outcome = Cached("straight_roll", 31);
  ASSERT_CONVERGED(outcome);
  Trajectory coarse = outcome.solution.trajectory;
  const int nc = coarse.num_elements();
  const double period = coarse.t.back() - coarse.t.front();
  auto coarse_mid = [&](int e) {
    return 0.5 * (coarse.t[e] + coarse.t[e + 1]);
  };
  auto law = [](double t) { return 0.3 - 0.07 * t; };
  for (int e = 0; e < nc; ++e) {
    coarse.elements[e][ElementLayout::kDelta + 2] = law(coarse_mid(e));
  }
  const int n = 7 * nc;
  std::vector<double> t(n + 1);
  for (int j = 0; j <= n; ++j) t[j] = coarse.t[0] + period * j / n;
  const Trajectory fine =
      InterpolatePeriodic(coarse, t, A4DModel().body().inertia);
  const double first = coarse_mid(0), last = coarse_mid(nc - 1);
  int interior = 0, wrapped = 0;
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (t[i] + t[i + 1]);
    double expected;
    if (tm >= first && tm < last) {
      expected = law(tm);
      ++interior;
    } else {
      const double from = tm < first ? last - period : last;
      const double s = (tm - from) / (first + period - last);
      expected = law(last) + s * (law(first) - law(last));
      ++wrapped;
    }
    EXPECT_NEAR(fine.elements[i][ElementLayout::kDelta + 2], expected, 1e-13)
        << "fine element " << i << " at mid-time " << tm;
  }
  EXPECT_GT(interior, n - 8);
  EXPECT_EQ(wrapped, n - interior);
}

// ---------------------------------------------------------------------------
// Other Ceres strategies reach the same solution.

struct StrategyCase {
  const char* label;
  ceres::TrustRegionStrategyType trust_region;
  ceres::LinearSolverType linear_solver;
};

void PrintTo(const StrategyCase& c, std::ostream* os) { *os << c.label; }

class SolverStrategyTest : public ::testing::TestWithParam<StrategyCase> {};

TEST_P(SolverStrategyTest, ConvergesToTheSameSolution) {
  const StrategyCase& variant = GetParam();
  const SolveOutcome& reference = Cached("straight_roll", 31);
  ASSERT_CONVERGED(reference);
  InverseOptions options = QuietOptions();
  options.trust_region = variant.trust_region;
  options.linear_solver = variant.linear_solver;
  if (const char* it = std::getenv("IFD_MAX_IT"))
    options.max_iterations = std::atoi(it);
  const SolveOutcome outcome = Solve("straight_roll", 31, options);
  ASSERT_CONVERGED(outcome);
  const double dc = MaxControlDifference(outcome.solution.trajectory,
                                         reference.solution.trajectory);
  const double dx = MaxPositionDifference(outcome.solution.trajectory,
                                          reference.solution.trajectory);
  std::printf(
      "%s: %d iterations, |r|_inf %.2e; differences controls "
      "%.2e rad, positions %.2e m\n",
      variant.label, outcome.solution.iterations,
      outcome.solution.final_residual_max_norm, dc, dx);
  EXPECT_LE(dc, 1e-8);
  EXPECT_LE(dx, 1e-8);
  EXPECT_LE(IndependentResidual("straight_roll", outcome.solution.trajectory),
            1e-10);
}

INSTANTIATE_TEST_SUITE_P(
    Strategies, SolverStrategyTest,
    ::testing::Values(
        StrategyCase{"dogleg_sparse_schur", ceres::DOGLEG, ceres::SPARSE_SCHUR},
        StrategyCase{"lm_sparse_normal_cholesky", ceres::LEVENBERG_MARQUARDT,
                     ceres::SPARSE_NORMAL_CHOLESKY},
        StrategyCase{"dogleg_sparse_normal_cholesky", ceres::DOGLEG,
                     ceres::SPARSE_NORMAL_CHOLESKY}),
    [](const ::testing::TestParamInfo<StrategyCase>& info) {
      return std::string(info.param.label);
    });

}  // namespace
}  // namespace ifd
