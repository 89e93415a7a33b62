// Tests of the continuous 6-DOF simulation (src/direct/continuous_sim.h):
// closed forms (free fall of a spinning body, torque-free invariants), the A-4D
// level trim as a steady state, control discontinuities, the implicit
// v_b_dot, and bad input.
#include "ifd/direct/continuous_sim.h"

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
#include "ifd/model/aircraft.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/model/aircraft_model_impl.h"
#include "ifd/model/force_laws.h"
#include "ifd/model/linear_aero_law.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace continuous_sim_test {
namespace {

using ::testing::HasSubstr;

// A-4D of docs/aircraft.md, built in code (tests/testing/test_util.h).
AircraftData A4dData() { return test::A4DAircraftData(); }

// Level trim of docs/aircraft.md (gamma = 0): alpha = theta, controls (0, de,
// 0, dT).
struct LevelTrim {
  double alpha = 3.6563 * kDegree;  // [rad]
  double elevator = -1.2298 * kDegree;
  double throttle = 0.26419;
};

ContinuousState LevelTrimState(double speed, double alpha) {
  ContinuousState s;
  Euler321ToQuaternion(0.0, alpha, 0.0, s.q.data());
  s.v_b = speed * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
  return s;
}

Eigen::Vector4d TrimControls(const LevelTrim& trim) {
  return Eigen::Vector4d(0.0, trim.elevator, 0.0, trim.throttle);
}

Eigen::Matrix3d Alpha(const ContinuousState& s) {
  return QuaternionToMatrix(s.q.data());
}

std::vector<double> Grid(double t_end, int n) {
  std::vector<double> t(n + 1);
  for (int j = 0; j <= n; ++j) t[j] = t_end * j / n;
  return t;
}

// ---------------------------------------------------------------- gravity

TEST(ContinuousSimTest, SpinningBodyFallsOnTheParabola) {
  RigidBody body;
  body.mass = 2.0;
  body.inertia << 0.3, 0, -0.02, 0, 0.5, 0, -0.02, 0, 0.6;
  body.gravity = kStandardGravity;
  const auto model = MakeAircraftModel("falling", body, ZeroForceLaw{}, 1, 1);

  ContinuousState s0;
  s0.x = Eigen::Vector3d(1.0, -2.0, 3.0);
  Euler321ToQuaternion(0.1, 0.2, 0.3, s0.q.data());
  s0.v_b = Eigen::Vector3d(10.0, -3.0, 2.0);
  s0.omega_b = Eigen::Vector3d(0.5, -0.3, 0.8);  // the body frame tumbles
  const Eigen::Vector3d v0 = Alpha(s0) * s0.v_b;
  const Eigen::Vector3d g(0, 0, kStandardGravity);

  const std::vector<double> t = Grid(3.0, 12);
  const std::vector<Eigen::Vector4d> controls(t.size() - 1,
                                              Eigen::Vector4d::Zero());
  std::vector<ContinuousState> states;
  std::string error;
  ASSERT_TRUE(SimulateContinuous(*model, t, controls, s0, ContinuousOptions(),
                                 &states, &error))
      << error;
  ASSERT_EQ(states.size(), t.size());
  double max_dx = 0, max_dv = 0;
  for (size_t j = 0; j < t.size(); ++j) {
    const Eigen::Vector3d x = s0.x + v0 * t[j] + 0.5 * g * t[j] * t[j];
    const Eigen::Vector3d v = v0 + g * t[j];
    max_dx = std::max(max_dx, (states[j].x - x).norm());
    max_dv = std::max(max_dv, (Alpha(states[j]) * states[j].v_b - v).norm());
    EXPECT_NEAR(states[j].q.norm(), 1.0, 1e-15);
  }
  std::printf(
      "free fall, 3 s: max |x - x_exact| = %.3g m, "
      "max |v - v_exact| = %.3g m/s\n",
      max_dx, max_dv);
  EXPECT_LT(max_dx, 1e-9);
  EXPECT_LT(max_dv, 1e-9);
  // The rotation really happened (the body-frame velocity changed a lot).
  EXPECT_GT((states.back().v_b - s0.v_b).norm(), 10.0);
}

// ----------------------------------------------------------- torque free

class TorqueFreeTest : public ::testing::Test {
 protected:
  TorqueFreeTest() {
    RigidBody body;
    body.mass = 1.0;
    body.inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
    body.gravity = 0.0;
    model_ = MakeAircraftModel("torque-free", body, ZeroForceLaw{}, 1, 1);
    s0_.omega_b = Eigen::Vector3d(0.01, 1.0, 0.01);  // near the middle axis
  }
  double Energy(const ContinuousState& s) const {
    return 0.5 * s.omega_b.dot(model_->body().inertia * s.omega_b);
  }
  Eigen::Vector3d InertialMomentum(const ContinuousState& s) const {
    return Alpha(s) * (model_->body().inertia * s.omega_b);
  }
  std::unique_ptr<AircraftModel> model_;
  ContinuousState s0_;
};

TEST_F(TorqueFreeTest, Dopri5ConservesEnergyAndInertialMomentum) {
  const std::vector<double> t = Grid(20.0, 200);
  const std::vector<Eigen::Vector4d> controls(t.size() - 1,
                                              Eigen::Vector4d::Zero());
  std::vector<ContinuousState> states;
  std::string error;
  ASSERT_TRUE(SimulateContinuous(*model_, t, controls, s0_, ContinuousOptions(),
                                 &states, &error))
      << error;
  const double e0 = Energy(s0_);
  const Eigen::Vector3d h0 = InertialMomentum(s0_);
  double max_de = 0, max_dh = 0, min_q = 1;
  for (const ContinuousState& s : states) {
    max_de = std::max(max_de, std::abs(Energy(s) / e0 - 1.0));
    max_dh = std::max(max_dh, (InertialMomentum(s) - h0).norm() / h0.norm());
    min_q = std::min(min_q, s.omega_b[1]);
  }
  std::printf(
      "torque-free DOPRI5, 20 s: max relative energy drift %.3g, "
      "max relative |h_i - h_i0| %.3g\n",
      max_de, max_dh);
  EXPECT_LT(max_de, 1e-10);
  // The whole inertial vector, not only its norm (this also checks the
  // kinematics q_dot = 1/2 q (0, omega_b)).
  EXPECT_LT(max_dh, 1e-10);
  // The middle-axis spin is unstable: the body flips within 20 s, so the
  // test exercises large rotations.
  EXPECT_LT(min_q, -0.9);
}

TEST_F(TorqueFreeTest, Rk4DriftsInEnergyAtLargeSteps) {
  const double dt = 0.5 / s0_.omega_b.norm();  // |omega| dt = 0.5 rad
  std::vector<ContinuousState> states;
  std::string error;
  ASSERT_TRUE(SimulateRk4(*model_, dt, 10000, Eigen::Vector4d::Zero(), s0_,
                          &states, &error))
      << error;
  ASSERT_EQ(states.size(), 10001u);
  const double e0 = Energy(s0_);
  const double h0 = InertialMomentum(s0_).norm();
  const double drift = std::abs(Energy(states.back()) / e0 - 1.0);
  const double h_drift =
      std::abs(InertialMomentum(states.back()).norm() / h0 - 1.0);
  std::printf(
      "torque-free RK4, |omega| dt = 0.5, 10000 steps: relative "
      "energy drift %.3g, relative |h| drift %.3g\n",
      drift, h_drift);
  EXPECT_GT(drift, 1e-4);
}

// ------------------------------------------------------------------ A-4D

class A4dTest : public ::testing::Test {
 protected:
  A4dTest()
      : aircraft_(A4dData()), model_(MakeLinearAircraftModel(aircraft_)) {}

