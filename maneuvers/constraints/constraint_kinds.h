// The library of constraint types (docs/method.md section 5,
// docs/maneuvers.md "Constraint types"): one explicit table,
// ConstraintKinds() (no self-registration), one row per type. A row is the
// whole of a type:
//   - its name and summary (the equation and its count);
//   - its parameters, the keys a maneuver file may give it besides `type`
//     and `reference`;
//   - its binding: how it takes its laws from the maneuver's motion laws
//     and its parameters (through a ConstraintSource,
//     maneuvers/constraints/constraint_source.h, which the maneuver file's
//     reader implements); none for a type that maneuver files do not pose
//     (pitch_angle, of flight records);
//   - its make: the laws -> the Constraint, one residual header of
//     residuals/constraints/ applied in one of the shapes of
//     maneuvers/constraints/constraint_shapes.h;
//   - its soft-form unit (docs/method.md section 10).
// Adding a type: its residual header and one row of the table
// (maneuvers/constraints/constraint_kinds.cc); maneuvers, maneuver files,
// the soft form and the report take it from there.
#ifndef IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_KINDS_H_
#define IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_KINDS_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/core/rigid_body.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/constraints/constraint_shapes.h"
#include "ifd/maneuvers/constraints/constraint_source.h"

namespace ifd {

// The time laws a constraint type is made from (those it needs).
struct ConstraintLaws {
  std::function<double(double)> scalar;           // e.g. phi(t) [rad]
  std::function<Eigen::Vector3d(double)> vector;  // e.g. x(t), v(t), e_0(t)
  // fixed_control: the control (0..kNumControls-1); phase: the node
  // (0..n-1, default 0).
  int index = -1;
  std::string origin;  // where it was stated, for messages (may be empty)
};

// What a type's output is in the soft form and its report: the output's
// display unit, the default reference and the unit of its (scaled)
// residual in the output's SI unit (which depends on the element length
// for the position constraints, divided by V dt).
struct SoftFormUnit {
  const char* display_unit;  // "m", "m/s", "deg", "" (the control's)
  double display_scale;      // SI per display unit
  double default_reference;  // [SI]
  // nullptr: the type has no soft form.
  double (*residual_unit)(const Scales& scales, double dt);
};

// Binds a type to a maneuver: sets the laws its make needs from the
// source's motion laws and parameters; false where it cannot (each problem
// reported through the source).
using ConstraintBinding =
    std::function<bool(ConstraintSource* source, ConstraintLaws* laws)>;
using ConstraintMaker =
    std::function<std::unique_ptr<Constraint>(const ConstraintLaws& laws)>;

struct ConstraintKind {
  std::string name;
  std::string summary;  // the equation and its count
  std::vector<std::string> parameters;
  ConstraintBinding bind;  // empty: not a type of maneuver files
  ConstraintMaker make;
  SoftFormUnit soft;
};

// The table, in order; which laws of ConstraintLaws each type's make takes
// is in its row (its summary, and the binding that sets them).
const std::vector<ConstraintKind>& ConstraintKinds();
const ConstraintKind* FindConstraintKind(const std::string& name);

// The soft-form unit of the type `name`; nullptr for a type that is not in
// the table or has no soft form.
const SoftFormUnit* FindSoftFormUnit(const std::string& name);
// The types with a soft form, comma-separated (for messages).
std::string SoftFormTypes();

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_CONSTRAINT_KINDS_H_
