// Other Ceres strategies (trust region, linear solver) reach the same
// solution of the periodic inverse problem (src/inverse/inverse.h,
// tests/inverse/inverse_checks.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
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
namespace solver_strategy_test {
namespace {

using test::Cached;
using test::IndependentResidual;
using test::MaxControlDifference;
using test::MaxPositionDifference;
using test::QuietOptions;
using test::Solve;
using test::SolveOutcome;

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
}  // namespace solver_strategy_test
}  // namespace ifd