  // Newton on the three longitudinal accelerations (u_dot, w_dot, q_dot) in
  // (alpha, elevator, throttle), with central-difference Jacobian: the level
  // trim of this model to round-off, by a route independent of the trim
  // residual.
  LevelTrim RefinedTrim() const {
    LevelTrim trim;
    auto residual = [&](const Eigen::Vector3d& p) {
      LevelTrim tr;
      tr.alpha = p[0], tr.elevator = p[1], tr.throttle = p[2];
      ContinuousState d;
      std::string error;
      EXPECT_TRUE(ContinuousDerivative(
          *model_, LevelTrimState(aircraft_.airspeed, tr.alpha),
          TrimControls(tr), &d, &error))
          << error;
      return Eigen::Vector3d(d.v_b[0], d.v_b[2], d.omega_b[1]);
    };
    Eigen::Vector3d p(trim.alpha, trim.elevator, trim.throttle);
    for (int it = 0; it < 8; ++it) {
      Eigen::Matrix3d jac;
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-6;
        Eigen::Vector3d plus = p, minus = p;
        plus[k] += h;
        minus[k] -= h;
        jac.col(k) = (residual(plus) - residual(minus)) / (2 * h);
      }
      p -= jac.lu().solve(residual(p));
    }
    trim.alpha = p[0], trim.elevator = p[1], trim.throttle = p[2];
    return trim;
  }

