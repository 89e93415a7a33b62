#include "maneuvers/maneuver.h"

#include <cstdio>

namespace ifd {

SteadyCondition Maneuver::SteadyConditionAt(double t) const {
  SteadyCondition c;
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "%s at t = %.6g s", name().c_str(), t);
  c.description = buffer;
  c.v_i = ReferenceVelocity(t);
  c.omega_i = ReferenceAngularVelocity(t);
  c.make_piloting = [this, t](const Scales& s) {
    return CreateAttitudeConstraint(t, s);
  };
  c.roll_guess = RollGuess(t);
  return c;
}

}  // namespace ifd
