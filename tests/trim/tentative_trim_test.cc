// The tentative solution of the paper maneuvers (src/trim/tentative.h,
// docs/method.md section 5): every node trims in a few Newton iterations,
// the equilibrium and the piloting conditions checked by hand
// (tests/trim/trim_checks.h).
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
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"
#include "tests/testing/test_util.h"
#include "tests/trim/trim_checks.h"

namespace ifd {
namespace tentative_trim_test {
namespace {

using test::A4DModel;
using test::Balance;
using test::ComputeBalance;
using test::kTolerance;
using test::Wrap;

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

}  // namespace
}  // namespace tentative_trim_test
}  // namespace ifd