  AircraftData aircraft_;
  std::unique_ptr<AircraftModel> model_;
};

// Holds trim for 5 s and returns the max deviations from the steady state.
struct TrimDeviation {
  double position = 0, velocity = 0, rate = 0, attitude = 0;
};
TrimDeviation FlyTrim(const AircraftModel& model, double speed,
                      const LevelTrim& trim) {
  const ContinuousState s0 = LevelTrimState(speed, trim.alpha);
  const std::vector<double> t = Grid(5.0, 10);
  const std::vector<Eigen::Vector4d> controls(t.size() - 1, TrimControls(trim));
  std::vector<ContinuousState> states;
  std::string error;
  EXPECT_TRUE(SimulateContinuous(model, t, controls, s0, ContinuousOptions(),
                                 &states, &error))
      << error;
  TrimDeviation d;
  for (size_t j = 0; j < states.size(); ++j) {
    const Eigen::Vector3d x = Eigen::Vector3d(speed * t[j], 0, 0);
    d.position = std::max(d.position, (states[j].x - x).norm());
    d.velocity = std::max(d.velocity, (states[j].v_b - s0.v_b).norm());
    d.rate = std::max(d.rate, states[j].omega_b.norm());
    d.attitude = std::max(
        d.attitude, OrientationDefect(states[j].q.data(), s0.q.data()).norm());
  }
  return d;
}

TEST_F(A4dTest, LevelTrimOfA4dMdIsSteady) {
  const LevelTrim trim;  // the rounded check values of docs/aircraft.md
  const double V = aircraft_.airspeed;
  ContinuousState d;
  std::string error;
  ASSERT_TRUE(ContinuousDerivative(*model_, LevelTrimState(V, trim.alpha),
                                   TrimControls(trim), &d, &error))
      << error;
  std::printf(
      "A-4D trim of docs/aircraft.md: residual v_b_dot = (%.3g, %.3g, %.3g) "
      "m/s^2, omega_b_dot = (%.3g, %.3g, %.3g) rad/s^2\n",
      d.v_b[0], d.v_b[1], d.v_b[2], d.omega_b[0], d.omega_b[1], d.omega_b[2]);
  // Rounding of the check values (alpha and elevator to 5e-5 deg = 8.7e-7
  // rad, throttle to 5e-6): CLa d_alpha ~ 3e-6 in CL gives ~1 N of lift
  // (1.3e-4 m/s^2 = 1.3e-5 g), T_max d_throttle ~ 0.17 N along e_1, and
  // Cma d_alpha, Cmde d_de ~ 4e-7 in Cm give ~0.5 N m (1.4e-5 rad/s^2). So a
  // residual of up to ~2e-4 m/s^2 and ~3e-5 rad/s^2 is the rounding, not an
  // error.
  EXPECT_LT(d.v_b.norm(), 2e-4);
  EXPECT_LT(d.omega_b.norm(), 3e-5);

  const TrimDeviation dev = FlyTrim(*model_, V, trim);
  std::printf(
      "A-4D trim of docs/aircraft.md, 5 s: max deviation position %.3g m, "
      "body velocity %.3g m/s, rates %.3g rad/s, attitude %.3g rad\n",
      dev.position, dev.velocity, dev.rate, dev.attitude);
  // Over T = 5 s a residual a <= 2e-4 m/s^2 moves the velocity by at most
  // a T = 1e-3 m/s and the position by a T^2 / 2 = 2.5e-3 m (the short
  // period, -1.07 1/s, damps the pitch response instead of letting it
  // grow); a pitch acceleration <= 3e-5 rad/s^2 gives rates <= 1.5e-4 rad/s
  // and an attitude change <= 4e-4 rad. Tolerances: these bounds.
  EXPECT_LT(dev.position, 2.5e-3);
  EXPECT_LT(dev.velocity, 1e-3);
  EXPECT_LT(dev.rate, 1.5e-4);
  EXPECT_LT(dev.attitude, 4e-4);
}

