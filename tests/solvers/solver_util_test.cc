// Tests of the stop of src/solvers/solver_util.h: the scaled step and its error
// estimate recomputed by hand (Eigen for the quaternion step), and, end to
// end, a periodic solve where the residual test alone stops early with the
// controls far from the root while the step test does not.
#include "ifd/solvers/solver_util.h"

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "gtest/gtest.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace solver_util_test {
namespace {

// r = [a_0 - 1, a_1 - 2, q_x, q_y, q_z]: any residual will do, the stop
// only evaluates it.
struct ToyResidual {
  template <typename T>
  bool operator()(const T* a, const T* q, T* r) const {
    r[0] = a[0] - T(1);
    r[1] = a[1] - T(2);
    r[2] = q[1];
    r[3] = q[2];
    r[4] = q[3];
    return true;
  }
};

class ToyProblem {
 public:
  ToyProblem() {
    problem_.AddParameterBlock(a_, 2);
    problem_.AddParameterBlock(q_, 4, new ceres::QuaternionManifold);
    problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ToyResidual, 5, 2, 4>(new ToyResidual),
        nullptr, a_, q_);
  }
  ceres::Problem& problem() { return problem_; }
  double a_[2] = {1.0, 2.0};
  double q_[4] = {1.0, 0.0, 0.0, 0.0};

 private:
  ceres::Problem problem_;
};

ceres::IterationSummary Iteration(int k) {
  ceres::IterationSummary summary;
  summary.iteration = k;
  summary.step_is_successful = true;
  return summary;
}

TEST(ResidualMaxNormMonitorTest, ScaledStepIsTheTangentStepOverItsScale) {
  ToyProblem toy;
  ResidualMaxNormMonitor monitor(toy.problem(), 1e-10, false);
  // Scales: a by (1, 2); the attitude tangent by 1 rad.
  monitor.EnableStepTest({{toy.a_, {1.0, 2.0}}, {toy.q_, {1.0, 1.0, 1.0}}},
                         1e-6);
  // Iteration 0 at the root: the residual test passes, but there is no step.
  EXPECT_EQ(monitor(Iteration(0)), ceres::SOLVER_CONTINUE);
  EXPECT_FALSE(monitor.converged());

  // Step 1: a moves by (1e-3, -4e-3), scaled (1e-3, 2e-3); q rotates by
  // 0.01 rad about z, which the quaternion manifold's tangent (a half
  // angle) sees as 0.005 (written here with Eigen).
  toy.a_[0] += 1e-3;
  toy.a_[1] -= 4e-3;
  const Eigen::Quaterniond rotated(
      Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()));
  toy.q_[0] = rotated.w();
  toy.q_[3] = rotated.z();
  EXPECT_EQ(monitor(Iteration(1)), ceres::SOLVER_CONTINUE);
  EXPECT_NEAR(monitor.history().back().scaled_step_max_norm, 0.005, 1e-12);
  EXPECT_NEAR(monitor.error_estimate(), 0.005, 1e-12);  // no rate yet

  // Step 2: near the root, a_1 = 2 + 4e-6: a scaled step of 0.005 again
  // (the attitude), theta = 1, not contracting, e = +inf.
  toy.a_[0] = 1.0;
  toy.a_[1] = 2.0 + 4e-6;
  toy.q_[0] = 1.0;
  toy.q_[3] = 0.0;
  EXPECT_EQ(monitor(Iteration(2)), ceres::SOLVER_CONTINUE);
  EXPECT_EQ(monitor.error_estimate(), std::numeric_limits<double>::infinity());

  // Step 3 to a_1 = 2 + 4e-12: |r|_inf = 4e-12 and a scaled step of
  // (4e-6 - 4e-12) / 2, theta = that / 0.005, e = theta / (1 - theta) s.
  toy.a_[1] = 2.0 + 4e-12;
  EXPECT_EQ(monitor(Iteration(3)), ceres::SOLVER_TERMINATE_SUCCESSFULLY);
  const double s = (4e-6 - 4e-12) / 2;
  const double theta = s / 0.005;
  EXPECT_NEAR(monitor.error_estimate(), theta / (1 - theta) * s, 1e-15);
  EXPECT_TRUE(monitor.converged());
  EXPECT_EQ(monitor.iterations(), 3);
}

