#include "ifd/maneuvers/constraints/constraint.h"

#include "glog/logging.h"
#include "ifd/residuals/soft/weighted_residual.h"

namespace ifd {

ConstraintBuilder::ConstraintBuilder(Trajectory* trajectory,
                                     const Scales& scales,
                                     ceres::Problem* problem, double law_period,
                                     bool periodic)
    : trajectory_(trajectory),
      t_(trajectory->t),
      scales_(scales),
      problem_(problem),
      periodic_(periodic) {
  CHECK(!t_.empty());
  if (law_period > 0 && t_.back() > t_.front()) {
    ScaleGridToPeriod(law_period, &t_);
  }
}

double* ConstraintBuilder::element(int i) {
  CHECK(i >= 0 && i < num_elements()) << i;
  return trajectory_->elements[i].data();
}

double* ConstraintBuilder::attitude(int j) {
  CHECK(j >= 0 && j <= num_elements()) << j;
  return trajectory_->nodes[j % num_state_nodes()].q.data();
}

double* ConstraintBuilder::position(int j) {
  CHECK(j >= 0 && j <= num_elements()) << j;
  return trajectory_->nodes[j].x.data();
}

double* ConstraintBuilder::momenta(int j) {
  CHECK(j >= 0 && j <= num_elements()) << j;
  return trajectory_->nodes[j % num_state_nodes()].pb.data();
}

void ConstraintBuilder::Add(ceres::CostFunction* cost,
                            const std::vector<double*>& blocks) {
  CHECK(cost != nullptr);
  equations_ += cost->num_residuals();
  if (weight_ != 1.0) cost = new WeightedResidual(cost, weight_);
  blocks_.push_back(adder_ ? adder_(cost, blocks)
                           : problem_->AddResidualBlock(cost, nullptr, blocks));
}

void ConstraintBuilder::AddOnElement(int i, ceres::CostFunction* cost) {
  Add(cost, {element(i)});
}

void ConstraintBuilder::AddOnAttitude(int j, ceres::CostFunction* cost) {
  Add(cost, {attitude(j)});
}

void ConstraintBuilder::AddOnPosition(int j, ceres::CostFunction* cost) {
  Add(cost, {position(j)});
}

}  // namespace ifd
