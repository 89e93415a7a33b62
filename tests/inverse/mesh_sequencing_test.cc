// Mesh sequencing of the periodic inverse problem (src/inverse/inverse.h)
// gives the solution of the trimmed start, and InterpolatePeriodic, the
// sequencing's transfer between grids, reproduces a solution on its own grid
// and is linear in the mid-times (tests/inverse/inverse_checks.h).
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
namespace mesh_sequencing_test {
namespace {

using test::A4DModel;
using test::Cached;
using test::IndependentResidual;
using test::MaxControlDifference;
using test::MaxPositionDifference;
using test::QuietOptions;
using test::RotationAngle;
using test::Solve;
using test::SolveOutcome;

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

}  // namespace
}  // namespace mesh_sequencing_test
}  // namespace ifd
