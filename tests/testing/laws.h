// Force laws for tests (the interface of src/model/linear_aero_law.h): a
// constant one and a probe whose every argument shows up in a known place.
#ifndef IFD_TESTS_TESTING_LAWS_H_
#define IFD_TESTS_TESTING_LAWS_H_

#include "Eigen/Core"

namespace ifd {
namespace test {

// ---------------------------------------------------------------------------
// Force laws for tests (the interface of src/model/linear_aero_law.h).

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

}  // namespace test
}  // namespace ifd

#endif  // IFD_TESTS_TESTING_LAWS_H_
