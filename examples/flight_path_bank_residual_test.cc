// Tests of this project's own constraint type (flight_path_bank_residual.h)
// with ifd's installed contract check (ifd/testing/residual_contract.h,
// target ifd::testing) and GoogleTest: the closed form of the bank in
// horizontal flight along the nose, where the bank about the flight path is
// the body's roll, and the contract every residual of ifd meets
// (tangent-space Jacobians against numeric ones, every entry written, q and
// -q, identity, tiny and random rotations).
#include "flight_path_bank_residual.h"

#include <cmath>
#include <memory>

#include "Eigen/Geometry"
#include "gtest/gtest.h"
#include "ifd/testing/residual_contract.h"

namespace level_turn {
namespace {

// Heading psi, then roll phi about the nose (no pitch), [w, x, y, z].
Eigen::Vector4d HeadingThenRoll(double psi, double phi) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX());
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

double Residual(const ceres::CostFunction& cost, const Eigen::Vector4d& q) {
  const double* parameters[] = {q.data()};
  double r = 0;
  EXPECT_TRUE(cost.Evaluate(parameters, &r, nullptr));
  return r;
}

// Flying along the nose at heading psi, level: the flight path's bank is
// the roll, so r = phi - mu_ref (one angle scale of 0.5 rad: r doubles).
TEST(FlightPathBankResidualTest, TheBankAlongTheNoseIsTheRoll) {
  ifd::Scales scales;
  scales.angle = 0.5;
  for (double psi : {0.0, 0.7, -2.5}) {
    const Eigen::Vector3d v(150 * std::cos(psi), 150 * std::sin(psi), 0);
    for (double phi : {0.0, 0.3, -1.2, 3.0}) {
      std::unique_ptr<ceres::CostFunction> cost(
          FlightPathBankResidual::Create(v, phi - 0.1, scales));
      EXPECT_NEAR(Residual(*cost, HeadingThenRoll(psi, phi)), 0.1 / 0.5, 1e-12)
          << "psi " << psi << " phi " << phi;
      EXPECT_NEAR(Residual(*cost, -HeadingThenRoll(psi, phi)), 0.1 / 0.5,
                  1e-12);
    }
  }
}

// The wrap: a bank of 179 deg against a reference of -179 deg is 2 deg off.
TEST(FlightPathBankResidualTest, WrapsAtHalfATurn) {
  const double deg = M_PI / 180;
  std::unique_ptr<ceres::CostFunction> cost(FlightPathBankResidual::Create(
      Eigen::Vector3d(100, 0, 0), -179 * deg, ifd::Scales()));
  EXPECT_NEAR(Residual(*cost, HeadingThenRoll(0, 179 * deg)), -2 * deg, 1e-12);
}

TEST(FlightPathBankResidualTest, MeetsTheContract) {
  std::unique_ptr<ceres::CostFunction> cost(FlightPathBankResidual::Create(
      Eigen::Vector3d(120, 40, -15), 0.4, ifd::Scales()));
  EXPECT_TRUE(ifd::test::CheckResidualContract(
      *cost, {ifd::test::ContractBlock::Attitude()}));
}

}  // namespace
}  // namespace level_turn
