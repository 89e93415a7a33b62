#include "ifd/maneuvers/straight_roll.h"

#include <cmath>

#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"

namespace ifd {

StraightRollMotion::StraightRollMotion(double speed, double period)
    : speed_(speed), period_(period) {
  CHECK_GT(speed, 0.0);
  CHECK_GT(period, 0.0);
}

double StraightRollMotion::RollAngle(double t) const {
  const double a = kPi * t / period_;
  return (2.0 * kPi / 16.0) * (std::cos(3.0 * a) - 9.0 * std::cos(a) + 8.0);
}

double StraightRollMotion::RollRate(double t) const {
  const double a = kPi * t / period_;
  const double a_dot = kPi / period_;
  return (2.0 * kPi / 16.0) * a_dot *
         (-3.0 * std::sin(3.0 * a) + 9.0 * std::sin(a));
}

Eigen::Vector3d StraightRollMotion::Velocity(double) const {
  return Eigen::Vector3d(speed_, 0, 0);
}

Eigen::Vector3d StraightRollMotion::AngularVelocity(double t) const {
  return Eigen::Vector3d(RollRate(t), 0, 0);
}

std::unique_ptr<Maneuver> MakeStraightRoll(double speed, double period) {
  auto motion = std::make_unique<StraightRollMotion>(speed, period);
  const StraightRollMotion* roll = motion.get();
  auto maneuver =
      std::make_unique<Maneuver>("straight_roll", period, std::move(motion));
  ConstraintLaws velocity;
  velocity.vector = [roll](double t) { return roll->Velocity(t); };
  maneuver->AddConstraint(
      FindConstraintKind("element_velocity")->make(velocity));
  ConstraintLaws roll_angle;
  roll_angle.scalar = [roll](double t) { return roll->RollAngle(t); };
  maneuver->AddConstraint(FindConstraintKind("roll_angle")->make(roll_angle));
  return maneuver;
}

}  // namespace ifd
