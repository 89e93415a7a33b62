// The prescribed motion of a maneuver as functions of time (after GTSAM's
// Scenario): inertial position (where the path is prescribed), velocity and
// angular velocity. It seeds the trims of the tentative solution
// (docs/method.md section 6) and the path of the reports; it adds no
// equation to any problem (the constraints of maneuvers/constraint.h do).
#ifndef IFD_MANEUVERS_REFERENCE_MOTION_H_
#define IFD_MANEUVERS_REFERENCE_MOTION_H_

#include <optional>

#include "Eigen/Core"

namespace ifd {

class ReferenceMotion {
 public:
  virtual ~ReferenceMotion() = default;

  // Inertial velocity [m/s] and angular velocity [rad/s] at time t.
  virtual Eigen::Vector3d Velocity(double t) const = 0;
  virtual Eigen::Vector3d AngularVelocity(double t) const = 0;
  // Inertial position [m] at time t where the path is prescribed.
  virtual std::optional<Eigen::Vector3d> Position(double /*t*/) const {
    return std::nullopt;
  }
  // A roll angle near the expected one at time t, to start a trim [rad].
  virtual double RollGuess(double t) const = 0;
  // A heading near the expected one at time t [rad], where the motion knows
  // it (a heading law); none: the trims start along the velocity.
  virtual std::optional<double> HeadingGuess(double /*t*/) const {
    return std::nullopt;
  }
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_REFERENCE_MOTION_H_
