// Checks of a ceres::CostFunction for GoogleTest (installed, for the tests
// of ifd's residuals and of a user's own; src/testing/residual_contract.h
// bundles them into one contract check):
//   - CheckJacobians: analytic Jacobians of a ceres::CostFunction against
//     Ridders-extrapolated central differences in the TANGENT space of each
//     parameter block's manifold (ceres::QuaternionManifold for quaternions,
//     Euclidean otherwise), with an absolute-plus-relative tolerance
//     |J_analytic - J_numeric| <= atol + rtol |J_numeric| per entry.
//     (ceres::GradientChecker's purely relative test fails where an exact
//     zero comes out as 1e-16.) With IFD_JACOBIAN_REPORT set in the
//     environment, every check prints its worst entry to stderr.
//   - CheckAllEntriesWritten: residuals and Jacobians pre-filled with NaN,
//     evaluated with no, all and each single Jacobian requested; every entry
//     must come back finite.
#ifndef IFD_TESTING_COST_FUNCTION_CHECKS_H_
#define IFD_TESTING_COST_FUNCTION_CHECKS_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/cost_function.h"
#include "ceres/manifold.h"
#include "gtest/gtest.h"
#include "ifd/testing/random_states.h"

namespace ifd {
namespace test {

// ---------------------------------------------------------------------------
// Manifolds. A null manifold pointer means the Euclidean space of the block.

const ceres::Manifold* Quaternion();
inline const ceres::Manifold* Euclidean() { return nullptr; }

// ---------------------------------------------------------------------------
// Evaluation helpers.

// Residual of `cost` at `parameters` (blocks in the cost's order). Fails the
// calling test (non-fatally) and returns NaNs if evaluation fails.
inline Eigen::VectorXd EvaluateResidual(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters) {
  Eigen::VectorXd r(cost.num_residuals());
  r.setConstant(std::numeric_limits<double>::quiet_NaN());
  const bool ok = cost.Evaluate(parameters.data(), r.data(), nullptr);
  EXPECT_TRUE(ok) << "CostFunction::Evaluate returned false";
  if (!ok) r.setConstant(std::numeric_limits<double>::quiet_NaN());
  return r;
}

struct JacobianTolerance {
  double atol = 1e-10;  // absolute, in residual units per tangent unit
  double rtol = 1e-8;   // relative to |J_numeric|
};

// Compares, for every parameter block b, the analytic tangent Jacobian
// J_b(x) * PlusJacobian_b(x) with Ridders central differences of
// r(Plus_b(x_b, d)) with respect to d at d = 0. `manifolds[b]` is the
// block's manifold (nullptr: Euclidean). Starting step of the
// extrapolation: 1e-2 on a manifold's tangent, 1e-2 max(1, |x_k|) in a
// Euclidean block. On failure reports the worst entry (largest ratio of
// |J_a - J_n| to the allowed atol + rtol |J_n|) and the number of failures.
::testing::AssertionResult CheckJacobians(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters,
    const std::vector<const ceres::Manifold*>& manifolds,
    const JacobianTolerance& tolerance = JacobianTolerance());

// Pre-fills residuals and Jacobians with NaN and evaluates with no
// Jacobian, all Jacobians and each single Jacobian requested. Fails if an
// evaluation returns false or any requested entry is left non-finite.
::testing::AssertionResult CheckAllEntriesWritten(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters);

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTING_COST_FUNCTION_CHECKS_H_
