// The solutions of the periodic inverse problem (src/inverse/inverse.h)
// validated by flying their controls (the direct problem and the
// continuous 6-DOF equations of src/direct/validation.h, the latter showing
// the O(dt^2) discretization error), and the controls converging under grid
// refinement (tests/inverse/inverse_checks.h).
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
#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "tests/inverse/inverse_checks.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace inverse_validation_test {
namespace {

using test::A4DModel;
using test::Cached;
using test::kRollPeriod;
using test::SolveOutcome;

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

}  // namespace
}  // namespace inverse_validation_test
}  // namespace ifd
