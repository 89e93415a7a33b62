// The trim (src/trim/trim.h) of steady rolls about the velocity vector on
// the A-4D, and SolveTrim's plain Newton against the Ceres solve of the same
// residuals (tests/trim/trim_checks.h).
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
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"
#include "tests/testing/test_util.h"
#include "tests/trim/trim_checks.h"

namespace ifd {
namespace roll_trim_test {
namespace {

using test::A4DModel;
using test::Balance;
using test::ComputeBalance;
using test::kSpeed;
using test::kTolerance;
using test::Trim;
using test::Wrap;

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

}  // namespace
}  // namespace roll_trim_test
}  // namespace ifd
