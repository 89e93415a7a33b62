// The direct problem's per-element stop is scale-aware: with a
// fixed 1e-12 the round-off of the position term, eps |x| / (V dt), exceeded
// it after about 11 s of flight at 1 ms steps (or at once far from the
// origin). RoundoffFloor raises the stop to what doubles can reach; the
// tolerance asked for still holds where it can be met.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/direct/direct.h"
#include "ifd/model/force_laws.h"
#include "ifd/trim/trim.h"

namespace ifd {
namespace direct_tolerance_test {
namespace {

using ::testing::HasSubstr;

class DirectToleranceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(LoadAircraftModel(IFD_SOURCE_DIR "/data/aircraft/a4d.yaml",
                                  &model_, &error))
        << error;
    const SteadyCondition level = LevelFlight(model_->reference_speed(), 0.0);
    DefaultTrimGuess(level, &trim_.q, &trim_.delta);
    ASSERT_TRUE(SolveTrim(*model_, level, TrimOptions(), &trim_, &error))
        << error;
  }

  // Level flight from x0 over n elements of dt with the trim's controls.
  bool Fly(const Eigen::Vector3d& x0, int n, double dt, double tolerance,
           Trajectory* trajectory, DirectReport* report, std::string* error) {
    std::vector<double> t(n + 1);
    for (int j = 0; j <= n; ++j) t[j] = j * dt;
    const std::vector<Eigen::Vector4d> controls(n, trim_.delta);
    const NodeState initial =
        MakeNodeState(model_->body(), trim_.q, x0, trim_.v_b, trim_.omega_b);
    DirectOptions options;
    options.tolerance = tolerance;
    return SolveDirect(*model_, t, controls, initial, options, trajectory,
                       report, error);
  }

  std::unique_ptr<AircraftModel> model_;
  TrimResult trim_;
};

TEST_F(DirectToleranceTest, RoundoffFloorGrowsWithTheDistanceOverTheStep) {
  const NodeState at_origin =
      MakeNodeState(model_->body(), trim_.q, Eigen::Vector3d::Zero(), trim_.v_b,
                    trim_.omega_b);
  NodeState far = at_origin;
  far.x = Eigen::Vector3d(5e6, 0, 0);
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LT(RoundoffFloor(model_->scales(), 1e-3, at_origin), 1e-12);
  const double expected =
      kRoundoffUlps * eps * 5e6 / (model_->reference_speed() * 1e-3);
  EXPECT_NEAR(RoundoffFloor(model_->scales(), 1e-3, far), expected,
              1e-12 * expected);
}

TEST_F(DirectToleranceTest, FarFromTheOriginTheMarchConverges) {
  // eps * 5e6 m / (193 m/s * 1 ms) = 5.7e-9: the old fixed 1e-12 failed on
  // element 1.
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  ASSERT_TRUE(Fly(Eigen::Vector3d(5e6, 0, 0), 20, 1e-3, 1e-12, &trajectory,
                  &report, &error))
      << error;
  EXPECT_GT(report.max_tolerance, 1e-12);
  // Still level flight at the trim speed: the stop is meaningful.
  const double flown = trajectory.nodes.back().x[0] - 5e6;
  EXPECT_NEAR(flown, 20 * 1e-3 * model_->reference_speed(), 1e-6);
}

TEST_F(DirectToleranceTest, LongRunAtMillisecondStepsConverges) {
  // 15 s at 1 ms: beyond the 11 s where the fixed stop failed.
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  ASSERT_TRUE(Fly(Eigen::Vector3d::Zero(), 15000, 1e-3, 1e-12, &trajectory,
                  &report, &error))
      << error;
  EXPECT_LE(report.max_residual_norm, report.max_tolerance);
}

TEST_F(DirectToleranceTest, TheToleranceAskedForHoldsNearTheOrigin) {
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  // Over 10 elements of 10 ms the floor stays below 64 eps * 10 = 1.4e-13.
  ASSERT_TRUE(Fly(Eigen::Vector3d::Zero(), 10, 1e-2, 1e-12, &trajectory,
                  &report, &error))
      << error;
  EXPECT_LE(report.max_residual_norm, 1e-12);
  EXPECT_DOUBLE_EQ(report.max_tolerance, 1e-12);
}

TEST_F(DirectToleranceTest, AnUnevaluableStartIsNamedAsSuch) {
  std::vector<double> t = {0, 0.01, 0.02};
  const std::vector<Eigen::Vector4d> controls(2, trim_.delta);
  const NodeState at_rest =
      MakeNodeState(model_->body(), trim_.q, Eigen::Vector3d::Zero(),
                    Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  EXPECT_FALSE(SolveDirect(*model_, t, controls, at_rest, DirectOptions(),
                           &trajectory, &report, &error));
  EXPECT_THAT(error, HasSubstr("starting point cannot be evaluated")) << error;
}

}  // namespace
}  // namespace direct_tolerance_test
}  // namespace ifd
