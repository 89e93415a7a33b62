// The independent second route to every trajectory: the continuous 6-DOF
// Newton-Euler equations in body components, integrated with Boost.Odeint's
// adaptive Dormand-Prince 5(4) (docs/method.md section 7). Nothing here shares
// code with the time-element scheme except the aircraft model (rigid body +
// force law) and the quaternion-to-matrix helper of rotation.h.
//
// Notation (notation.h): alpha = R(q_ib) maps body components to inertial
// ones; v_b = (u, v, w), omega_b = (p, q, r) are body components; x is the
// inertial position of the centre of mass; controls are (aileron, elevator,
// rudder [rad], throttle [-]).
//
// Equations (the same for SimulateContinuous and SimulateRk4):
//   m (v_b_dot + omega_b x v_b) = A_bar(v_b, omega_b, v_b_dot, delta)
//                                 + m alpha^T (g i_3)
//   J_bar omega_b_dot + omega_b x (J_bar omega_b)
//                               = G_bar(v_b, omega_b, v_b_dot, delta)
//   q_dot = 1/2 q * (0, omega_b)   (Hamilton product; body rates on the
//                                   right because alpha maps body to inertial)
//   x_dot = alpha v_b
// The force law may depend on v_b_dot (the linear law's G_bar does, through
// alpha_dot and Cmad; its A_bar does not). The implicit first equation is
// solved at every evaluation by the fixed point
//   v_b_dot^(0) = 0,
//   v_b_dot^(k+1) = A_bar(.., v_b_dot^(k), ..)/m + alpha^T g i_3
//                   - omega_b x v_b,
// iterated to convergence (at most kMaxAccelerationIterations); G_bar is then
// evaluated at the converged v_b_dot. When A_bar does not depend on v_b_dot
// (the linear law) the second iterate equals the first exactly, so the check
// costs one extra law evaluation and verifies the independence numerically.
// A law whose dependence is not contractive (e.g. an added mass larger than
// the body's) is reported as an error, never silently accepted.
//
// The quaternion is integrated as is (the equations preserve |q| exactly, so
// its norm drifts only at integrator accuracy, and QuaternionToMatrix is
// homogeneous in q); it is normalized in the returned states only.
#ifndef IFD_DIRECT_CONTINUOUS_SIM_H_
#define IFD_DIRECT_CONTINUOUS_SIM_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// State of the continuous equations, body-frame form.
struct ContinuousState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();        // position, inertial [m]
  Eigen::Vector4d q = Eigen::Vector4d(1, 0, 0, 0);    // q_ib [w, x, y, z]
  Eigen::Vector3d v_b = Eigen::Vector3d::Zero();      // (u, v, w) [m/s]
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();  // (p, q, r) [rad/s]
};

struct ContinuousOptions {
  // Odeint's error control: a step is accepted when, for every component,
  // |err_k| <= abs_tol + rel_tol (|y_k| + dt |y_k_dot|).
  double abs_tol = 1e-12;
  double rel_tol = 1e-12;
  double initial_step = 1e-3;  // first trial step of every interval [s]
  int max_steps = 1000000;     // accepted + rejected steps per interval
};

// Time derivative of the state at given controls (the right-hand side of
// the equations above, with v_b_dot resolved by the fixed point). Returns
// false with *error set if the force law cannot be evaluated, returns a
// non-finite value, or the fixed point does not converge.
bool ContinuousDerivative(const AircraftModel& model,
                          const ContinuousState& state,
                          const Eigen::Vector4d& controls,
                          ContinuousState* derivative, std::string* error);

// Integrates from t[0], state `initial`, with controls[i] held constant on
// [t[i], t[i+1]] (controls.size() == t.size() - 1). Each interval is
// integrated separately with a fresh adaptive DOPRI5 stepper that lands
// exactly on t[i+1], so control discontinuities are never stepped across.
// On success *states has t.size() entries, (*states)[j] the state at t[j]
// ((*states)[0] = initial, quaternion normalized).
// Returns false with *error set (and *states cleared) on bad input (t empty,
// non-finite or not strictly increasing; controls of the wrong size or
// non-finite; non-finite initial state or zero quaternion; non-positive
// tolerances, step or mass; singular inertia) or when the model cannot be
// evaluated or the integration fails (non-finite state, too many steps,
// step size underflow).
bool SimulateContinuous(const AircraftModel& model,
                        const std::vector<double>& t,
                        const std::vector<Eigen::Vector4d>& controls,
                        const ContinuousState& initial,
                        const ContinuousOptions& options,
                        std::vector<ContinuousState>* states,
                        std::string* error);

// Classical fixed-step fourth-order Runge-Kutta of the same equations:
// `steps` steps of size dt with constant controls. On success *states has
// steps + 1 entries (the initial state first, quaternions normalized).
// Returns false with *error set on bad input or failure as above.
bool SimulateRk4(const AircraftModel& model, double dt, int steps,
                 const Eigen::Vector4d& controls,
                 const ContinuousState& initial,
                 std::vector<ContinuousState>* states, std::string* error);

}  // namespace ifd

#endif  // IFD_DIRECT_CONTINUOUS_SIM_H_
