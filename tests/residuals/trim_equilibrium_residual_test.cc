// Tests of the steady-maneuver equilibrium
// (residuals/dynamics/trim_equilibrium_residual.h):
//   m omega_bar x v_bar - A_bar - m alpha^T (g i_3) = 0,
//   omega_bar x (J_bar omega_bar) - G_bar = 0.
// Consistent states by independent routes: the coordinated level turn
// (forces and gyroscopic moment derived by hand), the torque-free spin about
// a principal axis, and the published A-4D level trim of
// docs/aircraft.md.
#include "ifd/residuals/dynamics/trim_equilibrium_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "Eigen/Eigenvalues"
#include "gtest/gtest.h"
#include "ifd/model/linear_aero_law.h"
#include "tests/testing/test_util.h"

namespace ifd {
namespace trim_equilibrium_residual_test {
namespace {

using test::AngleAxisWxyz;
using test::CheckAllEntriesWritten;
using test::CheckJacobians;
using test::CheckResidualContract;
using test::ConstantLaw;
using test::ContractBlock;
using test::Euclidean;
using test::EvaluateResidual;
using test::ProbeLaw;
using test::Quaternion;
using test::RandomUnitQuaternion;
using test::RandomVector3;

const std::vector<const ceres::Manifold*> kManifolds = {Quaternion(),
                                                        Euclidean()};
// Residual entries are O(1); Ridders noise reaches ~1e-12 at exact zeros.
const test::JacobianTolerance kTolerance{1e-11, 1e-8};

LinearAeroLaw A4DLaw() {
  return LinearAeroLaw::FromAircraft(test::A4DAircraftData());
}

// alpha = R3(psi) R1(phi) with Eigen.
Eigen::Vector4d HeadingAndBank(double psi, double phi) {
  return test::ToWxyz(
      Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX())));
}

// 1a. Coordinated level turn at rate Omega about i_3, speed V, heading psi:
// bank tan(phi) = Omega V / g, lift A_bar = (0, 0, -m sqrt(g^2 + Omega^2
// V^2)), omega_bar = Omega (0, sin phi, cos phi) and the gyroscopic moment
// omega_bar x J_bar omega_bar = Omega^2 ((Izz - Iyy) s c, -Ixz c^2, Ixz s c).
TEST(TrimEquilibriumResidual, ZeroInCoordinatedLevelTurn) {
  const RigidBody body = test::A4DBody();
  const double iyy = body.inertia(1, 1), izz = body.inertia(2, 2);
  const double ixz = -body.inertia(0, 2);
  const double g = body.gravity, m = body.mass, V = 193.2432;
  for (double omega_z : {0.05, -0.2, 0.4}) {
    const double phi = std::atan2(omega_z * V, g);
    const double s = std::sin(phi), c = std::cos(phi);
    ConstantLaw law;
    law.force_b = Eigen::Vector3d(
        0, 0, -m * std::sqrt(g * g + omega_z * omega_z * V * V));
    law.moment_b =
        omega_z * omega_z *
        Eigen::Vector3d((izz - iyy) * s * c, -ixz * c * c, ixz * s * c);
    for (double psi : {0.0, 0.7, -2.5}) {
      const Eigen::Vector3d v_i =
          V * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0);
      const Eigen::Vector3d omega_i(0, 0, omega_z);
      std::unique_ptr<ceres::CostFunction> cost(
          TrimEquilibriumResidual<ConstantLaw>::Create(law, body, v_i, omega_i,
                                                       test::A4DScales()));
      const Eigen::Vector4d q = HeadingAndBank(psi, phi);
      const Eigen::Vector4d minus_q = -q;
      const Eigen::Vector4d delta(0.1, -0.2, 0.3, 0.5);
      EXPECT_LT(EvaluateResidual(*cost, {q.data(), delta.data()}).norm(), 1e-14)
          << omega_z << " " << psi;
      EXPECT_LT(EvaluateResidual(*cost, {minus_q.data(), delta.data()}).norm(),
                1e-14);
      // The opposite bank is not a trim of this turn.
      const Eigen::Vector4d wrong = HeadingAndBank(psi, -phi);
      EXPECT_GT(EvaluateResidual(*cost, {wrong.data(), delta.data()}).norm(),
                1e-3);
    }
  }
}

