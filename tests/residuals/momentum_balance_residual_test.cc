// Tests of the element momentum balance, equations (a), (b)
// (residuals/dynamics/momentum_balance_residual.h). Consistent states are built
// from a generalized force computed here with Eigen (midpoint attitude from
// Eigen::AngleAxisd, not from the project's helpers).
#include "ifd/residuals/dynamics/momentum_balance_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/model/linear_aero_law.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace momentum_balance_residual_test {
namespace {

using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ConstantLaw;
using test::ContractBlock;
using test::ElementBlock;
using test::Euclidean;
using test::EvaluateResidual;
using test::FromWxyz;
using test::MakeElement;
using test::MakeMomenta;
using test::MomentumBlock;
using test::ProbeLaw;
using test::Quaternion;
using test::RandomUnitQuaternion;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {
    Euclidean(), Quaternion(), Euclidean(), Euclidean()};

struct ElementState {
  ElementBlock element;
  Eigen::Vector4d q_i;
  MomentumBlock pb_i, pb_next;
  std::vector<const double*> Parameters() const {
    return {element.data(), q_i.data(), pb_i.data(), pb_next.data()};
  }
};

// alpha_mid = R(omega dt / 2) alpha_i, with Eigen alone.
Eigen::Matrix3d MidpointAttitude(const Eigen::Vector3d& omega, double dt,
                                 const Eigen::Vector4d& q_i) {
  const double angle = omega.norm() * dt / 2.0;
  const Eigen::Quaterniond half =
      angle > 0.0
          ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega.normalized()))
          : Eigen::Quaterniond::Identity();
  return (half * FromWxyz(q_i).normalized()).toRotationMatrix();
}

// A state satisfying (a) and (b) exactly for the ProbeLaw: the force does
// not depend on v_bar_dot, so f follows from v, omega, alpha_mid; then
// lb_{i+1} - lb_i = dt f fixes v_bar_dot and with it the moment.
ElementState ConsistentProbeState(const ProbeLaw& law, const RigidBody& body,
                                  double dt, const Eigen::Vector3d& v,
                                  const Eigen::Vector3d& omega,
                                  const Eigen::Vector3d& h,
                                  const Eigen::Vector4d& delta,
                                  const Eigen::Vector4d& q_i) {
  const Eigen::Matrix3d A = MidpointAttitude(omega, dt, q_i);
  const Eigen::Vector3d v_b = A.transpose() * v;
  const Eigen::Vector3d omega_b = A.transpose() * omega;
  const Eigen::Vector3d force_b =
      law.a.cwiseProduct(v_b) + Eigen::Vector3d(law.k[3] * delta[3], 0, 0);
  const Eigen::Vector3d f =
      body.mass * body.gravity * Eigen::Vector3d::UnitZ() + A * force_b;
  const Eigen::Vector3d vdot_i = f / body.mass - omega.cross(v);
  const Eigen::Vector3d vdot_b = A.transpose() * vdot_i;
  const Eigen::Vector3d moment_b =
      law.b.cwiseProduct(omega_b) + law.c.cwiseProduct(vdot_b) +
      law.k.head<3>().cwiseProduct(delta.head<3>());
  const Eigen::Vector3d m = A * moment_b;
  ElementState s;
  s.element = MakeElement(v, omega, h, delta);
  s.q_i = q_i;
  s.pb_i = MakeMomenta(body.mass * v - dt / 2 * f, h - dt / 2 * m);
  s.pb_next = MakeMomenta(body.mass * v + dt / 2 * f, h + dt / 2 * m);
  return s;
}

// An arbitrary (inconsistent) state with realistic magnitudes.
ElementState RandomState(const RigidBody& body, double dt, std::mt19937* rng) {
  ElementState s;
  const Eigen::Vector3d v =
      Eigen::Vector3d(190.0, 0.0, 0.0) + RandomVector3(20.0, rng);
  const Eigen::Vector3d omega = RandomVector3(1.0, rng);
  const Eigen::Vector3d h = RandomVector3(3e4, rng);
  const Eigen::Vector4d delta(0.05, -0.04, 0.03, 0.4);
  s.element =
      MakeElement(v, omega, h, delta + test::RandomVector(4, -0.02, 0.02, rng));
  s.q_i = RandomUnitQuaternion(rng);
  const Eigen::Vector3d dv =
      dt * (9.8 * Eigen::Vector3d::UnitZ() + RandomVector3(5.0, rng));
  s.pb_i = MakeMomenta(body.mass * (v - dv / 2) + RandomVector3(1e3, rng),
                       h + RandomVector3(2e3, rng));
  s.pb_next = MakeMomenta(body.mass * (v + dv / 2) + RandomVector3(1e3, rng),
                          h + RandomVector3(2e3, rng));
  return s;
}

