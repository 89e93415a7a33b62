// Control limits and the soft form (src/periodic/least_squares.h,
// src/solvers/constrained_gauss_newton.h, docs/method.md section 10). Every
// result is checked by an independent route: the limits against the numbers of
// data/aircraft/a4d.yaml, the inactive limits against the unbounded solve,
// the soft form of a nominal specification against the Ceres solve of the
// square system, a control on its limit by flying the controls with the
// direct problem, and the weighting against its closed-form answer (two
// conflicting roll prescriptions meet at the weighted mean, which a
// nominal solve of that mean reproduces).
#include "ifd/periodic/least_squares.h"

#include <cmath>
#include <memory>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/direct/validation.h"
#include "ifd/inverse/inverse.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/files/maneuver_file.h"
#include "ifd/maneuvers/helicoidal_roll.h"
#include "ifd/maneuvers/straight_roll.h"
#include "ifd/model/force_laws.h"
#include "tests/testing/a4d.h"

namespace ifd {
namespace least_squares_test {
namespace {

using ::testing::HasSubstr;

const std::string kA4dPath =
    std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml";

std::unique_ptr<AircraftModel> A4dWithRudderLimit(double degrees) {
  std::unique_ptr<AircraftModel> model;
  std::string error;
  CHECK(LoadAircraftModel(kA4dPath, &model, &error)) << error;
  model->SetControlLimits(2, -degrees * kDegree, degrees * kDegree);
  return model;
}

InverseOptions Quiet() {
  InverseOptions options;
  options.print_iterations = false;
  return options;
}

double MaxControlDifference(const Trajectory& a, const Trajectory& b) {
  double max = 0;
  for (int i = 0; i < a.num_elements(); ++i) {
    max = std::max(max, (a.controls(i) - b.controls(i)).cwiseAbs().maxCoeff());
  }
  return max;
}

// The straight roll (C++ maneuver) with its specification.
std::unique_ptr<Maneuver> StraightRoll(const AircraftModel& model,
                                       const Specification& spec) {
  std::unique_ptr<Maneuver> m = MakeStraightRoll(
      model.reference_speed(), StraightRollMotion::kDefaultPeriod);
  m->set_specification(spec);
  return m;
}

TEST(ControlLimitsTest,
     InactiveLimitsGiveTheUnboundedSolutionInTheSameIterations) {
  const AircraftModel& model = test::A4DModelFromFile();
  Specification free_spec;
  Specification limited;
  limited.limits = {true, true, false, true};  // the straight roll stays inside
  const std::unique_ptr<Maneuver> a = StraightRoll(model, free_spec);
  const std::unique_ptr<Maneuver> b = StraightRoll(model, limited);
  InverseSolution sa, sb;
  std::string error;
  ASSERT_TRUE(SolveInverse(model, *a, 61, Quiet(), &sa, &error)) << error;
  ASSERT_TRUE(SolveInverse(model, *b, 61, Quiet(), &sb, &error)) << error;
  ASSERT_TRUE(sa.converged && sb.converged);
  EXPECT_EQ(sa.iterations, sb.iterations);
  EXPECT_LE(MaxControlDifference(sa.trajectory, sb.trajectory), 1e-10);
  EXPECT_FALSE(sb.soft);
  const std::vector<ControlLimitUse> use =
      FindControlLimitUse(model, limited.limits, sb.trajectory);
  for (int k = 0; k < kNumControls; ++k) {
    EXPECT_EQ(use[k].applied, limited.limits[k]);
    EXPECT_EQ(use[k].seconds_on_lower + use[k].seconds_on_upper, 0.0);
  }
}

TEST(SoftFormTest, ANominalSpecificationGivesTheNominalSolution) {
  // Constrained Gauss-Newton on the soft form against Ceres on the square
  // system: the outputs' deviations vanish and the controls agree.
  const AircraftModel& model = test::A4DModelFromFile();
  Specification soft;
  soft.form = SpecificationForm::kSoft;
  const std::unique_ptr<Maneuver> a = StraightRoll(model, Specification());
  const std::unique_ptr<Maneuver> b = StraightRoll(model, soft);
  InverseSolution sa, sb;
  std::string error;
  ASSERT_TRUE(SolveInverse(model, *a, 31, Quiet(), &sa, &error)) << error;
  ASSERT_TRUE(SolveInverse(model, *b, 31, Quiet(), &sb, &error)) << error;
  ASSERT_TRUE(sb.converged) << sb.ceres_message;
  EXPECT_TRUE(sb.soft);
  EXPECT_LE(MaxControlDifference(sa.trajectory, sb.trajectory), 1e-9);
  EXPECT_LE(sb.dynamics_residual_max_norm, 1e-10);
  ASSERT_EQ(sb.outputs.size(), 2u);
  for (const OutputDeviation& d : sb.outputs) EXPECT_LE(d.max, 1e-9) << d.name;
}

TEST(SoftFormTest, AControlThatWouldExceedItsLimitEndsOnIt) {
  // The straight roll needs 36.4 deg of rudder; limited to 35 deg it flies
  // the closest feasible roll with the rudder on the limit.
  const std::unique_ptr<AircraftModel> model = A4dWithRudderLimit(35.0);
  Specification spec;
  spec.limits = {false, false, true, false};
  const std::unique_ptr<Maneuver> m = StraightRoll(*model, spec);
  InverseSolution s;
  std::string error;
  ASSERT_TRUE(SolveInverse(*model, *m, 31, Quiet(), &s, &error)) << error;
  ASSERT_TRUE(s.converged) << s.ceres_message;
  EXPECT_TRUE(s.soft);
  EXPECT_THAT(s.note, HasSubstr("leaves the control limits"));
  double max_rudder = -1e300;
  for (int i = 0; i < s.trajectory.num_elements(); ++i) {
    max_rudder = std::max(max_rudder, s.trajectory.controls(i)[2]);
  }
  EXPECT_NEAR(max_rudder, 35.0 * kDegree, 1e-14);
  const std::vector<ControlLimitUse> use =
      FindControlLimitUse(*model, spec.limits, s.trajectory);
  EXPECT_GT(use[2].seconds_on_upper, 0.0);
  EXPECT_EQ(use[0].seconds_on_upper, 0.0);
  // Outputs give way, the dynamics do not: the controls flown by the direct
  // problem reproduce the trajectory.
  EXPECT_GT(s.outputs[0].max + s.outputs[1].max, 1e-6);
  EXPECT_LE(s.dynamics_residual_max_norm, 1e-10);
  ValidationReport report;
  ASSERT_TRUE(ValidateByFlying(*model, s.trajectory, &report, &error)) << error;
  EXPECT_LE(report.direct.max_position, 1e-6);
}

// The helicoidal roll needs 1.69 of throttle; limited to 1 (the A-4D
// file's limit) it flies the closest feasible helix: the throttle ends on
// its limit (and never above it), the path gives way by metres, the
// element equations hold and the direct problem flies the controls back
// onto the solution. A rate regularization (100 deg/s) removes the
// element-to-element alternation of the controls that the outputs at the
// nodes do not see (docs/method.md section 10).
TEST(SoftFormTest, TheHelicoidalRollWithinTheThrottleLimit) {
  const AircraftModel& model = test::A4DModelFromFile();
  std::unique_ptr<Maneuver> m = MakeHelicoidalRoll(
      HelicoidalRollMotion::kDefaultRadius, HelicoidalRollMotion::kDefaultPitch,
      HelicoidalRollMotion::kDefaultPeriod);
  Specification spec;
  spec.limits[3] = true;
  spec.rate_regularization.fill(100 * kDegree);
  m->set_specification(spec);
  InverseSolution s;
  std::string error;
  ASSERT_TRUE(SolveInverse(model, *m, 51, Quiet(), &s, &error)) << error;
  ASSERT_TRUE(s.converged) << s.ceres_message;
  EXPECT_TRUE(s.soft);
  double max_throttle = -1e300;
  for (int i = 0; i < s.trajectory.num_elements(); ++i) {
    max_throttle = std::max(max_throttle, s.trajectory.controls(i)[3]);
  }
  EXPECT_NEAR(max_throttle, 1.0, 1e-12);
  const std::vector<ControlLimitUse> use =
      FindControlLimitUse(model, spec.limits, s.trajectory);
  EXPECT_GT(use[3].seconds_on_upper, 3.0);
  EXPECT_EQ(use[3].seconds_on_lower, 0.0);
  ASSERT_EQ(s.outputs.size(), 2u);
  EXPECT_EQ(s.outputs[0].name, "path");
  EXPECT_GT(s.outputs[0].max, 1.0);  // [m]: the path gives way
  EXPECT_LT(s.outputs[0].max, 10.0);
  EXPECT_LE(s.dynamics_residual_max_norm, 1e-10);
  ValidationReport report;
  ASSERT_TRUE(ValidateByFlying(model, s.trajectory, &report, &error)) << error;
  EXPECT_LE(report.direct.max_position, 1e-6);
}

// The straight roll with a second, conflicting roll prescription phi + c
// (reference r2) besides phi (reference r1): the least-squares roll is the
// weighted mean phi + c r1^2 / (r1^2 + r2^2) at every node, and it is
// feasible (a nominal roll law), so the deviations are exactly
// c r1^2 / (r1^2 + r2^2) and c r2^2 / (r1^2 + r2^2).
TEST(SoftFormTest, ConflictingPrescriptionsMeetAtTheWeightedMean) {
  const AircraftModel& model = test::A4DModelFromFile();
  const double T = StraightRollMotion::kDefaultPeriod;
  const double V = model.reference_speed();
  const double c = 3.0 * kDegree, r1 = 1.0 * kDegree, r2 = 2.0 * kDegree;
  const double shift = c * r1 * r1 / (r1 * r1 + r2 * r2);  // 0.6 deg
  auto make = [&](std::vector<double> offsets) {
    auto motion = std::make_shared<StraightRollMotion>(V, T);
    auto m = std::make_unique<Maneuver>(
        "two_rolls", T, std::make_unique<StraightRollMotion>(V, T));
    ConstraintLaws velocity;
    velocity.vector = [V](double) { return Eigen::Vector3d(V, 0, 0); };
    m->AddConstraint(FindConstraintKind("element_velocity")->make(velocity));
    for (double offset : offsets) {
      ConstraintLaws roll;
      roll.scalar = [motion, offset](double t) {
        return motion->RollAngle(t) + offset;
      };
      m->AddConstraint(FindConstraintKind("roll_angle")->make(roll));
    }
    return m;
  };
  std::unique_ptr<Maneuver> soft = make({0.0, c});
  Specification spec;
  spec.form = SpecificationForm::kSoft;
  spec.references = {0.0, r1, r2};  // 0: the default 1 m/s for the velocity
  soft->set_specification(spec);
  const std::unique_ptr<Maneuver> mean = make({shift});
  InverseSolution s_soft, s_mean;
  std::string error;
  ASSERT_TRUE(SolveInverse(model, *soft, 31, Quiet(), &s_soft, &error))
      << error;
  ASSERT_TRUE(s_soft.converged) << s_soft.ceres_message;
  ASSERT_TRUE(SolveInverse(model, *mean, 31, Quiet(), &s_mean, &error))
      << error;
  ASSERT_TRUE(s_mean.converged);
  ASSERT_EQ(s_soft.outputs.size(), 3u);
  EXPECT_LE(s_soft.outputs[0].max, 1e-9);  // the velocity is kept
  EXPECT_NEAR(s_soft.outputs[1].max, shift, 1e-9);
  EXPECT_NEAR(s_soft.outputs[1].rms, shift, 1e-9);
  EXPECT_NEAR(s_soft.outputs[2].max, c - shift, 1e-9);
  EXPECT_NEAR(s_soft.outputs[2].rms, c - shift, 1e-9);
  EXPECT_LE(MaxControlDifference(s_soft.trajectory, s_mean.trajectory), 1e-8);
}

TEST(SoftFormTest, ManeuverFileKeys) {
  const AircraftModel& model = test::A4DModelFromFile();
  const std::string head =
      "name: t\nperiod_s: 6\nelements: 31\nspeed_m_s: aircraft\n"
      "motion:\n  position:\n    - line: {direction: [1, 0, 0]}\n"
      "  roll_deg:\n    - ramp: {change: 360}\n";
  const std::string constraints =
      "constraints:\n  - type: element_velocity\n"
      "  - type: roll_angle\n    reference: 2\n";
  std::string error;
  auto make = [&](const std::string& extra) {
    std::unique_ptr<ManeuverFile> file =
        ManeuverFile::Parse(head + extra + constraints, "m.yaml", ".", &error);
    if (file == nullptr) return std::unique_ptr<Maneuver>();
    return file->Make(model, 0, &error);
  };
  std::unique_ptr<Maneuver> m =
      make("limits: [rudder, throttle]\nform: soft\n");
  ASSERT_NE(m, nullptr) << error;
  const Specification& spec = m->specification();
  EXPECT_EQ(spec.form, SpecificationForm::kSoft);
  EXPECT_FALSE(spec.limits[0]);
  EXPECT_TRUE(spec.limits[2]);
  EXPECT_TRUE(spec.limits[3]);
  ASSERT_EQ(spec.references.size(), 2u);
  EXPECT_EQ(spec.references[0], 0.0);
  EXPECT_DOUBLE_EQ(spec.references[1], 2.0 * kDegree);
  EXPECT_EQ(make("limits: [flaps]\n"), nullptr);
  EXPECT_THAT(error, HasSubstr("m.yaml:10: limits: unknown control 'flaps'"));
  EXPECT_EQ(make("form: hard\n"), nullptr);
  EXPECT_THAT(error, HasSubstr("form: must be nominal or soft"));
  EXPECT_EQ(make("regularization: {rudder_deg: 5}\n"), nullptr);
  EXPECT_THAT(error, HasSubstr("regularization: is a term of the soft form"));
  m = make(
      "form: soft\nregularization: {rudder_deg: 5}\n"
      "regularization_rate: {aileron_deg_s: 20, throttle_s: 0.5}\n");
  ASSERT_NE(m, nullptr) << error;
  EXPECT_DOUBLE_EQ(m->specification().regularization[2], 5 * kDegree);
  EXPECT_DOUBLE_EQ(m->specification().rate_regularization[0], 20 * kDegree);
  EXPECT_DOUBLE_EQ(m->specification().rate_regularization[3], 0.5);
  EXPECT_EQ(m->specification().rate_regularization[1], 0.0);
  EXPECT_EQ(make("regularization_rate: {throttle_s: 0.5}\n"), nullptr);
  EXPECT_THAT(error,
              HasSubstr("regularization_rate: is a term of the soft form"));
  EXPECT_EQ(make("form: soft\nregularization_rate: {throttle: 0.5}\n"),
            nullptr);
  EXPECT_THAT(error, HasSubstr("regularization_rate.throttle: unknown key"));
}

// The regularization terms between their limits, each against what it
// must tend to: a weak one (reference 1e8) leaves the nominal solution; a
// strong rate regularization (1 deg/s) of the throttle makes it constant
// over the cycle (the minimizer of the sum of its squared differences; the
// nominal throttle varies by more than 0.1); the dynamics hold throughout.
TEST(SoftFormTest, RegularizationTendsToItsLimits) {
  const AircraftModel& model = test::A4DModelFromFile();
  const int n = 31;
  InverseSolution nominal;
  std::string error;
  ASSERT_TRUE(SolveInverse(model, *StraightRoll(model, Specification()), n,
                           Quiet(), &nominal, &error))
      << error;
  const auto solve = [&](const Specification& spec, InverseSolution* s) {
    ASSERT_TRUE(
        SolveInverse(model, *StraightRoll(model, spec), n, Quiet(), s, &error))
        << error;
    ASSERT_TRUE(s->converged) << s->ceres_message;
    EXPECT_LE(s->dynamics_residual_max_norm, 1e-10);
  };
  Specification weak;
  weak.form = SpecificationForm::kSoft;
  weak.regularization.fill(1e8 * kDegree);
  weak.rate_regularization.fill(1e8 * kDegree);
  InverseSolution a;
  solve(weak, &a);
  EXPECT_LE(MaxControlDifference(a.trajectory, nominal.trajectory), 1e-8);

  Specification rate;
  rate.form = SpecificationForm::kSoft;
  rate.rate_regularization[3] = 1.0 * kDegree;
  InverseSolution b;
  solve(rate, &b);
  double lo = 1e300, hi = -1e300, nominal_lo = 1e300, nominal_hi = -1e300;
  for (int i = 0; i < n; ++i) {
    lo = std::min(lo, b.trajectory.controls(i)[3]);
    hi = std::max(hi, b.trajectory.controls(i)[3]);
    nominal_lo = std::min(nominal_lo, nominal.trajectory.controls(i)[3]);
    nominal_hi = std::max(nominal_hi, nominal.trajectory.controls(i)[3]);
  }
  EXPECT_GT(nominal_hi - nominal_lo, 0.1);
  EXPECT_LE(hi - lo, 1e-3 * (nominal_hi - nominal_lo))
      << hi - lo << " " << nominal_hi - nominal_lo;
}

}  // namespace
}  // namespace least_squares_test
}  // namespace ifd
