#include "ifd/maneuvers/helicoidal_roll.h"

#include <cmath>

#include "glog/logging.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"

namespace ifd {

HelicoidalRollMotion::HelicoidalRollMotion(double radius, double pitch,
                                           double period)
    : radius_(radius), pitch_(pitch), period_(period) {
  CHECK_GE(radius, 0.0);
  CHECK_GT(pitch, 0.0);
  CHECK_GT(period, 0.0);
}

double HelicoidalRollMotion::Phase(double t) const {
  return 2.0 * kPi * t / period_;
}

Eigen::Vector3d HelicoidalRollMotion::WingNormal(double t) const {
  // R(chi i_1) i_3: rotation of i_3 about i_1 by chi.
  const double chi = Phase(t);
  return Eigen::Vector3d(0.0, -std::sin(chi), std::cos(chi));
}

std::optional<Eigen::Vector3d> HelicoidalRollMotion::Position(double t) const {
  const double chi = Phase(t);
  return Eigen::Vector3d(pitch_ / period_ * t, radius_ * std::cos(chi),
                         radius_ * std::sin(chi));
}

Eigen::Vector3d HelicoidalRollMotion::Velocity(double t) const {
  const double chi = Phase(t);
  const double chi_dot = 2.0 * kPi / period_;
  return Eigen::Vector3d(pitch_ / period_, -radius_ * chi_dot * std::sin(chi),
                         radius_ * chi_dot * std::cos(chi));
}

Eigen::Vector3d HelicoidalRollMotion::AngularVelocity(double) const {
  return Eigen::Vector3d(2.0 * kPi / period_, 0, 0);
}

std::unique_ptr<Maneuver> MakeHelicoidalRoll(double radius, double pitch,
                                             double period) {
  auto motion = std::make_unique<HelicoidalRollMotion>(radius, pitch, period);
  const HelicoidalRollMotion* helix = motion.get();
  auto maneuver =
      std::make_unique<Maneuver>("helicoidal_roll", period, std::move(motion));
  ConstraintLaws path;
  path.vector = [helix](double t) { return *helix->Position(t); };
  maneuver->AddConstraint(FindConstraintKind("path")->make(path));
  ConstraintLaws wing_axis;
  wing_axis.vector = [helix](double t) { return helix->WingNormal(t); };
  maneuver->AddConstraint(FindConstraintKind("wing_axis")->make(wing_axis));
  return maneuver;
}

}  // namespace ifd