// A-4D in a rolling pull-out near the reference condition.
ElementState RealisticA4DState(const RigidBody& body, double dt) {
  ElementState s;
  Euler321ToQuaternion(25.0 * kDegree, 4.0 * kDegree, 1.0 * kDegree,
                       s.q_i.data());
  const Eigen::Vector3d v(193.0, 0.8, -1.2);
  const Eigen::Vector3d omega(0.45, 0.03, -0.02);
  const Eigen::Matrix3d alpha = test::EigenMatrix(s.q_i);
  const Eigen::Vector3d h = alpha * body.inertia * alpha.transpose() * omega;
  const Eigen::Vector4d delta(2.0 * kDegree, -1.5 * kDegree, 1.0 * kDegree,
                              0.3);
  s.element = MakeElement(v, omega, h, delta);
  const Eigen::Vector3d dv = dt * Eigen::Vector3d(-0.3, 1.5, 2.0);
  s.pb_i = MakeMomenta(body.mass * (v - dv / 2),
                       h - Eigen::Vector3d(300.0, -150.0, 80.0));
  s.pb_next = MakeMomenta(body.mass * (v + dv / 2),
                          h + Eigen::Vector3d(250.0, 100.0, -60.0));
  return s;
}

LinearAeroLaw A4DLaw() {
  return LinearAeroLaw::FromAircraft(test::A4DAircraftData());
}

constexpr double kDt = 6.0 / 61.0;  // straight roll element [s]

// Residuals are O(1) after scaling, but the Jacobian entries with respect to
// the momenta are O(1/(m V)) ~ 1e-6: a tight absolute floor keeps those
// entries checked (Ridders' error here is ~1e-15).
const test::JacobianTolerance kTolerance{1e-13, 1e-8};

// --- 1. Zero residual on closed-form consistent states ----------------------

TEST(MomentumBalanceResidual, ZeroUnderGravityAlone) {
  const RigidBody body = test::A4DBody();
  const Scales scales = test::A4DScales();
  std::unique_ptr<ceres::CostFunction> cost(
      MomentumBalanceResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, kDt,
                                                    scales));
  std::mt19937 rng(100);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d v = RandomVector3(200.0, &rng);
    const Eigen::Vector3d omega = RandomVector3(1.0, &rng);
    const Eigen::Vector3d h = RandomVector3(3e4, &rng);
    // f = m g i_3 exactly: lb_i = m v - dt/2 m g i_3, lb_{i+1} = m v + ...
    const Eigen::Vector3d half_impulse =
        kDt / 2 * body.mass * kStandardGravity * Eigen::Vector3d::UnitZ();
    ElementState s;
    s.element = MakeElement(v, omega, h, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
    s.q_i = RandomUnitQuaternion(&rng);
    s.pb_i = MakeMomenta(body.mass * v - half_impulse, h);
    s.pb_next = MakeMomenta(body.mass * v + half_impulse, h);
    EXPECT_LT(EvaluateResidual(*cost, s.Parameters()).lpNorm<Eigen::Infinity>(),
              1e-14);
  }
}

TEST(MomentumBalanceResidual, ZeroForTorqueFreeBodyWithoutGravity) {
  RigidBody body = test::A4DBody();
  body.gravity = 0.0;
  std::unique_ptr<ceres::CostFunction> cost(
      MomentumBalanceResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, 0.5,
                                                    test::A4DScales()));
  std::mt19937 rng(101);
  ElementState s;
  const Eigen::Vector3d v = RandomVector3(200.0, &rng);
  const Eigen::Vector3d h = RandomVector3(3e4, &rng);
  s.element =
      MakeElement(v, RandomVector3(1.0, &rng), h, Eigen::Vector4d::Zero());
  s.q_i = RandomUnitQuaternion(&rng);
  s.pb_i = MakeMomenta(body.mass * v, h);
  s.pb_next = s.pb_i;
  EXPECT_LT(EvaluateResidual(*cost, s.Parameters()).lpNorm<Eigen::Infinity>(),
            1e-15);
}

