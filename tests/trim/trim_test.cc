// Tests of the trim (src/trim/trim.h, docs/method.md section 6) on the A-4D of
// docs/aircraft.md. Every trim is checked by an independent route:
// the equilibrium m omega_bar x v_bar = A_bar + m alpha^T (g i_3),
// omega_bar x (J_bar omega_bar) = G_bar is recomputed here by hand from
// AircraftModel::BodyForces, with the rotation matrix built by Eigen (not by
// src/core/rotation.h), the piloting conditions from closed forms, and the turn
// figures from the textbook relations n = 1 / cos(mu), Omega = g tan(mu) / V.
// Also: the tentative solution of the two paper maneuvers (every node trims
// in a few Newton iterations), the envelope failures and RunTrim's exit
// codes.
// The shared helpers are tests/trim/trim_checks.h; the turns are
// turn_trim_test.cc's, the steady rolls roll_trim_test.cc's and the paper
// maneuvers' tentative solutions tentative_trim_test.cc's.
#include "ifd/trim/trim.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"
#include "tests/testing/test_util.h"
#include "tests/trim/trim_checks.h"

namespace ifd {
namespace trim_test {
namespace {

using test::A4DModel;
using test::Balance;
using test::ComputeBalance;
using test::kG;
using test::kSpeed;
using test::kTolerance;
using test::Trim;
using ::testing::AnyOf;
using ::testing::HasSubstr;

// ---------------------------------------------------------------------------
// Level flight.

// The check values of docs/aircraft.md: alpha = theta = 3.656 deg,
// elevator -1.230 deg, throttle 0.2642, aileron = rudder = 0.
TEST(Trim, LevelFlightReproducesA4DCheckValues) {
  const auto model = A4DModel();
  const SteadyCondition condition = LevelFlight(kSpeed, 0.0);
  TrimResult trim;
  std::string error;
  ASSERT_TRUE(Trim(*model, condition, &trim, &error)) << error;
  std::printf(
      "level trim: %d iterations, |r| %.2e; alpha %.4f deg, theta %.4f deg, "
      "elevator %.4f deg, throttle %.5f\n",
      trim.iterations, trim.residual_max_norm, trim.alpha_aoa / kDegree,
      trim.euler[1] / kDegree, trim.delta[1] / kDegree, trim.delta[3]);
  EXPECT_TRUE(trim.converged);
  EXPECT_LE(trim.residual_max_norm, kTolerance);
  EXPECT_GE(trim.iterations, 1);
  EXPECT_LE(trim.iterations, 10);

  // Angle of attack from the body velocity, computed here.
  const Eigen::Matrix3d alpha = test::EigenMatrix(trim.q);
  const Eigen::Vector3d v_b = alpha.transpose() * condition.v_i;
  const double alpha_aoa = std::atan2(v_b[2], v_b[0]);
  const double beta = std::asin(v_b[1] / v_b.norm());
  EXPECT_NEAR(alpha_aoa / kDegree, 3.656, 1e-3);
  EXPECT_NEAR(trim.alpha_aoa, alpha_aoa, 1e-12);
  EXPECT_NEAR(trim.delta[1] / kDegree, -1.230, 1e-3);
  EXPECT_NEAR(trim.delta[3], 0.2642, 1e-4);
  EXPECT_NEAR(trim.delta[0], 0.0, 1e-10);  // aileron
  EXPECT_NEAR(trim.delta[2], 0.0, 1e-10);  // rudder
  EXPECT_NEAR(beta, 0.0, 1e-10);
  EXPECT_NEAR(trim.beta, 0.0, 1e-10);
  // Wings level, heading along i_1, and theta = alpha since gamma = 0.
  EXPECT_NEAR(trim.euler[0], 0.0, 1e-10);
  EXPECT_NEAR(trim.euler[2], 0.0, 1e-10);
  EXPECT_NEAR(trim.euler[1], alpha_aoa, 1e-10);
  // Load factor 1: the body force carries the weight.
  EXPECT_NEAR(trim.load_factor, 1.0, 1e-9);
}

// With the trimmed values, body force plus gravity in body axes (written out
// by hand: m g (-sin theta, 0, cos theta) for wings level) balance, and so
// does the moment.
TEST(Trim, LevelFlightForcesBalanceGravity) {
  const auto model = A4DModel();
  const SteadyCondition condition = LevelFlight(kSpeed, 0.0);
  TrimResult trim;
  std::string error;
  ASSERT_TRUE(Trim(*model, condition, &trim, &error)) << error;
  const double m = model->body().mass;
  const double weight = m * kG;
  // Pitch from the quaternion by Eigen: e_1 = alpha i_1 = (cos th, 0, -sin
  // th).
  const Eigen::Vector3d e1 = test::EigenMatrix(trim.q).col(0);
  const double theta = std::atan2(-e1[2], e1[0]);
  const Eigen::Vector3d v_b =
      kSpeed * Eigen::Vector3d(std::cos(theta), 0, std::sin(theta));
  Eigen::Vector3d force_b, moment_b;
  ASSERT_TRUE(model->BodyForces(v_b, Eigen::Vector3d::Zero(),
                                Eigen::Vector3d::Zero(), trim.delta, &force_b,
                                &moment_b));
  const Eigen::Vector3d gravity_b =
      weight * Eigen::Vector3d(-std::sin(theta), 0, std::cos(theta));
  EXPECT_LE((force_b + gravity_b).lpNorm<Eigen::Infinity>(), 1e-8 * weight)
      << "A_bar " << force_b.transpose() << ", gravity "
      << gravity_b.transpose();
  EXPECT_LE(moment_b.lpNorm<Eigen::Infinity>(),
            1e-8 * weight * model->reference_length());
  // The lift is most of the weight: Z ~ -m g cos(theta).
  EXPECT_LT(force_b[2], -0.99 * weight);
  // The same with the general hand-written balance.
  const Balance b = ComputeBalance(*model, condition.v_i, condition.omega_i,
                                   trim.q, trim.delta);
  EXPECT_LE(b.scaled_max_norm, 1e-9);
}

// Climb at gamma = 5 deg: wings level and beta = 0, so theta - alpha =
// gamma; the thrust now also carries m g sin(gamma), about
// m g sin(gamma) / T_max of throttle more than level flight.
TEST(Trim, FlightPathAngleIsThetaMinusAlpha) {
  const auto model = A4DModel();
  const double gamma = 5.0 * kDegree;
  TrimResult level, climb;
  std::string error;
  ASSERT_TRUE(Trim(*model, LevelFlight(kSpeed, 0.0), &level, &error)) << error;
  const SteadyCondition condition = LevelFlight(kSpeed, gamma);
  ASSERT_TRUE(Trim(*model, condition, &climb, &error)) << error;
  EXPECT_LE(climb.residual_max_norm, kTolerance);
  const Eigen::Matrix3d alpha = test::EigenMatrix(climb.q);
  const Eigen::Vector3d v_b = alpha.transpose() * condition.v_i;
  const double alpha_aoa = std::atan2(v_b[2], v_b[0]);
  const Eigen::Vector3d e1 = alpha.col(0);
  const double theta = std::asin(-e1[2]);
  EXPECT_NEAR(theta - alpha_aoa, gamma, 1e-10);
  EXPECT_NEAR(climb.euler[1] - climb.alpha_aoa, gamma, 1e-10);
  EXPECT_NEAR(climb.euler[0], 0.0, 1e-10);
  EXPECT_NEAR(std::asin(v_b[1] / v_b.norm()), 0.0, 1e-10);
  // The velocity climbs at gamma: v_i = V (cos gamma, 0, -sin gamma).
  EXPECT_NEAR(std::atan2(-condition.v_i[2], condition.v_i[0]), gamma, 1e-15);
  EXPECT_NEAR(condition.v_i.norm(), kSpeed, 1e-12);

  const AircraftData aircraft = test::A4DAircraftData();
  const double extra =
      aircraft.mass * kG * std::sin(gamma) / aircraft.max_thrust;
  std::printf(
      "climb 5 deg: throttle %.5f (level %.5f, m g sin(gamma)/T_max "
      "%.5f), alpha %.4f deg\n",
      climb.delta[3], level.delta[3], extra, alpha_aoa / kDegree);
  EXPECT_GT(climb.delta[3], level.delta[3]);
  EXPECT_NEAR(climb.delta[3] - level.delta[3], extra, 0.1 * extra);
  const Balance b = ComputeBalance(*model, condition.v_i, condition.omega_i,
                                   climb.q, climb.delta);
  EXPECT_LE(b.scaled_max_norm, 1e-9);
}

// ---------------------------------------------------------------------------
// Failures: conditions the aircraft cannot fly.

// Either the trim is not found (a message naming the condition) or it is
// found outside the envelope (a message naming the violated quantity, which
// the trim values confirm).
void ExpectRejected(const AircraftModel& model,
                    const SteadyCondition& condition) {
  SCOPED_TRACE(condition.description);
  TrimResult trim;
  std::string error;
  if (!Trim(model, condition, &trim, &error)) {
    std::printf("rejected by SolveTrim: %s\n", error.c_str());
    EXPECT_THAT(error, HasSubstr(condition.description));
    EXPECT_THAT(error, HasSubstr("trim not found"));
    return;
  }
  const TrimEnvelope envelope;
  ASSERT_FALSE(CheckEnvelope(condition, trim, envelope, &error))
      << "alpha " << trim.alpha_aoa / kDegree << " deg, throttle "
      << trim.delta[3];
  std::printf("rejected by CheckEnvelope: %s\n", error.c_str());
  EXPECT_THAT(error, HasSubstr(condition.description));
  EXPECT_THAT(error,
              AnyOf(HasSubstr("angle of attack"), HasSubstr("throttle")));
  const double alpha_aoa = std::atan2(trim.v_b[2], trim.v_b[0]);
  if (error.find("angle of attack") != std::string::npos) {
    EXPECT_TRUE(alpha_aoa > envelope.alpha_max ||
                alpha_aoa < envelope.alpha_min)
        << alpha_aoa / kDegree;
  } else {
    EXPECT_TRUE(trim.delta[3] > envelope.throttle_max ||
                trim.delta[3] < envelope.throttle_min)
        << trim.delta[3];
  }
}

TEST(Trim, TooSlowIsRejected) {
  const auto model = A4DModel();
  ExpectRejected(*model, LevelFlight(60.0, 0.0));
}

TEST(Trim, LoadFactorSixIsRejected) {
  const auto model = A4DModel();
  ExpectRejected(*model, CoordinatedTurnFromLoadFactor(kSpeed, 6.0));
}

TEST(Trim, NominalLevelFlightIsInsideTheEnvelope) {
  const auto model = A4DModel();
  const SteadyCondition condition = LevelFlight(kSpeed, 0.0);
  TrimResult trim;
  std::string error;
  ASSERT_TRUE(Trim(*model, condition, &trim, &error)) << error;
  EXPECT_TRUE(CheckEnvelope(condition, trim, TrimEnvelope(), &error)) << error;
}

// ---------------------------------------------------------------------------
// Run() with problem = "trim": exit codes.

RunOptions TrimRunOptions(const std::string& maneuver) {
  RunOptions options;
  options.problem = "trim";
  options.maneuver = maneuver;
  options.aircraft = std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml";
  options.quiet = true;
  return options;
}

TEST(Trim, RunExitCodes) {
  EXPECT_EQ(ifd::Run(TrimRunOptions("level")), 0);
  RunOptions turn = TrimRunOptions("turn");
  turn.load_factor = 6.0;
  EXPECT_NE(ifd::Run(turn), 0);
  turn.load_factor = 2.0;
  EXPECT_EQ(ifd::Run(turn), 0);
  EXPECT_EQ(ifd::Run(TrimRunOptions("nonsense")), 2);
  RunOptions roll = TrimRunOptions("straight_roll");
  roll.time = 3.0;
  EXPECT_EQ(ifd::Run(roll), 0);
  roll.time = 7.0;  // T = 6 s
  EXPECT_EQ(ifd::Run(roll), 2);
  roll.time = -0.5;
  EXPECT_EQ(ifd::Run(roll), 2);
  RunOptions helix = TrimRunOptions("helicoidal_roll");
  helix.time = 12.5;  // T = 12 s
  EXPECT_EQ(ifd::Run(helix), 2);
}

}  // namespace
}  // namespace trim_test
}  // namespace ifd
