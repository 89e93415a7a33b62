#include "ifd/maneuvers/constraints/constraint_shapes.h"

#include <vector>

#include "glog/logging.h"
#include "ifd/residuals/constraints/heading_angle_residual.h"

namespace ifd {

void NodeAttitudeConstraint::AddTo(ConstraintBuilder* builder) const {
  for (int j = 0; j < builder->num_state_nodes(); ++j) {
    builder->AddOnAttitude(j, make_(builder->t()[j], builder->scales()));
  }
}

ceres::CostFunction* NodeAttitudeConstraint::CreatePilotingResidual(
    double t, const Scales& scales) const {
  return piloting_ ? make_(t, scales) : nullptr;
}

void ElementBlockConstraint::AddTo(ConstraintBuilder* builder) const {
  const std::vector<double>& t = builder->t();
  for (int i = 0; i < builder->num_elements(); ++i) {
    builder->AddOnElement(i, make_(t[i], t[i + 1], builder->scales()));
  }
}

void NodePositionConstraint::AddTo(ConstraintBuilder* builder) const {
  const std::vector<double>& t = builder->t();
  for (int j = 1; j <= builder->num_elements(); ++j) {
    builder->AddOnPosition(j, make_(t[j], t[j] - t[j - 1], builder->scales()));
  }
}

void NodeStateConstraint::AddTo(ConstraintBuilder* builder) const {
  for (int j = 0; j < builder->num_state_nodes(); ++j) {
    builder->Add(make_(builder->t()[j], builder->scales()),
                 {builder->attitude(j), builder->momenta(j)});
  }
}

ceres::CostFunction* NodeStateConstraint::CreatePilotingResidual(
    double t, const Scales& scales) const {
  return piloting_ ? piloting_(t, scales) : nullptr;
}

void PhaseConstraint::AddTo(ConstraintBuilder* builder) const {
  CHECK(CheckGrid(builder->num_elements()).empty())
      << CheckGrid(builder->num_elements());
  builder->AddOnAttitude(node_,
                         HeadingAngleResidual::Create(psi_, builder->scales()));
}

std::string PhaseConstraint::CheckGrid(int num_elements) const {
  if (node_ >= 0 && node_ < num_elements) return "";
  return (origin_.empty() ? std::string("phase") : origin_) + ": node " +
         std::to_string(node_ + 1) + " is not a distinct node of a grid of " +
         std::to_string(num_elements) + " elements (nodes 1.." +
         std::to_string(num_elements) + "; node n+1 is node 1)";
}

}  // namespace ifd
