// Shared helpers of the unit tests:
//   - CheckJacobians: analytic Jacobians of a ceres::CostFunction against
//     Ridders-extrapolated central differences in the TANGENT space of each
//     parameter block's manifold (ceres::QuaternionManifold for quaternions,
//     Euclidean otherwise), with an absolute-plus-relative tolerance
//     |J_analytic - J_numeric| <= atol + rtol |J_numeric| per entry.
//     (ceres::GradientChecker's purely relative test fails where an exact
//     zero comes out as 1e-16.) With IFD_JACOBIAN_REPORT set in the
//     environment, every check prints its worst entry to stderr.
//   - CheckAllEntriesWritten: residuals and Jacobians pre-filled with NaN,
//     evaluated with no, all and each single Jacobian requested; every entry
//     must come back finite.
//   - Seeded random unit quaternions and vectors, conversions between our
//     [w, x, y, z] storage and Eigen::Quaterniond, and the A-4D data of
//     ../shared/aircraft/A4D.md built in code (no YAML loader involved).
// Namespace ifd::test (not "testing": inside namespace ifd that name would
// shadow GoogleTest's ::testing).
#ifndef IFD_TESTS_TEST_UTIL_H_
#define IFD_TESTS_TEST_UTIL_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/cost_function.h"
#include "ceres/manifold.h"
#include "gtest/gtest.h"
#include "src/aircraft.h"
#include "src/notation.h"
#include "src/rigid_body.h"

namespace ifd {
namespace test {

// ---------------------------------------------------------------------------
// Manifolds. A null manifold pointer means the Euclidean space of the block.

inline const ceres::Manifold* Quaternion() {
  static const ceres::QuaternionManifold manifold;
  return &manifold;
}
inline const ceres::Manifold* Euclidean() { return nullptr; }

// ---------------------------------------------------------------------------
// Random numbers (seeded by the caller; reproducible on one standard library).

inline double RandomUniform(double lo, double hi, std::mt19937* rng) {
  return std::uniform_real_distribution<double>(lo, hi)(*rng);
}

// Entries uniform in [lo, hi].
inline Eigen::VectorXd RandomVector(int n, double lo, double hi,
                                    std::mt19937* rng) {
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = RandomUniform(lo, hi, rng);
  return v;
}

// Entries uniform in [-scale, scale].
inline Eigen::Vector3d RandomVector3(double scale, std::mt19937* rng) {
  return RandomVector(3, -scale, scale, rng);
}

// Unit quaternion [w, x, y, z], uniform on SO(3) (normalized Gaussian).
inline Eigen::Vector4d RandomUnitQuaternion(std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector4d q;
  do {
    for (int k = 0; k < 4; ++k) q[k] = normal(*rng);
  } while (q.norm() < 1e-3);
  return q.normalized();
}

// ---------------------------------------------------------------------------
// Eigen <-> [w, x, y, z].

inline Eigen::Vector4d ToWxyz(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}
inline Eigen::Quaterniond FromWxyz(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
// Quaternion of angle `angle` about the unit vector `axis`, [w, x, y, z].
inline Eigen::Vector4d AngleAxisWxyz(double angle,
                                     const Eigen::Vector3d& axis) {
  return ToWxyz(Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)));
}
// Quaternion of a rotation vector psi built with Eigen alone.
inline Eigen::Vector4d RotationVectorWxyz(const Eigen::Vector3d& psi) {
  const double angle = psi.norm();
  if (angle == 0.0) return Eigen::Vector4d(1, 0, 0, 0);
  return AngleAxisWxyz(angle, psi / angle);
}
// Rotation matrix of [w, x, y, z] computed by Eigen.
inline Eigen::Matrix3d EigenMatrix(const Eigen::Vector4d& q) {
  return FromWxyz(q).normalized().toRotationMatrix();
}

// Skew matrix [v]x, [v]x a = v x a.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return s;
}

// ---------------------------------------------------------------------------
// Parameter blocks (layouts of src/notation.h).

