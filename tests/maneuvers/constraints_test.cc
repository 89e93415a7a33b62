// Tests of the constraint library's table
// (maneuvers/constraints/constraint_kinds.h) for the types that are not one
// equation per node: airspeed and flight_path_angle (one per element, at the
// element's mid-time) and the phase condition (one equation in all, on one
// node's attitude), added through the real ConstraintBuilder
// (tests/testing/constraints.h) so that the counts are the builder's; and
// of the rows themselves: every make names its type and has the soft-form
// unit the soft form finds, and the bindings read the motion and the
// parameters through a ConstraintSource alone (one without a file here).
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/maneuver.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace constraints_test {
namespace {

using test::ConstraintHarness;
using test::EvaluateResidual;

// Level flight along i_1 (the motion is not used by the constraints).
class LevelMotion final : public ReferenceMotion {
 public:
  Eigen::Vector3d Velocity(double) const override { return {190.0, 0, 0}; }
  Eigen::Vector3d AngularVelocity(double) const override {
    return Eigen::Vector3d::Zero();
  }
  double RollGuess(double) const override { return 0.0; }
};

std::unique_ptr<Maneuver> With(const std::string& type,
                               const ConstraintLaws& laws, double period) {
  auto m = std::make_unique<Maneuver>("test", period,
                                      std::make_unique<LevelMotion>());
  const ConstraintKind* kind = FindConstraintKind(type);
  EXPECT_NE(kind, nullptr) << type;
  if (kind != nullptr) m->AddConstraint(kind->make(laws));
  return m;
}

Scales TestScales() {
  Scales s;
  s.speed = 193.2432;
  return s;
}

Eigen::Vector4d Attitude(double phi, double theta, double psi) {
  return test::Euler321Wxyz(phi, theta, psi);
}

TEST(ConstraintKinds, NamesAreUniqueAndFoundWithTheirSummaries) {
  std::set<std::string> names;
  for (const ConstraintKind& kind : ConstraintKinds()) {
    EXPECT_TRUE(names.insert(kind.name).second) << kind.name;
    EXPECT_EQ(FindConstraintKind(kind.name), &kind);
    EXPECT_FALSE(kind.summary.empty()) << kind.name;
  }
  for (const char* name : {"airspeed", "flight_path_angle", "phase"}) {
    EXPECT_EQ(names.count(name), 1u) << name;
  }
  EXPECT_EQ(FindConstraintKind("heading_at_node"), nullptr);
}

// airspeed: one equation per element, the law taken at the mid-time: an
// element flying V(t_mid) in any direction gives zero, one flying V(t_i)
// (the start time) gives (V(t_i) - V(t_mid)) / V_s.
TEST(AirspeedConstraint, OnePerElementAtTheMidTime) {
  ConstraintLaws laws;
  laws.scalar = [](double t) { return 180.0 + 2.0 * t; };
  const int n = 5;
  const double T = 10.0;
  ConstraintHarness h(*With("airspeed", laws, T), n, TestScales());
  EXPECT_EQ(h.equations(), n);
  std::mt19937 rng(1600);
  for (int i = 0; i < n; ++i) {
    const double t0 = T * i / n, t1 = T * (i + 1) / n;
    ElementVector& e = h.trajectory().elements[i];
    const std::vector<const ceres::CostFunction*> costs = h.CostsOn(e.data());
    ASSERT_EQ(costs.size(), 1u);
    EXPECT_EQ(costs[0]->num_residuals(), 1);
    const Eigen::Vector3d dir = test::RandomVector3(1.0, &rng).normalized();
    e.segment<3>(ElementLayout::kVelocity) = laws.scalar(0.5 * (t0 + t1)) * dir;
    EXPECT_LT(std::abs(EvaluateResidual(*costs[0], {e.data()})[0]), 1e-15);
    e.segment<3>(ElementLayout::kVelocity) = laws.scalar(t0) * dir;
    EXPECT_NEAR(EvaluateResidual(*costs[0], {e.data()})[0],
                (laws.scalar(t0) - laws.scalar(0.5 * (t0 + t1))) / 193.2432,
                1e-15);
  }
}

// flight_path_angle: likewise, the climb angle of the element's velocity.
TEST(FlightPathAngleConstraint, OnePerElementAtTheMidTime) {
  ConstraintLaws laws;
  laws.scalar = [](double t) { return 0.1 * std::sin(t); };
  const int n = 7;
  const double T = 2.0 * kPi;
  ConstraintHarness h(*With("flight_path_angle", laws, T), n, TestScales());
  EXPECT_EQ(h.equations(), n);
  for (int i = 0; i < n; ++i) {
    const double tm = T * (i + 0.5) / n, g = laws.scalar(tm);
    ElementVector& e = h.trajectory().elements[i];
    const std::vector<const ceres::CostFunction*> costs = h.CostsOn(e.data());
    ASSERT_EQ(costs.size(), 1u);
    e.segment<3>(ElementLayout::kVelocity) =
        150.0 * Eigen::Vector3d(std::cos(g) * std::cos(i),
                                std::cos(g) * std::sin(i), -std::sin(g));
    EXPECT_LT(std::abs(EvaluateResidual(*costs[0], {e.data()})[0]), 1e-15);
    e.segment<3>(ElementLayout::kVelocity) = Eigen::Vector3d(150.0, 0, 0);
    EXPECT_NEAR(EvaluateResidual(*costs[0], {e.data()})[0], -g, 1e-15);
  }
}

// phase: one equation whatever n, on the attitude of its node only (node
// n+1, node 1's block, too when the node is the first), zero at the
// heading for any roll and pitch, wrap-safe; not a piloting condition.
TEST(PhaseConstraint, OneEquationInAllOnItsNode) {
  for (int node : {0, 2}) {
    ConstraintLaws laws;
    laws.index = node;
    laws.scalar = [](double) { return 0.4; };
    const std::unique_ptr<Maneuver> m = With("phase", laws, 10.0);
    for (int n : {3, 5, 31}) {
      ConstraintHarness h(*m, n, TestScales());
      EXPECT_EQ(h.equations(), 1) << n;
      EXPECT_EQ(h.problem().NumResidualBlocks(), 1);
      for (int j = 0; j < n; ++j) {
        Eigen::Vector4d& q = h.trajectory().nodes[j].q;
        q = Attitude(0.3, -0.2, 1.0);
        const std::vector<const ceres::CostFunction*> costs =
            h.CostsOn(q.data());
        ASSERT_EQ(costs.size(), j == node ? 1u : 0u) << j;
        if (j != node) continue;
        EXPECT_NEAR(EvaluateResidual(*costs[0], {q.data()})[0], 0.6, 1e-14);
        for (double psi : {0.4, 0.4 + 2 * kPi, 0.4 - 2 * kPi}) {
          q = Attitude(1.2, 0.5, psi);
          EXPECT_LT(std::abs(EvaluateResidual(*costs[0], {q.data()})[0]),
                    1e-13);
          q = -q;
          EXPECT_LT(std::abs(EvaluateResidual(*costs[0], {q.data()})[0]),
                    1e-13);
        }
      }
    }
    std::unique_ptr<ceres::CostFunction> pilot(
        m->constraints()[0]->CreatePilotingResidual(0.0, TestScales()));
    EXPECT_EQ(pilot, nullptr);
  }
}

TEST(PhaseConstraint, DefaultsToHeadingZeroAtTheFirstNode) {
  const std::unique_ptr<Maneuver> m = With("phase", ConstraintLaws(), 10.0);
  const auto* phase =
      dynamic_cast<const PhaseConstraint*>(m->constraints()[0].get());
  ASSERT_NE(phase, nullptr);
  EXPECT_EQ(phase->node(), 0);
  EXPECT_EQ(phase->psi(), 0.0);
  ConstraintHarness h(*m, 3, TestScales());
  Eigen::Vector4d& q = h.trajectory().nodes[0].q;
  q = Attitude(0.5, 0.1, -0.25);
  const std::vector<const ceres::CostFunction*> costs = h.CostsOn(q.data());
  ASSERT_EQ(costs.size(), 1u);
  EXPECT_NEAR(EvaluateResidual(*costs[0], {q.data()})[0], -0.25, 1e-14);
}

// A node beyond the grid is refused by CheckGrid (the runners call it
// before any solve), naming where it was stated.
TEST(PhaseConstraint, CheckGridRefusesANodeBeyondTheGrid) {
  const PhaseConstraint phase(5, 0.0, "turn.yaml:9: constraints[4].node");
  EXPECT_EQ(phase.CheckGrid(7), "");
  EXPECT_EQ(phase.CheckGrid(6), "");
  EXPECT_EQ(phase.CheckGrid(5),
            "turn.yaml:9: constraints[4].node: node 6 is not a distinct node "
            "of a grid of 5 elements (nodes 1..5; node n+1 is node 1)");
  EXPECT_NE(PhaseConstraint(-1, 0.0).CheckGrid(5).find("phase: node 0"),
            std::string::npos);
  // The other types take any grid.
  for (const ConstraintKind& kind : ConstraintKinds()) {
    if (kind.name == "phase") continue;
    ConstraintLaws laws;
    laws.scalar = [](double) { return 0.0; };
    laws.vector = [](double) { return Eigen::Vector3d(190.0, 0, 0); };
    laws.index = 0;
    EXPECT_EQ(kind.make(laws)->CheckGrid(3), "") << kind.name;
  }
}

// Every row makes the constraint it names, and its soft-form unit is the
// one the soft form finds; only pitch_angle (flight records) has no
// binding.
TEST(ConstraintKinds, EveryRowMakesItsNamedConstraintWithItsSoftFormUnit) {
  const std::string soft_types = SoftFormTypes();
  for (const ConstraintKind& kind : ConstraintKinds()) {
    ConstraintLaws laws;
    laws.scalar = [](double) { return 0.0; };
    laws.vector = [](double) { return Eigen::Vector3d(190.0, 0, 0); };
    laws.index = 0;
    ASSERT_TRUE(kind.make) << kind.name;
    EXPECT_EQ(kind.make(laws)->name(), kind.name);
    EXPECT_NE(kind.soft.residual_unit, nullptr) << kind.name;
    EXPECT_EQ(FindSoftFormUnit(kind.name), &kind.soft);
    EXPECT_NE(soft_types.find(kind.name), std::string::npos) << kind.name;
    EXPECT_EQ(static_cast<bool>(kind.bind), kind.name != "pitch_angle")
        << kind.name;
  }
  EXPECT_EQ(FindSoftFormUnit("heading_at_node"), nullptr);
}

// A source of a type's binding without a file: the motion of a steady
// climb, the parameters given as numbers, the problems and checks kept.
class FakeSource final : public ConstraintSource {
 public:
  FakeSource(std::string type, std::map<std::string, double> parameters)
      : type_(std::move(type)), parameters_(std::move(parameters)) {
    motion_.velocity = [](double) { return Eigen::Vector3d(180, 0, -20); };
    motion_.position = [](double t) {
      return Eigen::Vector3d(180 * t, 0, -20 * t);
    };
  }
  const std::string& type() const override { return type_; }
  const MotionLaws& motion() const override { return motion_; }
  const AircraftModel& aircraft() const override {
    return test::A4DModelFromFile();
  }
  bool Has(const std::string& key) const override {
    return parameters_.count(key) > 0;
  }
  bool Number(const std::string& key, double* value) override {
    if (!Has(key)) return false;
    *value = parameters_.at(key);
    return true;
  }
  bool String(const std::string&, std::string*) override { return false; }
  bool NumberOrLaw(const std::string& key, ScalarLawFunction* law) override {
    double value = 0;
    if (!Number(key, &value)) return false;
    *law = [value](double) { return value; };
    return true;
  }
  void Fail(const std::string& key, const std::string& message) override {
    failures.push_back(key + ": " + message);
  }
  std::string Where(const std::string& key) const override { return key; }
  void CheckLaw(const std::string& key, ScalarLawFunction law, double lower,
                double upper) override {
    checks.push_back({key, law(0.0), lower, upper});
  }
  void PrescribePath() override { path_prescribed = true; }

  struct Check {
    std::string key;
    double value_at_0, lower, upper;
  };
  std::vector<std::string> failures;
  std::vector<Check> checks;
  bool path_prescribed = false;

 private:
  std::string type_;
  std::map<std::string, double> parameters_;
  MotionLaws motion_;
};

// The bindings take their laws through the source alone: a motion law the
// maneuver lacks is refused against the type, a number-or-law parameter
// is scaled to SI and checked, its default is the path's, and a path
// constraint makes the trims fly the path.
TEST(ConstraintKinds, BindingsReadTheMotionAndTheParametersThroughTheSource) {
  ConstraintLaws laws;
  FakeSource roll("roll_angle", {});
  EXPECT_FALSE(FindConstraintKind("roll_angle")->bind(&roll, &laws));
  ASSERT_EQ(roll.failures.size(), 1u);
  EXPECT_EQ(roll.failures[0], "type: roll_angle needs the law motion.roll_deg");

  FakeSource gamma("flight_path_angle", {{"gamma_deg", 5.0}});
  ASSERT_TRUE(FindConstraintKind("flight_path_angle")->bind(&gamma, &laws));
  EXPECT_NEAR(laws.scalar(3.0), 5.0 * kDegree, 1e-16);
  ASSERT_EQ(gamma.checks.size(), 1u);
  EXPECT_EQ(gamma.checks[0].key, "gamma_deg");
  EXPECT_EQ(gamma.checks[0].upper, 0.5 * kPi);

  FakeSource speed("airspeed", {});
  ASSERT_TRUE(FindConstraintKind("airspeed")->bind(&speed, &laws));
  EXPECT_NEAR(laws.scalar(1.0), std::hypot(180.0, 20.0), 1e-12);
  ASSERT_EQ(speed.checks.size(), 1u);
  EXPECT_EQ(speed.checks[0].key, "type");

  FakeSource path("path", {});
  ASSERT_TRUE(FindConstraintKind("path")->bind(&path, &laws));
  EXPECT_TRUE(path.path_prescribed);
  EXPECT_EQ(laws.vector(2.0), Eigen::Vector3d(360, 0, -40));

  FakeSource phase("phase", {{"node", 3}, {"heading_deg", 90}});
  ASSERT_TRUE(FindConstraintKind("phase")->bind(&phase, &laws));
  EXPECT_EQ(laws.index, 2);
  EXPECT_EQ(laws.origin, "node");
  EXPECT_NEAR(laws.scalar(0.0), 0.5 * kPi, 1e-15);
}

}  // namespace
}  // namespace constraints_test
}  // namespace ifd
