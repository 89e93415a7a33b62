#include "ifd/maneuvers/maneuver.h"

#include <utility>

#include "glog/logging.h"

namespace ifd {

const char* BoundaryFormName(BoundaryForm form) {
  switch (form) {
    case BoundaryForm::kPeriodic:
      return "periodic";
    case BoundaryForm::kSplit:
      return "split";
    case BoundaryForm::kInitialValue:
      return "initial_value";
  }
  return "?";
}

Maneuver::Maneuver(std::string name, double period,
                   std::unique_ptr<ReferenceMotion> reference)
    : name_(std::move(name)),
      period_(period),
      reference_(std::move(reference)) {
  CHECK(reference_ != nullptr);
}

void Maneuver::AddConstraint(std::unique_ptr<Constraint> constraint) {
  CHECK(constraint != nullptr);
  constraints_.push_back(std::move(constraint));
}

ceres::CostFunction* Maneuver::CreatePilotingResidual(
    double t, const Scales& scales) const {
  for (const std::unique_ptr<Constraint>& c : constraints_) {
    if (ceres::CostFunction* cost = c->CreatePilotingResidual(t, scales)) {
      return cost;
    }
  }
  return nullptr;
}

}  // namespace ifd
