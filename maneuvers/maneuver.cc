#include "ifd/maneuvers/maneuver.h"

#include <cmath>
#include <utility>

#include "glog/logging.h"
#include "ifd/core/notation.h"

namespace ifd {

std::string HeadingChangeSingularity(double dpsi) {
  if (std::abs(std::abs(std::remainder(dpsi, 2 * kPi)) - kPi) >= 1e-9) {
    return "";
  }
  return "a periodic maneuver turned by 180 deg is singular (the alternating "
         "mode of the boundary momenta closes in the horizontal, R_3(180 deg) "
         "c = -c; docs/method.md section 11.6): pose the reversal between two "
         "trims (boundary: split)";
}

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
