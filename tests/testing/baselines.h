// Helpers of the baseline-method tests (differentiation_method_test.cc,
// integration_method_test.cc): the A-4D with or without the controls'
// direct forces, and steady maneuvers held as "maneuvers" (a reference
// motion and a piloting condition, no other constraint) whose exact inverse
// solution is the trim at every instant.
#ifndef IFD_TESTS_TESTING_BASELINES_H_
#define IFD_TESTS_TESTING_BASELINES_H_

#include <cmath>
#include <memory>

#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/force_laws.h"
#include "ifd/residuals/constraints/symmetric_flight_residual.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace test {

// The A-4D; without_direct_forces sets C_L_de = C_Y_da = C_Y_dr = 0 (the
// surfaces then give moments only: no zero dynamics).
inline std::unique_ptr<AircraftModel> A4DModel(bool without_direct_forces) {
  AircraftData data = A4DAircraftData();
  if (without_direct_forces) {
    data.coefficients.CLde = 0;
    data.coefficients.CYda = 0;
    data.coefficients.CYdr = 0;
  }
  return MakeLinearAircraftModel(data);
}

// Level coordinated turn at speed V and turn rate Omega about i_3:
// v(t) = V (cos Omega t, sin Omega t, 0), omega = Omega i_3, zero sideslip.
class SteadyTurnMotion final : public ReferenceMotion {
 public:
  SteadyTurnMotion(double speed, double turn_rate)
      : speed_(speed), turn_rate_(turn_rate) {}
  Eigen::Vector3d Velocity(double t) const override {
    return speed_ * Eigen::Vector3d(std::cos(turn_rate_ * t),
                                    std::sin(turn_rate_ * t), 0);
  }
  Eigen::Vector3d AngularVelocity(double) const override {
    return Eigen::Vector3d(0, 0, turn_rate_);
  }
  double RollGuess(double) const override {
    return std::atan(turn_rate_ * speed_ / kStandardGravity);
  }

 private:
  double speed_, turn_rate_;
};

// The steady turn (turn_rate 0: level flight) held for `period` seconds,
// with zero sideslip as its piloting condition.
inline std::unique_ptr<Maneuver> SteadyTurnManeuver(double speed,
                                                    double turn_rate,
                                                    double period) {
  auto motion = std::make_unique<SteadyTurnMotion>(speed, turn_rate);
  const SteadyTurnMotion* turn = motion.get();
  auto maneuver =
      std::make_unique<Maneuver>("steady_turn", period, std::move(motion));
  maneuver->AddConstraint(std::make_unique<NodeAttitudeConstraint>(
      "symmetric_flight",
      [turn](double t, const Scales& s) {
        return SymmetricFlightResidual::Create(turn->Velocity(t), s);
      },
      /*piloting=*/true));
  return maneuver;
}

// A maneuver with a reference motion and no piloting condition.
inline std::unique_ptr<Maneuver> ManeuverWithoutPiloting(double speed) {
  return std::make_unique<Maneuver>(
      "no_piloting", 6.0, std::make_unique<SteadyTurnMotion>(speed, 0.0));
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TESTING_BASELINES_H_
