#include "maneuvers/straight_roll.h"

#include <cmath>

#include "glog/logging.h"
#include "residuals/element_velocity_residual.h"
#include "residuals/roll_angle_residual.h"

namespace ifd {

StraightRoll::StraightRoll(double speed, double period)
    : speed_(speed), period_(period) {
  CHECK_GT(speed, 0.0);
  CHECK_GT(period, 0.0);
}

double StraightRoll::RollAngle(double t) const {
  const double a = kPi * t / period_;
  return (2.0 * kPi / 16.0) * (std::cos(3.0 * a) - 9.0 * std::cos(a) + 8.0);
}

double StraightRoll::RollRate(double t) const {
  const double a = kPi * t / period_;
  const double a_dot = kPi / period_;
  return (2.0 * kPi / 16.0) * a_dot *
         (-3.0 * std::sin(3.0 * a) + 9.0 * std::sin(a));
}

Eigen::Vector3d StraightRoll::ReferenceVelocity(double) const {
  return Eigen::Vector3d(speed_, 0, 0);
}

Eigen::Vector3d StraightRoll::ReferenceAngularVelocity(double t) const {
  return Eigen::Vector3d(RollRate(t), 0, 0);
}

ceres::CostFunction* StraightRoll::CreateAttitudeConstraint(
    double t, const Scales& scales) const {
  return RollAngleResidual::Create(RollAngle(t), scales);
}

ceres::CostFunction* StraightRoll::CreateElementConstraint(
    double, double, const Scales& scales) const {
  return ElementVelocityResidual::Create(Eigen::Vector3d(speed_, 0, 0), scales);
}

}  // namespace ifd
