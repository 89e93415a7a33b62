// Tests of the linear force law (src/model/linear_aero_law.h) with the A-4D
// data: the documented level trim, each coefficient's effect by an independent
// route, Jet derivatives against numeric ones, and the degenerate state.
#include "ifd/model/linear_aero_law.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "ceres/autodiff_cost_function.h"
#include "ceres/jet.h"
#include "ceres/numeric_diff_cost_function.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/model/aircraft.h"

namespace ifd {
namespace linear_aero_law_test {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

AircraftData LoadA4d() {
  AircraftData aircraft;
  std::string error;
  const bool ok =
      LoadAircraft(std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml",
                   &aircraft, &error);
  EXPECT_TRUE(ok) << error;
  return aircraft;
}

// (force, moment) of the law at a state, in doubles.
struct State {
  Eigen::Vector3d v_b = Eigen::Vector3d::Zero();      // [m/s]
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();  // [rad/s]
  Eigen::Vector3d vdot_b = Eigen::Vector3d::Zero();   // [m/s^2]
  Eigen::Vector4d delta = Eigen::Vector4d::Zero();    // [rad, rad, rad, -]
};

Vector6d Evaluate(const LinearAeroLaw& law, const State& s) {
  Vector6d out;
  EXPECT_TRUE(law(s.v_b.data(), s.omega_b.data(), s.vdot_b.data(),
                  s.delta.data(), out.data(), out.data() + 3));
  return out;
}

// --------------------------------------------------------------------------
// (a) Level trim of docs/aircraft.md.

// Longitudinal equilibrium of level flight at speed V with alpha = theta,
// scaled: X + weight_x, Z + weight_z by m g; M by qbar S c.
Eigen::Vector3d LevelTrimResidual(const LinearAeroLaw& law, double mass,
                                  double speed, const Eigen::Vector3d& x) {
  const double alpha = x[0], elevator = x[1], throttle = x[2];
  State s;
  s.v_b << speed * std::cos(alpha), 0.0, speed * std::sin(alpha);
  s.delta << 0.0, elevator, 0.0, throttle;
  const Vector6d fm = Evaluate(law, s);
  const double weight = mass * kStandardGravity;
  const double qbar_S_c =
      0.5 * law.density * speed * speed * law.wing_area * law.chord;
  // Gravity in body axes: m g (-sin theta, 0, cos theta), theta = alpha.
  return Eigen::Vector3d((fm[0] - weight * std::sin(alpha)) / weight,
                         (fm[2] + weight * std::cos(alpha)) / weight,
                         fm[4] / qbar_S_c);
}

TEST(LinearAeroLawTest, LevelTrimOfTheDocumentedCheckValues) {
  const AircraftData a = LoadA4d();
  const LinearAeroLaw law = LinearAeroLaw::FromAircraft(a);
  const double speed = a.airspeed;

  // The documented trim, to its printed digits.
  const double kAlphaDeg = 3.6563, kElevatorDeg = -1.2298;
  const double kThrottle = 0.26419;
  const Eigen::Vector3d documented(kAlphaDeg * kDegree, kElevatorDeg * kDegree,
                                   kThrottle);

  // Lateral forces and moments vanish identically in symmetric flight.
  State s;
  s.v_b << speed * std::cos(documented[0]), 0.0,
      speed * std::sin(documented[0]);
  s.delta << 0.0, documented[1], 0.0, documented[2];
  const Vector6d fm = Evaluate(law, s);
  EXPECT_EQ(fm[1], 0.0);
  EXPECT_EQ(fm[3], 0.0);
  EXPECT_EQ(fm[5], 0.0);

  // At the printed values the residual is at the level their rounding
  // allows: one unit of the last digit of alpha (1e-4 deg) moves Z by
  // qbar S CLa 1.7e-6 = 2.1 N = 2.7e-5 m g. 1e-6 is not reachable there.
  const Eigen::Vector3d r0 = LevelTrimResidual(law, a.mass, speed, documented);
  std::printf(
      "residual at the printed trim: X %.3e, Z %.3e (of m g), "
      "M %.3e (of qbar S c)\n",
      r0[0], r0[1], r0[2]);
  EXPECT_LT(r0.lpNorm<Eigen::Infinity>(), 1e-5);

  // Solve the three longitudinal equations by Newton's method (Jacobian by
  // central differences) from a rough guess.
  Eigen::Vector3d x(3.0 * kDegree, -1.0 * kDegree, 0.3);
  int iterations = 0;
  for (; iterations < 20; ++iterations) {
    const Eigen::Vector3d r = LevelTrimResidual(law, a.mass, speed, x);
    if (r.lpNorm<Eigen::Infinity>() < 1e-14) break;
    Eigen::Matrix3d jacobian;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-7;
      Eigen::Vector3d xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      jacobian.col(k) = (LevelTrimResidual(law, a.mass, speed, xp) -
                         LevelTrimResidual(law, a.mass, speed, xm)) /
                        (2.0 * h);
    }
    x -= jacobian.lu().solve(r);
  }
  const Eigen::Vector3d r = LevelTrimResidual(law, a.mass, speed, x);
  std::printf(
      "Newton trim (%d iterations): alpha %.6f deg, elevator %.6f "
      "deg, throttle %.7f, residual %.1e\n",
      iterations, x[0] / kDegree, x[1] / kDegree, x[2],
      r.lpNorm<Eigen::Infinity>());
  // The solved trim balances forces and moment to far better than 1e-6 ...
  EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-12);
  // ... and agrees with the documented values to their printed digits.
  EXPECT_NEAR(x[0] / kDegree, kAlphaDeg, 0.5e-4);
  EXPECT_NEAR(x[1] / kDegree, kElevatorDeg, 0.5e-4);
  EXPECT_NEAR(x[2], kThrottle, 0.5e-5);
  // And with docs/aircraft.md's rounder check values.
  EXPECT_NEAR(x[0] / kDegree, 3.656, 0.5e-3);
  EXPECT_NEAR(x[1] / kDegree, -1.230, 0.5e-3);
  EXPECT_NEAR(x[2], 0.2642, 0.5e-4);
}

