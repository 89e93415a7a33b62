#include "ifd/testing/cost_function_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>

namespace ifd {
namespace test {
namespace {

// r(Plus(x, delta e_k)) for one parameter block `block`, tangent direction k.
bool EvaluatePerturbed(const ceres::CostFunction& cost,
                       const std::vector<const double*>& parameters, int block,
                       const ceres::Manifold* manifold, int k, double delta,
                       Eigen::VectorXd* r) {
  const int ambient = cost.parameter_block_sizes()[block];
  const int tangent = manifold ? manifold->TangentSize() : ambient;
  Eigen::VectorXd x_plus(ambient);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(tangent);
  d[k] = delta;
  if (manifold) {
    if (!manifold->Plus(parameters[block], d.data(), x_plus.data())) {
      return false;
    }
  } else {
    x_plus = Eigen::Map<const Eigen::VectorXd>(parameters[block], ambient) + d;
  }
  std::vector<const double*> p = parameters;
  p[block] = x_plus.data();
  r->resize(cost.num_residuals());
  return cost.Evaluate(p.data(), r->data(), nullptr);
}

// Ridders' extrapolation of central differences (Numerical Recipes dfridr,
// vector-valued): derivative of r(Plus(x, t e_k)) at t = 0, starting from
// step h0. *error is the extrapolation's error estimate (max norm).
bool RiddersDerivative(const ceres::CostFunction& cost,
                       const std::vector<const double*>& parameters, int block,
                       const ceres::Manifold* manifold, int k, double h0,
                       Eigen::VectorXd* derivative, double* error) {
  constexpr int kTable = 10;
  constexpr double kShrink = 1.4;
  constexpr double kShrink2 = kShrink * kShrink;
  constexpr double kSafe = 2.0;
  Eigen::VectorXd a[kTable][kTable];
  Eigen::VectorXd r_plus, r_minus;
  auto central = [&](double h, Eigen::VectorXd* d) {
    if (!EvaluatePerturbed(cost, parameters, block, manifold, k, h, &r_plus) ||
        !EvaluatePerturbed(cost, parameters, block, manifold, k, -h,
                           &r_minus)) {
      return false;
    }
    *d = (r_plus - r_minus) / (2.0 * h);
    return true;
  };
  double h = h0;
  if (!central(h, &a[0][0])) return false;
  *derivative = a[0][0];
  *error = std::numeric_limits<double>::infinity();
  for (int i = 1; i < kTable; ++i) {
    h /= kShrink;
    if (!central(h, &a[0][i])) return false;
    double factor = kShrink2;
    for (int j = 1; j <= i; ++j) {
      a[j][i] = (a[j - 1][i] * factor - a[j - 1][i - 1]) / (factor - 1.0);
      factor *= kShrink2;
      const double e =
          std::max((a[j][i] - a[j - 1][i]).lpNorm<Eigen::Infinity>(),
                   (a[j][i] - a[j - 1][i - 1]).lpNorm<Eigen::Infinity>());
      if (e <= *error) {
        *error = e;
        *derivative = a[j][i];
      }
    }
    if ((a[i][i] - a[i - 1][i - 1]).lpNorm<Eigen::Infinity>() >=
        kSafe * *error) {
      break;
    }
  }
  return true;
}

}  // namespace

const ceres::Manifold* Quaternion() {
  static const ceres::QuaternionManifold manifold;
  return &manifold;
}

::testing::AssertionResult CheckJacobians(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters,
    const std::vector<const ceres::Manifold*>& manifolds,
    const JacobianTolerance& tolerance) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  const int num_blocks = static_cast<int>(sizes.size());
  const int num_residuals = cost.num_residuals();
  if (static_cast<int>(parameters.size()) != num_blocks ||
      static_cast<int>(manifolds.size()) != num_blocks) {
    return ::testing::AssertionFailure()
           << "expected " << num_blocks << " parameter blocks and manifolds, "
           << "got " << parameters.size() << " and " << manifolds.size();
  }
  using RowMajor =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<RowMajor> jacobians(num_blocks);
  std::vector<double*> jacobian_ptrs(num_blocks);
  for (int b = 0; b < num_blocks; ++b) {
    jacobians[b].resize(num_residuals, sizes[b]);
    jacobian_ptrs[b] = jacobians[b].data();
  }
  Eigen::VectorXd r(num_residuals);
  if (!cost.Evaluate(parameters.data(), r.data(), jacobian_ptrs.data())) {
    return ::testing::AssertionFailure()
           << "Evaluate with Jacobians returned false";
  }

