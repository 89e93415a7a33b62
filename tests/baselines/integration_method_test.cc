// The integration method (src/baselines/integration.h):
//  - on steady flight held as a maneuver it holds the trim controls and its
//    controls, flown by the adaptive continuous integrator, reproduce its
//    trajectory to integrator accuracy;
//  - on a gentle roll at large steps it completes, every step's outputs met;
//  - on the paper's straight roll with the A-4D, and without the direct
//    control forces at small steps (the sampling zero of a relative degree
//    3 output), it stops with a clear message where it diverges;
//  - it refuses a maneuver without a piloting condition.
#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/baselines/integration.h"
#include "ifd/direct/validation.h"
#include "ifd/maneuvers/straight_roll.h"
#include "ifd/trim/trim.h"
#include "tests/testing/baselines.h"

namespace ifd {
namespace integration_method_test {
namespace {

using ::testing::HasSubstr;

void ExpectHoldsTheTrim(double turn_rate) {
  const auto model = test::A4DModel(false);
  const double V = model->reference_speed();
  const auto maneuver = test::SteadyTurnManeuver(V, turn_rate, 6.0);
  MarchingSolution s;
  std::string error;
  ASSERT_TRUE(
      SolveIntegration(*model, *maneuver, 61, MarchingOptions(), &s, &error))
      << error;
  ASSERT_TRUE(s.completed) << FailureMessage(s);
  // The independent route: the ready-made coordinated-turn trim.
  const SteadyCondition condition = CoordinatedTurnFromRate(V, turn_rate);
  TrimResult trim;
  DefaultTrimGuess(condition, &trim.q, &trim.delta);
  ASSERT_TRUE(SolveTrim(*model, condition, TrimOptions(), &trim, &error));
  for (size_t k = 0; k < s.nodal_controls.size(); ++k) {
    EXPECT_LT((s.nodal_controls[k] - trim.delta).cwiseAbs().maxCoeff(), 1e-8)
        << "step " << k;
  }
  ValidationReport v;
  ASSERT_TRUE(ValidateByFlying(*model, s.trajectory, &v, &error)) << error;
  EXPECT_LT(v.continuous.max_position, 1e-6);  // [m]
}

TEST(IntegrationMethodTest, SteadyLevelFlightHoldsTheTrim) {
  ExpectHoldsTheTrim(0.0);
}

TEST(IntegrationMethodTest, SteadyTurnHoldsTheTrim) { ExpectHoldsTheTrim(0.1); }

TEST(IntegrationMethodTest, GentleRollAtLargeStepsMeetsEveryStepsOutputs) {
  const auto model = test::A4DModel(false);
  const auto maneuver = MakeStraightRoll(model->reference_speed(), 60.0);
  for (int n : {30, 61}) {  // dt = 2 s, 0.98 s
    MarchingSolution s;
    std::string error;
    ASSERT_TRUE(
        SolveIntegration(*model, *maneuver, n, MarchingOptions(), &s, &error))
        << error;
    ASSERT_TRUE(s.completed) << FailureMessage(s);
    EXPECT_LE(s.max_residual, 1e-10);
    // Flown by DOPRI5 from the same initial state: the RK4 sub-steps'
    // error only.
    ValidationReport v;
    ASSERT_TRUE(ValidateByFlying(*model, s.trajectory, &v, &error)) << error;
    EXPECT_LT(v.continuous.max_position, 0.05) << "n = " << n;  // [m]
    // The roll angle is met at every node.
    for (int k = 0; k <= n; ++k) {
      const double t = s.trajectory.t[k];
      const double phi = PilotingResidual(*maneuver, t, model->scales(),
                                          s.trajectory.nodes[k].q);
      EXPECT_LT(std::abs(phi), 1e-9) << "node " << k << " t = " << t;
    }
  }
}

TEST(IntegrationMethodTest, PaperStraightRollDivergesWithAClearMessage) {
  const auto model = test::A4DModel(false);
  const auto maneuver = MakeStraightRoll(model->reference_speed(), 6.0);
  MarchingSolution s;
  std::string error;
  ASSERT_TRUE(
      SolveIntegration(*model, *maneuver, 61, MarchingOptions(), &s, &error))
      << error;
  ASSERT_FALSE(s.completed);
  EXPECT_GT(s.failure.step, 1);
  EXPECT_LT(s.failure.step, 61);
  EXPECT_GT(s.failure.growth_per_step, 1.5);
  const std::string message = FailureMessage(s);
  EXPECT_THAT(message, HasSubstr("integration method stopped at step"));
  EXPECT_THAT(message, HasSubstr("grew by"));
}

TEST(IntegrationMethodTest, SmallStepsOscillateWithoutDirectControlForces) {
  // Without direct forces the velocity output has relative degree 3 in the
  // elevator and rudder; one-step-ahead inversion of a sampled relative
  // degree 3 output has a sampling zero near -(2 + sqrt 3) = -3.73.
  const auto model = test::A4DModel(/*without_direct_forces=*/true);
  const auto maneuver = MakeStraightRoll(model->reference_speed(), 6.0);
  MarchingSolution s;
  std::string error;
  ASSERT_TRUE(
      SolveIntegration(*model, *maneuver, 241, MarchingOptions(), &s, &error))
      << error;
  ASSERT_FALSE(s.completed);
  EXPECT_LT(s.failure.time, 1.0);
  EXPECT_GT(s.failure.growth_per_step, 2.5);
}

TEST(IntegrationMethodTest, RefusesAManeuverWithoutPilotingCondition) {
  const auto model = test::A4DModel(false);
  const auto maneuver = test::ManeuverWithoutPiloting(model->reference_speed());
  MarchingSolution s;
  std::string error;
  EXPECT_FALSE(
      SolveIntegration(*model, *maneuver, 61, MarchingOptions(), &s, &error));
  EXPECT_THAT(error, HasSubstr("piloting condition"));
}

}  // namespace
}  // namespace integration_method_test
}  // namespace ifd