// --------------------------------------------------------------------------
// (b) Each coefficient's effect, by finite differences in the coefficient,
// against the partial derivative of the docs/aircraft.md formula written out
// here.

struct Derived {
  double alpha, beta, qbar_S, p_hat, q_hat, r_hat, ad_hat, CL;
};

// The non-dimensional state, computed independently of the law.
Derived DeriveState(const LinearAeroLaw& law, const State& s) {
  const double u = s.v_b[0], v = s.v_b[1], w = s.v_b[2];
  const double V = s.v_b.norm();
  Derived d;
  d.alpha = std::atan2(w, u);
  d.beta = std::asin(v / V);
  d.qbar_S = 0.5 * law.density * V * V * law.wing_area;
  d.p_hat = s.omega_b[0] * law.span / (2.0 * V);
  d.q_hat = s.omega_b[1] * law.chord / (2.0 * V);
  d.r_hat = s.omega_b[2] * law.span / (2.0 * V);
  // alpha_dot = d/dt atan2(w, u).
  const double alpha_dot =
      (u * s.vdot_b[2] - w * s.vdot_b[0]) / (u * u + w * w);
  d.ad_hat = alpha_dot * law.chord / (2.0 * V);
  d.CL = law.c.CL0 + law.c.CLa * d.alpha + law.c.CLde * s.delta[1];
  return d;
}

struct CoefficientEffect {
  const char* name;
  double LinearAeroCoefficients::*member;
  // d(X, Y, Z, L, M, N)/d(coefficient) at the state.
  Vector6d (*partial)(const LinearAeroLaw&, const State&, const Derived&);
};

