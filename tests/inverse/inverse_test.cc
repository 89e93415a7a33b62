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
// The shared helpers are tests/inverse/inverse_checks.h; the element
// equations are element_equations_test.cc's, the validation and refinement
// inverse_validation_test.cc's, mesh sequencing and interpolation
// mesh_sequencing_test.cc's, the other strategies solver_strategy_test.cc's.
#include "ifd/inverse/inverse.h"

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
#include "tests/inverse/inverse_checks.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace inverse_test {
namespace {

using test::A4DModel;
using test::AngleDifference;
using test::Cached;
using test::HelixPosition;
using test::HelixWingNormal;
using test::IndependentResidual;
using test::kRollSpeed;
using test::MakeManeuver;
using test::QuietOptions;
using test::RollLaw;
using test::SolveOutcome;
using ::testing::HasSubstr;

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

}  // namespace
}  // namespace inverse_test
}  // namespace ifd
