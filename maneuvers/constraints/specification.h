// How a maneuver's specification enters the periodic problem beyond the
// nominal case (docs/method.md section 10): which control limits apply as
// bounds, and whether the constraints are equations (the nominal form) or
// weighted least-squares residuals (the soft form), with a reference value
// per constraint and an optional regularization of the controls.
#ifndef IFD_MANEUVERS_CONSTRAINTS_SPECIFICATION_H_
#define IFD_MANEUVERS_CONSTRAINTS_SPECIFICATION_H_

#include <array>
#include <vector>

#include "ifd/core/notation.h"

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
  // the default of its type (its soft-form unit,
  // maneuvers/constraints/constraint_kinds.h).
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

}  // namespace ifd

#endif  // IFD_MANEUVERS_CONSTRAINTS_SPECIFICATION_H_
