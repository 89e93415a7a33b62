// Tests of the element-block Newton (src/solvers/newton_block.h): one Newton
// step from the trims equals the step of the general sparse LU (KLU) to
// round-off, on the straight roll (constraints on elements and attitudes)
// and the helicoidal roll (on attitudes and positions); the converged
// controls equal the Ceres path's to 1e-10; a problem whose constraints do
// not fit the element grouping is recognized and solved by the fallback.
#include "ifd/solvers/newton_block.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ceres/problem.h"
#include "gtest/gtest.h"
#include "ifd/element/time_element.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "ifd/periodic/periodic_scales.h"
#include "ifd/trim/tentative.h"
#include "tests/testing/periodic.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace newton_block_test {
namespace {

struct Case {
  const char* maneuver;
  double period;
};
const Case kCases[] = {{"straight_roll", 6.0}, {"helicoidal_roll", 12.0}};

class NewtonBlockTest : public ::testing::Test {
 protected:
  NewtonBlockTest()
      : model_(MakeLinearAircraftModel(test::A4DAircraftData())) {}

  InverseSolution Solve(const Case& c, int n, const char* solver,
                        int max_iterations = 20) {
    const std::unique_ptr<Maneuver> maneuver =
        FindManeuver(c.maneuver)->make(*model_, c.period);
    InverseOptions options;
    options.print_iterations = false;
    options.solver = solver;
    options.max_iterations = max_iterations;
    options.sequencing_above = 0;
    InverseSolution solution;
    std::string error;
    EXPECT_TRUE(SolveInverse(*model_, *maneuver, n, options, &solution, &error))
        << error;
    return solution;
  }

  std::unique_ptr<AircraftModel> model_;
};

// max over the grid of |a - b| for each kind of unknown against the largest
// change of that kind between `start` and `b` (the step), with a floor of
// 1e-14 of the largest value (a kind the step leaves unchanged).
void ExpectSameStep(const Trajectory& start, const Trajectory& a,
                    const Trajectory& b, double tolerance) {
  const int n = start.num_elements();
  double element_diff[4] = {0, 0, 0, 0}, element_step[4] = {0, 0, 0, 0};
  double element_size[4] = {0, 0, 0, 0};
  const int offsets[5] = {0, 3, 6, 9, 13};  // v, omega, h, delta
  for (int i = 0; i < n; ++i) {
    for (int part = 0; part < 4; ++part) {
      for (int k = offsets[part]; k < offsets[part + 1]; ++k) {
        element_diff[part] = std::max(
            element_diff[part], std::abs(a.elements[i][k] - b.elements[i][k]));
        element_step[part] =
            std::max(element_step[part],
                     std::abs(b.elements[i][k] - start.elements[i][k]));
        element_size[part] =
            std::max(element_size[part], std::abs(b.elements[i][k]));
      }
    }
  }
  for (int part = 0; part < 4; ++part) {
    SCOPED_TRACE("element part " + std::to_string(part));
    EXPECT_LE(element_diff[part],
              tolerance * element_step[part] + 1e-14 * element_size[part]);
  }
  double node_diff[3] = {0, 0, 0}, node_step[3] = {0, 0, 0};
  double node_size[3] = {1, 0, 0};
  for (int j = 0; j <= n; ++j) {
    const NodeState &s = start.nodes[j], &na = a.nodes[j], &nb = b.nodes[j];
    // Attitude: the angle between the rotations (sign-invariant).
    auto angle = [](const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
      const double c = std::abs(p.normalized().dot(q.normalized()));
      return 2.0 * std::acos(std::min(1.0, c));
    };
    node_diff[0] = std::max(node_diff[0], angle(na.q, nb.q));
    node_step[0] = std::max(node_step[0], angle(s.q, nb.q));
    node_diff[1] =
        std::max(node_diff[1], (na.pb - nb.pb).cwiseAbs().maxCoeff());
    node_step[1] = std::max(node_step[1], (s.pb - nb.pb).cwiseAbs().maxCoeff());
    node_diff[2] = std::max(node_diff[2], (na.x - nb.x).cwiseAbs().maxCoeff());
    node_step[2] = std::max(node_step[2], (s.x - nb.x).cwiseAbs().maxCoeff());
    node_size[1] = std::max(node_size[1], nb.pb.cwiseAbs().maxCoeff());
    node_size[2] = std::max(node_size[2], nb.x.cwiseAbs().maxCoeff());
  }
  for (int part = 0; part < 3; ++part) {
    SCOPED_TRACE("node part " + std::to_string(part));
    // acos resolves angles only to about 1e-8 rad.
    const double floor = part == 0 ? 3e-8 : 0.0;
    EXPECT_LE(node_diff[part],
              floor + tolerance * node_step[part] + 1e-14 * node_size[part]);
  }
}

TEST_F(NewtonBlockTest, OneStepEqualsTheSparseLuStep) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.maneuver);
    const int n = 31;
    const InverseSolution lu = Solve(c, n, "newton_lu", 1);
    const InverseSolution block = Solve(c, n, "newton_block", 1);
    ASSERT_EQ(lu.history.size(), 2u);
    ASSERT_EQ(block.history.size(), 2u);
    EXPECT_EQ(block.ceres_message.find("fit"), std::string::npos)
        << block.ceres_message;  // no fallback
    // The same full step: norms, and the iterate entry by entry.
    EXPECT_NEAR(block.history[1].step_norm, lu.history[1].step_norm,
                1e-9 * lu.history[1].step_norm);
    ExpectSameStep(lu.tentative.trajectory, block.trajectory, lu.trajectory,
                   1e-8);
  }
}

