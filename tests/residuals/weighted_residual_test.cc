// Tests of the weighted residual (residuals/soft/weighted_residual.h):
// r_w = w r, dr_w/dx = w dr/dx, of the soft form's constraints.
#include "ifd/residuals/soft/weighted_residual.h"

#include <memory>
#include <random>

#include "gtest/gtest.h"
#include "ifd/residuals/constraints/airspeed_residual.h"
#include "ifd/residuals/constraints/roll_angle_residual.h"
#include "ifd/residuals/constraints/sideslip_residual.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace weighted_residual_test {
namespace {

using test::CheckResidualContract;
using test::ContractBlock;
using test::ContractOptions;
using test::ElementBlock;
using test::JacobianTolerance;
using test::MakeElement;
using test::MakeMomenta;
using test::MomentumBlock;
using test::RandomUniform;
using test::RandomVector3;

// The contract (src/testing/residual_contract.h) of the soft form of a
// constraint on an attitude (the roll angle, 1 ref = 0.25 rad), on an
// attitude and nodal momenta (the sideslip, 1 ref = 0.05 of V_ref) and on
// an element (the airspeed, 1 ref = 5 m/s): elements of 50-250 m/s in any
// direction, momenta of an 8,000 kg aircraft at those speeds. Each with
// its constraint's own tolerance in the weighted residual's units (atol
// times the weight; rtol is unchanged by a weight): the check of w r is
// then the check of r.
TEST(WeightedResidual, MeetsTheContract) {
  const double mass = 8000.0, speed_ref = 193.2432;
  Scales scales;
  scales.speed = speed_ref;
  scales.linear_momentum = mass * speed_ref;
  auto in_weighted_units = [](const WeightedResidual& cost,
                              const JacobianTolerance& tolerance) {
    return ContractOptions{{tolerance.atol * cost.weight(), tolerance.rtol}};
  };

  WeightedResidual roll(RollAngleResidual::Create(0.5, scales), 1.0 / 0.25);
  EXPECT_TRUE(
      CheckResidualContract(roll, {ContractBlock::Attitude()},
                            in_weighted_units(roll, JacobianTolerance())));

  const auto momenta =
      ContractBlock::Euclidean([mass](std::mt19937* rng, double* block) {
        const double speed = RandomUniform(50.0, 250.0, rng);
        Eigen::Map<MomentumBlock>{block} =
            MakeMomenta(mass * speed * RandomVector3(1.0, rng).normalized(),
                        RandomVector3(3e4, rng));
      });
  WeightedResidual sideslip(SideslipResidual::Create(0.1, scales), 1.0 / 0.05);
  EXPECT_TRUE(CheckResidualContract(
      sideslip, {ContractBlock::Attitude(), momenta},
      in_weighted_units(sideslip, JacobianTolerance{1e-13, 1e-8})));

  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = RandomUniform(50.0, 250.0, rng);
        Eigen::Map<ElementBlock>{block} =
            MakeElement(speed * RandomVector3(1.0, rng).normalized(),
                        RandomVector3(1.0, rng), RandomVector3(3e4, rng),
                        test::RandomVector(4, -0.1, 0.5, rng));
      });
  WeightedResidual airspeed(AirspeedResidual::Create(speed_ref, scales),
                            speed_ref / 5.0);
  EXPECT_TRUE(CheckResidualContract(
      airspeed, {element}, in_weighted_units(airspeed, JacobianTolerance())));
}

}  // namespace
}  // namespace weighted_residual_test
}  // namespace ifd
