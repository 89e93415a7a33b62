// Tests of the direct problem (src/direct/direct.h): the element equations
// (a)-(e) marched with given controls. Every figure is checked against a route
// that shares no code with the time-element scheme: the invariants of the
// torque-free rigid body, the closed-form parabola of a body under gravity
// alone, the closed-form steady state of a trimmed aircraft, and the
// continuous 6-DOF equations integrated by DOPRI5
// (src/direct/continuous_sim.h), against which the scheme must converge at
// second order.
#include "ifd/direct/direct.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/core/rotation.h"
#include "ifd/core/trajectory.h"
#include "ifd/direct/continuous_sim.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/aircraft_model_impl.h"
#include "ifd/model/force_laws.h"
#include "ifd/model/linear_aero_law.h"
#include "ifd/trim/trim.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace direct_test {
namespace {

using ::testing::HasSubstr;

Eigen::Vector3d Lb(const NodeState& node) {
  return node.pb.segment<3>(MomentumLayout::kLinear);
}
Eigen::Vector3d Hb(const NodeState& node) {
  return node.pb.segment<3>(MomentumLayout::kAngular);
}

// Rotation matrix of a node by Eigen (not by rotation.h).
Eigen::Matrix3d Alpha(const NodeState& node) {
  return test::EigenMatrix(node.q);
}

// Nodal body rates J_bar^{-1} alpha_j^T hb_j.
Eigen::Vector3d NodalBodyRate(const RigidBody& body, const NodeState& node) {
  return body.inertia.inverse() * (Alpha(node).transpose() * Hb(node));
}

// Nodal kinetic energy of rotation, E_j = 1/2 hb_j . J_j^{-1} hb_j with
// J_j = alpha_j J_bar alpha_j^T.
double NodalEnergy(const RigidBody& body, const NodeState& node) {
  const Eigen::Matrix3d alpha = Alpha(node);
  const Eigen::Matrix3d j_inertial = alpha * body.inertia * alpha.transpose();
  return 0.5 * Hb(node).dot(j_inertial.inverse() * Hb(node));
}

// ------------------------------------------------------- torque-free body

// The energy-preserving property (docs/method.md section 3): for a torque-free
// body the nodal kinetic energy and |hb| are constant for any step size.
// The spin starts near the unstable middle axis, so the body tumbles (the
// middle-axis rate reverses again and again) over the 5000 s flown.
TEST(DirectTorqueFree, ConservesEnergyAtLargeStepsWhereRk4Drifts) {
  RigidBody body;
  body.mass = 1.0;
  body.inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  body.gravity = 0.0;
  const auto model = MakeAircraftModel("torque-free", body, ZeroForceLaw{},
                                       /*reference_speed=*/1.0,
                                       /*reference_length=*/1.0);
  const Eigen::Vector3d omega_b0(0.01, 1.0, 0.01);
  const double dt = 0.5 / omega_b0.norm();  // |omega| dt = 0.5 rad
  const int steps = 10000;
  std::vector<double> t(steps + 1);
  for (int j = 0; j <= steps; ++j) t[j] = j * dt;
  const std::vector<Eigen::Vector4d> controls(steps, Eigen::Vector4d::Zero());
  const Eigen::Vector4d q0 =
      test::AngleAxisWxyz(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized());
  const NodeState initial = MakeNodeState(body, q0, Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero(), omega_b0);

  // The conservation is exact for the exact solution of (a)-(e); what is
  // left is the per-element Newton stop. At the default 1e-12 (scaled) the
  // defects of (d), (e) accumulate to ~2e-11 in energy over 10,000 elements;
  // 1e-14 (still two orders above round-off) brings the drift to ~1e-13.
  DirectOptions options;
  options.tolerance = 1e-14;
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  ASSERT_TRUE(SolveDirect(*model, t, controls, initial, options, &trajectory,
                          &report, &error))
      << error;
  ASSERT_EQ(trajectory.nodes.size(), t.size());

  // Reference values from the physical initial state, not from node 0.
  const double e0 = 0.5 * omega_b0.dot(body.inertia * omega_b0);
  const double h0 = (body.inertia * omega_b0).norm();
  double max_de = 0, max_dh = 0;
  double min_q = std::numeric_limits<double>::infinity();
  double max_q = -min_q;
  for (const NodeState& node : trajectory.nodes) {
    max_de = std::max(max_de, std::abs(NodalEnergy(body, node) / e0 - 1.0));
    max_dh = std::max(max_dh, std::abs(Hb(node).norm() / h0 - 1.0));
    const double q = NodalBodyRate(body, node)[1];
    min_q = std::min(min_q, q);
    max_q = std::max(max_q, q);
  }

  // The same body, the same step, classical RK4 of the continuous equations.
  ContinuousState s0;
  s0.q = q0;
  s0.omega_b = omega_b0;
  std::vector<ContinuousState> states;
  ASSERT_TRUE(SimulateRk4(*model, dt, steps, Eigen::Vector4d::Zero(), s0,
                          &states, &error))
      << error;
  double rk4_de = 0;
  for (const ContinuousState& s : states) {
    const double e = 0.5 * s.omega_b.dot(body.inertia * s.omega_b);
    rk4_de = std::max(rk4_de, std::abs(e / e0 - 1.0));
  }
  std::printf(
      "torque-free, |omega| dt = 0.5 rad, %d steps (%.0f s): time elements "
      "max relative energy drift %.3g, |hb| drift %.3g (Newton: %d "
      "iterations, worst |r|_inf %.2g); RK4 max relative energy drift %.3g; "
      "nodal q in [%.3f, %.3f] rad/s\n",
      steps, t.back(), max_de, max_dh, report.total_iterations,
      report.max_residual_norm, rk4_de, min_q, max_q);

  EXPECT_LT(max_de, 1e-12);
  EXPECT_LT(max_dh, 1e-12);
  EXPECT_GT(rk4_de, 1e-4);
  // The body tumbles: the middle-axis rate reverses (and comes back).
  EXPECT_LT(min_q, -0.9);
  EXPECT_GT(max_q, 0.9);
}

// ------------------------------------------------------------ gravity only

// Under a constant force the scheme is exact: lb_{i+1} = lb_i + m g dt_i i_3
// and x_{i+1} = x_i + dt_i (lb_i + m g dt_i / 2 i_3) / m are the parabola
// sampled at the nodes, on any grid, whatever the body's rotation does.
TEST(DirectGravity, NodesLieOnTheParabola) {
  RigidBody body;
  body.mass = 2.0;
  body.inertia << 1.5, 0.0, -0.2, 0.0, 2.5, 0.0, -0.2, 0.0, 3.5;
  body.gravity = kStandardGravity;
  const auto model =
      MakeAircraftModel("falling", body, ZeroForceLaw{}, 10.0, 1.0);

  // A non-uniform grid of 40 elements (dt from 0.07 to 0.082 s) on ~[0, 3] s.
  std::vector<double> t = {0.0};
  for (int i = 0; i < 40; ++i) t.push_back(t.back() + 0.07 + 0.002 * (i % 7));
  const std::vector<Eigen::Vector4d> controls(t.size() - 1,
                                              Eigen::Vector4d::Zero());
  const Eigen::Vector4d q0 =
      test::AngleAxisWxyz(0.4, Eigen::Vector3d(0.3, 1.0, -0.2).normalized());
  const Eigen::Vector3d x0(1.0, -2.0, 3.0);
  const Eigen::Vector3d v_b0(10.0, -3.0, 2.0);
  const Eigen::Vector3d omega_b0(0.5, -0.3, 0.8);
  const NodeState initial = MakeNodeState(body, q0, x0, v_b0, omega_b0);
  const Eigen::Vector3d v0 = test::EigenMatrix(q0) * v_b0;
  const Eigen::Vector3d g(0.0, 0.0, kStandardGravity);

  Trajectory trajectory;
  DirectReport report;
  std::string error;
  ASSERT_TRUE(SolveDirect(*model, t, controls, initial, DirectOptions(),
                          &trajectory, &report, &error))
      << error;
  double max_dx = 0, max_dv = 0;
  for (size_t j = 0; j < t.size(); ++j) {
    const NodeState& node = trajectory.nodes[j];
    const Eigen::Vector3d x = x0 + v0 * t[j] + 0.5 * g * t[j] * t[j];
    const Eigen::Vector3d v = v0 + g * t[j];
    max_dx = std::max(max_dx, (node.x - x).norm() / x.norm());
    max_dv = std::max(max_dv, (Lb(node) / body.mass - v).norm() / v.norm());
  }
  // Angle of the rotation from the initial to the final attitude (Eigen).
  const double rotation = test::FromWxyz(trajectory.nodes.back().q)
                              .angularDistance(test::FromWxyz(q0));
  std::printf(
      "gravity only, %zu elements over %.2f s: max relative error position "
      "%.3g, velocity %.3g; rotated by %.3f rad\n",
      t.size() - 1, t.back(), max_dx, max_dv, rotation);
  // Exact up to the round-off of 40 accumulated sums (~1e-16 each).
  EXPECT_LT(max_dx, 1e-12);
  EXPECT_LT(max_dv, 1e-12);
  // The body did rotate (so the exactness is not that of a still body).
  EXPECT_GT(rotation, 1.0);
}

// ------------------------------------------------------------------ A-4D

class DirectA4dTest : public ::testing::Test {
 protected:
  DirectA4dTest()
      : aircraft_(test::A4DAircraftData()),
        model_(MakeLinearAircraftModel(aircraft_)) {}