using ElementBlock = Eigen::Matrix<double, ElementLayout::kSize, 1>;
using MomentumBlock = Eigen::Matrix<double, MomentumLayout::kSize, 1>;

inline ElementBlock MakeElement(const Eigen::Vector3d& v,
                                const Eigen::Vector3d& omega,
                                const Eigen::Vector3d& h,
                                const Eigen::Vector4d& delta) {
  ElementBlock e;
  e.segment<3>(ElementLayout::kVelocity) = v;
  e.segment<3>(ElementLayout::kOmega) = omega;
  e.segment<3>(ElementLayout::kH) = h;
  e.segment<4>(ElementLayout::kDelta) = delta;
  return e;
}

inline MomentumBlock MakeMomenta(const Eigen::Vector3d& lb,
                                 const Eigen::Vector3d& hb) {
  MomentumBlock p;
  p.segment<3>(MomentumLayout::kLinear) = lb;
  p.segment<3>(MomentumLayout::kAngular) = hb;
  return p;
}

// ---------------------------------------------------------------------------
// Evaluation helpers.

// Residual of `cost` at `parameters` (blocks in the cost's order). Fails the
// calling test (non-fatally) and returns NaNs if evaluation fails.
inline Eigen::VectorXd EvaluateResidual(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters) {
  Eigen::VectorXd r(cost.num_residuals());
  r.setConstant(std::numeric_limits<double>::quiet_NaN());
  const bool ok = cost.Evaluate(parameters.data(), r.data(), nullptr);
  EXPECT_TRUE(ok) << "CostFunction::Evaluate returned false";
  if (!ok) r.setConstant(std::numeric_limits<double>::quiet_NaN());
  return r;
}

namespace internal {

// r(Plus(x, delta e_k)) for one parameter block `block`, tangent direction k.
inline bool EvaluatePerturbed(const ceres::CostFunction& cost,
                              const std::vector<const double*>& parameters,
                              int block, const ceres::Manifold* manifold, int k,
                              double delta, Eigen::VectorXd* r) {
  const int ambient = cost.parameter_block_sizes()[block];
  const int tangent = manifold ? manifold->TangentSize() : ambient;
  Eigen::VectorXd x_plus(ambient);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(tangent);
  d[k] = delta;
  if (manifold) {
    if (!manifold->Plus(parameters[block], d.data(), x_plus.data())) {
      return false;
    }
  } else {
    x_plus = Eigen::Map<const Eigen::VectorXd>(parameters[block], ambient) + d;
  }
  std::vector<const double*> p = parameters;
  p[block] = x_plus.data();
  r->resize(cost.num_residuals());
  return cost.Evaluate(p.data(), r->data(), nullptr);
}

// Ridders' extrapolation of central differences (Numerical Recipes dfridr,
// vector-valued): derivative of r(Plus(x, t e_k)) at t = 0, starting from
// step h0. *error is the extrapolation's error estimate (max norm).
inline bool RiddersDerivative(const ceres::CostFunction& cost,
                              const std::vector<const double*>& parameters,
                              int block, const ceres::Manifold* manifold, int k,
                              double h0, Eigen::VectorXd* derivative,
                              double* error) {
  constexpr int kTable = 10;
  constexpr double kShrink = 1.4;
  constexpr double kShrink2 = kShrink * kShrink;
  constexpr double kSafe = 2.0;
  Eigen::VectorXd a[kTable][kTable];
  Eigen::VectorXd r_plus, r_minus;
  auto central = [&](double h, Eigen::VectorXd* d) {
    if (!EvaluatePerturbed(cost, parameters, block, manifold, k, h, &r_plus) ||
        !EvaluatePerturbed(cost, parameters, block, manifold, k, -h,
                           &r_minus)) {
      return false;
    }
    *d = (r_plus - r_minus) / (2.0 * h);
    return true;
  };
  double h = h0;
  if (!central(h, &a[0][0])) return false;
  *derivative = a[0][0];
  *error = std::numeric_limits<double>::infinity();
  for (int i = 1; i < kTable; ++i) {
    h /= kShrink;
    if (!central(h, &a[0][i])) return false;
    double factor = kShrink2;
    for (int j = 1; j <= i; ++j) {
      a[j][i] = (a[j - 1][i] * factor - a[j - 1][i - 1]) / (factor - 1.0);
      factor *= kShrink2;
      const double e =
          std::max((a[j][i] - a[j - 1][i]).lpNorm<Eigen::Infinity>(),
                   (a[j][i] - a[j - 1][i - 1]).lpNorm<Eigen::Infinity>());
      if (e <= *error) {
        *error = e;
        *derivative = a[j][i];
      }
    }
    if ((a[i][i] - a[i - 1][i - 1]).lpNorm<Eigen::Infinity>() >=
        kSafe * *error) {
      break;
    }
  }
  return true;
}

}  // namespace internal