TEST(ResidualMaxNormMonitorTest, RejectedStepKeepsTheLastAcceptedStep) {
  ToyProblem toy;
  ResidualMaxNormMonitor monitor(toy.problem(), 1e-10, false);
  monitor.EnableStepTest({{toy.a_, {1.0, 1.0}}, {toy.q_, {1.0, 1.0, 1.0}}},
                         1e-6);
  monitor(Iteration(0));
  toy.a_[0] += 1e-2;
  monitor(Iteration(1));
  ceres::IterationSummary rejected = Iteration(2);
  rejected.step_is_successful = false;
  EXPECT_EQ(monitor(rejected), ceres::SOLVER_CONTINUE);
  EXPECT_EQ(monitor.history().back().scaled_step_max_norm, 0.0);
  EXPECT_NEAR(monitor.error_estimate(), 1e-2, 1e-14);
  EXPECT_EQ(monitor.iterations(), 1);
}

// The monitor on a ResidualList with the parameter blocks given stops as
// the monitor on the ceres::Problem of the same residual: the same
// max-norms, scaled steps, error estimates and returns along the steps of
// the test above, whichever the order of the scales.
TEST(ResidualMaxNormMonitorTest, ListedBlocksStopAsTheProblem) {
  ToyProblem toy;
  ResidualList list;
  list.Add(
      new ceres::AutoDiffCostFunction<ToyResidual, 5, 2, 4>(new ToyResidual),
      {toy.a_, toy.q_});
  ResidualMaxNormMonitor on_problem(toy.problem(), 1e-10, false);
  ResidualMaxNormMonitor on_list(&list.blocks(), 1e-10, false);
  const std::vector<BlockScales> scales = {{toy.a_, {1.0, 2.0}},
                                           {toy.q_, {1.0, 1.0, 1.0}}};
  const ceres::QuaternionManifold quaternion;
  // The problem's monitor gets its scales in the other order (matched by
  // address), the list's in the blocks' order (matched in one pass).
  on_problem.EnableStepTest({scales[1], scales[0]}, 1e-6);
  on_list.EnableStepTest(
      scales, {{toy.a_, nullptr, 2, false}, {toy.q_, &quaternion, 4, false}},
      1e-6);
  toy.a_[0] = 1.5;  // the start: |r|_inf = 0.5, before any record
  EXPECT_EQ(on_list.last_max_norm(), 0.5);
  EXPECT_EQ(on_problem.last_max_norm(), 0.5);
  const Eigen::Quaterniond rotated(
      Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()));
  const double steps[4][3] = {{1.0, 2.0, 0.0},
                              {1.001, 1.996, rotated.z()},
                              {1.0, 2.0 + 4e-6, 0.0},
                              {1.0, 2.0 + 4e-12, 0.0}};
  for (int k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    toy.a_[0] = steps[k][0];
    toy.a_[1] = steps[k][1];
    toy.q_[3] = steps[k][2];
    toy.q_[0] = std::sqrt(1.0 - steps[k][2] * steps[k][2]);
    EXPECT_EQ(on_list(Iteration(k)), on_problem(Iteration(k)));
    const IterationRecord& a = on_list.history().back();
    const IterationRecord& b = on_problem.history().back();
    EXPECT_EQ(a.residual_max_norm, b.residual_max_norm);
    EXPECT_EQ(a.scaled_step_max_norm, b.scaled_step_max_norm);
    EXPECT_EQ(a.error_estimate, b.error_estimate);
  }
  EXPECT_TRUE(on_list.converged());
  EXPECT_EQ(on_list.iterations(), on_problem.iterations());
}

