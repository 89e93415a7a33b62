// Test helper: the constraints of a maneuver added, through the real
// ConstraintBuilder, to a problem of their own on a uniform grid of n
// elements over the period, so that a test can count them and evaluate the
// residual blocks on any element or node block.
#ifndef IFD_TESTS_TESTING_CONSTRAINTS_H_
#define IFD_TESTS_TESTING_CONSTRAINTS_H_

#include <memory>
#include <vector>

#include "ceres/problem.h"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/maneuver.h"

namespace ifd {
namespace test {

class ConstraintHarness {
 public:
  ConstraintHarness(const Maneuver& maneuver, int n, const Scales& scales) {
    trajectory_.t = UniformGrid(maneuver.period(), n);
    trajectory_.nodes.resize(n + 1);
    trajectory_.elements.assign(n, ElementVector::Zero());
    ConstraintBuilder builder(&trajectory_, scales, &problem_);
    for (const std::unique_ptr<Constraint>& c : maneuver.constraints()) {
      c->AddTo(&builder);
    }
    equations_ = builder.equations();
  }

  Trajectory& trajectory() { return trajectory_; }
  ceres::Problem& problem() { return problem_; }
  int equations() const { return equations_; }

  // The cost functions of the residual blocks on `block` (with no other
  // block), in the order they were added.
  std::vector<const ceres::CostFunction*> CostsOn(double* block) const {
    std::vector<ceres::ResidualBlockId> ids;
    if (!problem_.HasParameterBlock(block)) return {};
    problem_.GetResidualBlocksForParameterBlock(block, &ids);
    std::vector<const ceres::CostFunction*> costs;
    for (ceres::ResidualBlockId id : ids) {
      costs.push_back(problem_.GetCostFunctionForResidualBlock(id));
    }
    return costs;
  }

 private:
  Trajectory trajectory_;
  ceres::Problem problem_;
  int equations_ = 0;
};

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TESTING_CONSTRAINTS_H_
