// A boundary condition of a two-point problem (docs/method.md section 11):
// chosen combinations of a node's state deviations from an end trim's,
//   r = P [ d(alpha, alpha_ref) / s_angle ;
//           (lb - lb_ref) / s_l ;
//           (hb - hb_ref) / s_h ],
// with d the orientation defect of alpha alpha_ref^T (the rotation vector in
// the inertial frame, as the attitudes' manifold moves them, src/core/
// rotation.h) and P a constant (rows x 9) matrix: the identity rows of a
// whole state, or projections onto the attitude directions and rates the
// constraints leave free (src/periodic/boundary_conditions.h).
//
// Parameter blocks:
//   q (4)  alpha of the node, [w, x, y, z], body -> inertial
//   pb (6) [lb, hb] of the node (inertial frame)
// Residuals (rows of P), dimensionless.
#ifndef IFD_RESIDUALS_DYNAMICS_BOUNDARY_STATE_RESIDUAL_H_
#define IFD_RESIDUALS_DYNAMICS_BOUNDARY_STATE_RESIDUAL_H_

#include "Eigen/Core"
#include "ceres/autodiff_cost_function.h"
#include "glog/logging.h"
#include "ifd/core/rigid_body.h"
#include "ifd/core/rotation.h"

namespace ifd {

class BoundaryStateResidual {
 public:
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>;

  BoundaryStateResidual(const Eigen::Vector4d& q_ref,
                        const Eigen::Matrix<double, 6, 1>& pb_ref,
                        const Rows& rows, const Scales& scales)
      : q_ref_(q_ref.normalized()), pb_ref_(pb_ref), rows_(rows) {
    scale_ << 1.0 / scales.angle, 1.0 / scales.linear_momentum,
        1.0 / scales.angular_momentum;
  }

  template <typename T>
  bool operator()(const T* q, const T* pb, T* residual) const {
    const T q_ref[4] = {T(q_ref_[0]), T(q_ref_[1]), T(q_ref_[2]), T(q_ref_[3])};
    const Vector3<T> d = OrientationDefect(q, q_ref);
    Eigen::Matrix<T, 9, 1> e;
    for (int k = 0; k < 3; ++k) {
      e[k] = d[k] * T(scale_[0]);
      e[3 + k] = (pb[k] - T(pb_ref_[k])) * T(scale_[1]);
      e[6 + k] = (pb[3 + k] - T(pb_ref_[3 + k])) * T(scale_[2]);
    }
    for (int r = 0; r < rows_.rows(); ++r) {
      T sum(0.0);
      for (int c = 0; c < 9; ++c) sum += T(rows_(r, c)) * e[c];
      residual[r] = sum;
    }
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector4d& q_ref,
                                     const Eigen::Matrix<double, 6, 1>& pb_ref,
                                     const Rows& rows, const Scales& scales) {
    CHECK_GT(rows.rows(), 0);
    CHECK(scales.angle > 0 && scales.linear_momentum > 0 &&
          scales.angular_momentum > 0);
    return new ceres::AutoDiffCostFunction<BoundaryStateResidual,
                                           ceres::DYNAMIC, 4, 6>(
        new BoundaryStateResidual(q_ref, pb_ref, rows, scales),
        static_cast<int>(rows.rows()));
  }

 private:
  const Eigen::Vector4d q_ref_;
  const Eigen::Matrix<double, 6, 1> pb_ref_;
  const Rows rows_;
  Eigen::Vector3d scale_;
};

}  // namespace ifd

#endif  // IFD_RESIDUALS_DYNAMICS_BOUNDARY_STATE_RESIDUAL_H_
