// How a maneuver's specification enters the periodic problem beyond the
// nominal case (docs/method.md section 10): which control limits apply as
// bounds, and whether the constraints are equations (the nominal form) or
// weighted least-squares residuals (the soft form), with a reference value
// per constraint and an optional regularization of the controls.
#ifndef IFD_MANEUVERS_CONSTRAINTS_SPECIFICATION_H_
#define IFD_MANEUVERS_CONSTRAINTS_SPECIFICATION_H_

#include <array>
#include <string>
#include <vector>

#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

enum class SpecificationForm {
  // The constraints as equations, kNumControls per element and node (the
  // paper's case). With limits that make it infeasible, the solve falls
  // back to the soft form.
  kNominal,
  // Every constraint a weighted residual (y - y_ref) / ref, minimized
  // subject to the element equations (constrained Gauss-Newton).
  kSoft,
};

struct Specification {
  // The aircraft's control limits applied as bounds, per control.
  std::array<bool, kNumControls> limits{};
  SpecificationForm form = SpecificationForm::kNominal;
  // Per constraint of the maneuver, in its order: the reference value of
  // its output [SI: m, m/s, rad, or the control's unit]; 0 (or missing):
  // the default of its type (src/periodic/least_squares.h).
  std::vector<double> references;
  // The soft form's regularization: per control the reference [SI] of its
  // deviation from the trimmed tentative controls; 0: none.
  std::array<double, kNumControls> regularization{};
  // The rate regularization: per control the reference rate [SI/s] of its
  // change from each element to the next (ControlRateResidual); 0: none.
  std::array<double, kNumControls> rate_regularization{};

  bool any_limits() const {
    for (bool on : limits) {
      if (on) return true;
    }
    return false;
  }
};

// What one constraint type prescribes, for its soft form and its report:
// the output's unit, the default reference and the unit of its (scaled)
// residual in the output's SI unit (which depends on the element length
// for the position constraints, divided by V dt).
struct SoftOutputKind {
  const char*
      type;  // the constraint type (maneuvers/constraints/constraint_kinds.h)
  const char* display_unit;  // "m", "m/s", "deg", ""
  double display_scale;      // SI per display unit
  double default_reference;  // [SI]
  double (*residual_unit)(const Scales& scales, double dt);  // [SI]
};
// The table (path, altitude, element_velocity, roll_angle, heading,
// wing_axis, symmetric_flight, fixed_control, airspeed, flight_path_angle,
// sideslip, phase, pitch_angle); nullptr for a type without a soft form.
const SoftOutputKind* FindSoftOutputKind(const std::string& type);
// The types of the table, comma-separated (for messages).
std::string SoftOutputTypes();

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_SPECIFICATION_H_