TEST_F(A4dTest, RefinedLevelTrimIsSteadyToRoundOff) {
  const LevelTrim rounded;
  const LevelTrim trim = RefinedTrim();
  std::printf(
      "A-4D refined level trim: alpha %.7f deg, elevator %.7f deg, "
      "throttle %.8f\n",
      trim.alpha / kDegree, trim.elevator / kDegree, trim.throttle);
  // The refined trim rounds to the check values of docs/aircraft.md (3.656 deg,
  // -1.230 deg, 0.2642).
  EXPECT_NEAR(trim.alpha / kDegree, 3.656, 5e-4);
  EXPECT_NEAR(trim.elevator / kDegree, -1.230, 5e-4);
  EXPECT_NEAR(trim.throttle, 0.2642, 5e-5);
  EXPECT_NEAR(trim.alpha, rounded.alpha, 1e-5);
  ContinuousState d;
  std::string error;
  ASSERT_TRUE(ContinuousDerivative(
      *model_, LevelTrimState(aircraft_.airspeed, trim.alpha),
      TrimControls(trim), &d, &error))
      << error;
  std::printf(
      "A-4D refined trim: residual |v_b_dot| = %.3g m/s^2, "
      "|omega_b_dot| = %.3g rad/s^2\n",
      d.v_b.norm(), d.omega_b.norm());
  EXPECT_LT(d.v_b.norm(), 1e-12);
  EXPECT_LT(d.omega_b.norm(), 1e-14);
  const TrimDeviation dev = FlyTrim(*model_, aircraft_.airspeed, trim);
  std::printf(
      "A-4D refined trim, 5 s: max deviation position %.3g m, "
      "body velocity %.3g m/s, rates %.3g rad/s, attitude %.3g rad\n",
      dev.position, dev.velocity, dev.rate, dev.attitude);
  EXPECT_LT(dev.position, 1e-8);
  EXPECT_LT(dev.velocity, 1e-9);
  EXPECT_LT(dev.rate, 1e-11);
  EXPECT_LT(dev.attitude, 1e-11);
}

// The linear law's pitching moment depends on v_b_dot (Cmad): the returned
// omega_b_dot must use the G_bar evaluated at the returned v_b_dot, and the
// returned v_b_dot must satisfy the force equation. Recomputed here from
// BodyForces directly.
TEST_F(A4dTest, DerivativeUsesTheResolvedBodyAcceleration) {
  ContinuousState s = LevelTrimState(aircraft_.airspeed, 8.0 * kDegree);
  Euler321ToQuaternion(0.3, 0.05, 0.2, s.q.data());
  s.v_b[1] = 5.0;
  s.omega_b = Eigen::Vector3d(0.4, -0.1, 0.05);
  const Eigen::Vector4d delta(0.02, -0.05, 0.01, 0.5);
  ContinuousState d;
  std::string error;
  ASSERT_TRUE(ContinuousDerivative(*model_, s, delta, &d, &error)) << error;

  const RigidBody& body = model_->body();
  const Eigen::Matrix3d alpha = Alpha(s);
  Eigen::Vector3d force, moment, force0, moment0;
  ASSERT_TRUE(
      model_->BodyForces(s.v_b, s.omega_b, d.v_b, delta, &force, &moment));
  ASSERT_TRUE(model_->BodyForces(s.v_b, s.omega_b, Eigen::Vector3d::Zero(),
                                 delta, &force0, &moment0));
  const Eigen::Vector3d newton =
      body.mass * (d.v_b + s.omega_b.cross(s.v_b)) - force -
      body.mass * alpha.transpose() * Eigen::Vector3d(0, 0, body.gravity);
  const Eigen::Vector3d euler = body.inertia * d.omega_b +
                                s.omega_b.cross(body.inertia * s.omega_b) -
                                moment;
  EXPECT_LT(newton.norm(), 1e-9 * body.mass * kStandardGravity);
  EXPECT_LT(euler.norm(), 1e-9 * moment.norm());
  // The alpha_dot term matters here (a test using v_b_dot = 0 would fail).
  EXPECT_GT((moment - moment0).norm(), 1e-3 * moment.norm());
  // Kinematics.
  EXPECT_LT((d.x - alpha * s.v_b).norm(), 1e-12 * s.v_b.norm());
  const Eigen::Quaterniond q(s.q[0], s.q[1], s.q[2], s.q[3]);
  const Eigen::Quaterniond w(0, s.omega_b[0], s.omega_b[1], s.omega_b[2]);
  const Eigen::Quaterniond qdot = q * w;
  EXPECT_LT(
      (d.q - 0.5 * Eigen::Vector4d(qdot.w(), qdot.x(), qdot.y(), qdot.z()))
          .norm(),
      1e-15);
}

