// Continuous 6-DOF Newton-Euler equations, body-frame form, integrated with
// Boost.Odeint (adaptive DOPRI5, and classical RK4 for comparisons).
//
// Equations (alpha = R(q), q = q_ib [w, x, y, z]; see continuous_sim.h):
//   m (v_b_dot + omega_b x v_b) = A_bar(v_b, omega_b, v_b_dot, delta)
//                                 + m alpha^T (g i_3)
//   J_bar omega_b_dot + omega_b x (J_bar omega_b)
//                               = G_bar(v_b, omega_b, v_b_dot, delta)
//   q_dot = 1/2 q * (0, omega_b)
//         = 1/2 (-q_vec . omega_b,  q_w omega_b + q_vec x omega_b)
//   x_dot = alpha v_b
// v_b_dot appears on both sides of the first equation when the force law
// depends on it; it is found by the fixed point v_b_dot^(0) = 0,
//   v_b_dot^(k+1) = A_bar(v_b_dot^(k))/m + alpha^T g i_3 - omega_b x v_b,
// stopped when two iterates agree to kAccelerationTolerance times the size of
// the terms (exactly equal for a law whose A_bar ignores v_b_dot), and G_bar
// is taken from the evaluation at the converged v_b_dot.
//
// Odeint state layout (13 doubles): [x (3), q (4), v_b (3), omega_b (3)].
#include "ifd/direct/continuous_sim.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "Eigen/Cholesky"
#include "Eigen/LU"
#include "boost/numeric/odeint/stepper/controlled_runge_kutta.hpp"
#include "boost/numeric/odeint/stepper/generation.hpp"
#include "boost/numeric/odeint/stepper/runge_kutta4.hpp"
#include "boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp"
#include "ifd/core/rotation.h"

namespace ifd {
namespace {

namespace odeint = boost::numeric::odeint;

constexpr int kStateSize = 13;
constexpr int kX = 0, kQ = 3, kV = 7, kOmega = 10;
using OdeState = std::array<double, kStateSize>;

// Fixed point for v_b_dot.
constexpr int kMaxAccelerationIterations = 100;
constexpr double kAccelerationTolerance = 1e-13;

OdeState Pack(const ContinuousState& s) {
  OdeState y;
  Eigen::Map<Eigen::Vector3d>(y.data() + kX) = s.x;
  Eigen::Map<Eigen::Vector4d>(y.data() + kQ) = s.q;
  Eigen::Map<Eigen::Vector3d>(y.data() + kV) = s.v_b;
  Eigen::Map<Eigen::Vector3d>(y.data() + kOmega) = s.omega_b;
  return y;
}

ContinuousState Unpack(const OdeState& y) {
  ContinuousState s;
  s.x = Eigen::Map<const Eigen::Vector3d>(y.data() + kX);
  s.q = Eigen::Map<const Eigen::Vector4d>(y.data() + kQ);
  s.v_b = Eigen::Map<const Eigen::Vector3d>(y.data() + kV);
  s.omega_b = Eigen::Map<const Eigen::Vector3d>(y.data() + kOmega);
  return s;
}

ContinuousState UnpackNormalized(const OdeState& y) {
  ContinuousState s = Unpack(y);
  s.q.normalize();
  return s;
}

bool AllFinite(const double* y, int n) {
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(y[k])) return false;
  }
  return true;
}

std::string Format(const Eigen::VectorXd& v) {
  std::ostringstream os;
  os.precision(9);
  os << "(";
  for (int k = 0; k < v.size(); ++k) os << (k ? ", " : "") << v[k];
  os << ")";
  return os.str();
}

// The first failure seen by a Dynamics object (odeint copies the system, so
// the status lives outside it).
struct Status {
  bool failed = false;
  std::string message;
};

// Right-hand side of the equations at fixed controls.
class Dynamics {
 public:
  Dynamics(const AircraftModel& model, const Eigen::Matrix3d& inertia_inverse,
           const Eigen::Vector4d& controls, Status* status)
      : model_(&model),
        inertia_inverse_(inertia_inverse),
        controls_(controls),
        status_(status) {}