// Force (X, Z) per unit CL and per unit CD.
Vector6d PerCL(const LinearAeroLaw& law, const Derived& d) {
  const double dCD_dCL = 2.0 * law.c.K * d.CL;
  const double sa = std::sin(d.alpha), ca = std::cos(d.alpha);
  Vector6d e = Vector6d::Zero();
  e[0] = d.qbar_S * (sa - dCD_dCL * ca);
  e[2] = d.qbar_S * (-ca - dCD_dCL * sa);
  return e;
}
Vector6d PerCD(const Derived& d) {
  Vector6d e = Vector6d::Zero();
  e[0] = -d.qbar_S * std::cos(d.alpha);
  e[2] = -d.qbar_S * std::sin(d.alpha);
  return e;
}
// Y, L, M, N per unit CY, Cl, Cm, Cn.
Vector6d Unit(const LinearAeroLaw& law, const Derived& d, int row) {
  Vector6d e = Vector6d::Zero();
  const double length[6] = {1, 1, 1, law.span, law.chord, law.span};
  e[row] = d.qbar_S * length[row];
  return e;
}

const CoefficientEffect kEffects[] = {
    {"CL0", &LinearAeroCoefficients::CL0,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return PerCL(l, d);
     }},
    {"CLa", &LinearAeroCoefficients::CLa,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(PerCL(l, d) * d.alpha);
     }},
    {"CLde", &LinearAeroCoefficients::CLde,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(PerCL(l, d) * s.delta[1]);
     }},
    {"CD0", &LinearAeroCoefficients::CD0,
     [](const LinearAeroLaw&, const State&, const Derived& d) {
       return PerCD(d);
     }},
    {"K", &LinearAeroCoefficients::K,
     [](const LinearAeroLaw&, const State&, const Derived& d) {
       return Vector6d(PerCD(d) * d.CL * d.CL);
     }},
    {"CYb", &LinearAeroCoefficients::CYb,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 1) * d.beta);
     }},
    {"CYda", &LinearAeroCoefficients::CYda,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 1) * s.delta[0]);
     }},
    {"CYdr", &LinearAeroCoefficients::CYdr,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 1) * s.delta[2]);
     }},
    {"Clb", &LinearAeroCoefficients::Clb,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 3) * d.beta);
     }},
    {"Clp", &LinearAeroCoefficients::Clp,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 3) * d.p_hat);
     }},
    {"Clr", &LinearAeroCoefficients::Clr,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 3) * d.r_hat);
     }},
    {"Clda", &LinearAeroCoefficients::Clda,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 3) * s.delta[0]);
     }},
    {"Cldr", &LinearAeroCoefficients::Cldr,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 3) * s.delta[2]);
     }},
    {"Cm0", &LinearAeroCoefficients::Cm0,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Unit(l, d, 4);
     }},
    {"Cma", &LinearAeroCoefficients::Cma,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 4) * d.alpha);
     }},
    {"Cmq", &LinearAeroCoefficients::Cmq,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 4) * d.q_hat);
     }},
    {"Cmad", &LinearAeroCoefficients::Cmad,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 4) * d.ad_hat);
     }},
    {"Cmde", &LinearAeroCoefficients::Cmde,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 4) * s.delta[1]);
     }},
    {"Cnb", &LinearAeroCoefficients::Cnb,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 5) * d.beta);
     }},
    {"Cnp", &LinearAeroCoefficients::Cnp,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 5) * d.p_hat);
     }},
    {"Cnr", &LinearAeroCoefficients::Cnr,
     [](const LinearAeroLaw& l, const State&, const Derived& d) {
       return Vector6d(Unit(l, d, 5) * d.r_hat);
     }},
    {"Cnda", &LinearAeroCoefficients::Cnda,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 5) * s.delta[0]);
     }},
    {"Cndr", &LinearAeroCoefficients::Cndr,
     [](const LinearAeroLaw& l, const State& s, const Derived& d) {
       return Vector6d(Unit(l, d, 5) * s.delta[2]);
     }},
};
static_assert(sizeof(kEffects) / sizeof(kEffects[0]) * sizeof(double) ==
                  sizeof(LinearAeroCoefficients),
              "every coefficient needs its effect tested");