struct JacobianTolerance {
  double atol = 1e-10;  // absolute, in residual units per tangent unit
  double rtol = 1e-8;   // relative to |J_numeric|
};

// Compares, for every parameter block b, the analytic tangent Jacobian
// J_b(x) * PlusJacobian_b(x) with Ridders central differences of
// r(Plus_b(x_b, d)) with respect to d at d = 0. `manifolds[b]` is the
// block's manifold (nullptr: Euclidean). Starting step of the
// extrapolation: 1e-2 on a manifold's tangent, 1e-2 max(1, |x_k|) in a
// Euclidean block. On failure reports the worst entry (largest ratio of
// |J_a - J_n| to the allowed atol + rtol |J_n|) and the number of failures.
inline ::testing::AssertionResult CheckJacobians(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters,
    const std::vector<const ceres::Manifold*>& manifolds,
    const JacobianTolerance& tolerance = JacobianTolerance()) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  const int num_blocks = static_cast<int>(sizes.size());
  const int num_residuals = cost.num_residuals();
  if (static_cast<int>(parameters.size()) != num_blocks ||
      static_cast<int>(manifolds.size()) != num_blocks) {
    return ::testing::AssertionFailure()
           << "expected " << num_blocks << " parameter blocks and manifolds, "
           << "got " << parameters.size() << " and " << manifolds.size();
  }
  using RowMajor =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<RowMajor> jacobians(num_blocks);
  std::vector<double*> jacobian_ptrs(num_blocks);
  for (int b = 0; b < num_blocks; ++b) {
    jacobians[b].resize(num_residuals, sizes[b]);
    jacobian_ptrs[b] = jacobians[b].data();
  }
  Eigen::VectorXd r(num_residuals);
  if (!cost.Evaluate(parameters.data(), r.data(), jacobian_ptrs.data())) {
    return ::testing::AssertionFailure()
           << "Evaluate with Jacobians returned false";
  }

  double worst_ratio = 0;
  int failures = 0;
  std::ostringstream worst;
  for (int b = 0; b < num_blocks; ++b) {
    const ceres::Manifold* manifold = manifolds[b];
    if (manifold && manifold->AmbientSize() != sizes[b]) {
      return ::testing::AssertionFailure()
             << "block " << b << ": manifold ambient size "
             << manifold->AmbientSize() << " != block size " << sizes[b];
    }
    const int tangent = manifold ? manifold->TangentSize() : sizes[b];
    RowMajor plus_jacobian(sizes[b], tangent);
    if (manifold) {
      if (!manifold->PlusJacobian(parameters[b], plus_jacobian.data())) {
        return ::testing::AssertionFailure()
               << "block " << b << ": PlusJacobian failed";
      }
    } else {
      plus_jacobian.setIdentity();
    }
    const Eigen::MatrixXd analytic = jacobians[b] * plus_jacobian;
    for (int k = 0; k < tangent; ++k) {
      const double h0 =
          manifold ? 1e-2 : 1e-2 * std::max(1.0, std::abs(parameters[b][k]));
      Eigen::VectorXd numeric;
      double error = 0;
      if (!internal::RiddersDerivative(cost, parameters, b, manifold, k, h0,
                                       &numeric, &error)) {
        return ::testing::AssertionFailure()
               << "block " << b << ", tangent " << k
               << ": evaluation failed during numeric differentiation";
      }
      for (int i = 0; i < num_residuals; ++i) {
        const double diff = std::abs(analytic(i, k) - numeric[i]);
        const double allowed =
            tolerance.atol + tolerance.rtol * std::abs(numeric[i]);
        const double ratio = diff / allowed;
        if (!(diff <= allowed)) ++failures;
        if (!(ratio <= worst_ratio)) {
          worst_ratio = ratio;
          worst.str("");
          worst.precision(17);
          worst << "block " << b << (manifold ? " (tangent)" : "")
                << ", residual " << i << ", column " << k << ": analytic "
                << analytic(i, k) << ", numeric " << numeric[i] << ", |diff| "
                << diff << ", allowed " << allowed
                << ", Ridders error estimate " << error;
        }
      }
    }
  }
  if (failures > 0) {
    return ::testing::AssertionFailure()
           << failures << " Jacobian entries out of tolerance (atol "
           << tolerance.atol << ", rtol " << tolerance.rtol
           << "); worst: " << worst.str();
  }
  if (std::getenv("IFD_JACOBIAN_REPORT") != nullptr) {
    std::cerr << "[CheckJacobians] worst ratio " << worst_ratio << ": "
              << worst.str() << "\n";
  }
  return ::testing::AssertionSuccess() << "worst ratio " << worst_ratio;
}