TEST(MomentumBalanceResidual, ZeroForConstantBodyForceAtMidpointAttitude) {
  const RigidBody body = test::A4DBody();
  ConstantLaw law;
  law.force_b = Eigen::Vector3d(2.0e4, -3.0e3, -7.5e4);  // [N]
  law.moment_b = Eigen::Vector3d(1.5e4, -4.0e4, 6.0e3);  // [N m]
  std::mt19937 rng(102);
  for (double dt : {kDt, 0.7}) {
    std::unique_ptr<ceres::CostFunction> cost(
        MomentumBalanceResidual<ConstantLaw>::Create(law, body, dt,
                                                     test::A4DScales()));
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Vector3d v = RandomVector3(200.0, &rng);
      const Eigen::Vector3d omega = RandomVector3(2.0, &rng);
      const Eigen::Vector3d h = RandomVector3(3e4, &rng);
      const Eigen::Vector4d q_i = RandomUnitQuaternion(&rng);
      const Eigen::Matrix3d A = MidpointAttitude(omega, dt, q_i);
      const Eigen::Vector3d f =
          body.mass * kStandardGravity * Eigen::Vector3d::UnitZ() +
          A * law.force_b;
      const Eigen::Vector3d m = A * law.moment_b;
      ElementState s;
      s.element = MakeElement(v, omega, h, Eigen::Vector4d::Zero());
      s.q_i = q_i;
      s.pb_i = MakeMomenta(body.mass * v - dt / 2 * f, h - dt / 2 * m);
      s.pb_next = MakeMomenta(body.mass * v + dt / 2 * f, h + dt / 2 * m);
      EXPECT_LT(
          EvaluateResidual(*cost, s.Parameters()).lpNorm<Eigen::Infinity>(),
          1e-14);
      // -q_i is the same attitude.
      s.q_i = -q_i;
      EXPECT_LT(
          EvaluateResidual(*cost, s.Parameters()).lpNorm<Eigen::Infinity>(),
          1e-14);
    }
  }
}

// The law sees v_bar, omega_bar, v_bar_dot (corotational) and delta in the
// right frame and order: the probe law's state-dependent force balances.
TEST(MomentumBalanceResidual, ZeroForStateDependentProbeLaw) {
  const RigidBody body = test::A4DBody();
  const ProbeLaw law;
  std::mt19937 rng(103);
  for (double dt : {kDt, 0.7}) {
    std::unique_ptr<ceres::CostFunction> cost(
        MomentumBalanceResidual<ProbeLaw>::Create(law, body, dt,
                                                  test::A4DScales()));
    for (int trial = 0; trial < 10; ++trial) {
      const ElementState s = ConsistentProbeState(
          law, body, dt, RandomVector3(200.0, &rng), RandomVector3(2.0, &rng),
          RandomVector3(3e4, &rng), test::RandomVector(4, -0.5, 0.5, &rng),
          RandomUnitQuaternion(&rng));
      EXPECT_LT(
          EvaluateResidual(*cost, s.Parameters()).lpNorm<Eigen::Infinity>(),
          1e-14);
    }
  }
}

// Each block is the defect divided by its own scale.
TEST(MomentumBalanceResidual, ResidualIsTheScaledDefect) {
  RigidBody body = test::A4DBody();
  body.gravity = 0.0;
  Scales scales;
  scales.linear_momentum = 1.0e6;
  scales.angular_momentum = 2.0e5;
  std::unique_ptr<ceres::CostFunction> cost(
      MomentumBalanceResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, kDt,
                                                    scales));
  const Eigen::Vector3d v(190, 1, 2), h(1e3, 2e3, -3e3);
  const Eigen::Vector3d dl(10, -20, 30), dh(-4, 5, 6);
  ElementState s;
  s.element = MakeElement(v, Eigen::Vector3d(0.1, 0.2, 0.3), h,
                          Eigen::Vector4d::Zero());
  s.q_i = Eigen::Vector4d(1, 0, 0, 0);
  s.pb_i = MakeMomenta(body.mass * v + dl, h + dh);
  s.pb_next = MakeMomenta(body.mass * v, h);
  const Eigen::VectorXd r = EvaluateResidual(*cost, s.Parameters());
  EXPECT_LT((r.segment<3>(0) + dl / 1.0e6).norm(), 1e-15);
  EXPECT_LT((r.segment<3>(3) + dh / 2.0e5).norm(), 1e-15);
  EXPECT_LT(r.segment<6>(6).norm(), 1e-15);
}

// --- 2. Jacobians against numeric differentiation, random points ------------