// 1b. Free body (g = 0, no forces) spinning about a principal axis of J_bar
// and moving along it: any attitude carrying that axis is a trim.
TEST(TrimEquilibriumResidual, ZeroForTorqueFreeSpinAboutPrincipalAxis) {
  RigidBody body = test::A4DBody();
  body.gravity = 0.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(body.inertia);
  std::mt19937 rng(500);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d e_p = eig.eigenvectors().col(axis);
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const Eigen::Matrix3d alpha = test::EigenMatrix(q);
    const Eigen::Vector3d v_i = alpha * (150.0 * e_p);
    const Eigen::Vector3d omega_i = alpha * (0.8 * e_p);
    std::unique_ptr<ceres::CostFunction> cost(
        TrimEquilibriumResidual<ZeroForceLaw>::Create(
            ZeroForceLaw(), body, v_i, omega_i, test::A4DScales()));
    const Eigen::Vector4d delta = Eigen::Vector4d::Zero();
    EXPECT_LT(EvaluateResidual(*cost, {q.data(), delta.data()}).norm(), 1e-12)
        << "axis " << axis;
    EXPECT_TRUE(CheckJacobians(*cost, {q.data(), delta.data()}, kManifolds,
                               kTolerance));
  }
}

// 1c. The published level trim of the A-4D (docs/aircraft.md:
// alpha = theta = 3.656 deg, elevator -1.230 deg, throttle 0.2642), to the
// rounding of the published digits.
TEST(TrimEquilibriumResidual, PublishedA4DLevelTrimBalances) {
  const RigidBody body = test::A4DBody();
  const Eigen::Vector3d v_i(193.2432, 0, 0);
  std::unique_ptr<ceres::CostFunction> cost(
      TrimEquilibriumResidual<LinearAeroLaw>::Create(
          A4DLaw(), body, v_i, Eigen::Vector3d::Zero(), test::A4DScales()));
  const Eigen::Vector4d q =
      AngleAxisWxyz(3.656 * kDegree, Eigen::Vector3d::UnitY());
  const Eigen::Vector4d delta(0, -1.230 * kDegree, 0, 0.2642);
  const Eigen::VectorXd r = EvaluateResidual(*cost, {q.data(), delta.data()});
  // Rounding: 5e-4 deg of alpha moves Z by ~4e-5 m g, 5e-5 of throttle moves
  // X by ~2e-5 m g; the moment by ~2e-5 m g c.
  EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 2e-4) << r.transpose();
  // Lateral equations exactly balanced in symmetric flight.
  EXPECT_LT(std::abs(r[1]) + std::abs(r[3]) + std::abs(r[5]), 1e-15);
  // A degree off in pitch is clearly not a trim.
  const Eigen::Vector4d off =
      AngleAxisWxyz(4.656 * kDegree, Eigen::Vector3d::UnitY());
  EXPECT_GT(EvaluateResidual(*cost, {off.data(), delta.data()})
                .lpNorm<Eigen::Infinity>(),
            1e-2);
}

// Scaled value: gravity alone at rest-rate, identity attitude, ZeroForceLaw:
// r = (0, 0, -m g / (m g0), 0, 0, 0).
TEST(TrimEquilibriumResidual, ResidualIsTheScaledDefect) {
  RigidBody body = test::A4DBody();
  body.gravity = 2.0;
  std::unique_ptr<ceres::CostFunction> cost(
      TrimEquilibriumResidual<ZeroForceLaw>::Create(
          ZeroForceLaw(), body, Eigen::Vector3d(100, 0, 0),
          Eigen::Vector3d::Zero(), test::A4DScales()));
  const Eigen::Vector4d q(1, 0, 0, 0);
  const Eigen::Vector4d delta = Eigen::Vector4d::Zero();
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
  expected[2] = -2.0 / kStandardGravity;
  EXPECT_LT(
      (EvaluateResidual(*cost, {q.data(), delta.data()}) - expected).norm(),
      1e-15);
}

// 2. Jacobians at random points (probe law) and at an A-4D helicoidal-roll
// state with the linear aerodynamic law.
TEST(TrimEquilibriumResidual, JacobiansAtRandomPoints) {
  const RigidBody body = test::A4DBody();
  std::mt19937 rng(501);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector3d v_i =
        Eigen::Vector3d(190.0, 0, 0) + RandomVector3(20.0, &rng);
    const Eigen::Vector3d omega_i = RandomVector3(1.0, &rng);
    std::unique_ptr<ceres::CostFunction> cost(
        TrimEquilibriumResidual<ProbeLaw>::Create(ProbeLaw(), body, v_i,
                                                  omega_i, test::A4DScales()));
    const Eigen::Vector4d q = RandomUnitQuaternion(&rng);
    const Eigen::Vector4d delta = test::RandomVector(4, -0.1, 0.5, &rng);
    EXPECT_TRUE(CheckJacobians(*cost, {q.data(), delta.data()}, kManifolds,
                               kTolerance));
  }
}