// An aileron doublet: +2 deg on [0, 1] s, -2 deg on [1, 2] s, then trim.
// Splitting every control interval into two with the same controls must not
// change the states: the integrator restarts exactly at each discontinuity
// and nowhere steps across one.
TEST_F(A4dTest, DoubletHonoursControlDiscontinuities) {
  const LevelTrim trim;
  const ContinuousState s0 = LevelTrimState(aircraft_.airspeed, trim.alpha);
  const Eigen::Vector4d da(2.0 * kDegree, 0, 0, 0);
  const std::vector<double> t = {0.0, 1.0, 2.0, 4.0};
  const std::vector<Eigen::Vector4d> controls = {
      TrimControls(trim) + da, TrimControls(trim) - da, TrimControls(trim)};
  std::vector<double> t_fine;
  std::vector<Eigen::Vector4d> controls_fine;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    t_fine.push_back(t[i]);
    t_fine.push_back(0.5 * (t[i] + t[i + 1]));
    controls_fine.push_back(controls[i]);
    controls_fine.push_back(controls[i]);
  }
  t_fine.push_back(t.back());

  std::vector<ContinuousState> coarse, fine;
  std::string error;
  ASSERT_TRUE(SimulateContinuous(*model_, t, controls, s0, ContinuousOptions(),
                                 &coarse, &error))
      << error;
  ASSERT_TRUE(SimulateContinuous(*model_, t_fine, controls_fine, s0,
                                 ContinuousOptions(), &fine, &error))
      << error;
  ASSERT_EQ(fine.size(), 2 * coarse.size() - 1);
  double dx = 0, dv = 0, dw = 0, dq = 0;
  for (size_t j = 0; j < coarse.size(); ++j) {
    const ContinuousState& a = coarse[j];
    const ContinuousState& b = fine[2 * j];
    dx = std::max(dx, (a.x - b.x).norm());
    dv = std::max(dv, (a.v_b - b.v_b).norm());
    dw = std::max(dw, (a.omega_b - b.omega_b).norm());
    dq = std::max(dq, (a.q - b.q).norm());
  }
  std::printf(
      "doublet, coarse vs refined grid: max |dx| %.3g m, |dv_b| "
      "%.3g m/s, |domega_b| %.3g rad/s, |dq| %.3g\n",
      dx, dv, dw, dq);
  EXPECT_LT(dx, 1e-9);
  EXPECT_LT(dv, 1e-9);
  EXPECT_LT(dw, 1e-9);
  EXPECT_LT(dq, 1e-9);
  // The doublet did something: a clear roll at t = 1 s and back at 2 s.
  const double phi1 = QuaternionToEuler321(coarse[1].q.data())[0];
  const double phi2 = QuaternionToEuler321(coarse[2].q.data())[0];
  std::printf("doublet: roll angle %.4f deg at 1 s, %.4f deg at 2 s\n",
              phi1 / kDegree, phi2 / kDegree);
  EXPECT_GT(phi1, 2.0 * kDegree);
  EXPECT_GT(coarse[1].omega_b[0], 0.05);
  EXPECT_LT(coarse[2].omega_b[0], 0.0);
}

