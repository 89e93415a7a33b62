// The prescribed motion of a maneuver as functions of time (after GTSAM's
// Scenario): inertial position (where the path is prescribed), velocity and
// angular velocity. It seeds the trims of the tentative solution
// (docs/method.md section 6) and the path of the reports; it adds no
// equation to any problem (the constraints of
// maneuvers/constraints/constraint.h do).
#ifndef IFD_MANEUVERS_REFERENCE_MOTION_H_
#define IFD_MANEUVERS_REFERENCE_MOTION_H_

#include <cmath>
#include <optional>

#include "Eigen/Core"
#include "Eigen/Geometry"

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

// The trim reference derived from a path (maneuver files, recorded
// trajectories): the turn rate of the velocity v plus the roll rate
// phi_dot about it,
//   omega = v x a / |v|^2 + phi_dot v / |v|   (zero where v = 0).
inline Eigen::Vector3d PathAngularVelocity(const Eigen::Vector3d& v,
                                           const Eigen::Vector3d& a,
                                           double roll_rate) {
  const double v2 = v.squaredNorm();
  if (!(v2 > 0.0)) return Eigen::Vector3d::Zero();
  return v.cross(a) / v2 + roll_rate * v / std::sqrt(v2);
}

// The bank that tilts the lift onto the specific force the path needs,
// f = g i_3 - a: phi = atan2(-f . h, f . i_3), h the horizontal right of the
// velocity v (g [m/s^2] down).
inline double CoordinatedRollGuess(const Eigen::Vector3d& v,
                                   const Eigen::Vector3d& a, double gravity) {
  const double psi = std::atan2(v[1], v[0]);
  const Eigen::Vector3d h(-std::sin(psi), std::cos(psi), 0.0);
  const Eigen::Vector3d f = gravity * Eigen::Vector3d::UnitZ() - a;
  return std::atan2(-f.dot(h), f[2]);
}

}  // namespace ifd

#endif  // IFD_MANEUVERS_REFERENCE_MOTION_H_