  void SetUp() override {
    const SteadyCondition level = LevelFlight(aircraft_.airspeed, 0.0);
    DefaultTrimGuess(level, &trim_.q, &trim_.delta);
    TrimOptions options;
    options.tolerance = 1e-12;
    std::string error;
    ASSERT_TRUE(SolveTrim(*model_, level, options, &trim_, &error)) << error;
    const Eigen::Vector3d v_i(aircraft_.airspeed, 0.0, 0.0);
    initial_ = MakeNodeState(model_->body(), trim_.q, Eigen::Vector3d::Zero(),
                             test::EigenMatrix(trim_.q).transpose() * v_i,
                             Eigen::Vector3d::Zero());
  }

  AircraftData aircraft_;
  std::unique_ptr<AircraftModel> model_;
  TrimResult trim_;
  NodeState initial_;
};

// With the trim controls held, the exact trim is a fixed point of the
// element equations (omega = 0, lb constant, f = m g i_3 + alpha A_bar = 0):
// the aircraft flies along i_1 at V with constant attitude and momenta.
TEST_F(DirectA4dTest, HoldsTheLevelTrim) {
  const double V = aircraft_.airspeed;
  const std::vector<double> t = UniformGrid(6.0, 61);
  const std::vector<Eigen::Vector4d> controls(61, trim_.delta);
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  ASSERT_TRUE(SolveDirect(*model_, t, controls, initial_, DirectOptions(),
                          &trajectory, &report, &error))
      << error;
  const Eigen::Vector3d lb0 = Lb(initial_);
  double max_dx = 0, max_dq = 0, max_dlb = 0, max_dhb = 0;
  for (size_t j = 0; j < t.size(); ++j) {
    const NodeState& node = trajectory.nodes[j];
    const Eigen::Vector3d x(V * t[j], 0.0, 0.0);
    if (j > 0) max_dx = std::max(max_dx, (node.x - x).norm() / x.norm());
    max_dq = std::max(max_dq,
                      OrientationDefect(node.q.data(), trim_.q.data()).norm());
    max_dlb = std::max(max_dlb, (Lb(node) - lb0).norm() / lb0.norm());
    max_dhb = std::max(max_dhb,
                       Hb(node).norm() / (model_->scales().angular_momentum));
  }
  std::printf(
      "A-4D level trim (alpha %.6f deg, elevator %.6f deg, throttle %.7f, "
      "|r| %.2g) held 6 s with 61 elements: max relative position error "
      "%.3g, attitude %.3g rad, |dlb|/|lb| %.3g, |hb|/h_ref %.3g\n",
      trim_.alpha_aoa / kDegree, trim_.delta[1] / kDegree, trim_.delta[3],
      trim_.residual_max_norm, max_dx, max_dq, max_dlb, max_dhb);
  // The trim is solved to 1e-12 in the scaled residual: a force defect of at
  // most 1e-12 m g and a moment defect of at most 1e-12 m g c move the
  // aircraft by < 1e-12 g T^2 / 2 = 2e-10 m against V T = 1160 m, and build
  // up |hb| < 1e-12 m g c T, i.e. 1e-12 h_ref, in 6 s. The bounds below
  // leave two orders of margin for the per-element Newton tolerance.
  EXPECT_LT(max_dx, 1e-10);
  EXPECT_LT(max_dq, 1e-10);
  EXPECT_LT(max_dlb, 1e-10);
  EXPECT_LT(max_dhb, 1e-10);
}

// Aileron doublet: +2 deg on [1, 2) s, -2 deg on [2, 3) s, trim otherwise.
Eigen::Vector4d DoubletControls(const Eigen::Vector4d& trim, double t_mid) {
  Eigen::Vector4d d = trim;
  if (t_mid >= 1.0 && t_mid < 2.0) d[0] += 2.0 * kDegree;
  if (t_mid >= 2.0 && t_mid < 3.0) d[0] -= 2.0 * kDegree;
  return d;
}

struct DoubletError {
  double position = 0;  // max over nodes [m]
  double attitude = 0;  // max over nodes [rad]
  double roll = 0;      // max |phi| of the direct solution [rad]
};

// The time-element solution of the doublet on n uniform elements against the
// continuous equations on the same grid (DOPRI5 at tight tolerances, restarted
// at every node, so that the control steps are never crossed).
DoubletError FlyDoublet(const AircraftModel& model, const NodeState& initial,
                        const Eigen::Vector4d& trim, int n) {
  const std::vector<double> t = UniformGrid(6.0, n);
  std::vector<Eigen::Vector4d> controls(n);
  for (int i = 0; i < n; ++i) {
    controls[i] = DoubletControls(trim, 0.5 * (t[i] + t[i + 1]));
  }
  DoubletError e;
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  EXPECT_TRUE(SolveDirect(model, t, controls, initial, DirectOptions(),
                          &trajectory, &report, &error))
      << error;
  if (trajectory.nodes.size() != t.size()) return e;

  const RigidBody& body = model.body();
  const Eigen::Matrix3d alpha0 = Alpha(initial);
  ContinuousState s0;
  s0.x = initial.x;
  s0.q = initial.q;
  s0.v_b = alpha0.transpose() * Lb(initial) / body.mass;
  s0.omega_b = body.inertia.inverse() * (alpha0.transpose() * Hb(initial));
  ContinuousOptions options;
  options.abs_tol = 1e-13;
  options.rel_tol = 1e-13;
  std::vector<ContinuousState> states;
  EXPECT_TRUE(
      SimulateContinuous(model, t, controls, s0, options, &states, &error))
      << error;
  if (states.size() != t.size()) return e;
  for (size_t j = 0; j < t.size(); ++j) {
    const NodeState& node = trajectory.nodes[j];
    e.position = std::max(e.position, (node.x - states[j].x).norm());
    e.attitude =
        std::max(e.attitude,
                 OrientationDefect(node.q.data(), states[j].q.data()).norm());
    e.roll = std::max(e.roll, std::abs(QuaternionToEuler321(node.q.data())[0]));
  }
  return e;
}

TEST_F(DirectA4dTest, DoubletConvergesAtSecondOrder) {
  const int ns[] = {60, 120, 240, 480};
  DoubletError e[4];
  for (int k = 0; k < 4; ++k)
    e[k] = FlyDoublet(*model_, initial_, trim_.delta, ns[k]);
  std::printf(
      "A-4D aileron doublet (+-2 deg), 6 s, time elements vs DOPRI5:\n"
      "  %5s  %14s  %7s  %14s  %7s\n",
      "n", "position [m]", "ratio", "attitude [rad]", "ratio");
  for (int k = 0; k < 4; ++k) {
    if (k == 0) {
      std::printf("  %5d  %14.6e  %7s  %14.6e  %7s\n", ns[k], e[k].position, "",
                  e[k].attitude, "");
    } else {
      std::printf("  %5d  %14.6e  %7.4f  %14.6e  %7.4f\n", ns[k], e[k].position,
                  e[k - 1].position / e[k].position, e[k].attitude,
                  e[k - 1].attitude / e[k].attitude);
    }
  }
  std::printf("  max roll angle %.3f deg\n", e[0].roll / kDegree);
  // The doublet is a real manoeuvre, not a trim hold.
  EXPECT_GT(e[0].roll, 5.0 * kDegree);
  for (int k = 1; k < 4; ++k) {
    const double position_ratio = e[k - 1].position / e[k].position;
    const double attitude_ratio = e[k - 1].attitude / e[k].attitude;
    EXPECT_GE(position_ratio, 3.5) << "n = " << ns[k];
    EXPECT_LE(position_ratio, 4.5) << "n = " << ns[k];
    EXPECT_GE(attitude_ratio, 3.5) << "n = " << ns[k];
    EXPECT_LE(attitude_ratio, 4.5) << "n = " << ns[k];
  }
}

// The assembled direct problem solves the same equations as the march: the
// two routes give the same trajectory (doublet, 120 elements).
TEST_F(DirectA4dTest, AssembledSolveEqualsTheMarch) {
  const int n = 120;
  const std::vector<double> t = UniformGrid(6.0, n);
  std::vector<Eigen::Vector4d> controls(n, trim_.delta);
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (t[i] + t[i + 1]);
    if (tm >= 1.0 && tm < 2.0) controls[i][0] += 2.0 * kDegree;
    if (tm >= 2.0 && tm < 3.0) controls[i][0] -= 2.0 * kDegree;
  }
  Trajectory march, assembled;
  DirectReport march_report, assembled_report;
  std::string error;
  ASSERT_TRUE(SolveDirect(*model_, t, controls, initial_, DirectOptions(),
                          &march, &march_report, &error))
      << error;
  DirectOptions options;
  options.assembled = true;
  ASSERT_TRUE(SolveDirect(*model_, t, controls, initial_, options, &assembled,
                          &assembled_report, &error))
      << error;
  double max_dx = 0, max_dq = 0;
  for (int j = 0; j <= n; ++j) {
    max_dx = std::max(max_dx, (march.nodes[j].x - assembled.nodes[j].x).norm());
    max_dq = std::max(
        max_dq, test::FromWxyz(march.nodes[j].q)
                    .angularDistance(test::FromWxyz(assembled.nodes[j].q)));
  }
  std::printf(
      "march vs assembled: %.3g m, %.3g rad; %d Newton iterations "
      "assembled\n",
      max_dx, max_dq, assembled_report.total_iterations);
  EXPECT_LT(max_dx, 1e-7);
  EXPECT_LT(max_dq, 1e-9);
  EXPECT_LE(assembled_report.total_iterations, 10);
}

