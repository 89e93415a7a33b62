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
#include "ifd/trim/trim.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/app/run.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;

constexpr double kG = 9.80665;        // [m/s^2]
constexpr double kSpeed = 193.2432;   // V = 634 ft/s [m/s]
constexpr double kTolerance = 1e-10;  // scaled residual max-norm

std::unique_ptr<AircraftModel> A4DModel() {
  return MakeLinearAircraftModel(test::A4DAircraftData());
}

// Trims from the default start.
bool Trim(const AircraftModel& model, const SteadyCondition& condition,
          TrimResult* trim, std::string* error) {
  DefaultTrimGuess(condition, &trim->q, &trim->delta);
  return SolveTrim(model, condition, TrimOptions(), trim, error);
}

// The steady-maneuver equilibrium recomputed by hand (Eigen's rotation
// matrix, the model's force law, gravity and the gyroscopic terms written
// out here).
struct Balance {
  Eigen::Vector3d v_b, omega_b;   // body components [m/s], [rad/s]
  Eigen::Vector3d force_b;        // A_bar [N]
  Eigen::Vector3d moment_b;       // G_bar [N m]
  Eigen::Vector3d gravity_b;      // m alpha^T (g i_3) [N]
  Eigen::Vector3d force_defect;   // m omega_bar x v_bar - A_bar - gravity [N]
  Eigen::Vector3d moment_defect;  // omega_bar x J omega_bar - G_bar [N m]
  // Both defects divided by m g and m g c (the trim's scales).
  double scaled_max_norm = 0;
};

Balance ComputeBalance(const AircraftModel& model, const Eigen::Vector3d& v_i,
                       const Eigen::Vector3d& omega_i, const Eigen::Vector4d& q,
                       const Eigen::Vector4d& delta) {
  const AircraftData aircraft = test::A4DAircraftData();
  const double m = aircraft.mass;
  const Eigen::Matrix3d& J = aircraft.inertia;
  const Eigen::Matrix3d alpha = test::EigenMatrix(q);
  Balance b;
  b.v_b = alpha.transpose() * v_i;
  b.omega_b = alpha.transpose() * omega_i;
  EXPECT_TRUE(model.BodyForces(b.v_b, b.omega_b, Eigen::Vector3d::Zero(), delta,
                               &b.force_b, &b.moment_b));
  b.gravity_b = alpha.transpose() * Eigen::Vector3d(0, 0, m * kG);
  b.force_defect = m * b.omega_b.cross(b.v_b) - b.force_b - b.gravity_b;
  b.moment_defect = b.omega_b.cross(J * b.omega_b) - b.moment_b;
  b.scaled_max_norm = std::max(
      b.force_defect.lpNorm<Eigen::Infinity>() / (m * kG),
      b.moment_defect.lpNorm<Eigen::Infinity>() / (m * kG * aircraft.chord));
  return b;
}

double Wrap(double angle) {
  return std::atan2(std::sin(angle), std::cos(angle));
}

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
// Coordinated turn.

