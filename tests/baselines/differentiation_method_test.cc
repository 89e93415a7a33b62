// The differentiation method (src/baselines/differentiation.h):
//  - on steady flight held as a maneuver it is the trim at every step;
//  - without the controls' direct forces (no zero dynamics) its controls,
//    flown by the continuous 6-DOF integrator, follow its trajectory with a
//    deviation that falls at second order in dt;
//  - on the paper's straight roll with the A-4D it stops with a clear
//    message where it diverges;
//  - it refuses a maneuver without a piloting condition.
#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/baselines/differentiation.h"
#include "ifd/core/rotation.h"
#include "ifd/direct/validation.h"
#include "ifd/maneuvers/straight_roll.h"
#include "ifd/trim/trim.h"
#include "tests/testing/baselines.h"

namespace ifd {
namespace differentiation_method_test {
namespace {

using ::testing::HasSubstr;

// Solves the trim of `condition` from the default guess.
TrimResult Trim(const AircraftModel& model, const SteadyCondition& condition) {
  TrimResult trim;
  DefaultTrimGuess(condition, &trim.q, &trim.delta);
  std::string error;
  EXPECT_TRUE(SolveTrim(model, condition, TrimOptions(), &trim, &error))
      << error;
  return trim;
}

void ExpectEveryStepIsTheTrim(double turn_rate) {
  const auto model = test::A4DModel(false);
  const double V = model->reference_speed();
  const auto maneuver = test::SteadyTurnManeuver(V, turn_rate, 6.0);
  MarchingSolution s;
  std::string error;
  ASSERT_TRUE(SolveDifferentiation(*model, *maneuver, 61, MarchingOptions(), &s,
                                   &error))
      << error;
  ASSERT_TRUE(s.completed) << FailureMessage(s);
  // The independent route: the ready-made coordinated-turn trim.
  const TrimResult trim = Trim(*model, CoordinatedTurnFromRate(V, turn_rate));
  ASSERT_EQ(s.nodal_controls.size(), 62u);
  for (size_t k = 0; k < s.nodal_controls.size(); ++k) {
    EXPECT_LT((s.nodal_controls[k] - trim.delta).cwiseAbs().maxCoeff(), 1e-8)
        << "step " << k;
    const Eigen::Vector3d euler =
        QuaternionToEuler321(s.trajectory.nodes[k].q.data());
    EXPECT_NEAR(euler[0], trim.euler[0], 1e-8) << "roll at step " << k;
    EXPECT_NEAR(euler[1], trim.euler[1], 1e-8) << "pitch at step " << k;
  }
}

TEST(DifferentiationMethodTest, SteadyLevelFlightIsTheTrimAtEveryStep) {
  ExpectEveryStepIsTheTrim(0.0);
}

TEST(DifferentiationMethodTest, SteadyTurnIsTheTrimAtEveryStep) {
  ExpectEveryStepIsTheTrim(0.1);  // [rad/s], about 63 deg of bank
}

TEST(DifferentiationMethodTest,
     FlownDeviationFallsAtSecondOrderWithoutDirectControlForces) {
  const auto model = test::A4DModel(/*without_direct_forces=*/true);
  const auto maneuver = MakeStraightRoll(model->reference_speed(), 6.0);
  double previous = 0;
  for (int n : {61, 121, 241}) {
    MarchingSolution s;
    std::string error;
    ASSERT_TRUE(SolveDifferentiation(*model, *maneuver, n, MarchingOptions(),
                                     &s, &error))
        << error;
    ASSERT_TRUE(s.completed) << FailureMessage(s);
    EXPECT_LE(s.max_residual, 1e-10);
    ValidationReport v;
    ASSERT_TRUE(ValidateByFlying(*model, s.trajectory, &v, &error)) << error;
    const double deviation = v.continuous.max_position;  // [m]
    if (previous > 0) {
      EXPECT_GT(previous / deviation, 3.5) << "n = " << n;
    }
    previous = deviation;
  }
  EXPECT_LT(previous, 0.5);  // [m] at n = 241, over 1160 m of flight
}

TEST(DifferentiationMethodTest, PaperStraightRollDivergesWithAClearMessage) {
  const auto model = test::A4DModel(false);
  const auto maneuver = MakeStraightRoll(model->reference_speed(), 6.0);
  MarchingSolution s;
  std::string error;
  ASSERT_TRUE(SolveDifferentiation(*model, *maneuver, 61, MarchingOptions(), &s,
                                   &error))
      << error;
  ASSERT_FALSE(s.completed);
  EXPECT_GT(s.failure.step, 1);
  EXPECT_LT(s.failure.step, 61);
  EXPECT_NEAR(s.failure.time, s.failure.step * 6.0 / 61, 1e-12);
  EXPECT_GT(s.failure.growth_per_step, 1.5);
  const std::string message = FailureMessage(s);
  EXPECT_THAT(message, HasSubstr("differentiation method stopped at step"));
  EXPECT_THAT(message, HasSubstr("diverged"));
  EXPECT_THAT(message, HasSubstr("grew by"));
}

TEST(DifferentiationMethodTest, RefusesAManeuverWithoutPilotingCondition) {
  const auto model = test::A4DModel(false);
  const auto maneuver = test::ManeuverWithoutPiloting(model->reference_speed());
  MarchingSolution s;
  std::string error;
  EXPECT_FALSE(SolveDifferentiation(*model, *maneuver, 61, MarchingOptions(),
                                    &s, &error));
  EXPECT_THAT(error, HasSubstr("no_piloting"));
  EXPECT_THAT(error, HasSubstr("piloting condition"));
}

TEST(DifferentiationMethodTest, RefusesAnUnknownDifferenceOrder) {
  const auto model = test::A4DModel(false);
  const auto maneuver = MakeStraightRoll(model->reference_speed(), 6.0);
  MarchingOptions options;
  options.difference_order = 3;
  MarchingSolution s;
  std::string error;
  EXPECT_FALSE(
      SolveDifferentiation(*model, *maneuver, 61, options, &s, &error));
  EXPECT_THAT(error, HasSubstr("order 1 or 2"));
}

}  // namespace
}  // namespace differentiation_method_test
}  // namespace ifd
