// Tests of the time laws of maneuver files (maneuvers/files/motion_terms.h):
// every primitive's rate and acceleration against Ridders-free central
// differences of its own value (an independent route), the closed forms at
// the ends of the transitions, the helix against the C++ helicoidal roll,
// expressions (values, derivatives, parse errors with their position) and
// tables (interpolation, non-increasing times), the turn between straight
// legs against an independent quadrature.
#include "ifd/maneuvers/files/motion_terms.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/maneuvers/helicoidal_roll.h"

namespace ifd {
namespace motion_terms_test {
namespace {

// Central differences of the value (and of the rate) at t, step h.
void ExpectDerivativesMatch(const ScalarTerm& term, double t, double h,
                            double tolerance) {
  const ScalarSample s = term.At(t);
  const double rate = (term.At(t + h).value - term.At(t - h).value) / (2 * h);
  const double acceleration =
      (term.At(t + h).rate - term.At(t - h).rate) / (2 * h);
  EXPECT_NEAR(s.rate, rate, tolerance * (1 + std::abs(rate))) << "t = " << t;
  EXPECT_NEAR(s.acceleration, acceleration,
              tolerance * (1 + std::abs(acceleration)))
      << "t = " << t;
}

TEST(MotionTerms, PrimitiveDerivativesMatchDifferences) {
  const double T = 10.0;
  const std::vector<std::shared_ptr<const ScalarTerm>> terms = {
      MakePolynomial({1.0, -2.0, 0.5, 0.25}), MakeRamp(360.0, T),
      MakeSinusoid(22.5, 1.5, 0.3, T), MakeCosineBump(-60.0, 2.0, 8.0),
      MakeQuintic(150.0, 1.0, 9.0)};
  for (const auto& term : terms) {
    for (double t : {0.5, 1.7, 3.3, 5.0, 7.9, 9.4}) {
      ExpectDerivativesMatch(*term, t, 1e-5, 1e-6);
    }
  }
}

TEST(MotionTerms, TransitionsEndWithZeroRateAndAcceleration) {
  const std::shared_ptr<const ScalarTerm> q = MakeQuintic(150.0, 1.0, 9.0);
  for (double t : {0.0, 1.0}) {
    EXPECT_EQ(q->At(t).value, 0.0);
    EXPECT_EQ(q->At(t).rate, 0.0);
  }
  EXPECT_NEAR(q->At(9.0).value, 150.0, 1e-12);
  EXPECT_NEAR(q->At(9.0 - 1e-9).rate, 0.0, 1e-6);
  EXPECT_NEAR(q->At(5.0).value, 75.0, 1e-12);  // symmetric about the middle
  const std::shared_ptr<const ScalarTerm> b = MakeCosineBump(-60.0, 2.0, 8.0);
  EXPECT_NEAR(b->At(5.0).value, -60.0, 1e-12);
  EXPECT_EQ(b->At(1.0).value, 0.0);
  EXPECT_NEAR(b->At(8.0 - 1e-9).rate, 0.0, 1e-6);
}

TEST(MotionTerms, HelixIsTheHelicoidalRollPath) {
  const double T = 12.0, R = 15.24, p = 2318.9184;
  const HelicoidalRollMotion cpp(R, p, T);
  const std::shared_ptr<const VectorTerm> helix = MakeHelix(R, p, 1, 0, T);
  for (double t : {0.0, 1.3, 6.0, 11.7, 12.0}) {
    const VectorSample s = helix->At(t);
    EXPECT_LE((s.value - *cpp.Position(t)).norm(), 1e-12);
    EXPECT_LE((s.rate - cpp.Velocity(t)).norm(), 1e-12);
    // Acceleration by differences of the C++ velocity.
    const Eigen::Vector3d a =
        (cpp.Velocity(t + 1e-5) - cpp.Velocity(t - 1e-5)) / 2e-5;
    EXPECT_LE((s.acceleration - a).norm(), 1e-6);
  }
}

TEST(MotionTerms, CircleAndLine) {
  const double T = 60.0, R = 1000.0;
  const std::shared_ptr<const VectorTerm> left = MakeCircle(R, 1, -1, T);
  EXPECT_LE(left->At(0).value.norm(), 1e-12);
  EXPECT_LE((left->At(T / 2).value - Eigen::Vector3d(0, -2 * R, 0)).norm(),
            1e-9);
  const double w = 2 * kPi / T;
  EXPECT_LE((left->At(0).rate - Eigen::Vector3d(R * w, 0, 0)).norm(), 1e-12);
  EXPECT_LE(
      (left->At(0).acceleration - Eigen::Vector3d(0, -R * w * w, 0)).norm(),
      1e-12);  // centripetal, to the left
  const std::shared_ptr<const VectorTerm> line =
      MakeLine(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(100, 0, -5));
  EXPECT_LE((line->At(2).value - Eigen::Vector3d(201, 2, -7)).norm(), 1e-12);
  const std::shared_ptr<const VectorTerm> on_y =
      MakeOnAxis(1, MakeRamp(10.0, 5.0));
  EXPECT_EQ(on_y->At(2.5).value, Eigen::Vector3d(0, 5, 0));
}

// The turn between straight legs: its rate and acceleration against central
// differences of its value and rate; its heading change, turn rate and
// straight legs; its position against a composite Simpson integral of
// V (cos psi, sin psi) with psi from the rate's own differences (an
// independent quadrature, 20,000 panels); and during the steady part a
// circle of radius V / r.
TEST(MotionTerms, TurnBetweenStraightLegs) {
  const double V = 193.2432, t0 = 5, t1 = 26.8708, entry = 4;
  const double change = 90 * kDegree;
  const std::shared_ptr<const VectorTerm> turn =
      MakeTurn(change, t0, t1, entry, V);
  auto heading = [&](double t) {
    const Eigen::Vector3d v = turn->At(t).rate;
    return std::atan2(v[1], v[0]);
  };
  for (double t : {1.0, 5.5, 8.0, 15.0, 24.0, 26.5, 30.0}) {
    const VectorSample s = turn->At(t);
    const double h = 1e-4;
    const Eigen::Vector3d rate =
        (turn->At(t + h).value - turn->At(t - h).value) / (2 * h);
    const Eigen::Vector3d acceleration =
        (turn->At(t + h).rate - turn->At(t - h).rate) / (2 * h);
    EXPECT_LE((s.rate - rate).norm(), 1e-6 * V) << t;
    EXPECT_LE((s.acceleration - acceleration).norm(), 1e-5) << t;
    EXPECT_NEAR(s.rate.norm(), V, 1e-9 * V);
    EXPECT_EQ(s.value[2], 0.0);
  }
  EXPECT_NEAR(heading(2.0), 0.0, 1e-12);
  EXPECT_NEAR(heading(30.0), change, 1e-12);
  const double r = change / (t1 - t0 - entry);
  EXPECT_NEAR((heading(15.0 + 1e-3) - heading(15.0 - 1e-3)) / 2e-3, r, 1e-9);
  // Simpson's rule on V (cos psi, sin psi) from 0 to t.
  for (double t : {12.0, 26.8708, 32.0}) {
    const int panels = 20000;
    const double dt = t / panels;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = 0; k <= panels; ++k) {
      const double psi = heading(k * dt);
      const double weight = (k == 0 || k == panels) ? 1 : (k % 2 ? 4 : 2);
      sum += weight * Eigen::Vector2d(std::cos(psi), std::sin(psi));
    }
    const Eigen::Vector2d simpson = V * dt / 3 * sum;
    EXPECT_LE((turn->At(t).value.head<2>() - simpson).norm(), 1e-6) << t;
  }
  // The steady part is a circle of radius V / r: equidistant from a centre.
  const Eigen::Vector3d p = turn->At(15).value, v = turn->At(15).rate;
  const Eigen::Vector3d centre =
      p + V / r * Eigen::Vector3d(-v[1], v[0], 0).normalized();
  for (double t : {10.0, 15.0, 20.0}) {
    EXPECT_NEAR((turn->At(t).value - centre).norm(), V / r, 1e-7 * V / r);
  }
}

TEST(MotionTerms, ExpressionsOfTAndPeriod) {
  std::string error;
  const std::shared_ptr<const ScalarTerm> e = MakeExpression(
      "22.5*(cos(3*pi*t/T) - 9*cos(pi*t/T) + 8)", 6.0, 193.0, &error);
  ASSERT_NE(e, nullptr) << error;
  for (double t : {0.0, 1.0, 3.0, 5.5}) {
    const double a = kPi * t / 6.0;
    EXPECT_NEAR(e->At(t).value, 22.5 * (std::cos(3 * a) - 9 * std::cos(a) + 8),
                1e-12);
    EXPECT_NEAR(e->At(t).rate,
                22.5 * kPi / 6.0 * (9 * std::sin(a) - 3 * std::sin(3 * a)),
                1e-7);
    EXPECT_NEAR(
        e->At(t).acceleration,
        22.5 * kPi * kPi / 36.0 * (9 * std::cos(a) - 9 * std::cos(3 * a)),
        1e-5);
  }
  const std::shared_ptr<const ScalarTerm> v =
      MakeExpression("V*t", 6, 193, &error);
  ASSERT_NE(v, nullptr) << error;
  EXPECT_DOUBLE_EQ(v->At(2.0).value, 386.0);
}

TEST(MotionTerms, ExpressionErrorsNameThePosition) {
  std::string error;
  EXPECT_EQ(MakeExpression("2*t + * 3", 6, 193, &error), nullptr);
  EXPECT_NE(error.find("position 7"), std::string::npos) << error;
  EXPECT_EQ(MakeExpression("sin(t", 6, 193, &error), nullptr);
  EXPECT_NE(error.find("position"), std::string::npos) << error;
  EXPECT_EQ(MakeExpression("2*x", 6, 193, &error), nullptr);
  EXPECT_NE(error.find("position 3"), std::string::npos) << error;
  EXPECT_EQ(MakeExpression("1/(t-t)", 6, 193, &error), nullptr);  // inf at 0
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;
}

TEST(MotionTerms, TablesInterpolateAndRefuseNonIncreasingTimes) {
  std::string error;
  const std::shared_ptr<const ScalarTerm> table =
      MakeTable({0, 1, 2, 4}, {0, 10, 20, 40}, &error);
  ASSERT_NE(table, nullptr) << error;
  // Linear data: the Catmull-Rom Hermite spline reproduces it.
  for (double t : {0.5, 1.0, 1.5, 3.0}) {
    EXPECT_NEAR(table->At(t).value, 10 * t, 1e-12);
    EXPECT_NEAR(table->At(t).rate, 10.0, 1e-12);
  }
  ExpectDerivativesMatch(*MakeTable({0, 1, 2, 4}, {0, 3, -1, 2}, &error), 2.7,
                         1e-5, 1e-6);
  EXPECT_EQ(MakeTable({0, 1, 1, 2}, {0, 1, 2, 3}, &error), nullptr);
  EXPECT_NE(error.find("row 3: the times must increase, got t = 1 after 1"),
            std::string::npos)
      << error;
  EXPECT_EQ(MakeTable({0}, {0}, &error), nullptr);
}

}  // namespace
}  // namespace motion_terms_test
}  // namespace ifd
