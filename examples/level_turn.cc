#include "level_turn.h"

#include <cmath>
#include <utility>

#include "flight_path_bank_residual.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"

namespace level_turn {

LevelTurnMotion::LevelTurnMotion(double speed, double bank)
    : speed_(speed),
      bank_(bank),
      turn_rate_(ifd::kStandardGravity * std::tan(bank) / speed) {
  CHECK_GT(speed, 0.0);
  CHECK_GT(bank, 0.0);
  CHECK_LT(bank, 0.5 * ifd::kPi);
}

double LevelTurnMotion::period() const { return 2.0 * ifd::kPi / turn_rate_; }

Eigen::Vector3d LevelTurnMotion::Velocity(double t) const {
  const double heading = turn_rate_ * t;
  return speed_ * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
}

Eigen::Vector3d LevelTurnMotion::AngularVelocity(double) const {
  return Eigen::Vector3d(0.0, 0.0, turn_rate_);
}

std::unique_ptr<ifd::Constraint> MakeFlightPathBank(
    std::function<Eigen::Vector3d(double)> velocity, double bank) {
  return std::make_unique<ifd::NodeAttitudeConstraint>(
      "flight_path_bank",
      [velocity = std::move(velocity), bank](double t,
                                             const ifd::Scales& scales) {
        return FlightPathBankResidual::Create(velocity(t), bank, scales);
      },
      /*piloting=*/true);
}

std::unique_ptr<ifd::Maneuver> MakeLevelTurn(double speed, double bank) {
  auto motion = std::make_unique<LevelTurnMotion>(speed, bank);
  const LevelTurnMotion* turn = motion.get();
  auto maneuver = std::make_unique<ifd::Maneuver>("level_turn", turn->period(),
                                                  std::move(motion));
  const auto velocity = [turn](double t) { return turn->Velocity(t); };
  // ifd's own constraint type, from its table...
  ifd::ConstraintLaws laws;
  laws.vector = velocity;
  maneuver->AddConstraint(
      ifd::FindConstraintKind("element_velocity")->make(laws));
  // ... and this example's.
  maneuver->AddConstraint(MakeFlightPathBank(velocity, bank));
  return maneuver;
}

}  // namespace level_turn
