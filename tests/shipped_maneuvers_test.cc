// The maneuver files of data/maneuvers (the contract of every shipped file):
// each loads and poses its problem, converges from the trims, and the
// continuous 6-DOF flight of its controls (ValidateByFlying, an independent
// integrator) deviates from the inverse trajectory by an amount that falls
// about 4x when n doubles (second order). The steady coordinated turn's
// discrete solution is the same on every element and tends to the
// steady-turn trim at second order.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "maneuvers/maneuver_file.h"
#include "src/force_laws.h"
#include "src/inverse.h"
#include "src/trim.h"
#include "src/validation.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace {

const AircraftModel& A4D() { return test::A4DModelFromFile(); }

std::string Path(const std::string& name) {
  return std::string(IFD_SOURCE_DIR) + "/data/maneuvers/" + name + ".yaml";
}

std::unique_ptr<Maneuver> Load(const std::string& name) {
  std::string error;
  std::unique_ptr<ManeuverFile> file = ManeuverFile::Load(Path(name), &error);
  EXPECT_NE(file, nullptr) << error;
  if (file == nullptr) return nullptr;
  std::unique_ptr<Maneuver> m = file->Make(A4D(), 0, &error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

bool Solve(const Maneuver& m, int n, InverseSolution* solution) {
  InverseOptions options;
  options.print_iterations = false;
  std::string error;
  if (!SolveInverse(A4D(), m, n, options, solution, &error)) {
    ADD_FAILURE() << error;
    return false;
  }
  EXPECT_TRUE(solution->converged) << solution->ceres_message;
  return solution->converged;
}

std::vector<std::string> ShippedFiles() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(IFD_SOURCE_DIR) + "/data/maneuvers")) {
    if (entry.path().extension() == ".yaml") {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedManeuver : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedManeuver, ConvergesAndFliesAtSecondOrder) {
  const std::unique_ptr<Maneuver> m = Load(GetParam());
  ASSERT_NE(m, nullptr);
  double previous = 0;
  for (int n : {241, 481}) {
    InverseSolution solution;
    ASSERT_TRUE(Solve(*m, n, &solution));
    EXPECT_LE(solution.iterations, 6);
    ValidationReport report;
    std::string error;
    ASSERT_TRUE(ValidateByFlying(A4D(), solution.trajectory, &report, &error))
        << error;
    EXPECT_LE(report.direct.max_position, 1e-5);
    const double d = report.continuous.max_position;
    std::printf(
        "%s n = %d: %d iterations, continuous deviation %.4e m, "
        "%.4e deg%s\n",
        GetParam().c_str(), n, solution.iterations, d,
        report.continuous.max_attitude * 180 / 3.141592653589793,
        previous > 0 ? (", ratio " + std::to_string(previous / d)).c_str()
                     : "");
    if (previous > 0) {
      // dt ratio 481/241: second order gives 3.98. (At 61 -> 121 the
      // quintic transitions are not yet asymptotic: 3.3 and 5.5.)
      EXPECT_GT(previous / d, 3.5);
      EXPECT_LT(previous / d, 4.5);
    }
    previous = d;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryShippedFile, ShippedManeuver,
                         ::testing::ValuesIn(ShippedFiles()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param;
                         });

// The coordinated turn is steady: every element has the same controls, and
// they tend to those of the steady-turn trim (v = V i_1, omega = 2 pi / T
// i_3, zero sideslip) at second order in dt.
TEST(CoordinatedTurn, DiscreteSolutionIsSteadyAndTendsToTheTrim) {
  const std::unique_ptr<Maneuver> m = Load("coordinated_turn");
  ASSERT_NE(m, nullptr);
  const double V = A4D().reference_speed(), T = m->period();
  TrimResult trim;
  const SteadyCondition turn = CoordinatedTurnFromRate(V, 2 * M_PI / T);
  DefaultTrimGuess(turn, &trim.q, &trim.delta);
  std::string error;
  ASSERT_TRUE(SolveTrim(A4D(), turn, TrimOptions(), &trim, &error)) << error;
  double previous = 0;
  for (int n : {31, 61, 121}) {
    InverseSolution solution;
    ASSERT_TRUE(Solve(*m, n, &solution));
    const std::vector<ElementVector>& e = solution.trajectory.elements;
    double spread = 0, error_to_trim = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector4d d = e[i].segment<4>(ElementLayout::kDelta);
      spread = std::max(spread, (d - e[0].segment<4>(ElementLayout::kDelta))
                                    .lpNorm<Eigen::Infinity>());
      error_to_trim =
          std::max(error_to_trim, (d - trim.delta).lpNorm<Eigen::Infinity>());
    }
    EXPECT_LE(spread, 1e-9) << "n = " << n;
    const Eigen::Vector4d d = e[0].segment<4>(ElementLayout::kDelta);
    std::printf(
        "coordinated_turn n = %d: aileron %.6f elevator %.6f rudder %.6f deg "
        "throttle %.6f; spread %.1e; |delta - trim| %.4e%s\n",
        n, d[0] * 180 / M_PI, d[1] * 180 / M_PI, d[2] * 180 / M_PI, d[3],
        spread, error_to_trim,
        previous > 0
            ? (", ratio " + std::to_string(previous / error_to_trim)).c_str()
            : "");
    if (previous > 0) {
      EXPECT_GT(previous / error_to_trim, 3.5);  // (2n+-1)/n squared ~ 3.9
      EXPECT_LT(previous / error_to_trim, 4.5);
    }
    previous = error_to_trim;
  }
  std::printf(
      "trim: aileron %.6f elevator %.6f rudder %.6f deg throttle %.6f\n",
      trim.delta[0] * 180 / M_PI, trim.delta[1] * 180 / M_PI,
      trim.delta[2] * 180 / M_PI, trim.delta[3]);
}

}  // namespace
}  // namespace ifd
