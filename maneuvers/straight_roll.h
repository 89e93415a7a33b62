// Straight roll of 360 deg (paper eq. 11, docs/method.md section 5): level,
// straight flight at constant velocity V i_1 while the roll angle follows
//   phi(t) = (2 pi / 16) (cos(3 pi t / T) - 9 cos(pi t / T) + 8),
// which rises smoothly from 0 to 2 pi with zero rate at both ends.
// Constraints: element_velocity v_i = V i_1 (3 per element); roll_angle
// phi(alpha_j) = phi(t_j) (1 per node). Reference motion: v = V i_1,
// omega = phi_dot(t) i_1.
#ifndef IFD_MANEUVERS_STRAIGHT_ROLL_H_
#define IFD_MANEUVERS_STRAIGHT_ROLL_H_

#include <memory>

#include "Eigen/Core"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/maneuvers/reference_motion.h"

namespace ifd {

class StraightRollMotion final : public ReferenceMotion {
 public:
  static constexpr double kDefaultPeriod = 6.0;  // [s]
  static constexpr int kDefaultElements = 61;

  StraightRollMotion(double speed, double period);

  Eigen::Vector3d Velocity(double t) const override;
  Eigen::Vector3d AngularVelocity(double t) const override;
  double RollGuess(double t) const override { return RollAngle(t); }

  double RollAngle(double t) const;  // phi(t) [rad]
  double RollRate(double t) const;   // phi_dot(t) [rad/s]
  double speed() const { return speed_; }

 private:
  double speed_;   // V [m/s]
  double period_;  // T [s]
};

// The maneuver "straight_roll" at speed V [m/s] and period T [s].
std::unique_ptr<Maneuver> MakeStraightRoll(double speed, double period);

}  // namespace ifd

#endif  // IFD_MANEUVERS_STRAIGHT_ROLL_H_