TEST(MomentumBalanceResidual, JacobiansAtRandomPoints) {
  const RigidBody body = test::A4DBody();
  std::mt19937 rng(104);
  for (double dt : {kDt, 0.7}) {
    std::unique_ptr<ceres::CostFunction> probe(
        MomentumBalanceResidual<ProbeLaw>::Create(ProbeLaw(), body, dt,
                                                  test::A4DScales()));
    std::unique_ptr<ceres::CostFunction> zero(
        MomentumBalanceResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, dt,
                                                      test::A4DScales()));
    for (int trial = 0; trial < 5; ++trial) {
      const ElementState s = RandomState(body, dt, &rng);
      EXPECT_TRUE(
          CheckJacobians(*probe, s.Parameters(), kManifolds, kTolerance));
      EXPECT_TRUE(
          CheckJacobians(*zero, s.Parameters(), kManifolds, kTolerance));
    }
  }
}

TEST(MomentumBalanceResidual, JacobiansWithLinearAeroLawAtA4DFlightState) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> cost(
      MomentumBalanceResidual<LinearAeroLaw>::Create(A4DLaw(), body, kDt,
                                                     test::A4DScales()));
  const ElementState s = RealisticA4DState(body, kDt);
  EXPECT_TRUE(CheckJacobians(*cost, s.Parameters(), kManifolds, kTolerance));
  // The same with a longer element and some sideslip.
  std::unique_ptr<ceres::CostFunction> cost_long(
      MomentumBalanceResidual<LinearAeroLaw>::Create(A4DLaw(), body, 0.5,
                                                     test::A4DScales()));
  ElementState t = RealisticA4DState(body, 0.5);
  t.element.segment<3>(ElementLayout::kVelocity) += Eigen::Vector3d(0, 8, 3);
  EXPECT_TRUE(
      CheckJacobians(*cost_long, t.Parameters(), kManifolds, kTolerance));
}

// --- 3. Degenerate points
// -----------------------------------------------------

TEST(MomentumBalanceResidual, ZeroRateIdentityAttitudeAndSignFlip) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> aero(
      MomentumBalanceResidual<LinearAeroLaw>::Create(A4DLaw(), body, kDt,
                                                     test::A4DScales()));
  std::unique_ptr<ceres::CostFunction> probe(
      MomentumBalanceResidual<ProbeLaw>::Create(ProbeLaw(), body, kDt,
                                                test::A4DScales()));
  std::vector<ElementState> states;
  {
    ElementState s = RealisticA4DState(body, kDt);  // zero rate
    s.element.segment<3>(ElementLayout::kOmega).setZero();
    states.push_back(s);
    s.q_i = Eigen::Vector4d(1, 0, 0, 0);  // and identity attitude
    states.push_back(s);
    // Level, wings level, exactly along i_1: v_bar = (V, 0, 0), beta = 0.
    s.element.segment<3>(ElementLayout::kVelocity) =
        Eigen::Vector3d(193.2432, 0, 0);
    states.push_back(s);
    s.element.segment<3>(ElementLayout::kH).setZero();
    s.pb_i = MakeMomenta(body.mass * Eigen::Vector3d(193.2432, 0, 0),
                         Eigen::Vector3d::Zero());
    s.pb_next = s.pb_i;
    states.push_back(s);
  }
  for (const ElementState& s : states) {
    for (ceres::CostFunction* cost : {aero.get(), probe.get()}) {
      EXPECT_TRUE(
          CheckJacobians(*cost, s.Parameters(), kManifolds, kTolerance));
      ElementState flipped = s;
      flipped.q_i = -s.q_i;
      const Eigen::VectorXd r = EvaluateResidual(*cost, s.Parameters());
      const Eigen::VectorXd r_flipped =
          EvaluateResidual(*cost, flipped.Parameters());
      EXPECT_LT((r - r_flipped).lpNorm<Eigen::Infinity>(), 1e-15);
      EXPECT_TRUE(
          CheckJacobians(*cost, flipped.Parameters(), kManifolds, kTolerance));
    }
  }
  // Sign flip at a rolling state too.
  const ElementState s = RealisticA4DState(body, kDt);
  ElementState flipped = s;
  flipped.q_i = -s.q_i;
  EXPECT_LT((EvaluateResidual(*aero, s.Parameters()) -
             EvaluateResidual(*aero, flipped.Parameters()))
                .lpNorm<Eigen::Infinity>(),
            1e-15);
  EXPECT_TRUE(
      CheckJacobians(*aero, flipped.Parameters(), kManifolds, kTolerance));
}