// A ResidualList's ids give back its entries; an id of another list (or of
// a ceres::Problem) is refused.
TEST(ResidualListTest, IdsGiveBackTheirEntries) {
  double a[2] = {0.0, 0.0}, q[4] = {1.0, 0.0, 0.0, 0.0};
  ResidualList list, other;
  std::vector<ceres::ResidualBlockId> ids;
  for (int k = 0; k < 3; ++k) {
    ids.push_back(list.Add(
        new ceres::AutoDiffCostFunction<ToyResidual, 5, 2, 4>(new ToyResidual),
        {a, q}));
  }
  ASSERT_EQ(list.blocks().size(), 3u);
  const ResidualLookup lookup = list.Lookup();
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ids[k], list.IdOf(k));
    EXPECT_EQ(&list.Get(ids[k]), &list.blocks()[k]);
    ResidualBlockView view;
    lookup(ids[k], &view);
    EXPECT_EQ(view.cost, list.blocks()[k].cost);
    EXPECT_EQ(view.parameters, (std::vector<double*>{a, q}));
  }
  EXPECT_DEATH(other.Get(ids[2]), "not an id of this residual list");
}

TEST(ResidualMaxNormMonitorTest, WithoutScalesOnlyTheResidualCounts) {
  ToyProblem toy;
  ResidualMaxNormMonitor monitor(toy.problem(), 1e-10, false);
  EXPECT_EQ(monitor(Iteration(0)), ceres::SOLVER_TERMINATE_SUCCESSFULLY);
  EXPECT_EQ(monitor.history().back().scaled_step_max_norm, -1.0);
}

// End to end: the straight roll at n = 61 with a loose residual tolerance
// of 1e-7. The residual test alone stops after two Newton iterations
// (|r|_inf = 1.1e-8) with the controls about 1e-6 rad from the root; with
// the step test the controls agree with a solve at a 20x tighter tolerance.
double MaxControlDifference(const Trajectory& a, const Trajectory& b) {
  double d = 0.0;
  for (int i = 0; i < a.num_elements(); ++i) {
    d = std::max(d, (a.controls(i) - b.controls(i)).cwiseAbs().maxCoeff());
  }
  return d;
}

InverseSolution SolveStraightRoll(int n, double tolerance,
                                  double step_tolerance) {
  static const std::unique_ptr<AircraftModel> model =
      MakeLinearAircraftModel(test::A4DAircraftData());
  const std::unique_ptr<Maneuver> maneuver =
      FindManeuver("straight_roll")->make(*model, 6.0);
  InverseOptions options;
  options.print_iterations = false;
  options.tolerance = tolerance;
  options.step_tolerance = step_tolerance;
  InverseSolution solution;
  std::string error;
  CHECK(SolveInverse(*model, *maneuver, n, options, &solution, &error))
      << error;
  CHECK(solution.converged);
  return solution;
}

TEST(StopCriterionTest, ReportedConvergenceMeansConvergedControls) {
  const double tolerance = 1e-7;
  const InverseSolution reference =
      SolveStraightRoll(61, tolerance / 20, InverseOptions().step_tolerance);
  // The residual test alone is fooled here (the defect the step test is for).
  const InverseSolution residual_only = SolveStraightRoll(61, tolerance, 0.0);
  EXPECT_EQ(residual_only.iterations, 2);
  EXPECT_GT(
      MaxControlDifference(residual_only.trajectory, reference.trajectory),
      1e-7);
  // With the step test.
  const InverseSolution stopped =
      SolveStraightRoll(61, tolerance, InverseOptions().step_tolerance);
  EXPECT_LE(MaxControlDifference(stopped.trajectory, reference.trajectory),
            1e-8);
}

}  // namespace
}  // namespace solver_util_test
}  // namespace ifd