  // Odeint interface. On failure records the reason in *status_ (first one
  // only) and returns a NaN derivative, which the drivers detect.
  void operator()(const OdeState& y, OdeState& dydt, double t) const {
    std::string why;
    if (!Evaluate(y.data(), dydt.data(), &why)) {
      if (!status_->failed) {
        std::ostringstream os;
        os.precision(12);
        os << "at t = " << t << " s: " << why;
        status_->failed = true;
        status_->message = os.str();
      }
      dydt.fill(std::numeric_limits<double>::quiet_NaN());
    }
  }

  bool Evaluate(const double* y, double* dydt, std::string* why) const {
    const RigidBody& body = model_->body();
    const Eigen::Map<const Eigen::Vector4d> q(y + kQ);
    const Eigen::Map<const Eigen::Vector3d> v_b(y + kV);
    const Eigen::Map<const Eigen::Vector3d> omega_b(y + kOmega);
    const Eigen::Matrix3d alpha = QuaternionToMatrix(q.data());
    const Eigen::Vector3d gravity_b =
        alpha.transpose().col(2) * body.gravity;  // alpha^T (g i_3)
    const Eigen::Vector3d coriolis = omega_b.cross(v_b);

    // Fixed point for the implicit v_b_dot.
    Eigen::Vector3d vdot_b = Eigen::Vector3d::Zero();
    Eigen::Vector3d force_b, moment_b;
    bool converged = false;
    double last_change = 0;
    for (int k = 0; k < kMaxAccelerationIterations; ++k) {
      if (!model_->BodyForces(v_b, omega_b, vdot_b, controls_, &force_b,
                              &moment_b)) {
        *why = "the force law cannot be evaluated at v_b = " + Format(v_b) +
               " m/s, omega_b = " + Format(omega_b) +
               " rad/s, controls = " + Format(controls_);
        return false;
      }
      if (!force_b.allFinite() || !moment_b.allFinite()) {
        *why = "the force law returned a non-finite force " + Format(force_b) +
               " N or moment " + Format(moment_b) +
               " N m at v_b = " + Format(v_b) +
               " m/s, omega_b = " + Format(omega_b) + " rad/s";
        return false;
      }
      const Eigen::Vector3d specific_force = force_b / body.mass;
      const Eigen::Vector3d next = specific_force + gravity_b - coriolis;
      last_change = (next - vdot_b).norm();
      const double scale =
          specific_force.norm() + gravity_b.norm() + coriolis.norm();
      if (k > 0 && last_change <= kAccelerationTolerance * scale) {
        // force_b and moment_b were evaluated at vdot_b, which agrees with
        // `next` to the tolerance.
        vdot_b = next;
        converged = true;
        break;
      }
      vdot_b = next;
      if (!vdot_b.allFinite()) break;
    }
    if (!converged) {
      std::ostringstream os;
      os << "the fixed point for v_b_dot did not converge in "
         << kMaxAccelerationIterations << " iterations (last change "
         << last_change
         << " m/s^2): the force law's dependence on v_b_dot is not "
            "contractive (e.g. an added mass >= the body mass)";
      *why = os.str();
      return false;
    }

    const Eigen::Matrix3d& J = body.inertia;
    const Eigen::Vector3d omegadot_b =
        inertia_inverse_ * (moment_b - omega_b.cross(J * omega_b));
    const Eigen::Vector3d x_dot = alpha * v_b;
    // q_dot = 1/2 q * (0, omega_b).
    const double qw = q[0];
    const Eigen::Vector3d qv = q.tail<3>();
    const Eigen::Vector3d qv_dot = 0.5 * (qw * omega_b + qv.cross(omega_b));
    const double qw_dot = -0.5 * qv.dot(omega_b);

    Eigen::Map<Eigen::Vector3d>(dydt + kX) = x_dot;
    dydt[kQ] = qw_dot;
    Eigen::Map<Eigen::Vector3d>(dydt + kQ + 1) = qv_dot;
    Eigen::Map<Eigen::Vector3d>(dydt + kV) = vdot_b;
    Eigen::Map<Eigen::Vector3d>(dydt + kOmega) = omegadot_b;
    if (!AllFinite(dydt, kStateSize)) {
      *why = "non-finite state derivative";
      return false;
    }
    return true;
  }

 private:
  const AircraftModel* model_;
  Eigen::Matrix3d inertia_inverse_;
  Eigen::Vector4d controls_;
  Status* status_;
};