  double worst_ratio = 0;
  int failures = 0;
  std::ostringstream worst;
  for (int b = 0; b < num_blocks; ++b) {
    const ceres::Manifold* manifold = manifolds[b];
    if (manifold && manifold->AmbientSize() != sizes[b]) {
      return ::testing::AssertionFailure()
             << "block " << b << ": manifold ambient size "
             << manifold->AmbientSize() << " != block size " << sizes[b];
    }
    const int tangent = manifold ? manifold->TangentSize() : sizes[b];
    RowMajor plus_jacobian(sizes[b], tangent);
    if (manifold) {
      if (!manifold->PlusJacobian(parameters[b], plus_jacobian.data())) {
        return ::testing::AssertionFailure()
               << "block " << b << ": PlusJacobian failed";
      }
    } else {
      plus_jacobian.setIdentity();
    }
    const Eigen::MatrixXd analytic = jacobians[b] * plus_jacobian;
    for (int k = 0; k < tangent; ++k) {
      const double h0 =
          manifold ? 1e-2 : 1e-2 * std::max(1.0, std::abs(parameters[b][k]));
      Eigen::VectorXd numeric;
      double error = 0;
      if (!RiddersDerivative(cost, parameters, b, manifold, k, h0, &numeric,
                             &error)) {
        return ::testing::AssertionFailure()
               << "block " << b << ", tangent " << k
               << ": evaluation failed during numeric differentiation";
      }
      for (int i = 0; i < num_residuals; ++i) {
        const double diff = std::abs(analytic(i, k) - numeric[i]);
        const double allowed =
            tolerance.atol + tolerance.rtol * std::abs(numeric[i]);
        const double ratio = diff / allowed;
        if (!(diff <= allowed)) ++failures;
        if (!(ratio <= worst_ratio)) {
          worst_ratio = ratio;
          worst.str("");
          worst.precision(17);
          worst << "block " << b << (manifold ? " (tangent)" : "")
                << ", residual " << i << ", column " << k << ": analytic "
                << analytic(i, k) << ", numeric " << numeric[i] << ", |diff| "
                << diff << ", allowed " << allowed
                << ", Ridders error estimate " << error;
        }
      }
    }
  }
  if (failures > 0) {
    return ::testing::AssertionFailure()
           << failures << " Jacobian entries out of tolerance (atol "
           << tolerance.atol << ", rtol " << tolerance.rtol
           << "); worst: " << worst.str();
  }
  if (std::getenv("IFD_JACOBIAN_REPORT") != nullptr) {
    std::cerr << "[CheckJacobians] worst ratio " << worst_ratio << ": "
              << worst.str() << "\n";
  }
  return ::testing::AssertionSuccess() << "worst ratio " << worst_ratio;
}

::testing::AssertionResult CheckAllEntriesWritten(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  const int num_blocks = static_cast<int>(sizes.size());
  const int num_residuals = cost.num_residuals();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Request pattern: -1 = none, num_blocks = all, else the one block.
  for (int pattern = -1; pattern <= num_blocks; ++pattern) {
    std::vector<double> r(num_residuals, nan);
    std::vector<std::vector<double>> jac(num_blocks);
    std::vector<double*> jac_ptrs(num_blocks, nullptr);
    for (int b = 0; b < num_blocks; ++b) {
      if (pattern == num_blocks || pattern == b) {
        jac[b].assign(num_residuals * sizes[b], nan);
        jac_ptrs[b] = jac[b].data();
      }
    }
    const std::string what =
        pattern < 0
            ? "no Jacobian"
            : (pattern == num_blocks
                   ? "all Jacobians"
                   : "only the Jacobian of block " + std::to_string(pattern));
    if (!cost.Evaluate(parameters.data(), r.data(),
                       pattern < 0 ? nullptr : jac_ptrs.data())) {
      return ::testing::AssertionFailure()
             << "Evaluate returned false (" << what << ")";
    }
    for (int i = 0; i < num_residuals; ++i) {
      if (!std::isfinite(r[i])) {
        return ::testing::AssertionFailure()
               << "residual " << i << " not written (" << what << ")";
      }
    }
    for (int b = 0; b < num_blocks; ++b) {
      for (size_t e = 0; e < jac[b].size(); ++e) {
        if (!std::isfinite(jac[b][e])) {
          return ::testing::AssertionFailure()
                 << "Jacobian of block " << b << " entry (" << e / sizes[b]
                 << ", " << e % sizes[b] << ") not written (" << what << ")";
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace test
}  // namespace ifd