// A non-trivial state: every input non-zero, every non-dimensional state
// well away from zero, sideslip and angle of attack of a few degrees.
State RandomState(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  State s;
  s.v_b << 190.0 + 5.0 * unit(rng), 12.0 + 2.0 * unit(rng),
      15.0 + 3.0 * unit(rng);
  s.omega_b << 0.8 + 0.1 * unit(rng), 0.2 + 0.05 * unit(rng),
      -0.3 + 0.05 * unit(rng);
  s.vdot_b << -2.0 + 0.5 * unit(rng), 1.5 + 0.5 * unit(rng),
      6.0 + 1.0 * unit(rng);
  s.delta << 0.05 + 0.01 * unit(rng), -0.04 + 0.01 * unit(rng),
      0.03 + 0.01 * unit(rng), 0.6 + 0.1 * unit(rng);
  return s;
}

TEST(LinearAeroLawTest, EachCoefficientHasItsDocumentedEffect) {
  const LinearAeroLaw base = LinearAeroLaw::FromAircraft(LoadA4d());
  for (unsigned seed : {1u, 2u, 3u}) {
    const State s = RandomState(seed);
    const Derived d = DeriveState(base, s);
    for (const CoefficientEffect& effect : kEffects) {
      SCOPED_TRACE(std::string(effect.name) + ", seed " + std::to_string(seed));
      const double eps = 1e-3;
      LinearAeroLaw plus = base, minus = base;
      plus.c.*effect.member += eps;
      minus.c.*effect.member -= eps;
      // The law is at most quadratic in any coefficient (K CL^2 in CL0,
      // CLa, CLde), so the central difference is exact up to round-off.
      const Vector6d numeric =
          (Evaluate(plus, s) - Evaluate(minus, s)) / (2.0 * eps);
      const Vector6d expected = effect.partial(base, s, d);
      const double scale = d.qbar_S * base.span;  // largest per-unit effect
      EXPECT_LT((numeric - expected).lpNorm<Eigen::Infinity>(), 1e-9 * scale)
          << "numeric " << numeric.transpose() << "\nexpected "
          << expected.transpose();
    }
  }
}

// Y and the three moments are linear in the coefficients, so they are the
// sum of coefficient times its partial: the whole law from the parts.
TEST(LinearAeroLawTest, SideForceAndMomentsAreTheSumOfTheEffects) {
  const LinearAeroLaw law = LinearAeroLaw::FromAircraft(LoadA4d());
  const State s = RandomState(7);
  const Derived d = DeriveState(law, s);
  Vector6d sum = Vector6d::Zero();
  for (const CoefficientEffect& effect : kEffects) {
    sum += law.c.*effect.member * effect.partial(law, s, d);
  }
  const Vector6d fm = Evaluate(law, s);
  const double scale = d.qbar_S * law.span;
  for (int row : {1, 3, 4, 5}) {
    EXPECT_NEAR(fm[row], sum[row], 1e-12 * scale) << row;
  }
  // X and Z from CL and CD directly, with the thrust along e_1.
  const double CD = law.c.CD0 + law.c.K * d.CL * d.CL;
  const double sa = std::sin(d.alpha), ca = std::cos(d.alpha);
  EXPECT_NEAR(fm[0],
              d.qbar_S * (d.CL * sa - CD * ca) + law.max_thrust * s.delta[3],
              1e-12 * scale);
  EXPECT_NEAR(fm[2], d.qbar_S * (-d.CL * ca - CD * sa), 1e-12 * scale);
}

// --------------------------------------------------------------------------
// (c) Jet derivatives against Ridders' numeric derivatives.

struct LawFunctor {
  LinearAeroLaw law;
  template <typename T>
  bool operator()(const T* v_b, const T* omega_b, const T* vdot_b,
                  const T* delta, T* out) const {
    return law(v_b, omega_b, vdot_b, delta, out, out + 3);
  }
};