// Checks the rigid body and returns J_bar^{-1}.
bool CheckModel(const AircraftModel& model, Eigen::Matrix3d* inertia_inverse,
                std::string* error) {
  const RigidBody& body = model.body();
  if (!(std::isfinite(body.mass) && body.mass > 0)) {
    *error = "model '" + model.name() + "': mass must be positive and finite";
    return false;
  }
  if (!std::isfinite(body.gravity)) {
    *error = "model '" + model.name() + "': gravity is not finite";
    return false;
  }
  const Eigen::Matrix3d& J = body.inertia;
  if (!J.allFinite() || (J - J.transpose()).norm() > 1e-12 * J.norm() ||
      Eigen::LLT<Eigen::Matrix3d>(J).info() != Eigen::Success) {
    *error = "model '" + model.name() +
             "': inertia J_bar must be finite, symmetric and positive "
             "definite";
    return false;
  }
  *inertia_inverse = J.inverse();
  return true;
}

bool CheckInitialState(const ContinuousState& s, std::string* error) {
  if (!s.x.allFinite() || !s.q.allFinite() || !s.v_b.allFinite() ||
      !s.omega_b.allFinite()) {
    *error = "initial state is not finite";
    return false;
  }
  if (!(s.q.norm() > 0)) {
    *error = "initial quaternion q_ib is zero";
    return false;
  }
  return true;
}

bool CheckControls(const Eigen::Vector4d& controls, int index,
                   std::string* error) {
  if (!controls.allFinite()) {
    std::ostringstream os;
    os << "controls[" << index << "] = " << Format(controls)
       << " is not finite";
    *error = os.str();
    return false;
  }
  return true;
}

// One interval [t0, t1] at constant controls with a fresh DOPRI5 stepper,
// landing exactly on t1. A step whose stages hit a state where the law
// cannot be evaluated is retried with half the step; the failure is
// reported once the step size underflows.
bool IntegrateInterval(const Dynamics& dynamics, Status* status,
                       const ContinuousOptions& options, double t0, double t1,
                       OdeState* y, std::string* error) {
  // The state at t0 itself must be evaluable.
  OdeState dydt;
  status->failed = false;
  dynamics(*y, dydt, t0);
  if (status->failed) {
    *error = status->message;
    return false;
  }
  auto stepper = odeint::make_controlled(
      options.abs_tol, options.rel_tol, odeint::runge_kutta_dopri5<OdeState>());
  const double min_step =
      1e-14 * std::max(1.0, std::max(std::abs(t0), std::abs(t1)));
  double t = t0;
  double dt = std::min(options.initial_step, t1 - t0);
  int attempts = 0;
  while (t < t1) {
    if (++attempts > options.max_steps) {
      std::ostringstream os;
      os.precision(12);
      os << "more than " << options.max_steps << " steps on [" << t0 << ", "
         << t1 << "] s (stopped at t = " << t << " s)";
      *error = os.str();
      return false;
    }
    const bool last = dt >= t1 - t;
    if (last) dt = t1 - t;
    const OdeState y_saved = *y;
    const double t_saved = t;
    const double dt_tried = dt;
    status->failed = false;
    const odeint::controlled_step_result result =
        stepper.try_step(std::cref(dynamics), *y, t, dt);
    if (status->failed) {
      // A stage left the law's domain: discard the attempt entirely (the
      // FSAL derivative may be NaN) and retry with a smaller step.
      *y = y_saved;
      t = t_saved;
      dt = 0.5 * dt_tried;
      stepper.reset();
      if (dt < min_step) {
        *error = status->message;
        return false;
      }
      continue;
    }
    if (result == odeint::fail) {
      if (dt < min_step) {
        std::ostringstream os;
        os.precision(12);
        os << "step size underflow at t = " << t << " s (dt = " << dt << " s)";
        *error = os.str();
        return false;
      }
      continue;
    }
    if (!AllFinite(y->data(), kStateSize)) {
      std::ostringstream os;
      os.precision(12);
      os << "non-finite state at t = " << t << " s";
      *error = os.str();
      return false;
    }
    if (last) t = t1;  // t + (t1 - t) may differ from t1 by one ulp
  }
  return true;
}

}  // namespace