// At 60 deg of bank: n = 1 / cos(60 deg) = 2 and Omega = g tan(60 deg) / V.
// In a level turn the inertial body force is alpha A_bar = m (omega x v) -
// m g i_3 = m g (0, tan 60, -1): normal to v, banked exactly 60 deg about v.
// Why the Euler roll phi is not exactly 60 deg:
//  - mainly, phi is a rotation about the body axis e_1, which lies above v
//    by alpha in the banked plane of symmetry. With beta = 0 the wind axes
//    are x_w = i_1, y_w = e_2 = (0, cos mu, sin mu), z_w = (0, -sin mu,
//    cos mu), where mu is the bank of the plane of symmetry about v, and
//    e_1 = cos(alpha) x_w - sin(alpha) z_w. The 3-2-1 angles then satisfy
//      cos(theta) sin(phi) = e_2 . i_3 = sin(mu),
//      sin(theta) = -e_1 . i_3 = sin(alpha) cos(mu),
//      tan(psi) = tan(alpha) sin(mu):
//    phi > mu, theta ~ alpha / 2, and the nose points into the turn;
//  - slightly, mu itself differs from 60 deg because the coordinating
//    rudder (and aileron) make a side force Y = A_bar . e_2 = m g (tan 60
//    cos mu - sin mu), i.e. sin(60 deg - mu) = Y cos(60 deg) / (m g).
TEST(Trim, CoordinatedTurnAt60DegreesBank) {
  const auto model = A4DModel();
  const double bank = 60.0 * kDegree;
  const SteadyCondition condition = CoordinatedTurnFromBank(kSpeed, bank);
  const double omega_expected = kG * std::tan(bank) / kSpeed;
  EXPECT_NEAR(condition.omega_i[2], omega_expected, 1e-15);
  EXPECT_EQ(condition.omega_i.head<2>(), Eigen::Vector2d::Zero());
  EXPECT_EQ(condition.v_i, Eigen::Vector3d(kSpeed, 0, 0));
  TrimResult trim;
  std::string error;
  ASSERT_TRUE(Trim(*model, condition, &trim, &error)) << error;
  EXPECT_LE(trim.residual_max_norm, kTolerance);
  ASSERT_TRUE(CheckEnvelope(condition, trim, TrimEnvelope(), &error)) << error;

  const AircraftData aircraft = test::A4DAircraftData();
  const double m = aircraft.mass;
  const Balance b = ComputeBalance(*model, condition.v_i, condition.omega_i,
                                   trim.q, trim.delta);
  EXPECT_LE(b.scaled_max_norm, 1e-9);
  // Load factor: from the trim and from the forces recomputed here.
  const double n_forces = b.force_b.norm() / (m * kG);
  EXPECT_NEAR(trim.load_factor, 2.0, 1e-8);
  EXPECT_NEAR(n_forces, 2.0, 1e-8);
  // Turn rate from the forces: the inertial body force is m (omega x v) -
  // m g i_3, whose i_2 component is m Omega V.
  const Eigen::Matrix3d alpha = test::EigenMatrix(trim.q);
  const Eigen::Vector3d force_i = alpha * b.force_b;
  EXPECT_NEAR(force_i[1] / (m * kSpeed), omega_expected, 1e-9 * omega_expected);
  EXPECT_NEAR(force_i[2], -m * kG, 1e-8 * m * kG);
  EXPECT_NEAR(force_i[0], 0.0, 1e-8 * m * kG);
  // Bank of the body force about v: exactly 60 deg.
  EXPECT_NEAR(std::atan2(force_i[1], -force_i[2]), bank, 1e-9);
  // Sideslip from v_b computed here.
  EXPECT_NEAR(std::asin(b.v_b[1] / b.v_b.norm()), 0.0, 1e-10);
  EXPECT_NEAR(trim.beta, 0.0, 1e-10);
  // The rudder coordinates: it is not zero.
  EXPECT_GT(std::abs(trim.delta[2]), 0.05 * kDegree);
  // Euler angles: near 60 deg of roll, not exactly; the relations above.
  const Eigen::Vector3d euler = trim.euler;
  const double alpha_aoa = std::atan2(b.v_b[2], b.v_b[0]);
  const double side_force = b.force_b[1];
  const double mu = bank - std::asin(side_force * std::cos(bank) / (m * kG));
  const Eigen::Vector3d e2 = alpha.col(1);
  EXPECT_NEAR(std::atan2(e2[2], e2[1]), mu, 1e-10);
  EXPECT_NEAR(mu, bank, 0.1 * kDegree);
  EXPECT_NEAR(euler[0], bank, 1.0 * kDegree);
  EXPECT_GT(euler[0], bank);
  EXPECT_NEAR(std::cos(euler[1]) * std::sin(euler[0]), std::sin(mu), 1e-10);
  EXPECT_NEAR(std::sin(euler[1]), std::sin(alpha_aoa) * std::cos(mu), 1e-10);
  EXPECT_NEAR(std::tan(euler[2]), std::tan(alpha_aoa) * std::sin(mu), 1e-10);
  std::printf(
      "turn 60 deg: n %.6f (forces %.6f), Omega %.6f rad/s (g tan/V "
      "%.6f); alpha %.4f deg, mu %.4f deg, Euler roll %.4f pitch %.4f yaw "
      "%.4f deg; "
      "aileron %.4f, elevator %.4f, rudder %.4f deg, throttle %.5f; %d "
      "iterations\n",
      trim.load_factor, n_forces, force_i[1] / (m * kSpeed), omega_expected,
      alpha_aoa / kDegree, mu / kDegree, euler[0] / kDegree, euler[1] / kDegree,
      euler[2] / kDegree, trim.delta[0] / kDegree, trim.delta[1] / kDegree,
      trim.delta[2] / kDegree, trim.delta[3], trim.iterations);
}

