// Straight roll of 360 deg (paper eq. 11, DESIGN.md section 5): level,
// straight flight at constant velocity V i_1 while the roll angle follows
//   phi(t) = (2 pi / 16) (cos(3 pi t / T) - 9 cos(pi t / T) + 8),
// which rises smoothly from 0 to 2 pi with zero rate at both ends.
// Constraints: per element v_i = V i_1 (3); per node phi(alpha_j) = phi(t_j)
// (1). Trim reference: v = V i_1, omega = phi_dot(t) i_1.
#ifndef IFD_MANEUVERS_STRAIGHT_ROLL_H_
#define IFD_MANEUVERS_STRAIGHT_ROLL_H_

#include "maneuvers/maneuver.h"

namespace ifd {

class StraightRoll final : public Maneuver {
 public:
  static constexpr double kDefaultPeriod = 6.0;  // [s]
  static constexpr int kDefaultElements = 61;

  StraightRoll(double speed, double period);

  std::string name() const override { return "straight_roll"; }
  double period() const override { return period_; }
  Eigen::Vector3d ReferenceVelocity(double t) const override;
  Eigen::Vector3d ReferenceAngularVelocity(double t) const override;
  double RollGuess(double t) const override { return RollAngle(t); }
  ceres::CostFunction* CreateAttitudeConstraint(
      double t, const Scales& scales) const override;
  ceres::CostFunction* CreateElementConstraint(
      double t0, double t1, const Scales& scales) const override;

  double RollAngle(double t) const;  // phi(t) [rad]
  double RollRate(double t) const;   // phi_dot(t) [rad/s]

 private:
  double speed_;   // V [m/s]
  double period_;  // T [s]
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_STRAIGHT_ROLL_H_