TEST(LinearAeroLawTest, JetDerivativesMatchNumericDerivatives) {
  const LinearAeroLaw law = LinearAeroLaw::FromAircraft(LoadA4d());
  ceres::AutoDiffCostFunction<LawFunctor, 6, 3, 3, 3, 4> autodiff(
      new LawFunctor{law});
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-2;
  ceres::NumericDiffCostFunction<LawFunctor, ceres::RIDDERS, 6, 3, 3, 3, 4>
      numeric(new LawFunctor{law}, ceres::TAKE_OWNERSHIP, 6, options);

  for (unsigned seed : {11u, 12u, 13u}) {
    SCOPED_TRACE(seed);
    State s = RandomState(seed);
    const double* parameters[] = {s.v_b.data(), s.omega_b.data(),
                                  s.vdot_b.data(), s.delta.data()};
    const int sizes[] = {3, 3, 3, 4};
    const char* names[] = {"v_b", "omega_b", "vdot_b", "delta"};
    Vector6d r_auto, r_numeric;
    std::vector<std::vector<double>> j_auto(4), j_numeric(4);
    double* ja[4];
    double* jn[4];
    for (int b = 0; b < 4; ++b) {
      j_auto[b].assign(6 * sizes[b], 0.0);
      j_numeric[b].assign(6 * sizes[b], 0.0);
      ja[b] = j_auto[b].data();
      jn[b] = j_numeric[b].data();
    }
    ASSERT_TRUE(autodiff.Evaluate(parameters, r_auto.data(), ja));
    ASSERT_TRUE(numeric.Evaluate(parameters, r_numeric.data(), jn));
    // The Jet and double evaluations agree to round-off (Jet division
    // multiplies by the reciprocal).
    const Vector6d r_double = Evaluate(law, s);
    EXPECT_EQ(r_numeric, r_double);
    EXPECT_LT((r_auto - r_double).lpNorm<Eigen::Infinity>(),
              1e-14 * r_double.lpNorm<Eigen::Infinity>());
    double worst = 0.0;
    for (int b = 0; b < 4; ++b) {
      for (int row = 0; row < 6; ++row) {
        for (int col = 0; col < sizes[b]; ++col) {
          const double a = j_auto[b][row * sizes[b] + col];
          const double n = j_numeric[b][row * sizes[b] + col];
          // Relative to the size of the row's output and the input's scale.
          const double tolerance = 1e-8 * (std::abs(a) + 1.0);
          EXPECT_NEAR(a, n, tolerance)
              << names[b] << "[" << col << "], output " << row;
          worst = std::max(worst, std::abs(a - n) / (std::abs(a) + 1.0));
        }
      }
    }
    std::printf(
        "seed %u: worst |autodiff - Ridders| / (|autodiff| + 1) = "
        "%.2e\n",
        seed, worst);
  }
}

// --------------------------------------------------------------------------
// (d) No airflow in the symmetry plane.

TEST(LinearAeroLawTest, RejectsZeroAirspeedInTheSymmetryPlane) {
  const LinearAeroLaw law = LinearAeroLaw::FromAircraft(LoadA4d());
  const double omega[3] = {0.1, 0.2, 0.3};
  const double vdot[3] = {1.0, 0.0, 2.0};
  const double delta[4] = {0.01, 0.02, 0.03, 0.5};
  double force[3], moment[3];
  for (double v : {0.0, 5.0, -5.0}) {
    SCOPED_TRACE(v);
    const double v_b[3] = {0.0, v, 0.0};
    EXPECT_FALSE(law(v_b, omega, vdot, delta, force, moment));
  }
  // The same with Jets.
  using Jet = ceres::Jet<double, 4>;
  const Jet v_b[3] = {Jet(0.0, 0), Jet(0.0, 1), Jet(0.0, 2)};
  const Jet omega_j[3] = {Jet(0.1), Jet(0.2), Jet(0.3)};
  const Jet vdot_j[3] = {Jet(1.0), Jet(0.0), Jet(2.0)};
  const Jet delta_j[4] = {Jet(0.0), Jet(0.0), Jet(0.0), Jet(0.5, 3)};
  Jet force_j[3], moment_j[3];
  EXPECT_FALSE(law(v_b, omega_j, vdot_j, delta_j, force_j, moment_j));
  // A small but non-zero airspeed is evaluated.
  const double v_small[3] = {1e-3, 0.0, 0.0};
  EXPECT_TRUE(law(v_small, omega, vdot, delta, force, moment));
}

}  // namespace
}  // namespace linear_aero_law_test
}  // namespace ifd