TEST(MomentumBalanceResidual, ReturnsFalseWithoutAirflow) {
  const RigidBody body = test::A4DBody();
  std::unique_ptr<ceres::CostFunction> cost(
      MomentumBalanceResidual<LinearAeroLaw>::Create(A4DLaw(), body, kDt,
                                                     test::A4DScales()));
  ElementState s = RealisticA4DState(body, kDt);
  s.element.segment<3>(ElementLayout::kVelocity).setZero();
  double r[12];
  EXPECT_FALSE(cost->Evaluate(s.Parameters().data(), r, nullptr));
}

// --- 4. Every residual entry written ----------------------------------------

TEST(MomentumBalanceResidual, WritesEveryEntry) {
  const RigidBody body = test::A4DBody();
  std::mt19937 rng(105);
  std::unique_ptr<ceres::CostFunction> aero(
      MomentumBalanceResidual<LinearAeroLaw>::Create(A4DLaw(), body, kDt,
                                                     test::A4DScales()));
  std::unique_ptr<ceres::CostFunction> zero(
      MomentumBalanceResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, kDt,
                                                    test::A4DScales()));
  std::unique_ptr<ceres::CostFunction> probe(
      MomentumBalanceResidual<ProbeLaw>::Create(ProbeLaw(), body, kDt,
                                                test::A4DScales()));
  ElementState at_rest = RealisticA4DState(body, kDt);
  at_rest.element.segment<3>(ElementLayout::kOmega).setZero();
  EXPECT_TRUE(
      CheckAllEntriesWritten(*aero, RealisticA4DState(body, kDt).Parameters()));
  EXPECT_TRUE(CheckAllEntriesWritten(*aero, at_rest.Parameters()));
  EXPECT_TRUE(
      CheckAllEntriesWritten(*zero, RandomState(body, kDt, &rng).Parameters()));
  EXPECT_TRUE(CheckAllEntriesWritten(*zero, at_rest.Parameters()));
  EXPECT_TRUE(CheckAllEntriesWritten(
      *probe, RandomState(body, kDt, &rng).Parameters()));
}

// The contract (src/testing/residual_contract.h) with the zero, probe and
// A-4D linear aerodynamic laws: elements of 50-250 m/s, rates of about
// 1 rad/s and controls of a few tenths, nodal momenta of the A-4D's mass
// and inertia.
TEST(MomentumBalanceResidual, MeetsTheContract) {
  const RigidBody body = test::A4DBody();
  const auto element =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Vector4d delta = test::RandomVector(4, -0.3, 0.3, rng);
        delta[3] = test::RandomUniform(0.0, 1.0, rng);
        Eigen::Map<ElementBlock>{block} = MakeElement(
            speed * RandomVector3(1.0, rng).normalized(),
            RandomVector3(1.0, rng), RandomVector3(4e4, rng), delta);
      });
  const auto momenta =
      ContractBlock::Euclidean([&body](std::mt19937* rng, double* block) {
        const double speed = test::RandomUniform(50.0, 250.0, rng);
        Eigen::Map<MomentumBlock>{block} = MakeMomenta(
            body.mass * speed * RandomVector3(1.0, rng).normalized(),
            RandomVector3(4e4, rng));
      });
  const std::vector<ContractBlock> blocks = {element, ContractBlock::Attitude(),
                                             momenta, momenta};
  for (double dt : {kDt, 0.7}) {
    std::unique_ptr<ceres::CostFunction> zero(
        MomentumBalanceResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, dt,
                                                      test::A4DScales()));
    EXPECT_TRUE(CheckResidualContract(*zero, blocks, {kTolerance}));
    std::unique_ptr<ceres::CostFunction> probe(
        MomentumBalanceResidual<ProbeLaw>::Create(ProbeLaw(), body, dt,
                                                  test::A4DScales()));
    EXPECT_TRUE(CheckResidualContract(*probe, blocks, {kTolerance}));
    std::unique_ptr<ceres::CostFunction> aero(
        MomentumBalanceResidual<LinearAeroLaw>::Create(A4DLaw(), body, dt,
                                                       test::A4DScales()));
    EXPECT_TRUE(CheckResidualContract(*aero, blocks, {kTolerance}));
  }
}

}  // namespace
}  // namespace momentum_balance_residual_test
}  // namespace ifd