TEST(TrimEquilibriumResidual, JacobiansWithLinearAeroLawAtA4DFlightState) {
  const RigidBody body = test::A4DBody();
  // Helicoidal roll reference at chi = 1 rad: v = x_dot, omega = 2 pi/T i_1.
  const double T = 12.0, R = 15.24, p = 2318.9184, chi = 1.0;
  const double chi_dot = 2.0 * kPi / T;
  const Eigen::Vector3d v_i(p / T, -R * chi_dot * std::sin(chi),
                            R * chi_dot * std::cos(chi));
  const Eigen::Vector3d omega_i(chi_dot, 0, 0);
  std::unique_ptr<ceres::CostFunction> cost(
      TrimEquilibriumResidual<LinearAeroLaw>::Create(
          A4DLaw(), body, v_i, omega_i, test::A4DScales()));
  Eigen::Vector4d q;
  Euler321ToQuaternion(57.3 * kDegree, 3.5 * kDegree, -1.0 * kDegree, q.data());
  const Eigen::Vector4d delta(-1.0 * kDegree, -1.3 * kDegree, 0.7 * kDegree,
                              0.28);
  EXPECT_TRUE(
      CheckJacobians(*cost, {q.data(), delta.data()}, kManifolds, kTolerance));
  const Eigen::Vector4d minus_q = -q;
  EXPECT_TRUE(CheckJacobians(*cost, {minus_q.data(), delta.data()}, kManifolds,
                             kTolerance));
}

// 3. Degenerate: zero rate, identity attitude (v_bar = (V, 0, 0), alpha =
// beta = 0), sign flip.
TEST(TrimEquilibriumResidual, ZeroRateIdentityAttitudeAndSignFlip) {
  const RigidBody body = test::A4DBody();
  const Eigen::Vector3d v_i(193.2432, 0, 0);
  std::unique_ptr<ceres::CostFunction> aero(
      TrimEquilibriumResidual<LinearAeroLaw>::Create(
          A4DLaw(), body, v_i, Eigen::Vector3d::Zero(), test::A4DScales()));
  std::unique_ptr<ceres::CostFunction> probe(
      TrimEquilibriumResidual<ProbeLaw>::Create(
          ProbeLaw(), body, v_i, Eigen::Vector3d::Zero(), test::A4DScales()));
  std::unique_ptr<ceres::CostFunction> zero(
      TrimEquilibriumResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, v_i,
                                                    Eigen::Vector3d::Zero(),
                                                    test::A4DScales()));
  std::mt19937 rng(502);
  const std::vector<Eigen::Vector4d> attitudes = {
      Eigen::Vector4d(1, 0, 0, 0),
      AngleAxisWxyz(3.656 * kDegree, Eigen::Vector3d::UnitY()),
      RandomUnitQuaternion(&rng)};
  const std::vector<Eigen::Vector4d> controls = {
      Eigen::Vector4d::Zero(), Eigen::Vector4d(0, -1.23 * kDegree, 0, 0.2642)};
  for (ceres::CostFunction* cost : {aero.get(), probe.get(), zero.get()}) {
    for (const Eigen::Vector4d& q : attitudes) {
      if (cost == aero.get() && std::abs(test::EigenMatrix(q)(0, 0)) < 0.2) {
        continue;  // keep airflow in the symmetry plane for the aero law
      }
      for (const Eigen::Vector4d& delta : controls) {
        const Eigen::Vector4d minus_q = -q;
        const Eigen::VectorXd r =
            EvaluateResidual(*cost, {q.data(), delta.data()});
        const Eigen::VectorXd r_flipped =
            EvaluateResidual(*cost, {minus_q.data(), delta.data()});
        EXPECT_LT((r - r_flipped).lpNorm<Eigen::Infinity>(), 1e-15);
        EXPECT_TRUE(CheckJacobians(*cost, {q.data(), delta.data()}, kManifolds,
                                   kTolerance));
        EXPECT_TRUE(CheckJacobians(*cost, {minus_q.data(), delta.data()},
                                   kManifolds, kTolerance));
      }
    }
  }
}

