// What a constraint type reads to be posed (docs/maneuvers.md, "Constraint
// types"): the maneuver's motion laws and the constraint's own parameters.
// The binding of each row of the table of constraint types
// (maneuvers/constraints/constraint_kinds.h) reads them through this
// interface; the maneuver file's reader implements it
// (maneuvers/files/constraint_reader.h), so that the table knows nothing of
// YAML or of files. Parameters are named by their keys ("speed_m_s"), in
// the units their names state; problems are reported against a key, as
//   <file>:<line>: constraints[k].<key>: <message>
// by the file's reader.
#ifndef IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_SOURCE_H_
#define IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_SOURCE_H_

#include <functional>
#include <string>

#include "Eigen/Core"
#include "ifd/model/aircraft_model.h"

namespace ifd {

using ScalarLawFunction = std::function<double(double t)>;
using VectorLawFunction = std::function<Eigen::Vector3d(double t)>;

// The motion laws of a maneuver as functions of t [s] in [0, T], in SI.
struct MotionLaws {
  VectorLawFunction position;  // x(t) [m], inertial, i_3 down
  VectorLawFunction velocity;  // x_dot(t) [m/s]
  // phi(t), psi(t) [rad]; empty where the maneuver has no such law (its
  // key in a maneuver file: motion.roll_deg, motion.heading_deg).
  ScalarLawFunction roll, heading;
};

class ConstraintSource {
 public:
  virtual ~ConstraintSource() = default;

  // The constraint's type ("airspeed"), for messages.
  virtual const std::string& type() const = 0;
  // The maneuver's motion laws.
  virtual const MotionLaws& motion() const = 0;
  // The aircraft the maneuver is posed for (its controls, for
  // fixed_control).
  virtual const AircraftModel& aircraft() const = 0;

  // Whether the constraint states the parameter `key` (one of its type's).
  virtual bool Has(const std::string& key) const = 0;
  // The parameter `key` as a finite number, a non-empty string, or a
  // number-or-law (a plain number is a constant; the law in the unit of
  // the key, not converted). False, with the problem reported, where it is
  // missing or not such a value.
  virtual bool Number(const std::string& key, double* value) = 0;
  virtual bool String(const std::string& key, std::string* value) = 0;
  virtual bool NumberOrLaw(const std::string& key, ScalarLawFunction* law) = 0;

  // Reports a problem of the parameter `key` ("type": of the constraint's
  // type, e.g. a motion law it needs and the maneuver lacks).
  virtual void Fail(const std::string& key, const std::string& message) = 0;
  // Where `key` is stated, for a message given later (CheckGrid's):
  // "turn.yaml:9: constraints[4].node".
  virtual std::string Where(const std::string& key) const = 0;

  // Asks that `law` [SI] be checked, once the whole motion is known, to
  // lie in [lower, upper] and to return to its value at 0 after T; its
  // problems reported against `key`, in the soft-form display unit of the
  // type.
  virtual void CheckLaw(const std::string& key, ScalarLawFunction law,
                        double lower, double upper) = 0;
  // The trims fly the motion's position (ReferenceMotion::Position): the
  // constraint prescribes the whole path.
  virtual void PrescribePath() = 0;
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_SOURCE_H_