TEST_F(NewtonBlockTest, ConvergesToTheControlsOfTheCeresPath) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.maneuver);
    for (int n : {31, 61}) {
      SCOPED_TRACE(n);
      const InverseSolution ceres = Solve(c, n, "ceres");
      const InverseSolution block = Solve(c, n, "newton_block");
      ASSERT_TRUE(ceres.converged);
      ASSERT_TRUE(block.converged) << block.ceres_message;
      EXPECT_EQ(block.num_residuals, 25 * n);
      double d = 0.0;
      for (int i = 0; i < n; ++i) {
        d = std::max(
            d, (block.trajectory.controls(i) - ceres.trajectory.controls(i))
                   .cwiseAbs()
                   .maxCoeff());
      }
      EXPECT_LE(d, 1e-10);
    }
  }
}

// The system factors while it linearizes, with -r of that linearization as
// its right-hand side: Solve takes that b and refuses any other.
TEST_F(NewtonBlockTest, SolveTakesOnlyTheResidualItFactored) {
  const int n = 31;
  const std::unique_ptr<Maneuver> maneuver =
      FindManeuver("straight_roll")->make(*model_, 6.0);
  Trajectory traj = test::TrimmedStart(*model_, *maneuver, n);
  ceres::Problem problem;
  const std::vector<ElementEquationIds> ids =
      test::AddPeriodicElementEquations(*model_, &traj, &problem);
  ConstraintBuilder builder(&traj, model_->scales(), &problem);
  for (const std::unique_ptr<Constraint>& c : maneuver->constraints()) {
    c->AddTo(&builder);
  }
  std::string error;
  PeriodicStructure structure;
  structure.trajectory = &traj;
  structure.problem = &problem;
  structure.element_equations = &ids;
  std::string reason;
  std::unique_ptr<SquareNewtonSystem> system =
      MakeElementBlockSystem(*model_, structure, 1, &reason);
  ASSERT_NE(system, nullptr) << reason;
  std::vector<double> r(system->size());
  ASSERT_TRUE(system->Evaluate(true, r.data()));
  std::vector<double> b(r.size());
  for (size_t k = 0; k < r.size(); ++k) b[k] = -r[k];
  std::vector<double> other = b;
  other[7] += 1e-3;
  EXPECT_FALSE(system->Solve(other.data(), &error));
  EXPECT_NE(error.find("not -r of the last linearization"), std::string::npos)
      << error;
  error.clear();
  EXPECT_TRUE(system->Solve(b.data(), &error)) << error;
}

