// What the end-to-end tests of the periodic inverse problem share
// (inverse_test.cc and the test files beside it, see inverse_test.cc): the
// reference maneuvers of docs/method.md section 5 written out, the A-4D,
// the solves (cached, once per test binary), and the independent checks of
// a solution.
#ifndef IFD_TESTS_INVERSE_INVERSE_CHECKS_H_
#define IFD_TESTS_INVERSE_INVERSE_CHECKS_H_

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "glog/logging.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/core/trajectory.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/force_laws.h"
#include "ifd/solvers/solver_util.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace test {

// The reference maneuvers of docs/method.md section 5, written out here.
inline constexpr double kRollPeriod = 6.0;             // T [s]
inline constexpr double kRollSpeed = 634.0 * kFoot;    // V [m/s]
inline constexpr double kHelixPeriod = 12.0;           // T [s]
inline constexpr double kHelixRadius = 50.0 * kFoot;   // R [m]
inline constexpr double kHelixPitch = 7608.0 * kFoot;  // p [m]
inline constexpr double kTwoPi = 2.0 * kPi;

// phi(t) = (2 pi / 16) (cos(3 pi t / T) - 9 cos(pi t / T) + 8).
inline double RollLaw(double t) {
  const double a = kPi * t / kRollPeriod;
  return kTwoPi / 16.0 * (std::cos(3.0 * a) - 9.0 * std::cos(a) + 8.0);
}

// x(t) = ((p / T) t, R cos chi, R sin chi), chi = 2 pi t / T.
inline Eigen::Vector3d HelixPosition(double t) {
  const double chi = kTwoPi * t / kHelixPeriod;
  return Eigen::Vector3d(kHelixPitch / kHelixPeriod * t,
                         kHelixRadius * std::cos(chi),
                         kHelixRadius * std::sin(chi));
}

// e_0 = R(chi i_1) i_3, by Eigen.
inline Eigen::Vector3d HelixWingNormal(double t) {
  const double chi = kTwoPi * t / kHelixPeriod;
  return Eigen::AngleAxisd(chi, Eigen::Vector3d::UnitX()) *
         Eigen::Vector3d::UnitZ();
}

// Sign-invariant rotation angle between two [w, x, y, z] quaternions (Eigen).
inline double RotationAngle(const Eigen::Vector4d& a,
                            const Eigen::Vector4d& b) {
  return test::FromWxyz(a).normalized().angularDistance(
      test::FromWxyz(b).normalized());
}

// Wrapped difference a - b in [-pi, pi].
inline double AngleDifference(double a, double b) {
  return std::remainder(a - b, kTwoPi);
}

inline const AircraftModel& A4DModel() {
  static const std::unique_ptr<AircraftModel> model =
      MakeLinearAircraftModel(test::A4DAircraftData());
  return *model;
}

inline std::unique_ptr<Maneuver> MakeManeuver(const std::string& name) {
  const ManeuverInfo* info = FindManeuver(name);
  CHECK(info != nullptr) << name;
  const double period = name == "straight_roll" ? kRollPeriod : kHelixPeriod;
  return info->make(A4DModel(), period);
}

inline InverseOptions QuietOptions() {
  InverseOptions options;
  options.print_iterations = false;
  return options;
}

struct SolveOutcome {
  bool ok = false;
  std::string error;
  InverseSolution solution;
};

inline SolveOutcome Solve(const std::string& maneuver_name, int n,
                          const InverseOptions& options) {
  SolveOutcome outcome;
  const std::unique_ptr<Maneuver> maneuver = MakeManeuver(maneuver_name);
  outcome.ok = SolveInverse(A4DModel(), *maneuver, n, options,
                            &outcome.solution, &outcome.error);
  return outcome;
}

// Solutions with the default (quiet) options, solved once per test binary.
inline const SolveOutcome& Cached(const std::string& maneuver_name, int n) {
  static std::map<std::pair<std::string, int>, SolveOutcome> cache;
  const auto key = std::make_pair(maneuver_name, n);
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache.emplace(key, Solve(maneuver_name, n, QuietOptions())).first;
  }
  return it->second;
}

// The iteration history, for failure messages.
inline std::string HistoryString(const InverseSolution& solution) {
  std::string out = "\n  iter         cost      |r|_inf       |step| accepted";
  char line[120];
  for (const IterationRecord& r : solution.history) {
    std::snprintf(line, sizeof(line), "\n  %4d %12.4e %12.4e %12.4e %d",
                  r.iteration, r.cost, r.residual_max_norm, r.step_norm,
                  r.step_accepted ? 1 : 0);
    out += line;
  }
  return out;
}

#define ASSERT_CONVERGED(outcome)                           \
  do {                                                      \
    ASSERT_TRUE((outcome).ok) << (outcome).error;           \
    ASSERT_TRUE((outcome).solution.converged)               \
        << (outcome).solution.ceres_message << ", |r|_inf " \
        << (outcome).solution.final_residual_max_norm       \
        << ::ifd::test::HistoryString((outcome).solution);  \
  } while (0)

// Scaled residual max-norm of a trajectory, on a freshly assembled problem.
inline double IndependentResidual(const std::string& maneuver_name,
                                  const Trajectory& trajectory) {
  Trajectory copy = trajectory;
  const std::unique_ptr<Maneuver> maneuver = MakeManeuver(maneuver_name);
  std::string error;
  std::unique_ptr<PeriodicProblem> problem =
      PeriodicProblem::Create(A4DModel(), *maneuver, &copy, &error);
  CHECK(problem != nullptr) << error;
  return ResidualMaxNorm(problem->problem());
}

// Max |a - b| over the controls (aileron, elevator, rudder, throttle) and
// the node positions of two trajectories on the same grid.
inline double MaxControlDifference(const Trajectory& a, const Trajectory& b) {
  double d = 0;
  for (int i = 0; i < a.num_elements(); ++i) {
    d = std::max(d, (a.controls(i) - b.controls(i)).lpNorm<Eigen::Infinity>());
  }
  return d;
}
inline double MaxPositionDifference(const Trajectory& a, const Trajectory& b) {
  double d = 0;
  for (size_t j = 0; j < a.nodes.size(); ++j) {
    d = std::max(d, (a.nodes[j].x - b.nodes[j].x).lpNorm<Eigen::Infinity>());
  }
  return d;
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_INVERSE_INVERSE_CHECKS_H_
