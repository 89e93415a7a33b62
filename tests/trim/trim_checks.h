// What the tests of the trim share (trim_test.cc and the test files beside
// it): the A-4D, the trim from the default start, and the steady-maneuver
// equilibrium recomputed by hand.
#ifndef IFD_TESTS_TRIM_TRIM_CHECKS_H_
#define IFD_TESTS_TRIM_TRIM_CHECKS_H_

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/trim.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace test {

inline constexpr double kG = 9.80665;        // [m/s^2]
inline constexpr double kSpeed = 193.2432;   // V = 634 ft/s [m/s]
inline constexpr double kTolerance = 1e-10;  // scaled residual max-norm

// The A-4D of docs/aircraft.md, linear derivatives.
inline std::unique_ptr<AircraftModel> A4DModel() {
  return MakeLinearAircraftModel(test::A4DAircraftData());
}

// Trims from the default start.
inline bool Trim(const AircraftModel& model, const SteadyCondition& condition,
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

// The balance of a trim (q, delta) at the inertial v_i, omega_i.
inline Balance ComputeBalance(const AircraftModel& model,
                              const Eigen::Vector3d& v_i,
                              const Eigen::Vector3d& omega_i,
                              const Eigen::Vector4d& q,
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

// `angle` wrapped into [-pi, pi].
inline double Wrap(double angle) {
  return std::atan2(std::sin(angle), std::cos(angle));
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TRIM_TRIM_CHECKS_H_
