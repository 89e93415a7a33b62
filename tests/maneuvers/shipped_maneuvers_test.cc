// The maneuver files of data/maneuvers (the contract of every shipped file):
// each loads and poses its problem for its aircraft (the A-4D, or the one
// its `aircraft:` key names: the Bo105 files), converges from the trims,
// and the continuous 6-DOF flight of its controls (ValidateByFlying, an
// independent integrator) deviates from the inverse trajectory by an amount
// that falls about 4x when n doubles (second order). The steady turns'
// discrete solutions (the A-4D's coordinated turn, the Bo105's turn) are
// the same on every element and tend to the steady-turn trim at second
// order.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/core/rotation.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/trim.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace shipped_maneuvers_test {
namespace {

const AircraftModel& A4D() { return test::A4DModelFromFile(); }

const AircraftModel& Bo105() { return test::Bo105ModelFromFile(); }

std::string Path(const std::string& name) {
  return std::string(IFD_SOURCE_DIR) + "/data/maneuvers/" + name + ".yaml";
}

// The aircraft a file is written for: its aircraft: key, else the A-4D.
const AircraftModel* ModelFor(const ManeuverFile& file) {
  if (file.aircraft().empty()) return &A4D();
  if (file.aircraft() == "bo105") return &Bo105();
  ADD_FAILURE() << "no test model for aircraft " << file.aircraft();
  return nullptr;
}

std::unique_ptr<Maneuver> Load(const std::string& name,
                               const AircraftModel** model = nullptr) {
  std::string error;
  std::unique_ptr<ManeuverFile> file = ManeuverFile::Load(Path(name), &error);
  EXPECT_NE(file, nullptr) << error;
  if (file == nullptr) return nullptr;
  const AircraftModel* aircraft = ModelFor(*file);
  if (aircraft == nullptr) return nullptr;
  if (model != nullptr) *model = aircraft;
  std::unique_ptr<Maneuver> m = file->Make(*aircraft, 0, &error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

// Over the elements of a steady solution: the largest change of the
// controls from element 1's (a steady turn's are all equal), and the
// largest distance of the controls from the trim's.
std::pair<double, double> SpreadAndErrorToTrim(const Trajectory& trajectory,
                                               const Eigen::Vector4d& trim) {
  double spread = 0, error_to_trim = 0;
  for (int i = 0; i < trajectory.num_elements(); ++i) {
    const Eigen::Vector4d d = trajectory.controls(i);
    spread = std::max(spread,
                      (d - trajectory.controls(0)).lpNorm<Eigen::Infinity>());
    error_to_trim =
        std::max(error_to_trim, (d - trim).lpNorm<Eigen::Infinity>());
  }
  return {spread, error_to_trim};
}

bool Solve(const AircraftModel& model, const Maneuver& m, int n,
           InverseSolution* solution) {
  InverseOptions options;
  options.print_iterations = false;
  std::string error;
  if (!SolveInverse(model, m, n, options, solution, &error)) {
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
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> m = Load(GetParam(), &model);
  ASSERT_NE(m, nullptr);
  double previous = 0;
  // The Bo105 files are asymptotic earlier (ratios 3.9-4.2 from 121 to 241;
  // the hover sidestep 4.6 from 61 to 121) and cost more per element.
  const bool bo105 = model == &Bo105();
  for (int n :
       bo105 ? std::vector<int>{121, 241} : std::vector<int>{241, 481}) {
    InverseSolution solution;
    ASSERT_TRUE(Solve(*model, *m, n, &solution));
    EXPECT_LE(solution.iterations, 6);
    ValidationReport report;
    std::string error;
    ASSERT_TRUE(ValidateByFlying(*model, solution.trajectory, &report, &error))
        << error;
    // The direct problem reproduces the solution to the solve's residual:
    // 1e-5 m, or 1e-8 of a long path's extent (the 30 s acceleration's
    // 5 km).
    const Trajectory& t = solution.trajectory;
    const double extent = (t.nodes.back().x - t.nodes.front().x).norm();
    EXPECT_LE(report.direct.max_position, std::max(1e-5, 1e-8 * extent));
    const double d = report.continuous.max_position;
    std::printf(
        "%s n = %d: %d iterations, continuous deviation %.4e m, "
        "%.4e deg%s\n",
        GetParam().c_str(), n, solution.iterations, d,
        report.continuous.max_attitude * 180 / 3.141592653589793,
        previous > 0 ? (", ratio " + std::to_string(previous / d)).c_str()
                     : "");
    if (previous > 0) {
      // dt ratio 481/241: second order gives 3.98 (241/121: 3.97). (At
      // 61 -> 121 the A-4D's quintic transitions are not yet asymptotic:
      // 3.3 and 5.5.)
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
    ASSERT_TRUE(Solve(A4D(), *m, n, &solution));
    const std::vector<ElementVector>& e = solution.trajectory.elements;
    const auto [spread, error_to_trim] =
        SpreadAndErrorToTrim(solution.trajectory, trim.delta);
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

// The trimmed level turn at bank phi and zero sideslip: its turn rate, by a
// secant iteration on the rate of CoordinatedTurnFromRate (whose trim has
// zero sideslip and gives the bank that holds the rate).
double TrimmedTurnRate(double V, double bank) {
  auto bank_at = [&](double rate) {
    TrimResult trim;
    const SteadyCondition turn = CoordinatedTurnFromRate(V, rate);
    DefaultTrimGuess(turn, &trim.q, &trim.delta);
    std::string error;
    EXPECT_TRUE(SolveTrim(A4D(), turn, TrimOptions(), &trim, &error)) << error;
    return trim.euler[0];
  };
  double r0 = 9.80665 * std::tan(bank) / V, r1 = 1.01 * r0;
  double f0 = bank_at(r0) - bank, f1 = bank_at(r1) - bank;
  for (int k = 0; k < 20 && std::abs(f1) > 1e-14; ++k) {
    const double r2 = r1 - f1 * (r1 - r0) / (f1 - f0);
    r0 = r1, f0 = f1;
    r1 = r2, f1 = bank_at(r1) - bank;
  }
  EXPECT_LT(std::abs(f1), 1e-12);
  return r1;
}

// The turn of 60 deg bank at the reference speed with the period an
// unknown (docs/method.md section 4.3): the period found tends to 2 pi over
// the trimmed turn rate at that bank and speed at second order, the
// solution is steady, and it has the bank, airspeed and heading phase it
// was given.
TEST(CoordinatedTurnUnknownPeriod, FindsThePeriodOfTheTrimmedTurn) {
  const std::unique_ptr<Maneuver> m = Load("coordinated_turn_unknown_period");
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->period_unknown());
  EXPECT_EQ(m->period(), 65.0);  // the first guess
  const double V = A4D().reference_speed();
  const double T_trim = 2 * M_PI / TrimmedTurnRate(V, 60 * M_PI / 180);
  double previous = 0;
  for (int n : {31, 61, 121}) {
    InverseSolution solution;
    ASSERT_TRUE(Solve(A4D(), *m, n, &solution));
    const Trajectory& traj = solution.trajectory;
    const double T = traj.t.back() - traj.t.front();
    EXPECT_NEAR(traj.t[1], T / n, 1e-12 * T);  // the grid of the period found
    double spread = 0;
    for (int i = 0; i < n; ++i) {
      spread = std::max(spread, (traj.elements[i] - traj.elements[0])
                                    .segment<4>(ElementLayout::kDelta)
                                    .lpNorm<Eigen::Infinity>());
      const Eigen::Vector3d euler =
          QuaternionToEuler321(traj.nodes[i].q.data());
      EXPECT_NEAR(euler[0], 60 * M_PI / 180, 1e-9);
      EXPECT_NEAR(traj.elements[i].segment<3>(ElementLayout::kVelocity).norm(),
                  V, 1e-7 * V);
    }
    EXPECT_NEAR(QuaternionToEuler321(traj.nodes[0].q.data())[2], 0.0, 1e-9);
    EXPECT_LE(spread, 1e-9) << "n = " << n;
    const double error = std::abs(T - T_trim);
    std::printf(
        "coordinated_turn_unknown_period n = %d: %d iterations, T = %.9f s "
        "(trim %.9f s), |T - T_trim| %.4e s%s\n",
        n, solution.iterations, T, T_trim, error,
        previous > 0 ? (", ratio " + std::to_string(previous / error)).c_str()
                     : "");
    if (previous > 0) {
      EXPECT_GT(previous / error, 3.5);  // (2n+-1)/n squared ~ 3.9
      EXPECT_LT(previous / error, 4.5);
    }
    previous = error;
  }
}

// The same problem solved by the sparse-LU Newton is refused: only the
// Ceres solver takes the period block.
TEST(CoordinatedTurnUnknownPeriod, NewtonLuRefusesTheUnknownPeriod) {
  const std::unique_ptr<Maneuver> m = Load("coordinated_turn_unknown_period");
  ASSERT_NE(m, nullptr);
  InverseOptions options;
  options.print_iterations = false;
  options.solver = "newton_lu";
  InverseSolution solution;
  std::string error;
  EXPECT_FALSE(SolveInverse(A4D(), *m, 31, options, &solution, &error));
  EXPECT_NE(error.find("--solver=newton_lu: maneuver "
                       "coordinated_turn_unknown_period has an unknown "
                       "period, which only the Ceres solver"),
            std::string::npos)
      << error;
}

// The Bo105's steady level turn (data/maneuvers/bo105_turn.yaml: 60 kn,
// turn rate g tan(30 deg) / V, zero sideslip) is the helicopter analogue:
// the same controls on every element, tending at second order in dt to the
// steady-turn trim (ifd --problem=trim --maneuver=turn with the rate),
// which is solved here from the helicopter's own start.
TEST(Bo105Turn, DiscreteSolutionIsSteadyAndTendsToTheTrim) {
  const AircraftModel* model = nullptr;
  const std::unique_ptr<Maneuver> m = Load("bo105_turn", &model);
  ASSERT_NE(m, nullptr);
  const double V = 60 * 1852.0 / 3600, T = m->period();
  EXPECT_NEAR(T, 2 * M_PI * V / (9.80665 * std::tan(M_PI / 6)), 1e-6);
  TrimResult trim;
  const SteadyCondition turn = CoordinatedTurnFromRate(V, 2 * M_PI / T);
  DefaultTrimGuess(*model, turn, &trim.q, &trim.delta);
  std::string error;
  ASSERT_TRUE(SolveTrim(*model, turn, TrimOptions(), &trim, &error)) << error;
  double previous = 0;
  for (int n : {31, 61, 121}) {
    InverseSolution solution;
    ASSERT_TRUE(Solve(*model, *m, n, &solution));
    EXPECT_LE(solution.iterations, 4);
    const std::vector<ElementVector>& e = solution.trajectory.elements;
    const auto [spread, error_to_trim] =
        SpreadAndErrorToTrim(solution.trajectory, trim.delta);
    EXPECT_LE(spread, 1e-9) << "n = " << n;
    const Eigen::Vector4d d = e[0].segment<4>(ElementLayout::kDelta);
    std::printf(
        "bo105_turn n = %d: collective %.6f long. cyclic %.6f lat. cyclic "
        "%.6f tail rotor %.6f deg; %d iterations; spread %.1e; "
        "|delta - trim| %.4e deg%s\n",
        n, d[0] * 180 / M_PI, d[1] * 180 / M_PI, d[2] * 180 / M_PI,
        d[3] * 180 / M_PI, solution.iterations, spread,
        error_to_trim * 180 / M_PI,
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
      "trim: collective %.6f long. cyclic %.6f lat. cyclic %.6f tail rotor "
      "%.6f deg\n",
      trim.delta[0] * 180 / M_PI, trim.delta[1] * 180 / M_PI,
      trim.delta[2] * 180 / M_PI, trim.delta[3] * 180 / M_PI);
}

}  // namespace
}  // namespace shipped_maneuvers_test
}  // namespace ifd
