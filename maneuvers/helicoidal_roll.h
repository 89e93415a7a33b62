// Helicoidal roll of 360 deg (paper eq. 11, docs/method.md section 5): the
// centre of mass flies the helix
//   x(t) = ((p/T) t, R cos chi, R sin chi),  chi = 2 pi t / T,
// of radius R and pitch p about the i_1 axis, and the wing stays normal to
// e_0 = R(chi i_1) i_3 (e_2 . e_0 = 0), so the aircraft rolls once per turn.
// Constraints: path x_j = x(t_j) (3 per node, nodes 2..n+1; node 1 is held
// at x(t_1)); wing_axis e_2 . e_0(t_j) = 0 (1 per node).
// Reference motion: x(t), v = x_dot(t), omega = (2 pi / T) i_1.
#ifndef IFD_MANEUVERS_HELICOIDAL_ROLL_H_
#define IFD_MANEUVERS_HELICOIDAL_ROLL_H_

#include <memory>
#include <optional>

#include "Eigen/Core"
#include "ifd/core/notation.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/maneuvers/reference_motion.h"

namespace ifd {

class HelicoidalRollMotion final : public ReferenceMotion {
 public:
  static constexpr double kDefaultPeriod = 12.0;  // [s]
  static constexpr int kDefaultElements = 101;
  static constexpr double kDefaultRadius = 50.0 * kFoot;   // R [m]
  static constexpr double kDefaultPitch = 7608.0 * kFoot;  // p [m]

  HelicoidalRollMotion(double radius, double pitch, double period);

  Eigen::Vector3d Velocity(double t) const override;
  Eigen::Vector3d AngularVelocity(double t) const override;
  std::optional<Eigen::Vector3d> Position(double t) const override;
  double RollGuess(double t) const override { return Phase(t); }

  double Phase(double t) const;                // chi(t) [rad]
  Eigen::Vector3d WingNormal(double t) const;  // e_0(t)

 private:
  double radius_;  // R [m]
  double pitch_;   // p [m]
  double period_;  // T [s]
};

// The maneuver "helicoidal_roll" of radius R [m], pitch p [m], period T [s].
std::unique_ptr<Maneuver> MakeHelicoidalRoll(double radius, double pitch,
                                             double period);

}  // namespace ifd

#endif  // IFD_MANEUVERS_HELICOIDAL_ROLL_H_
