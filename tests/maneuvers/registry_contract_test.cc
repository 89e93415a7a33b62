// Contract tests that scale with the registries: every registered maneuver
// and every registered force law must satisfy the same properties, so that
// adding a row to a table adds it to these tests.
//   Maneuvers: the constraints add exactly kNumControls equations per element
//   and node; the periodic problem converges from the trims at a small n;
//   the solution is periodic (node n+1 is node 1 in rotation and momenta);
//   its controls written to elements.csv and read back fly (direct problem)
//   the same nodes.
//   Force laws: every shipped aircraft file of data/aircraft loads; its law
//   is a row of the table; its model names kNumControls controls; the
//   model's element force equals BodyForces rotated (two routes); the
//   momentum-balance residual's Jacobians match Ridders differences.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/core/rotation.h"
#include "ifd/direct/direct.h"
#include "ifd/direct/validation.h"
#include "ifd/element/time_element.h"
#include "ifd/inverse/inverse.h"
#include "ifd/io/files.h"
#include "ifd/maneuvers/registry.h"
#include "ifd/model/force_laws.h"
#include "ifd/report/trajectory_files.h"
#include "ifd/residuals/dynamics/momentum_balance_residual.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace registry_contract_test {
namespace {

const AircraftModel& A4D() { return test::A4DModelFromFile(); }

class ManeuverContract : public ::testing::TestWithParam<std::string> {};

TEST_P(ManeuverContract, ConstraintCountIsOnePerControl) {
  const ManeuverInfo* info = FindManeuver(GetParam());
  ASSERT_NE(info, nullptr);
  const std::unique_ptr<Maneuver> maneuver =
      info->make(A4D(), info->default_period);
  for (int n : {3, 7, 31}) {
    test::ConstraintHarness harness(*maneuver, n, A4D().scales());
    EXPECT_EQ(harness.equations(), kNumControls * n) << "n = " << n;
  }
  // The trims need a piloting condition.
  std::unique_ptr<ceres::CostFunction> piloting(
      maneuver->CreatePilotingResidual(0.0, A4D().scales()));
  EXPECT_NE(piloting, nullptr);
}

TEST_P(ManeuverContract, ConvergesPeriodicAndFliesBack) {
  const ManeuverInfo* info = FindManeuver(GetParam());
  const std::unique_ptr<Maneuver> maneuver =
      info->make(A4D(), info->default_period);
  const int n = 31;
  InverseOptions options;
  options.print_iterations = false;
  InverseSolution solution;
  std::string error;
  ASSERT_TRUE(SolveInverse(A4D(), *maneuver, n, options, &solution, &error))
      << error;
  ASSERT_TRUE(solution.converged) << solution.ceres_message;
  EXPECT_LE(solution.iterations, 6);
  EXPECT_LE(solution.final_residual_max_norm, options.tolerance);

  // Periodic: node n+1 is node 1 as a rotation (q or -q) and in momenta.
  const Trajectory& traj = solution.trajectory;
  const Eigen::Vector4d q0 = traj.nodes[0].q, qn = traj.nodes[n].q;
  EXPECT_NEAR(std::abs(q0.dot(qn)), 1.0, 1e-12);
  EXPECT_LE((traj.nodes[0].pb - traj.nodes[n].pb).lpNorm<Eigen::Infinity>(),
            1e-9 * traj.nodes[0].pb.norm());

  // Round trip: the controls through elements.csv, flown by the direct
  // problem from node 1, reproduce the nodes.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("ifd_contract_" + GetParam() + "_" + std::to_string(::getpid()));
  ASSERT_TRUE(WriteFiles(dir.string(),
                         {{"elements.csv", ElementsCsv(traj)},
                          {"nodes.csv", NodesCsv(A4D().body(), traj)}},
                         &error))
      << error;
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  ASSERT_TRUE(
      ReadControls((dir / "elements.csv").string(), &t, &controls, &error))
      << error;
  NodeState initial;
  double t0 = 0;
  ASSERT_TRUE(ReadInitialNode((dir / "nodes.csv").string(), A4D().body(),
                              &initial, &t0, &error))
      << error;
  std::filesystem::remove_all(dir);
  Trajectory flown;
  DirectReport report;
  ASSERT_TRUE(SolveDirect(A4D(), t, controls, initial, DirectOptions(), &flown,
                          &report, &error))
      << error;
  const Deviation d = CompareNodes(flown.nodes, traj.nodes);
  EXPECT_LE(d.max_position, 1e-6) << "m";
  EXPECT_LE(d.max_attitude, 1e-8) << "rad";
}

std::vector<std::string> ManeuverNamesList() {
  std::vector<std::string> names;
  for (const ManeuverInfo& info : Maneuvers()) names.push_back(info.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredManeuver, ManeuverContract,
                         ::testing::ValuesIn(ManeuverNamesList()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param;
                         });

// The shipped aircraft files, each with the law it names.
std::vector<std::string> AircraftFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(IFD_SOURCE_DIR) + "/data/aircraft")) {
    if (entry.path().extension() == ".yaml") {
      files.push_back(entry.path().stem().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class ForceLawContract : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(LoadAircraftModel(
        std::string(IFD_SOURCE_DIR) + "/data/aircraft/" + GetParam() + ".yaml",
        &model_, &error))
        << error;
  }
  std::unique_ptr<AircraftModel> model_;
};

TEST_P(ForceLawContract, NamesItsControls) {
  ASSERT_EQ(static_cast<int>(model_->controls().size()), kNumControls);
  std::set<std::string> names;
  for (const ControlInfo& c : model_->controls()) {
    EXPECT_FALSE(c.name.empty());
    EXPECT_TRUE(c.unit == "rad" || c.unit == "-") << c.unit;
    EXPECT_GT(c.display_scale, 0.0);
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
  }
  EXPECT_GT(model_->reference_speed(), 0.0);
  EXPECT_GT(model_->reference_length(), 0.0);
}

// A level, slightly perturbed element at the reference speed.
struct ElementState {
  test::ElementBlock element;
  Eigen::Vector4d q_i;
  test::MomentumBlock pb_i, pb_next;
};

ElementState StateFor(const AircraftModel& model, double dt) {
  ElementState s;
  const double V = model.reference_speed();
  const RigidBody& body = model.body();
  s.q_i =
      test::AngleAxisWxyz(0.05, Eigen::Vector3d(0.2, 1.0, 0.1).normalized());
  const Eigen::Vector3d v(V, 0.02 * V, 0.05 * V);
  const Eigen::Vector3d omega(0.05, -0.02, 0.03);
  s.element = test::MakeElement(v, omega, body.inertia * omega,
                                Eigen::Vector4d(0.02, 0.05, -0.01, 0.3));
  s.pb_i = test::MakeMomenta(body.mass * v, body.inertia * omega);
  s.pb_next =
      test::MakeMomenta(body.mass * (v + Eigen::Vector3d(0.1, -0.2, 0.3) * dt),
                        body.inertia * omega);
  return s;
}

// Two routes to the element force: ElementForce (the residual's own
// evaluation) and BodyForces at the element's body-frame arguments, rotated
// by alpha_mid, plus gravity.
TEST_P(ForceLawContract, ElementForceIsTheBodyForceAtMidElement) {
  const double dt = 0.05;
  ElementState s = StateFor(*model_, dt);
  Eigen::Vector3d f, m;
  ASSERT_TRUE(model_->ElementForce(dt, s.element.data(), s.q_i.data(),
                                   s.pb_i.data(), s.pb_next.data(), &f, &m));
  const Eigen::Vector3d v = s.element.segment<3>(ElementLayout::kVelocity);
  const Eigen::Vector3d omega = s.element.segment<3>(ElementLayout::kOmega);
  const Eigen::Matrix3d alpha_mid =
      MidElementAttitude(omega.data(), dt, s.q_i.data());
  const Eigen::Matrix3d alpha_i = QuaternionToMatrix(s.q_i.data());
  const RigidBody& body = model_->body();
  const Eigen::Vector3d lb_dot =
      (s.pb_next.segment<3>(0) - s.pb_i.segment<3>(0)) / (body.mass * dt);
  const Eigen::Vector3d vdot_b =
      alpha_mid.transpose() * (lb_dot - omega.cross(v));
  Eigen::Vector3d force_b, moment_b;
  ASSERT_TRUE(model_->BodyForces(
      alpha_mid.transpose() * v, alpha_i.transpose() * omega, vdot_b,
      s.element.segment<4>(ElementLayout::kDelta), &force_b, &moment_b));
  const Eigen::Vector3d f_expected =
      body.mass * body.gravity * Eigen::Vector3d::UnitZ() + alpha_mid * force_b;
  const Eigen::Vector3d m_expected = alpha_mid * moment_b;
  EXPECT_LE((f - f_expected).norm(), 1e-9 * f_expected.norm());
  EXPECT_LE((m - m_expected).norm(), 1e-9 * (1.0 + m_expected.norm()));
}

TEST_P(ForceLawContract, MomentumBalanceJacobiansMatchRidders) {
  const double dt = 0.05;
  ElementState s = StateFor(*model_, dt);
  std::unique_ptr<ceres::CostFunction> cost(model_->CreateMomentumBalance(dt));
  test::JacobianTolerance tolerance;
  tolerance.atol = 1e-7;
  tolerance.rtol = 1e-6;
  EXPECT_TRUE(test::CheckJacobians(
      *cost, {s.element.data(), s.q_i.data(), s.pb_i.data(), s.pb_next.data()},
      {test::Euclidean(), test::Quaternion(), test::Euclidean(),
       test::Euclidean()},
      tolerance));
}

TEST(ForceLawContract, EveryShippedFileNamesARegisteredLaw) {
  std::set<std::string> used;
  for (const std::string& name : AircraftFiles()) {
    std::unique_ptr<AircraftModel> model;
    std::string error;
    EXPECT_TRUE(LoadAircraftModel(
        std::string(IFD_SOURCE_DIR) + "/data/aircraft/" + name + ".yaml",
        &model, &error))
        << error;
  }
  EXPECT_GE(ForceLaws().size(), 2u);
  for (const ForceLawInfo& law : ForceLaws()) {
    EXPECT_EQ(FindForceLaw(law.name), &law);
    EXPECT_NE(ForceLawNames().find(law.name), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryShippedAircraft, ForceLawContract,
                         ::testing::ValuesIn(AircraftFiles()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param;
                         });

}  // namespace
}  // namespace registry_contract_test
}  // namespace ifd