// The periodic problem without a ceres::Problem (ProblemLayout::kListed,
// the path SolveInverse takes for newton_block) is solved by the same
// iterates as the problem on Ceres: the same residual max-norm and scaled
// step at every iteration and the same unknowns, bit for bit.
TEST_F(NewtonBlockTest, AListedProblemIsSolvedAsTheCeresProblem) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.maneuver);
    const int n = 31;
    const std::unique_ptr<Maneuver> maneuver =
        FindManeuver(c.maneuver)->make(*model_, c.period);
    Trajectory listed_traj = test::TrimmedStart(*model_, *maneuver, n);
    Trajectory ceres_traj = listed_traj;
    std::string error;
    const std::unique_ptr<PeriodicProblem> listed =
        PeriodicProblem::Create(*model_, *maneuver, &listed_traj, &error, false,
                                nullptr, ProblemLayout::kListed);
    const std::unique_ptr<PeriodicProblem> ceres =
        PeriodicProblem::Create(*model_, *maneuver, &ceres_traj, &error, false,
                                nullptr, ProblemLayout::kTrajectory);
    ASSERT_NE(listed, nullptr) << error;
    ASSERT_NE(ceres, nullptr) << error;
    ASSERT_NE(listed->listed(), nullptr);
    EXPECT_EQ(listed->listed()->blocks().size(),
              static_cast<size_t>(ceres->problem().NumResidualBlocks()));

    ResidualMaxNormMonitor listed_monitor(&listed->listed()->blocks(), 1e-10,
                                          false);
    ResidualMaxNormMonitor ceres_monitor(ceres->problem(), 1e-10, false);
    EXPECT_EQ(listed_monitor.last_max_norm(), ceres_monitor.last_max_norm());
    listed_monitor.EnableStepTest(listed->StepScales(*model_),
                                  listed->ListedParameterBlocks(), 1e-6);
    ceres_monitor.EnableStepTest(ceres->StepScales(*model_), 1e-6);

    PeriodicStructure listed_structure, ceres_structure;
    listed_structure.trajectory = &listed_traj;
    listed_structure.listed = listed->listed();
    listed_structure.element_equations = &listed->element_equations();
    ceres_structure.trajectory = &ceres_traj;
    ceres_structure.problem = &ceres->problem();
    ceres_structure.element_equations = &ceres->element_equations();
    ceres::Solver::Summary listed_summary, ceres_summary;
    std::string listed_fallback, ceres_fallback;
    ASSERT_TRUE(SolveNewtonBlock(NewtonLuOptions(), *model_, listed_structure,
                                 &listed_monitor, &listed_summary,
                                 &listed_fallback));
    ASSERT_TRUE(SolveNewtonBlock(NewtonLuOptions(), *model_, ceres_structure,
                                 &ceres_monitor, &ceres_summary,
                                 &ceres_fallback));
    EXPECT_TRUE(listed_fallback.empty()) << listed_fallback;
    EXPECT_TRUE(ceres_fallback.empty()) << ceres_fallback;
    ASSERT_TRUE(listed_monitor.converged()) << listed_summary.message;
    ASSERT_EQ(listed_monitor.history().size(), ceres_monitor.history().size());
    for (size_t k = 0; k < listed_monitor.history().size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_EQ(listed_monitor.history()[k].residual_max_norm,
                ceres_monitor.history()[k].residual_max_norm);
      EXPECT_EQ(listed_monitor.history()[k].scaled_step_max_norm,
                ceres_monitor.history()[k].scaled_step_max_norm);
    }
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(listed_traj.elements[i], ceres_traj.elements[i]) << i;
    }
    for (int j = 0; j <= n; ++j) {
      EXPECT_EQ(listed_traj.nodes[j].q, ceres_traj.nodes[j].q) << j;
      EXPECT_EQ(listed_traj.nodes[j].pb, ceres_traj.nodes[j].pb) << j;
      EXPECT_EQ(listed_traj.nodes[j].x, ceres_traj.nodes[j].x) << j;
    }
    EXPECT_EQ(listed->DynamicsResidualMaxNorm(),
              ceres->DynamicsResidualMaxNorm());
  }
}

// r = a(q_j) + b(q_k): the sum of two attitude residuals of one row each.
class SumOfTwo : public ceres::CostFunction {
 public:
  SumOfTwo(ceres::CostFunction* a, ceres::CostFunction* b) : a_(a), b_(b) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign({4, 4});
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double ra, rb;
    // Two entries each, so that no inlining sees an access out of bounds.
    double* ja[2] = {jacobians != nullptr ? jacobians[0] : nullptr, nullptr};
    double* jb[2] = {jacobians != nullptr ? jacobians[1] : nullptr, nullptr};
    if (!a_->Evaluate(parameters, &ra, jacobians != nullptr ? ja : nullptr) ||
        !b_->Evaluate(parameters + 1, &rb,
                      jacobians != nullptr ? jb : nullptr)) {
      return false;
    }
    residuals[0] = ra + rb;
    return true;
  }

 private:
  std::unique_ptr<ceres::CostFunction> a_, b_;
};