bool ContinuousDerivative(const AircraftModel& model,
                          const ContinuousState& state,
                          const Eigen::Vector4d& controls,
                          ContinuousState* derivative, std::string* error) {
  Eigen::Matrix3d inertia_inverse;
  if (!CheckModel(model, &inertia_inverse, error)) return false;
  Status status;
  const Dynamics dynamics(model, inertia_inverse, controls, &status);
  const OdeState y = Pack(state);
  OdeState dydt;
  if (!dynamics.Evaluate(y.data(), dydt.data(), error)) return false;
  *derivative = Unpack(dydt);
  return true;
}

bool SimulateContinuous(const AircraftModel& model,
                        const std::vector<double>& t,
                        const std::vector<Eigen::Vector4d>& controls,
                        const ContinuousState& initial,
                        const ContinuousOptions& options,
                        std::vector<ContinuousState>* states,
                        std::string* error) {
  const std::string prefix = "SimulateContinuous: ";
  states->clear();
  std::string why;
  auto fail = [&](const std::string& message) {
    *error = prefix + message;
    states->clear();
    return false;
  };
  if (t.empty()) return fail("the time grid t is empty");
  for (size_t j = 0; j < t.size(); ++j) {
    if (!std::isfinite(t[j])) {
      return fail("t[" + std::to_string(j) + "] is not finite");
    }
    if (j > 0 && !(t[j] > t[j - 1])) {
      std::ostringstream os;
      os.precision(17);
      os << "times must be strictly increasing, but t[" << j << "] = " << t[j]
         << " <= t[" << j - 1 << "] = " << t[j - 1];
      return fail(os.str());
    }
  }
  if (controls.size() != t.size() - 1) {
    return fail("expected " + std::to_string(t.size() - 1) +
                " controls (one per interval of the " +
                std::to_string(t.size()) + " times), got " +
                std::to_string(controls.size()));
  }
  for (size_t i = 0; i < controls.size(); ++i) {
    if (!CheckControls(controls[i], static_cast<int>(i), &why)) {
      return fail(why);
    }
  }
  if (!(options.abs_tol > 0) || !(options.rel_tol > 0) ||
      !(options.initial_step > 0) || options.max_steps <= 0) {
    return fail(
        "options: abs_tol, rel_tol, initial_step and max_steps must be "
        "positive");
  }
  if (!CheckInitialState(initial, &why)) return fail(why);
  Eigen::Matrix3d inertia_inverse;
  if (!CheckModel(model, &inertia_inverse, &why)) return fail(why);

  states->reserve(t.size());
  OdeState y = Pack(initial);
  states->push_back(UnpackNormalized(y));
  Status status;
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    const Dynamics dynamics(model, inertia_inverse, controls[i], &status);
    if (!IntegrateInterval(dynamics, &status, options, t[i], t[i + 1], &y,
                           &why)) {
      return fail("interval " + std::to_string(i) + ": " + why);
    }
    states->push_back(UnpackNormalized(y));
  }
  return true;
}

bool SimulateRk4(const AircraftModel& model, double dt, int steps,
                 const Eigen::Vector4d& controls,
                 const ContinuousState& initial,
                 std::vector<ContinuousState>* states, std::string* error) {
  const std::string prefix = "SimulateRk4: ";
  states->clear();
  std::string why;
  auto fail = [&](const std::string& message) {
    *error = prefix + message;
    states->clear();
    return false;
  };
  if (!(std::isfinite(dt) && dt > 0)) {
    return fail("step dt must be positive and finite");
  }
  if (steps < 0) return fail("number of steps must be non-negative");
  if (!CheckControls(controls, 0, &why)) return fail(why);
  if (!CheckInitialState(initial, &why)) return fail(why);
  Eigen::Matrix3d inertia_inverse;
  if (!CheckModel(model, &inertia_inverse, &why)) return fail(why);

  Status status;
  const Dynamics dynamics(model, inertia_inverse, controls, &status);
  odeint::runge_kutta4<OdeState> stepper;
  OdeState y = Pack(initial);
  states->reserve(static_cast<size_t>(steps) + 1);
  states->push_back(UnpackNormalized(y));
  for (int n = 0; n < steps; ++n) {
    stepper.do_step(std::cref(dynamics), y, n * dt, dt);
    if (status.failed) return fail(status.message);
    if (!AllFinite(y.data(), kStateSize)) {
      return fail("non-finite state after step " + std::to_string(n + 1));
    }
    states->push_back(UnpackNormalized(y));
  }
  return true;
}

}  // namespace ifd