// RK4 at a small step agrees with DOPRI5 (same equations, different
// integrator) on the first second of the doublet.
TEST_F(A4dTest, Rk4AtSmallStepAgreesWithDopri5) {
  const LevelTrim trim;
  const ContinuousState s0 = LevelTrimState(aircraft_.airspeed, trim.alpha);
  const Eigen::Vector4d delta =
      TrimControls(trim) + Eigen::Vector4d(2.0 * kDegree, 0, 0, 0);
  std::vector<ContinuousState> dopri, rk4;
  std::string error;
  ASSERT_TRUE(SimulateContinuous(*model_, {0.0, 1.0}, {delta}, s0,
                                 ContinuousOptions(), &dopri, &error))
      << error;
  ASSERT_TRUE(SimulateRk4(*model_, 1e-3, 1000, delta, s0, &rk4, &error))
      << error;
  const ContinuousState& a = dopri.back();
  const ContinuousState& b = rk4.back();
  std::printf(
      "RK4 (dt 1 ms) vs DOPRI5 after 1 s: |dx| %.3g m, |dv_b| %.3g "
      "m/s, |domega_b| %.3g rad/s\n",
      (a.x - b.x).norm(), (a.v_b - b.v_b).norm(),
      (a.omega_b - b.omega_b).norm());
  EXPECT_LT((a.x - b.x).norm(), 1e-8);
  EXPECT_LT((a.v_b - b.v_b).norm(), 1e-9);
  EXPECT_LT((a.omega_b - b.omega_b).norm(), 1e-11);
  EXPECT_LT((a.q - b.q).norm(), 1e-11);
}

// ------------------------------------------------- implicit v_b_dot law

// A body force that depends on v_b_dot: A_bar = -m_a v_b_dot (an "added
// mass" in body axes). With zero rates the body falls with acceleration
// g m / (m + m_a); the fixed point converges for m_a < m.
struct AddedMassLaw {
  double added_mass = 0;  // [kg]
  template <typename T>
  bool operator()(const T*, const T*, const T* vdot_b, const T*, T* force_b,
                  T* moment_b) const {
    for (int k = 0; k < 3; ++k) {
      force_b[k] = T(-added_mass) * vdot_b[k];
      moment_b[k] = T(0.0);
    }
    return true;
  }
};

RigidBody FallingBody() {
  RigidBody body;
  body.mass = 2.0;
  body.inertia = Eigen::Vector3d(0.3, 0.5, 0.6).asDiagonal();
  body.gravity = kStandardGravity;
  return body;
}

TEST(ContinuousSimTest, ForceDependingOnBodyAccelerationIsResolved) {
  const RigidBody body = FallingBody();
  const auto model =
      MakeAircraftModel("added mass", body, AddedMassLaw{1.0}, 1, 1);
  ContinuousState s0;
  Euler321ToQuaternion(0.4, -0.3, 1.0, s0.q.data());  // tilted: all axes
  s0.v_b = Eigen::Vector3d(3.0, 1.0, -2.0);
  const Eigen::Vector3d v0 = Alpha(s0) * s0.v_b;
  const Eigen::Vector3d a(0, 0, kStandardGravity * 2.0 / 3.0);
  const std::vector<double> t = Grid(2.0, 4);
  std::vector<ContinuousState> states;
  std::string error;
  ASSERT_TRUE(SimulateContinuous(
      *model, t, std::vector<Eigen::Vector4d>(4, Eigen::Vector4d::Zero()), s0,
      ContinuousOptions(), &states, &error))
      << error;
  for (size_t j = 0; j < t.size(); ++j) {
    EXPECT_LT((states[j].x - (v0 * t[j] + 0.5 * a * t[j] * t[j])).norm(), 1e-9);
    EXPECT_LT((Alpha(states[j]) * states[j].v_b - (v0 + a * t[j])).norm(),
              1e-9);
  }
}