// ------------------------------------------------------------- bad input

class DirectBadInputTest : public ::testing::Test {
 protected:
  DirectBadInputTest()
      : model_(MakeLinearAircraftModel(test::A4DAircraftData())),
        t_(UniformGrid(1.0, 4)),
        controls_(4, Eigen::Vector4d(0.0, -0.02, 0.0, 0.26)) {
    initial_ = MakeNodeState(
        model_->body(), Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d::Zero(),
        Eigen::Vector3d(193.0, 0.0, 12.0), Eigen::Vector3d::Zero());
  }

  // Runs SolveDirect, expects failure and returns the message.
  std::string Fails(const std::vector<double>& t,
                    const std::vector<Eigen::Vector4d>& controls) {
    Trajectory trajectory;
    DirectReport report;
    std::string error;
    EXPECT_FALSE(SolveDirect(*model_, t, controls, initial_, DirectOptions(),
                             &trajectory, &report, &error));
    EXPECT_FALSE(error.empty());
    return error;
  }

  std::unique_ptr<AircraftModel> model_;
  std::vector<double> t_;
  std::vector<Eigen::Vector4d> controls_;
  NodeState initial_;
};

TEST_F(DirectBadInputTest, GoodInputSolves) {
  Trajectory trajectory;
  DirectReport report;
  std::string error;
  EXPECT_TRUE(SolveDirect(*model_, t_, controls_, initial_, DirectOptions(),
                          &trajectory, &report, &error))
      << error;
}