// The same turn with the rudder held at zero (no piloting condition: 6
// equilibrium equations for attitude, aileron, elevator, throttle) flies
// with sideslip: the rudder of the coordinated trim is what removes it.
TEST(Trim, TurnWithoutRudderHasSideslip) {
  const auto model = A4DModel();
  const SteadyCondition condition =
      CoordinatedTurnFromBank(kSpeed, 60.0 * kDegree);
  TrimResult coordinated;
  std::string error;
  ASSERT_TRUE(Trim(*model, condition, &coordinated, &error)) << error;

  Eigen::Vector4d q = coordinated.q;
  Eigen::Vector4d delta = coordinated.delta;
  delta[2] = 0.0;
  ceres::Problem problem;
  problem.AddParameterBlock(q.data(), 4, new ceres::QuaternionManifold);
  problem.AddParameterBlock(delta.data(), 4, new ceres::SubsetManifold(4, {2}));
  problem.AddResidualBlock(
      model->CreateTrimEquilibrium(condition.v_i, condition.omega_i), nullptr,
      q.data(), delta.data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-30;
  options.gradient_tolerance = 1e-30;
  options.parameter_tolerance = 1e-30;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const Balance b =
      ComputeBalance(*model, condition.v_i, condition.omega_i, q, delta);
  ASSERT_LE(b.scaled_max_norm, 1e-9) << summary.BriefReport();
  EXPECT_EQ(delta[2], 0.0);
  const double beta = std::asin(b.v_b[1] / b.v_b.norm());
  std::printf(
      "turn 60 deg, rudder held at 0: beta %.4f deg (coordinated "
      "rudder %.4f deg)\n",
      beta / kDegree, coordinated.delta[2] / kDegree);
  EXPECT_GT(std::abs(beta), 0.02 * kDegree);
}

// The three ways to ask for the same turn give the same trim.
TEST(Trim, TurnFromLoadFactorAndRateEqualsTurnFromBank) {
  const auto model = A4DModel();
  const double bank = 60.0 * kDegree;
  const SteadyCondition from_bank = CoordinatedTurnFromBank(kSpeed, bank);
  const SteadyCondition from_n = CoordinatedTurnFromLoadFactor(kSpeed, 2.0);
  const SteadyCondition from_rate =
      CoordinatedTurnFromRate(kSpeed, kG * std::sqrt(3.0) / kSpeed);
  TrimResult reference;
  std::string error;
  ASSERT_TRUE(Trim(*model, from_bank, &reference, &error)) << error;
  for (const SteadyCondition* c : {&from_n, &from_rate}) {
    SCOPED_TRACE(c->description);
    EXPECT_NEAR((c->omega_i - from_bank.omega_i).norm(), 0.0, 1e-15);
    EXPECT_NEAR((c->v_i - from_bank.v_i).norm(), 0.0, 1e-15);
    TrimResult trim;
    ASSERT_TRUE(Trim(*model, *c, &trim, &error)) << error;
    EXPECT_LE(trim.residual_max_norm, kTolerance);
    EXPECT_NEAR(trim.load_factor, 2.0, 1e-8);
    EXPECT_LE((test::EigenMatrix(trim.q) - test::EigenMatrix(reference.q))
                  .lpNorm<Eigen::Infinity>(),
              1e-9);
    EXPECT_LE((trim.delta - reference.delta).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

// ---------------------------------------------------------------------------
// Steady roll about the velocity vector.

// omega = p i_1, v = V i_1: the body rates are alpha^T (p, 0, 0), i.e. p
// times the first row of R3(psi) R2(theta) R1(phi) (built here with Eigen
// from the trim's Euler angles), and the gyroscopic moment enters the
// balance.
TEST(Trim, SteadyRollBodyRatesAreAlphaTransposeP) {
  const auto model = A4DModel();
  const double p = 30.0 * kDegree;
  for (double phi : {0.0, 40.0 * kDegree, 135.0 * kDegree, -100.0 * kDegree}) {
    SCOPED_TRACE("phi = " + std::to_string(phi / kDegree) + " deg");
    const SteadyCondition condition = SteadyRoll(kSpeed, p, phi);
    TrimResult trim;
    std::string error;
    ASSERT_TRUE(Trim(*model, condition, &trim, &error)) << error;
    EXPECT_TRUE(trim.converged);
    EXPECT_LE(trim.residual_max_norm, kTolerance);
    EXPECT_LE(trim.iterations, 10);
    const Eigen::Vector3d& e = trim.euler;
    EXPECT_NEAR(Wrap(e[0] - phi), 0.0, 1e-10);
    const Eigen::Matrix3d alpha =
        (Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    EXPECT_LE((alpha - test::EigenMatrix(trim.q)).lpNorm<Eigen::Infinity>(),
              1e-12);
    const Eigen::Vector3d rates = alpha.transpose() * Eigen::Vector3d(p, 0, 0);
    EXPECT_LE((trim.omega_b - rates).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_NEAR(trim.omega_b.norm(), p, 1e-12);
    const Balance b = ComputeBalance(*model, condition.v_i, condition.omega_i,
                                     trim.q, trim.delta);
    EXPECT_LE(b.scaled_max_norm, 1e-9);
    // A steady roll needs aileron against the roll damping Clp.
    EXPECT_GT(std::abs(trim.delta[0]), 0.1 * kDegree);
  }
}

// SolveTrim's plain Newton (TrimOptions::newton: 7 x 7, backtracking)
// lands on the root that Ceres's Levenberg-Marquardt finds on the same
// residuals from the same start (SolveTrim's default route, and its route
// where Newton does not converge): level flight, a 60 deg turn, steady
// rolls.
TEST(Trim, NewtonTrimEqualsTheCeresSolveOfTheSameResiduals) {
  const auto model = A4DModel();
  const SteadyCondition conditions[] = {
      LevelFlight(kSpeed, 0.0), LevelFlight(kSpeed, 10.0 * kDegree),
      CoordinatedTurnFromBank(kSpeed, 60.0 * kDegree),
      SteadyRoll(kSpeed, 30.0 * kDegree, 135.0 * kDegree),
      SteadyRoll(kSpeed, -60.0 * kDegree, -40.0 * kDegree)};
  for (const SteadyCondition& condition : conditions) {
    SCOPED_TRACE(condition.description);
    TrimResult trim;
    DefaultTrimGuess(condition, &trim.q, &trim.delta);
    TrimOptions newton;
    newton.newton = true;
    std::string error;
    ASSERT_TRUE(SolveTrim(*model, condition, newton, &trim, &error)) << error;
    EXPECT_LE(trim.residual_max_norm, kTolerance);
    EXPECT_LE(trim.iterations, 10);

    Eigen::Vector4d q, delta;
    DefaultTrimGuess(condition, &q, &delta);
    ceres::Problem problem;
    problem.AddParameterBlock(q.data(), 4, new ceres::QuaternionManifold);
    problem.AddParameterBlock(delta.data(), 4);
    problem.AddResidualBlock(
        model->CreateTrimEquilibrium(condition.v_i, condition.omega_i), nullptr,
        q.data(), delta.data());
    problem.AddResidualBlock(condition.make_piloting(model->scales()), nullptr,
                             q.data());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.function_tolerance = 1e-16;
    options.gradient_tolerance = 1e-16;
    options.parameter_tolerance = 1e-16;
    options.max_num_iterations = 100;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    ASSERT_LE(summary.final_cost, 1e-24) << summary.BriefReport();
    q.normalize();
    // The same rotation (the sign of q is free) and the same controls.
    EXPECT_NEAR(std::abs(q.dot(trim.q)), 1.0, 1e-12);
    EXPECT_LE((delta - trim.delta).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

// ---------------------------------------------------------------------------
// The tentative solution of the paper maneuvers: every node trims.

double PaperRollAngle(double t, double period) {  // docs/method.md section 5
  const double a = kPi * t / period;
  return (2.0 * kPi / 16.0) * (std::cos(3 * a) - 9 * std::cos(a) + 8);
}
double PaperRollRate(double t, double period) {
  const double a = kPi * t / period;
  return (2.0 * kPi / 16.0) * (kPi / period) *
         (9 * std::sin(a) - 3 * std::sin(3 * a));
}

struct PaperCase {
  const char* name;
  double period;
};

TEST(Trim, PaperManeuversTrimAtEveryNode) {
  const auto model = A4DModel();
  const AircraftData aircraft = test::A4DAircraftData();
  const double radius = 50.0 * 0.3048, pitch = 7608.0 * 0.3048;
  for (const PaperCase& c :
       {PaperCase{"straight_roll", 6.0}, PaperCase{"helicoidal_roll", 12.0}}) {
    const ManeuverInfo* info = FindManeuver(c.name);
    ASSERT_NE(info, nullptr) << c.name;
    const std::unique_ptr<Maneuver> maneuver = info->make(*model, c.period);
    const double T = c.period;
    const bool helix = std::string(c.name) == "helicoidal_roll";
    for (int n : {61, 101}) {
      SCOPED_TRACE(std::string(c.name) + ", n = " + std::to_string(n));
      const std::vector<double> t = UniformGrid(T, n);
      TentativeSolution tentative;
      std::string error;
      ASSERT_TRUE(BuildTentativeSolution(*model, *maneuver, t, TrimOptions(),
                                         &tentative, &error))
          << error;
      ASSERT_EQ(static_cast<int>(tentative.trims.size()), n);
      int sum = 0, max = 0;
      double worst_balance = 0, worst_piloting = 0;
      for (int j = 0; j < n; ++j) {
        const TrimResult& trim = tentative.trims[j];
        EXPECT_TRUE(trim.converged) << "node " << j + 1;
        EXPECT_LE(trim.residual_max_norm, kTolerance) << "node " << j + 1;
        EXPECT_LE(trim.iterations, 6) << "node " << j + 1;
        sum += trim.iterations;
        max = std::max(max, trim.iterations);
        // The reference steady flight, in closed form.
        Eigen::Vector3d v_i, omega_i;
        double piloting;
        if (helix) {
          const double chi_dot = 2 * kPi / T, chi = chi_dot * t[j];
          v_i << pitch / T, -radius * chi_dot * std::sin(chi),
              radius * chi_dot * std::cos(chi);
          omega_i << chi_dot, 0, 0;
          const Eigen::Vector3d e0 =
              Eigen::AngleAxisd(chi, Eigen::Vector3d::UnitX()) *
              Eigen::Vector3d::UnitZ();
          piloting = test::EigenMatrix(trim.q).col(1).dot(e0);
        } else {
          v_i << aircraft.airspeed, 0, 0;
          omega_i << PaperRollRate(t[j], T), 0, 0;
          const Eigen::Vector4d q = trim.q.normalized();
          const Eigen::Vector3d euler = QuaternionToEuler321(q.data());
          piloting = Wrap(euler[0] - PaperRollAngle(t[j], T));
        }
        worst_piloting = std::max(worst_piloting, std::abs(piloting));
        const Balance b =
            ComputeBalance(*model, v_i, omega_i, trim.q, trim.delta);
        worst_balance = std::max(worst_balance, b.scaled_max_norm);
      }
      EXPECT_LE(worst_piloting, 1e-10);
      EXPECT_LE(worst_balance, 1e-9);
      EXPECT_EQ(tentative.trim_iterations_max, max);
      EXPECT_DOUBLE_EQ(tentative.trim_iterations_mean,
                       static_cast<double>(sum) / n);
      EXPECT_LE(tentative.trim_iterations_max, 6);
      EXPECT_GE(tentative.trim_iterations_mean, 1.0);
      std::printf(
          "%s n = %d: trim iterations mean %.3f, max %d; worst hand-computed "
          "balance %.2e, piloting %.2e\n",
          c.name, n, tentative.trim_iterations_mean,
          tentative.trim_iterations_max, worst_balance, worst_piloting);
    }
  }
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
}  // namespace ifd