TEST(ContinuousSimTest, NonContractiveAccelerationDependenceIsAnError) {
  const auto model =
      MakeAircraftModel("added mass", FallingBody(), AddedMassLaw{3.0}, 1, 1);
  ContinuousState s0;
  Euler321ToQuaternion(0.4, -0.3, 1.0, s0.q.data());
  std::vector<ContinuousState> states;
  std::string error;
  EXPECT_FALSE(SimulateContinuous(*model, {0.0, 1.0}, {Eigen::Vector4d::Zero()},
                                  s0, ContinuousOptions(), &states, &error));
  EXPECT_THAT(error, HasSubstr("did not converge"));
  EXPECT_TRUE(states.empty());
}

// -------------------------------------------------------------- bad input

TEST_F(A4dTest, BadInputIsRejectedWithAClearError) {
  const LevelTrim trim;
  const ContinuousState s0 = LevelTrimState(aircraft_.airspeed, trim.alpha);
  const Eigen::Vector4d u = TrimControls(trim);
  const ContinuousOptions options;
  std::vector<ContinuousState> states;
  std::string error;

  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0, 1.0}, {u, u}, s0, options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("strictly increasing"));
  EXPECT_THAT(error, HasSubstr("t[2]"));
  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 2.0, 1.0}, {u, u}, s0, options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("strictly increasing"));
  EXPECT_FALSE(SimulateContinuous(
      *model_, {0.0, std::numeric_limits<double>::quiet_NaN()}, {u}, s0,
      options, &states, &error));
  EXPECT_THAT(error, HasSubstr("t[1] is not finite"));
  EXPECT_FALSE(
      SimulateContinuous(*model_, {}, {}, s0, options, &states, &error));
  EXPECT_THAT(error, HasSubstr("empty"));

  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0, 2.0}, {u}, s0, options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("expected 2 controls"));
  EXPECT_THAT(error, HasSubstr("got 1"));
  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0}, {u, u}, s0, options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("expected 1 controls"));

  Eigen::Vector4d nan_control = u;
  nan_control[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0, 2.0}, {u, nan_control},
                                  s0, options, &states, &error));
  EXPECT_THAT(error, HasSubstr("controls[1]"));
  EXPECT_THAT(error, HasSubstr("not finite"));
  EXPECT_TRUE(states.empty());

  ContinuousState zero_q = s0;
  zero_q.q.setZero();
  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0}, {u}, zero_q, options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("quaternion"));

  ContinuousOptions bad_options;
  bad_options.rel_tol = 0;
  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0}, {u}, s0, bad_options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("rel_tol"));

  // No airflow: the linear law cannot be evaluated.
  ContinuousState still = s0;
  still.v_b.setZero();
  EXPECT_FALSE(SimulateContinuous(*model_, {0.0, 1.0}, {u}, still, options,
                                  &states, &error));
  EXPECT_THAT(error, HasSubstr("cannot be evaluated"));
  EXPECT_THAT(error, HasSubstr("interval 0"));

  EXPECT_FALSE(SimulateRk4(*model_, 0.0, 10, u, s0, &states, &error));
  EXPECT_THAT(error, HasSubstr("dt"));
  EXPECT_FALSE(
      SimulateRk4(*model_, 0.01, 10, nan_control, s0, &states, &error));
  EXPECT_THAT(error, HasSubstr("not finite"));
  EXPECT_FALSE(SimulateRk4(*model_, 0.01, 10, u, still, &states, &error));
  EXPECT_THAT(error, HasSubstr("cannot be evaluated"));
}

TEST(ContinuousSimTest, SingleTimeReturnsTheInitialState) {
  const auto model =
      MakeAircraftModel("falling", FallingBody(), ZeroForceLaw{}, 1, 1);
  ContinuousState s0;
  s0.q = Eigen::Vector4d(2, 0, 0, 0);  // any norm; returned normalized
  std::vector<ContinuousState> states;
  std::string error;
  ASSERT_TRUE(SimulateContinuous(*model, {1.5}, {}, s0, ContinuousOptions(),
                                 &states, &error))
      << error;
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].q, Eigen::Vector4d(1, 0, 0, 0));
}

}  // namespace
}  // namespace continuous_sim_test
}  // namespace ifd
