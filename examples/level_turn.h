// A steady coordinated level turn of 360 deg: this example's maneuver, made
// in a project of its own from ifd's installed interfaces. Constant speed V
// on a horizontal circle, the velocity turning about i_3 at the rate of a
// coordinated turn banked by mu, Omega = g tan(mu) / V:
//   v(t) = V (cos(Omega t), sin(Omega t), 0),   omega = Omega i_3,
// over one turn, T = 2 pi / Omega (a right turn for mu > 0).
// Constraints: ifd's element_velocity, v_i = v(t_mid) (3 per element), and
// this example's flight_path_bank, mu(alpha_j) = mu at every node
// (flight_path_bank_residual.h; 1 per node, also the trims' piloting
// condition): 4 per element and node, one per control.
#ifndef IFD_EXAMPLES_LEVEL_TURN_H_
#define IFD_EXAMPLES_LEVEL_TURN_H_

#include <functional>
#include <memory>

#include "Eigen/Core"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/maneuvers/reference_motion.h"

namespace level_turn {

class LevelTurnMotion final : public ifd::ReferenceMotion {
 public:
  // speed V [m/s] > 0, bank mu [rad] in (0, pi/2).
  LevelTurnMotion(double speed, double bank);

  Eigen::Vector3d Velocity(double t) const override;
  Eigen::Vector3d AngularVelocity(double t) const override;
  double RollGuess(double) const override { return bank_; }

  double speed() const { return speed_; }          // V [m/s]
  double bank() const { return bank_; }            // mu [rad]
  double turn_rate() const { return turn_rate_; }  // Omega [rad/s]
  double period() const;                           // T = 2 pi / Omega [s]

 private:
  double speed_;
  double bank_;
  double turn_rate_;
};

// The constraint type flight_path_bank: on the attitude of every node j,
// bank about v(t_j) = mu.
std::unique_ptr<ifd::Constraint> MakeFlightPathBank(
    std::function<Eigen::Vector3d(double)> velocity, double bank);

// The maneuver "level_turn" at speed V [m/s] and bank mu [rad].
std::unique_ptr<ifd::Maneuver> MakeLevelTurn(double speed, double bank);

}  // namespace level_turn

#endif  // IFD_EXAMPLES_LEVEL_TURN_H_
