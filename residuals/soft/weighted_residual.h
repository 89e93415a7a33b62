// A residual block multiplied by a constant weight (the soft form of a
// maneuver's constraint, docs/method.md section 10):
//   r_w = w r,   dr_w/dx = w dr/dx,
// for any cost function r (owned). With w = s / ref a constraint whose
// residual r is divided by its own scale s becomes (y - y_ref) / ref:
// "1 ref of this output costs as much as 1 ref of every other".
//
// Parameter blocks: those of the wrapped cost function.
// Residuals: those of the wrapped cost function.
#ifndef IFD_RESIDUALS_SOFT_WEIGHTED_RESIDUAL_H_
#define IFD_RESIDUALS_SOFT_WEIGHTED_RESIDUAL_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "ceres/cost_function.h"
#include "glog/logging.h"

namespace ifd {

class WeightedResidual final : public ceres::CostFunction {
 public:
  WeightedResidual(ceres::CostFunction* cost, double weight)
      : cost_(cost), weight_(weight) {
    CHECK(cost != nullptr);
    set_num_residuals(cost->num_residuals());
    *mutable_parameter_block_sizes() = cost->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!cost_->Evaluate(parameters, residuals, jacobians)) return false;
    const int m = num_residuals();
    for (int k = 0; k < m; ++k) residuals[k] *= weight_;
    if (jacobians != nullptr) {
      const std::vector<int32_t>& sizes = parameter_block_sizes();
      for (size_t b = 0; b < sizes.size(); ++b) {
        if (jacobians[b] == nullptr) continue;
        for (int k = 0; k < m * sizes[b]; ++k) jacobians[b][k] *= weight_;
      }
    }
    return true;
  }

  double weight() const { return weight_; }
  const ceres::CostFunction& inner() const { return *cost_; }

 private:
  std::unique_ptr<ceres::CostFunction> cost_;
  double weight_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_SOFT_WEIGHTED_RESIDUAL_H_