TEST_F(NewtonBlockTest, AProblemThatDoesNotFitFallsBackToTheSparseLu) {
  // The straight roll with node 5's roll condition replaced by the sum of
  // the conditions of nodes 5 and 8: the same root, a square regular
  // system, but a row that spans two nodes and no element.
  const int n = 31;
  const std::unique_ptr<Maneuver> maneuver =
      FindManeuver("straight_roll")->make(*model_, 6.0);
  const std::vector<double> t = UniformGrid(6.0, n);
  Trajectory traj = test::TrimmedStart(*model_, *maneuver, n);
  // The constraints, with node 5's roll condition replaced.
  auto add_constraints = [&](ConstraintBuilder* builder) {
    for (const std::unique_ptr<Constraint>& c : maneuver->constraints()) {
      if (c->name() != "roll_angle") {
        c->AddTo(builder);
        continue;
      }
      for (int j = 0; j < n; ++j) {
        ceres::CostFunction* own =
            c->CreatePilotingResidual(t[j], model_->scales());
        if (j != 5) {
          builder->AddOnAttitude(j, own);
          continue;
        }
        builder->Add(new SumOfTwo(own, c->CreatePilotingResidual(
                                           t[8], model_->scales())),
                     {builder->attitude(5), builder->attitude(8)});
      }
    }
  };
  // Listed (no ceres::Problem): not solved, nothing moved, the reason said.
  {
    Trajectory listed_traj = traj;
    ResidualList list;
    const ResidualAdder add = [&list](ceres::CostFunction* cost,
                                      const std::vector<double*>& blocks) {
      return list.Add(cost, blocks);
    };
    const std::vector<ElementEquationIds> listed_ids = AddAllElementEquations(
        *model_, &listed_traj, true, nullptr, nullptr, add);
    ConstraintBuilder builder(&listed_traj, model_->scales(), nullptr);
    builder.set_adder(add);
    add_constraints(&builder);
    PeriodicStructure structure;
    structure.trajectory = &listed_traj;
    structure.listed = &list;
    structure.element_equations = &listed_ids;
    ResidualMaxNormMonitor monitor(&list.blocks(), 1e-10, false);
    ceres::Solver::Summary summary;
    std::string fallback;
    EXPECT_FALSE(SolveNewtonBlock(NewtonLuOptions(), *model_, structure,
                                  &monitor, &summary, &fallback));
    EXPECT_NE(fallback.find("more than one node"), std::string::npos)
        << fallback;
    EXPECT_NE(summary.message.find("does not fit"), std::string::npos)
        << summary.message;
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(listed_traj.elements[i], traj.elements[i]) << i;
    }
  }
  // On a ceres::Problem: solved by the sparse LU.
  ceres::Problem problem;
  const std::vector<ElementEquationIds> ids =
      test::AddPeriodicElementEquations(*model_, &traj, &problem);
  ConstraintBuilder builder(&traj, model_->scales(), &problem);
  add_constraints(&builder);
  ASSERT_EQ(builder.equations(), 4 * n);
  PeriodicStructure structure;
  structure.trajectory = &traj;
  structure.problem = &problem;
  structure.element_equations = &ids;
  std::string reason;
  EXPECT_EQ(MakeElementBlockSystem(*model_, structure, 1, &reason), nullptr);
  EXPECT_NE(reason.find("more than one node"), std::string::npos) << reason;

  ResidualMaxNormMonitor monitor(problem, 1e-10, false);
  monitor.EnableStepTest(PeriodicStepScales(traj, *model_), 1e-6);
  ceres::Solver::Summary summary;
  std::string fallback;
  ASSERT_TRUE(SolveNewtonBlock(NewtonLuOptions(), *model_, structure, &monitor,
                               &summary, &fallback));
  EXPECT_FALSE(fallback.empty());
  ASSERT_TRUE(monitor.converged()) << summary.message;
  const InverseSolution ceres = Solve({"straight_roll", 6.0}, n, "ceres");
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    d = std::max(d, (traj.controls(i) - ceres.trajectory.controls(i))
                        .cwiseAbs()
                        .maxCoeff());
  }
  EXPECT_LE(d, 1e-10);
}

}  // namespace
}  // namespace newton_block_test
}  // namespace ifd
