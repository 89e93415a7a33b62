// The rate of a control between consecutive elements (the soft form's rate
// regularization, docs/method.md section 10): with elements a = i and
// b = i + 1 (mod n on a periodic grid) of mid-times dt apart,
//   r = (delta_b[k] - delta_a[k]) / (dt rate_ref),
// the control's finite-difference rate in units of its reference rate
// rate_ref [SI/s]. Minimizing sum r^2 (Tikhonov on the first difference)
// keeps a solution from following the noise of a recorded trajectory.
//
// Parameter blocks:
//   element a (13) [v_a, omega_a, h_a, delta_a]; only delta_a[k] enters
//   element b (13) likewise
// Residuals (1).
#ifndef IFD_RESIDUALS_SOFT_CONTROL_RATE_RESIDUAL_H_
#define IFD_RESIDUALS_SOFT_CONTROL_RATE_RESIDUAL_H_

#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/notation.h"

namespace ifd {

class ControlRateResidual {
 public:
  ControlRateResidual(int control, double dt, double rate_ref)
      : index_(ElementLayout::kDelta + control),
        inv_scale_(1.0 / (dt * rate_ref)) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    residual[0] = (b[index_] - a[index_]) * T(inv_scale_);
    return true;
  }

  // control: 0..kNumControls-1; dt > 0 [s]; rate_ref > 0 [SI/s].
  static ceres::CostFunction* Create(int control, double dt, double rate_ref) {
    CHECK(control >= 0 && control < kNumControls) << control;
    CHECK_GT(dt, 0.0);
    CHECK_GT(rate_ref, 0.0);
    return new ceres::AutoDiffCostFunction<
        ControlRateResidual, 1, ElementLayout::kSize, ElementLayout::kSize>(
        new ControlRateResidual(control, dt, rate_ref));
  }

 private:
  const int index_;
  const double inv_scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_SOFT_CONTROL_RATE_RESIDUAL_H_
