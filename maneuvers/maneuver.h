// The maneuver interface. A maneuver states, as functions of time, the
// steady flight its trim follows (reference velocity and angular velocity,
// piloting condition) and the constraints it adds to the periodic inverse
// problem (DESIGN.md section 5): per element and per node, exactly
// kNumControls = 4 equations in all, one per control.
//
// Adding a maneuver: one .h/.cc pair here, one row in registry.cc, one test.
#ifndef IFD_MANEUVERS_MANEUVER_H_
#define IFD_MANEUVERS_MANEUVER_H_

#include <optional>
#include <string>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "src/rigid_body.h"
#include "src/trim.h"

namespace ifd {

class Maneuver {
 public:
  virtual ~Maneuver() = default;

  virtual std::string name() const = 0;
  virtual double period() const = 0;  // T [s]

  // Reference steady flight at time t (the trim of the tentative solution):
  // inertial velocity [m/s] and angular velocity [rad/s].
  virtual Eigen::Vector3d ReferenceVelocity(double t) const = 0;
  virtual Eigen::Vector3d ReferenceAngularVelocity(double t) const = 0;
  // A roll angle near the expected one at time t, to start a trim [rad].
  virtual double RollGuess(double t) const = 0;

  // Piloting condition on the orientation of the node at time t (one
  // residual on q). The trim and the periodic problem use the same functor.
  virtual ceres::CostFunction* CreateAttitudeConstraint(
      double t, const Scales& scales) const = 0;

  // Constraint on the element block of [t0, t1], or nullptr.
  virtual ceres::CostFunction* CreateElementConstraint(
      double /*t0*/, double /*t1*/, const Scales& /*scales*/) const {
    return nullptr;
  }

  // Prescribed position x(t) [m] if the maneuver prescribes the path; then
  // nodes 2..n+1 get a position constraint and node 1 is held at x(t_1).
  virtual std::optional<Eigen::Vector3d> PrescribedPosition(
      double /*t*/) const {
    return std::nullopt;
  }

  // The steady condition the trim at time t solves.
  SteadyCondition SteadyConditionAt(double t) const;
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_MANEUVER_H_
