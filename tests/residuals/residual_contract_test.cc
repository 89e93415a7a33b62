// Tests of the contract check itself (src/testing/residual_contract.h): it
// passes a correct residual and fails each kind of broken one, with a
// message naming what broke.
#include "ifd/testing/residual_contract.h"

#include <memory>
#include <random>

#include "ceres/autodiff_cost_function.h"
#include "ceres/sized_cost_function.h"
#include "gtest/gtest.h"

namespace ifd {
namespace residual_contract_test {
namespace {

using test::CheckResidualContract;
using test::ContractBlock;

// r = (q_w^2 - q_x^2) x_0, even in q: correct.
struct EvenResidual {
  template <typename T>
  bool operator()(const T* q, const T* x, T* r) const {
    r[0] = (q[0] * q[0] - q[1] * q[1]) * x[0];
    return true;
  }
};

// r = q_w x_0, odd in q: depends on the sign of the quaternion.
struct OddResidual {
  template <typename T>
  bool operator()(const T* q, const T* x, T* r) const {
    r[0] = q[0] * x[0];
    return true;
  }
};

// The even residual, with a Jacobian off by 1 % in its x column, or with
// its second residual entry never written.
class BrokenResidual final : public ceres::SizedCostFunction<2, 4, 1> {
 public:
  enum class Fault { kJacobian, kUnwritten };
  explicit BrokenResidual(Fault fault) : fault_(fault) {}
  bool Evaluate(double const* const* p, double* r,
                double** jacobians) const override {
    const double* q = p[0];
    const double x = p[1][0];
    const double c = q[0] * q[0] - q[1] * q[1];
    r[0] = c * x;
    if (fault_ != Fault::kUnwritten) r[1] = 0.0;
    if (jacobians == nullptr) return true;
    if (jacobians[0] != nullptr) {
      double* j = jacobians[0];
      const double row0[4] = {2 * q[0] * x, -2 * q[1] * x, 0, 0};
      for (int k = 0; k < 4; ++k) {
        j[k] = row0[k];
        j[4 + k] = 0.0;
      }
    }
    if (jacobians[1] != nullptr) {
      jacobians[1][0] = fault_ == Fault::kJacobian ? 1.01 * c : c;
      jacobians[1][1] = 0.0;
    }
    return true;
  }

 private:
  Fault fault_;
};

ContractBlock Scalar() {
  return ContractBlock::Euclidean([](std::mt19937* rng, double* x) {
    x[0] = std::uniform_real_distribution<double>(0.5, 2.0)(*rng);
  });
}

TEST(ResidualContract, PassesACorrectResidual) {
  ceres::AutoDiffCostFunction<EvenResidual, 1, 4, 1> cost(new EvenResidual);
  EXPECT_TRUE(
      CheckResidualContract(cost, {ContractBlock::Attitude(), Scalar()}));
}

TEST(ResidualContract, FailsAResidualOfTheQuaternionsSign) {
  ceres::AutoDiffCostFunction<OddResidual, 1, 4, 1> cost(new OddResidual);
  const ::testing::AssertionResult result =
      CheckResidualContract(cost, {ContractBlock::Attitude(), Scalar()});
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("at -q"), std::string::npos)
      << result.message();
}

TEST(ResidualContract, FailsAWrongJacobian) {
  BrokenResidual cost(BrokenResidual::Fault::kJacobian);
  const ::testing::AssertionResult result =
      CheckResidualContract(cost, {ContractBlock::Attitude(), Scalar()});
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("out of tolerance"),
            std::string::npos)
      << result.message();
}

TEST(ResidualContract, FailsAnEntryNotWritten) {
  BrokenResidual cost(BrokenResidual::Fault::kUnwritten);
  const ::testing::AssertionResult result =
      CheckResidualContract(cost, {ContractBlock::Attitude(), Scalar()});
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("not written"),
            std::string::npos)
      << result.message();
}

TEST(ResidualContract, RefusesBlocksThatDoNotMatch) {
  ceres::AutoDiffCostFunction<EvenResidual, 1, 4, 1> cost(new EvenResidual);
  EXPECT_FALSE(CheckResidualContract(cost, {ContractBlock::Attitude()}));
  EXPECT_FALSE(CheckResidualContract(
      cost, {ContractBlock::Attitude(), ContractBlock::Attitude()}));
}

}  // namespace
}  // namespace residual_contract_test
}  // namespace ifd
