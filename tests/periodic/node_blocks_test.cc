// Tests of the node-block layout (src/periodic/node_blocks.h): a cost function
// on the trajectory's own blocks, evaluated on the node blocks, has the same
// residuals and the Jacobian of central differences in the node blocks'
// ambient coordinates (on the elements that close the cycle and hold the
// translation gauge); a periodic solve on the layout takes the iterations
// of the own layout and ends on its controls.
#include "ifd/periodic/node_blocks.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ceres/problem.h"
#include "gtest/gtest.h"
#include "ifd/element/time_element.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/tentative.h"
#include "tests/testing/periodic.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace node_blocks_test {
namespace {

class NodeBlocksTest : public ::testing::Test {
 protected:
  NodeBlocksTest() : model_(MakeLinearAircraftModel(test::A4DAircraftData())) {}
  std::unique_ptr<AircraftModel> model_;
};

// Residuals and ambient Jacobian of residual block `id` against central
// differences of its own residuals.
void ExpectJacobianMatchesDifferences(ceres::Problem* problem,
                                      ceres::ResidualBlockId id) {
  const ceres::CostFunction* cost =
      problem->GetCostFunctionForResidualBlock(id);
  std::vector<double*> blocks;
  problem->GetParameterBlocksForResidualBlock(id, &blocks);
  const int rows = cost->num_residuals();
  const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
  std::vector<std::vector<double>> jacobians(blocks.size());
  std::vector<double*> jacobian_ptrs(blocks.size());
  for (size_t p = 0; p < blocks.size(); ++p) {
    jacobians[p].assign(rows * sizes[p], 0.0);
    jacobian_ptrs[p] = jacobians[p].data();
  }
  std::vector<double> r(rows), plus(rows), minus(rows);
  ASSERT_TRUE(cost->Evaluate(blocks.data(), r.data(), jacobian_ptrs.data()));
  for (size_t p = 0; p < blocks.size(); ++p) {
    for (int c = 0; c < sizes[p]; ++c) {
      double* value = blocks[p] + c;
      const double saved = *value;
      const double h = 1e-6 * std::max(1.0, std::abs(saved));
      *value = saved + h;
      ASSERT_TRUE(cost->Evaluate(blocks.data(), plus.data(), nullptr));
      *value = saved - h;
      ASSERT_TRUE(cost->Evaluate(blocks.data(), minus.data(), nullptr));
      *value = saved;
      for (int row = 0; row < rows; ++row) {
        const double numeric = (plus[row] - minus[row]) / (2 * h);
        EXPECT_NEAR(jacobians[p][row * sizes[p] + c], numeric,
                    1e-6 * std::max(1.0, std::abs(numeric)))
            << "block " << p << " column " << c << " row " << row;
      }
    }
  }
}

TEST_F(NodeBlocksTest, WrappedEquationsHaveTheirResidualsAndJacobians) {
  const int n = 5;
  const std::unique_ptr<Maneuver> maneuver =
      FindManeuver("straight_roll")->make(*model_, 6.0);
  Trajectory traj = test::TrimmedStart(*model_, *maneuver, n);
  ceres::Problem problem;
  AddNodeBlocks(&traj, &problem);
  // 2n + 1 blocks: elements, nodes 0..n-1, x_n; node 0 holds x_0.
  EXPECT_EQ(problem.NumParameterBlocks(), 2 * n + 1);
  EXPECT_EQ(problem.ParameterBlockTangentSize(traj.nodes[0].q.data()), 9);
  EXPECT_EQ(problem.ParameterBlockTangentSize(traj.nodes[1].q.data()), 12);
  const ResidualAdder add = [&](ceres::CostFunction* cost,
                                const std::vector<double*>& blocks) {
    return AddOnNodeBlocks(traj, cost, blocks, &problem);
  };
  // Element 0 (x_0, the held gauge) and element n-1 (closing on node 0
  // and x_n).
  for (int i : {0, n - 1}) {
    SCOPED_TRACE("element " + std::to_string(i));
    const ElementBlocks b = BlocksOfElement(&traj, i, true);
    const ElementEquationIds ids =
        AddElementEquations(*model_, traj.dt(i), b, &problem, nullptr, add);
    // The same residuals as the functors on their own blocks.
    ceres::Problem own;
    AddTrajectoryBlocks(&traj, true, nullptr, &own);
    const ElementEquationIds own_ids =
        AddElementEquations(*model_, traj.dt(i), b, &own);
    const ceres::ResidualBlockId pairs[4][2] = {
        {ids.momentum, own_ids.momentum},
        {ids.position, own_ids.position},
        {ids.rotation, own_ids.rotation},
        {ids.angular, own_ids.angular}};
    for (const auto& pair : pairs) {
      double wrapped[12], direct[12];
      ASSERT_TRUE(problem.EvaluateResidualBlock(pair[0], false, nullptr,
                                                wrapped, nullptr));
      ASSERT_TRUE(
          own.EvaluateResidualBlock(pair[1], false, nullptr, direct, nullptr));
      const int rows =
          problem.GetCostFunctionForResidualBlock(pair[0])->num_residuals();
      for (int row = 0; row < rows; ++row) {
        EXPECT_EQ(wrapped[row], direct[row]);
      }
      ExpectJacobianMatchesDifferences(&problem, pair[0]);
    }
  }
}

TEST_F(NodeBlocksTest, SolvesInTheIterationsAndToTheControlsOfTheOwnBlocks) {
  for (const char* name : {"straight_roll", "helicoidal_roll"}) {
    SCOPED_TRACE(name);
    const double period = std::string(name) == "straight_roll" ? 6.0 : 12.0;
    const std::unique_ptr<Maneuver> maneuver =
        FindManeuver(name)->make(*model_, period);
    InverseSolution own, node;
    for (bool node_blocks : {false, true}) {
      InverseOptions options;
      options.print_iterations = false;
      options.node_blocks = node_blocks;
      std::string error;
      ASSERT_TRUE(SolveInverse(*model_, *maneuver, 31, options,
                               node_blocks ? &node : &own, &error))
          << error;
    }
    ASSERT_TRUE(own.converged);
    ASSERT_TRUE(node.converged) << node.ceres_message;
    EXPECT_EQ(node.iterations, own.iterations);
    EXPECT_EQ(node.num_parameters, own.num_parameters);  // tangent sizes
    double d = 0.0;
    for (int i = 0; i < 31; ++i) {
      d = std::max(d, (node.trajectory.controls(i) - own.trajectory.controls(i))
                          .cwiseAbs()
                          .maxCoeff());
    }
    EXPECT_LE(d, 1e-10);
  }
}

}  // namespace
}  // namespace node_blocks_test
}  // namespace ifd
