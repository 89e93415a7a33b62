// The trim (src/trim/trim.h) of coordinated turns on the A-4D, checked
// against the textbook relations n = 1 / cos(mu), Omega = g tan(mu) / V and
// the equilibrium recomputed by hand (tests/trim/trim_checks.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"
#include "tests/testing/test_util.h"
#include "tests/trim/trim_checks.h"

namespace ifd {
namespace turn_trim_test {
namespace {

using test::A4DModel;
using test::Balance;
using test::ComputeBalance;
using test::kG;
using test::kSpeed;
using test::kTolerance;
using test::Trim;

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

}  // namespace
}  // namespace turn_trim_test
}  // namespace ifd
