// A control held at a constant value on every element (maneuver constraint,
// docs/maneuvers.md): delta_i[k] - delta_ref = 0, in the control's SI unit
// (rad for the surfaces, a fraction of T_max for the throttle), undivided
// (both are of order 1).
//
// Parameter blocks:
//   element (13) [v_i, omega_i, h_i, delta_i]; only delta_i[k] enters
// Residuals (1).
#ifndef IFD_RESIDUALS_CONSTRAINTS_FIXED_CONTROL_RESIDUAL_H_
#define IFD_RESIDUALS_CONSTRAINTS_FIXED_CONTROL_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"

namespace ifd {

class FixedControlResidual {
 public:
  FixedControlResidual(int control, double value)
      : index_(ElementLayout::kDelta + control), value_(value) {}

  template <typename T>
  bool operator()(const T* element, T* residual) const {
    residual[0] = element[index_] - T(value_);
    return true;
  }

  // control: 0..kNumControls-1, the order of delta (src/core/notation.h).
  static ceres::CostFunction* Create(int control, double value) {
    CHECK(control >= 0 && control < kNumControls) << control;
    return new ceres::AutoDiffCostFunction<FixedControlResidual, 1,
                                           ElementLayout::kSize>(
        new FixedControlResidual(control, value));
  }

 private:
  const int index_;
  const double value_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_CONSTRAINTS_FIXED_CONTROL_RESIDUAL_H_