// Pre-fills residuals and Jacobians with NaN and evaluates with no
// Jacobian, all Jacobians and each single Jacobian requested. Fails if an
// evaluation returns false or any requested entry is left non-finite.
inline ::testing::AssertionResult CheckAllEntriesWritten(
    const ceres::CostFunction& cost,
    const std::vector<const double*>& parameters) {
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  const int num_blocks = static_cast<int>(sizes.size());
  const int num_residuals = cost.num_residuals();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Request pattern: -1 = none, num_blocks = all, else the one block.
  for (int pattern = -1; pattern <= num_blocks; ++pattern) {
    std::vector<double> r(num_residuals, nan);
    std::vector<std::vector<double>> jac(num_blocks);
    std::vector<double*> jac_ptrs(num_blocks, nullptr);
    for (int b = 0; b < num_blocks; ++b) {
      if (pattern == num_blocks || pattern == b) {
        jac[b].assign(num_residuals * sizes[b], nan);
        jac_ptrs[b] = jac[b].data();
      }
    }
    const std::string what =
        pattern < 0
            ? "no Jacobian"
            : (pattern == num_blocks
                   ? "all Jacobians"
                   : "only the Jacobian of block " + std::to_string(pattern));
    if (!cost.Evaluate(parameters.data(), r.data(),
                       pattern < 0 ? nullptr : jac_ptrs.data())) {
      return ::testing::AssertionFailure()
             << "Evaluate returned false (" << what << ")";
    }
    for (int i = 0; i < num_residuals; ++i) {
      if (!std::isfinite(r[i])) {
        return ::testing::AssertionFailure()
               << "residual " << i << " not written (" << what << ")";
      }
    }
    for (int b = 0; b < num_blocks; ++b) {
      for (size_t e = 0; e < jac[b].size(); ++e) {
        if (!std::isfinite(jac[b][e])) {
          return ::testing::AssertionFailure()
                 << "Jacobian of block " << b << " entry (" << e / sizes[b]
                 << ", " << e % sizes[b] << ") not written (" << what << ")";
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------
// Force laws for tests (the interface of src/linear_aero_law.h).

// Constant body force and moment, whatever the state.
struct ConstantLaw {
  Eigen::Vector3d force_b = Eigen::Vector3d::Zero();   // A_bar [N]
  Eigen::Vector3d moment_b = Eigen::Vector3d::Zero();  // G_bar [N m]

  template <typename T>
  bool operator()(const T*, const T*, const T*, const T*, T* force,
                  T* moment) const {
    for (int k = 0; k < 3; ++k) {
      force[k] = T(force_b[k]);
      moment[k] = T(moment_b[k]);
    }
    return true;
  }
};

// A law in which every argument shows up in a different, known place, so
// that a test can tell whether the residual passes v_bar, omega_bar,
// v_bar_dot and delta in the right frame and order:
//   A_bar = a .* v_bar + (k_T delta_3, 0, 0)
//   G_bar = b .* omega_bar + c .* v_bar_dot + (k_a delta_0, k_e delta_1,
//           k_r delta_2)
struct ProbeLaw {
  Eigen::Vector3d a{-40.0, -90.0, -350.0};         // [N s/m]
  Eigen::Vector3d b{-2.0e3, -8.0e3, -5.0e3};       // [N m s]
  Eigen::Vector3d c{150.0, -400.0, 300.0};         // [N s^2]
  Eigen::Vector4d k{3.0e4, -6.0e4, 2.0e4, 3.4e4};  // [N m, N m, N m, N]

  template <typename T>
  bool operator()(const T* v_b, const T* omega_b, const T* vdot_b,
                  const T* delta, T* force, T* moment) const {
    for (int i = 0; i < 3; ++i) {
      force[i] = T(a[i]) * v_b[i];
      moment[i] =
          T(b[i]) * omega_b[i] + T(c[i]) * vdot_b[i] + T(k[i]) * delta[i];
    }
    force[0] += T(k[3]) * delta[3];
    return true;
  }
};

// ---------------------------------------------------------------------------
// The A-4D of ../shared/aircraft/A4D.md (15,000 ft, 634 ft/s), in code.

inline AircraftData A4DAircraftData() {
  AircraftData a;
  a.name = "A-4D (test copy of shared/aircraft/A4D.md)";
  a.mass = 7973.26;
  const double ixx = 10968.57, iyy = 35115.68, izz = 39589.88, ixz = 1762.56;
  a.inertia << ixx, 0, -ixz, 0, iyy, 0, -ixz, 0, izz;
  a.wing_area = 24.15479;
  a.span = 8.382;
  a.chord = 3.29184;
  a.max_thrust = 34251.3;
  a.altitude = 4572.0;
  a.airspeed = 193.2432;
  a.density = 0.770816;
  LinearAeroCoefficients& c = a.coefficients;
  c.CL0 = 0.008;
  c.CLa = 3.50;
  c.CLde = 0.377;
  c.CD0 = 0.0185;
  c.K = 0.150;
  c.CYb = -0.984;
  c.CYda = -0.023;
  c.CYdr = 0.174;
  c.Clb = -0.147;
  c.Clp = -0.271;
  c.Clr = 0.149;
  c.Clda = 0.0795;
  c.Cldr = 0.0392;
  c.Cm0 = 0.014;
  c.Cma = -0.399;
  c.Cmq = -3.71;
  c.Cmad = -1.10;
  c.Cmde = -0.534;
  c.Cnb = 0.253;
  c.Cnp = 0.028;
  c.Cnr = -0.348;
  c.Cnda = 0.0107;
  c.Cndr = -0.11;
  return a;
}

inline RigidBody A4DBody() {
  const AircraftData a = A4DAircraftData();
  RigidBody body;
  body.mass = a.mass;
  body.inertia = a.inertia;
  body.gravity = 9.80665;
  return body;
}

// Scales of the A-4D: V_ref = 193.2432 m/s, c_ref = mean chord.
inline Scales A4DScales() {
  const AircraftData a = A4DAircraftData();
  return Scales::For(A4DBody(), a.airspeed, a.chord);
}

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TEST_UTIL_H_
