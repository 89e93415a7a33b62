// The contract of a residual, one check for GoogleTest (installed, for the
// tests of ifd's residuals and of a user's own, examples/): every
// ceres::CostFunction that a functor's Create makes must
//   1. at random points, write every residual and Jacobian entry it is
//      asked for (CheckAllEntriesWritten), and have Jacobians equal, in the
//      tangent space of each parameter block's manifold, to Ridders'
//      extrapolated central differences (CheckJacobians);
//   2. not depend on the sign of an attitude's quaternion: q and -q are the
//      same rotation, so the residual and the tangent-space Jacobian at -q
//      equal those at q;
//   3. meet 1 and 2 with its attitudes at the identity, at tiny rotations
//      (1e-7 rad about a random axis, where Taylor branches such as those of
//      src/core/rotation.h take over) and at random rotations.
// The residual's closed-form zero, and its degenerate states other than the
// attitudes' (zero speed, zero rate), are its own tests: a contract cannot
// know them.
//
//   EXPECT_TRUE(CheckResidualContract(
//       *cost, {ContractBlock::Attitude(),
//               ContractBlock::Euclidean([](std::mt19937* rng, double* x) {
//                 ... fill the block with a random valid value ...
//               })}));
#ifndef IFD_TESTING_RESIDUAL_CONTRACT_H_
#define IFD_TESTING_RESIDUAL_CONTRACT_H_

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "ceres/manifold.h"
#include "gtest/gtest.h"
#include "ifd/testing/cost_function_checks.h"
#include "ifd/testing/random_states.h"

namespace ifd {
namespace test {

// A parameter block of the residual under contract: an attitude q_ib
// [w, x, y, z] (on ceres::QuaternionManifold, drawn by the contract), or a
// Euclidean block whose random valid values `sample` writes (its size is
// the cost function's).
struct ContractBlock {
  bool attitude = false;
  std::function<void(std::mt19937* rng, double* block)> sample;

  static ContractBlock Attitude() { return {true, nullptr}; }
  static ContractBlock Euclidean(
      std::function<void(std::mt19937* rng, double* block)> sample) {
    return {false, std::move(sample)};
  }
};

struct ContractOptions {
  JacobianTolerance tolerance;
  int random_points = 5;     // points of each kind of attitude
  unsigned seed = 2026;      // of the random points
  double tiny_angle = 1e-7;  // [rad]
};

// The contract above; on failure the message names the point (its kind and
// number) and what failed.
::testing::AssertionResult CheckResidualContract(
    const ceres::CostFunction& cost, const std::vector<ContractBlock>& blocks,
    const ContractOptions& options = ContractOptions());

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTING_RESIDUAL_CONTRACT_H_
