#include "ifd/testing/residual_contract.h"

#include <cmath>
#include <string>

#include "ceres/manifold.h"
#include "ifd/testing/random_states.h"

namespace ifd {
namespace test {
namespace {

// The tangent-space Jacobian of block b at `parameters`, or an empty matrix
// if the evaluation fails.
Eigen::MatrixXd TangentJacobian(const ceres::CostFunction& cost,
                                const std::vector<const double*>& parameters,
                                int b, const ceres::Manifold* manifold) {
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
::testing::AssertionResult CheckSignInvariance(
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

}  // namespace

::testing::AssertionResult CheckResidualContract(
    const ceres::CostFunction& cost, const std::vector<ContractBlock>& blocks,
    const ContractOptions& options) {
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
        ::testing::AssertionResult sign = CheckSignInvariance(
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
