#include "maneuvers/helicoidal_roll.h"

#include <cmath>

#include "glog/logging.h"
#include "residuals/wing_axis_residual.h"

namespace ifd {

HelicoidalRoll::HelicoidalRoll(double radius, double pitch, double period)
    : radius_(radius), pitch_(pitch), period_(period) {
  CHECK_GE(radius, 0.0);
  CHECK_GT(pitch, 0.0);
  CHECK_GT(period, 0.0);
}

double HelicoidalRoll::Phase(double t) const { return 2.0 * kPi * t / period_; }

Eigen::Vector3d HelicoidalRoll::WingNormal(double t) const {
  // R(chi i_1) i_3: rotation of i_3 about i_1 by chi.
  const double chi = Phase(t);
  return Eigen::Vector3d(0.0, -std::sin(chi), std::cos(chi));
}

std::optional<Eigen::Vector3d> HelicoidalRoll::PrescribedPosition(
    double t) const {
  const double chi = Phase(t);
  return Eigen::Vector3d(pitch_ / period_ * t, radius_ * std::cos(chi),
                         radius_ * std::sin(chi));
}

Eigen::Vector3d HelicoidalRoll::ReferenceVelocity(double t) const {
  const double chi = Phase(t);
  const double chi_dot = 2.0 * kPi / period_;
  return Eigen::Vector3d(pitch_ / period_, -radius_ * chi_dot * std::sin(chi),
                         radius_ * chi_dot * std::cos(chi));
}

Eigen::Vector3d HelicoidalRoll::ReferenceAngularVelocity(double) const {
  return Eigen::Vector3d(2.0 * kPi / period_, 0, 0);
}

ceres::CostFunction* HelicoidalRoll::CreateAttitudeConstraint(
    double t, const Scales&) const {
  return WingAxisResidual::Create(WingNormal(t));
}

}  // namespace ifd