TEST(TrimEquilibriumResidual, ReturnsFalseWithoutAirflowInSymmetryPlane) {
  const RigidBody body = test::A4DBody();
  // Identity attitude, v along e_2: u = w = 0.
  std::unique_ptr<ceres::CostFunction> cost(
      TrimEquilibriumResidual<LinearAeroLaw>::Create(
          A4DLaw(), body, Eigen::Vector3d(0, 100, 0), Eigen::Vector3d::Zero(),
          test::A4DScales()));
  const Eigen::Vector4d q(1, 0, 0, 0), delta = Eigen::Vector4d::Zero();
  const double* params[2] = {q.data(), delta.data()};
  double r[6];
  EXPECT_FALSE(cost->Evaluate(params, r, nullptr));
}

// 4. Every residual entry written.
TEST(TrimEquilibriumResidual, WritesEveryEntry) {
  const RigidBody body = test::A4DBody();
  const Eigen::Vector3d v_i(193.0, 2.0, -3.0), omega_i(0.5, 0.01, 0.02);
  std::unique_ptr<ceres::CostFunction> aero(
      TrimEquilibriumResidual<LinearAeroLaw>::Create(
          A4DLaw(), body, v_i, omega_i, test::A4DScales()));
  std::unique_ptr<ceres::CostFunction> zero(
      TrimEquilibriumResidual<ZeroForceLaw>::Create(ZeroForceLaw(), body, v_i,
                                                    Eigen::Vector3d::Zero(),
                                                    test::A4DScales()));
  Eigen::Vector4d q;
  Euler321ToQuaternion(0.3, 0.05, 0.01, q.data());
  const Eigen::Vector4d delta(0.01, -0.02, 0.005, 0.3);
  const Eigen::Vector4d identity(1, 0, 0, 0);
  EXPECT_TRUE(CheckAllEntriesWritten(*aero, {q.data(), delta.data()}));
  EXPECT_TRUE(CheckAllEntriesWritten(*zero, {identity.data(), delta.data()}));
}

// The contract (src/testing/residual_contract.h) with the probe law at a
// random A-4D-like velocity and rate, and with the A-4D linear aerodynamic
// law at the level trim's and the helicoidal roll's velocity and rate;
// controls of a few tenths, the throttle in [0, 1].
TEST(TrimEquilibriumResidual, MeetsTheContract) {
  const RigidBody body = test::A4DBody();
  const auto delta =
      ContractBlock::Euclidean([](std::mt19937* rng, double* block) {
        Eigen::Map<Eigen::Vector4d> d(block);
        d = test::RandomVector(4, -0.3, 0.3, rng);
        d[3] = test::RandomUniform(0.0, 1.0, rng);
      });
  const std::vector<ContractBlock> blocks = {ContractBlock::Attitude(), delta};
  std::mt19937 rng(503);
  const Eigen::Vector3d v_probe =
      Eigen::Vector3d(190.0, 0, 0) + RandomVector3(20.0, &rng);
  const Eigen::Vector3d omega_probe = RandomVector3(1.0, &rng);
  std::unique_ptr<ceres::CostFunction> probe(
      TrimEquilibriumResidual<ProbeLaw>::Create(
          ProbeLaw(), body, v_probe, omega_probe, test::A4DScales()));
  EXPECT_TRUE(CheckResidualContract(*probe, blocks, {kTolerance}));
  const double T = 12.0, R = 15.24, p = 2318.9184, chi = 1.0;
  const double chi_dot = 2.0 * kPi / T;
  const Eigen::Vector3d v_roll(p / T, -R * chi_dot * std::sin(chi),
                               R * chi_dot * std::cos(chi));
  struct Flight {
    Eigen::Vector3d v_i, omega_i;
  };
  for (const Flight& flight :
       {Flight{Eigen::Vector3d(193.2432, 0, 0), Eigen::Vector3d::Zero()},
        Flight{v_roll, Eigen::Vector3d(chi_dot, 0, 0)}}) {
    std::unique_ptr<ceres::CostFunction> aero(
        TrimEquilibriumResidual<LinearAeroLaw>::Create(
            A4DLaw(), body, flight.v_i, flight.omega_i, test::A4DScales()));
    EXPECT_TRUE(CheckResidualContract(*aero, blocks, {kTolerance}));
  }
}

}  // namespace
}  // namespace trim_equilibrium_residual_test
}  // namespace ifd
