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

namespace internal {

// The tangent-space Jacobian of block b at `parameters`, or an empty matrix
// if the evaluation fails.
inline Eigen::MatrixXd TangentJacobian(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters, int b,
    const ceres::Manifold* manifold) {
  using RowMajor =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  std::vector<RowMajor> jacobians(sizes.size());
  std::vector<double*> pointers(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    jacobians[k].resize(cost.num_residuals(), sizes[k]);
    pointers[k] = jacobians[k].data();
  }
  Eigen::VectorXd r(cost.num_residuals());
  if (!cost.Evaluate(parameters.data(), r.data(), pointers.data())) {
    return Eigen::MatrixXd();
  }
  RowMajor plus(sizes[b], manifold->TangentSize());
  if (!manifold->PlusJacobian(parameters[b], plus.data())) {
    return Eigen::MatrixXd();
  }
  return jacobians[b] * plus;
}

// q and -q of attitude block b: the same residual and tangent Jacobian.
inline ::testing::AssertionResult CheckSignInvariance(
    const ceres::CostFunction& cost, std::vector<std::vector<double>> values,
    int b, const JacobianTolerance& tolerance) {
  static const ceres::QuaternionManifold quaternion;
  auto pointers = [](const std::vector<std::vector<double>>& v) {
    std::vector<const double*> p;
    for (const std::vector<double>& block : v) p.push_back(block.data());
    return p;
  };
  const std::vector<const double*> plus_q = pointers(values);
  Eigen::VectorXd r_plus(cost.num_residuals());
  const bool ok_plus = cost.Evaluate(plus_q.data(), r_plus.data(), nullptr);
  const Eigen::MatrixXd j_plus = TangentJacobian(cost, plus_q, b, &quaternion);
  std::vector<std::vector<double>> negated = values;
  for (double& x : negated[b]) x = -x;
  const std::vector<const double*> minus_q = pointers(negated);
  Eigen::VectorXd r_minus(cost.num_residuals());
  const bool ok_minus = cost.Evaluate(minus_q.data(), r_minus.data(), nullptr);
  const Eigen::MatrixXd j_minus =
      TangentJacobian(cost, minus_q, b, &quaternion);
  if (!ok_plus || !ok_minus || j_plus.size() == 0 || j_minus.size() == 0) {
    return ::testing::AssertionFailure()
           << "block " << b << ": evaluation at q or -q failed";
  }
  for (int i = 0; i < r_plus.size(); ++i) {
    const double allowed =
        tolerance.atol + tolerance.rtol * std::abs(r_plus[i]);
    if (!(std::abs(r_plus[i] - r_minus[i]) <= allowed)) {
      return ::testing::AssertionFailure()
             << "block " << b << ": residual " << i << " is " << r_plus[i]
             << " at q and " << r_minus[i] << " at -q";
    }
  }
  for (int i = 0; i < j_plus.rows(); ++i) {
    for (int k = 0; k < j_plus.cols(); ++k) {
      const double allowed =
          tolerance.atol + tolerance.rtol * std::abs(j_plus(i, k));
      if (!(std::abs(j_plus(i, k) - j_minus(i, k)) <= allowed)) {
        return ::testing::AssertionFailure()
               << "block " << b << ": tangent Jacobian (" << i << ", " << k
               << ") is " << j_plus(i, k) << " at q and " << j_minus(i, k)
               << " at -q";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace internal

// The contract above; on failure the message names the point (its kind and
// number) and what failed.
inline ::testing::AssertionResult CheckResidualContract(
    const ceres::CostFunction& cost, const std::vector<ContractBlock>& blocks,
    const ContractOptions& options = ContractOptions()) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  if (blocks.size() != sizes.size()) {
    return ::testing::AssertionFailure()
           << "the cost function has " << sizes.size()
           << " parameter blocks, the contract was given " << blocks.size();
  }
  for (size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b].attitude ? sizes[b] != 4 : !blocks[b].sample) {
      return ::testing::AssertionFailure()
             << "block " << b
             << (blocks[b].attitude ? ": an attitude has 4 entries, not " +
                                          std::to_string(sizes[b])
                                    : ": a Euclidean block needs a sampler");
    }
  }
  std::mt19937 rng(options.seed);
  std::vector<const ceres::Manifold*> manifolds;
  for (const ContractBlock& block : blocks) {
    manifolds.push_back(block.attitude ? Quaternion() : Euclidean());
  }
  // The kinds of attitude: identity, tiny and random rotations.
  enum Kind { kIdentity, kTiny, kRandom };
  const char* const kKindNames[] = {"identity", "tiny rotation",
                                    "random rotation"};
  for (Kind kind : {kIdentity, kTiny, kRandom}) {
    for (int point = 0; point < options.random_points; ++point) {
      std::vector<std::vector<double>> values(blocks.size());
      for (size_t b = 0; b < blocks.size(); ++b) {
        values[b].assign(sizes[b], 0.0);
        if (!blocks[b].attitude) {
          blocks[b].sample(&rng, values[b].data());
          continue;
        }
        Eigen::Vector4d q(1, 0, 0, 0);
        if (kind == kTiny) {
          q = AngleAxisWxyz(options.tiny_angle,
                            RandomUnitQuaternion(&rng).tail<3>().normalized());
        } else if (kind == kRandom) {
          q = RandomUnitQuaternion(&rng);
        }
        for (int k = 0; k < 4; ++k) values[b][k] = q[k];
      }
      std::vector<const double*> parameters;
      for (const std::vector<double>& block : values) {
        parameters.push_back(block.data());
      }
      const std::string where = std::string(kKindNames[kind]) + ", point " +
                                std::to_string(point + 1) + ": ";
      ::testing::AssertionResult written =
          CheckAllEntriesWritten(cost, parameters);
      if (!written) {
        return ::testing::AssertionFailure() << where << written.message();
      }
      ::testing::AssertionResult jacobians =
          CheckJacobians(cost, parameters, manifolds, options.tolerance);
      if (!jacobians) {
        return ::testing::AssertionFailure() << where << jacobians.message();
      }
      for (size_t b = 0; b < blocks.size(); ++b) {
        if (!blocks[b].attitude) continue;
        ::testing::AssertionResult sign = internal::CheckSignInvariance(
            cost, values, static_cast<int>(b), options.tolerance);
        if (!sign)
          return ::testing::AssertionFailure() << where << sign.message();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTING_RESIDUAL_CONTRACT_H_