TEST_F(DirectBadInputTest, ControlsSizeMismatch) {
  std::vector<Eigen::Vector4d> three(controls_.begin(), controls_.end() - 1);
  EXPECT_THAT(Fails(t_, three), HasSubstr("5 node times need 4 control rows, "
                                          "got 3"));
  std::vector<Eigen::Vector4d> five = controls_;
  five.push_back(controls_[0]);
  EXPECT_THAT(Fails(t_, five), HasSubstr("need 4 control rows, got 5"));
  EXPECT_THAT(Fails({0.0}, {}), HasSubstr("control rows"));
}

TEST_F(DirectBadInputTest, NonIncreasingTimes) {
  std::vector<double> t = t_;
  t[2] = t[1];
  EXPECT_THAT(Fails(t, controls_), HasSubstr("must increase strictly"));
  t = t_;
  t[3] = 0.1;
  EXPECT_THAT(Fails(t, controls_), HasSubstr("must increase strictly"));
  t = t_;
  t[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(Fails(t, controls_), HasSubstr("t[4] is not"));
  t = t_;
  t[4] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(Fails(t, controls_), HasSubstr("node times"));
}

// A non-finite first time must be rejected like any other bad time (it once
// reached a Ceres CHECK through an infinite first step).
TEST_F(DirectBadInputTest, NonFiniteFirstTime) {
  std::vector<double> t = t_;
  t[0] = -std::numeric_limits<double>::infinity();
  EXPECT_THAT(Fails(t, controls_), HasSubstr("node times"));
}

TEST_F(DirectBadInputTest, NonFiniteControls) {
  std::vector<Eigen::Vector4d> controls = controls_;
  controls[2][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(Fails(t_, controls),
              HasSubstr("controls of element 3 are not finite"));
  controls = controls_;
  controls[0][3] = -std::numeric_limits<double>::infinity();
  EXPECT_THAT(Fails(t_, controls),
              HasSubstr("controls of element 1 are not finite"));
}

}  // namespace
}  // namespace direct_test
}  // namespace ifd
