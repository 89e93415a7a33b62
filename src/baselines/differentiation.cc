#include "ifd/baselines/differentiation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "ceres/manifold.h"
#include "ceres/numeric_diff_cost_function.h"
#include "ceres/problem.h"
#include "ifd/core/rotation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/element/time_element.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {
namespace {

Eigen::Vector4d Conjugate(const Eigen::Vector4d& q) {
  return Eigen::Vector4d(q[0], -q[1], -q[2], -q[3]);
}

// Body rates and angular accelerations at t_k from the attitude history
// (history[j-1] = q_{k-j}, unit) and q_k (any norm), see the header.
void DifferenceRates(const Eigen::Vector4d& q_k,
                     const std::array<Eigen::Vector4d, 3>& history, double dt,
                     int order, Eigen::Vector3d* omega_b,
                     Eigen::Vector3d* omegadot_b) {
  const Eigen::Vector4d q_conj = Conjugate(q_k.normalized());
  Eigen::Vector3d psi[3];
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector4d d;
    ComposeQuaternions(q_conj.data(), history[j].data(), d.data());
    psi[j] = LogQuaternion(d);
  }
  if (order == 1) {
    *omega_b = -psi[0] / dt;
    *omegadot_b = (-2.0 * psi[0] + psi[1]) / (dt * dt);
  } else {
    *omega_b = (-4.0 * psi[0] + psi[1]) / (2.0 * dt);
    *omegadot_b = (-5.0 * psi[0] + 4.0 * psi[1] - psi[2]) / (dt * dt);
  }
}

// The 6 Newton-Euler equations of step k, scaled by the trim's force and
// moment scales. Parameter blocks: q_k (4), delta_k (4).
class StepEquilibrium {
 public:
  StepEquilibrium(const AircraftModel& model, const Eigen::Vector3d& v_i,
                  const Eigen::Vector3d& a_i,
                  const std::array<Eigen::Vector4d, 3>& history, double dt,
                  int order)
      : model_(&model),
        v_i_(v_i),
        a_i_(a_i),
        history_(history),
        dt_(dt),
        order_(order) {}

  bool operator()(const double* q_ptr, const double* delta_ptr,
                  double* residual) const {
    const Eigen::Map<const Eigen::Vector4d> q(q_ptr);
    const Eigen::Map<const Eigen::Vector4d> delta(delta_ptr);
    const RigidBody& body = model_->body();
    const Eigen::Matrix3d alpha = QuaternionToMatrix(q.data());
    const Eigen::Vector3d v_b = alpha.transpose() * v_i_;
    const Eigen::Vector3d a_b = alpha.transpose() * a_i_;
    Eigen::Vector3d omega_b, omegadot_b;
    DifferenceRates(q, history_, dt_, order_, &omega_b, &omegadot_b);
    const Eigen::Vector3d vdot_b = a_b - omega_b.cross(v_b);
    Eigen::Vector3d force_b, moment_b;
    if (!model_->BodyForces(v_b, omega_b, vdot_b, delta, &force_b, &moment_b)) {
      return false;
    }
    const Eigen::Vector3d gravity_b =
        body.mass * body.gravity * alpha.transpose().col(2);
    const Eigen::Matrix3d& J = body.inertia;
    const Scales& s = model_->scales();
    Eigen::Map<Eigen::Matrix<double, 6, 1>> r(residual);
    r.head<3>() = (body.mass * a_b - force_b - gravity_b) / s.force;
    r.tail<3>() =
        (J * omegadot_b + omega_b.cross(J * omega_b) - moment_b) / s.moment;
    return r.allFinite();
  }

 private:
  const AircraftModel* model_;
  Eigen::Vector3d v_i_, a_i_;
  std::array<Eigen::Vector4d, 3> history_;
  double dt_;
  int order_;
};

// One step's Newton solve for (q, delta) at time t: the six Newton-Euler
// equations with the prescribed velocity and acceleration and the attitude
// history's backward differences, plus the piloting condition; from the
// start in *q, *delta (updated), q made continuous with past[0].
struct StepResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0;
  std::string message;
};

StepResult SolveStep(const AircraftModel& model, const Maneuver& maneuver,
                     const MarchingOptions& options, double t, double dt,
                     const Eigen::Vector3d& v_i,
                     const std::array<Eigen::Vector4d, 3>& past,
                     Eigen::Vector4d* q, Eigen::Vector4d* delta) {
  const Eigen::Vector3d a_i = ReferenceAcceleration(maneuver.reference(), t);
  ceres::Problem problem;
  problem.AddParameterBlock(q->data(), 4, new ceres::QuaternionManifold);
  problem.AddParameterBlock(delta->data(), 4);
  problem.AddResidualBlock(
      new ceres::NumericDiffCostFunction<StepEquilibrium, ceres::CENTRAL, 6, 4,
                                         4>(new StepEquilibrium(
          model, v_i, a_i, past, dt, options.difference_order)),
      nullptr, q->data(), delta->data());
  problem.AddResidualBlock(maneuver.CreatePilotingResidual(t, model.scales()),
                           nullptr, q->data());
  ResidualMaxNormMonitor monitor(problem, options.tolerance, false);
  StepResult result;
  result.message =
      SolveSmallProblem(options.max_iterations, &problem, &monitor);
  q->normalize();
  if (q->dot(past[0]) < 0) *q = -*q;
  result.converged = monitor.converged();
  result.iterations = monitor.iterations();
  result.residual = monitor.last_max_norm();
  return result;
}

// The attitude history before t_0: the steady rotation of the trim,
// history[j] = q at t_0 - (j + 1) dt.
std::array<Eigen::Vector4d, 3> TrimHistory(const TrimResult& trim, double dt) {
  std::array<Eigen::Vector4d, 3> history;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d psi = -trim.omega_b * (j + 1) * dt;
    Eigen::Vector4d step;
    ExpQuaternion(psi.data(), step.data());
    ComposeQuaternions(trim.q.data(), step.data(), history[j].data());
  }
  return history;
}

// Step k of the march from the attitude *q and controls *delta of step
// k - 1 (both updated) and the attitude history *past (past[0] = q_{k-1},
// shifted): the start turned by the reference rate, the step's Newton
// solve, then node k and its controls. False when the march stops there
// (the divergence guard, a stalled Newton: solution->failure says why).
bool MarchStep(const AircraftModel& model, const Maneuver& maneuver,
               const MarchingOptions& options, int k, double dt,
               std::array<Eigen::Vector4d, 3>* past, Eigen::Vector4d* q,
               Eigen::Vector4d* delta, MarchingSolution* solution) {
  const ReferenceMotion& reference = maneuver.reference();
  Trajectory& traj = solution->trajectory;
  const double t = traj.t[k];
  // Start: the previous attitude turned by the reference rate.
  const Eigen::Vector3d turn = reference.AngularVelocity(t - 0.5 * dt) * dt;
  Eigen::Vector4d q_turn, q_start;
  ExpQuaternion(turn.data(), q_turn.data());
  ComposeQuaternions(q_turn.data(), q->data(), q_start.data());
  *q = q_start;

  const Eigen::Vector3d v_i = reference.Velocity(t);
  const StepResult step =
      SolveStep(model, maneuver, options, t, dt, v_i, *past, q, delta);
  solution->iterations.push_back(step.iterations);
  solution->total_iterations += step.iterations;
  solution->max_iterations =
      std::max(solution->max_iterations, step.iterations);

  const Eigen::Matrix3d alpha = QuaternionToMatrix(q->data());
  const Eigen::Vector3d v_b = alpha.transpose() * v_i;
  if (!WithinGuard(options, k, t, *delta, v_b, solution->nodal_controls,
                   &solution->failure)) {
    return false;
  }
  if (!step.converged) {
    char what[256];
    std::snprintf(what, sizeof(what),
                  "Newton stalled: scaled residual %.3g > tolerance %.1g "
                  "after %d iterations (%s)",
                  step.residual, options.tolerance, step.iterations,
                  step.message.c_str());
    StopMarch(k, t, what, solution);
    return false;
  }
  solution->max_residual = std::max(solution->max_residual, step.residual);

  Eigen::Vector3d omega_b, omegadot_b;
  DifferenceRates(*q, *past, dt, options.difference_order, &omega_b,
                  &omegadot_b);
  Eigen::Vector3d x;
  if (const std::optional<Eigen::Vector3d> path = reference.Position(t)) {
    x = *path;
  } else {
    x = traj.nodes.back().x + 0.5 * dt * (reference.Velocity(t - dt) + v_i);
  }
  traj.nodes.push_back(MakeNodeState(model.body(), *q, x, v_b, omega_b));
  solution->nodal_controls.push_back(*delta);
  *past = {*q, (*past)[0], (*past)[1]};
  return true;
}

}  // namespace

bool SolveDifferentiation(const AircraftModel& model, const Maneuver& maneuver,
                          int n, const MarchingOptions& options,
                          MarchingSolution* solution, std::string* error) {
  const auto start = Now();
  if (!CheckMarchable(maneuver, n, model.scales(), error)) return false;
  if (options.difference_order != 1 && options.difference_order != 2) {
    *error =
        "the differentiation method's backward differences are of "
        "order 1 or 2, not " +
        std::to_string(options.difference_order);
    return false;
  }
  if (!StartMarch(model, maneuver, n, options, "differentiation", solution,
                  error)) {
    return false;
  }
  const TrimResult& trim = solution->initial_trim;
  const double dt = maneuver.period() / n;
  const std::array<Eigen::Vector4d, 3> history = TrimHistory(trim, dt);
  // history[0] = q_{k-1}, ...; shifted as the march goes.
  std::array<Eigen::Vector4d, 3> past = {trim.q, history[0], history[1]};
  Eigen::Vector4d q = trim.q;
  Eigen::Vector4d delta = trim.delta;
  for (int k = 1; k <= n; ++k) {
    if (!MarchStep(model, maneuver, options, k, dt, &past, &q, &delta,
                   solution)) {
      solution->seconds = SecondsSince(start);
      return true;
    }
  }
  std::vector<Eigen::Vector4d> element_controls(n);
  for (int i = 0; i < n; ++i) {
    element_controls[i] =
        0.5 * (solution->nodal_controls[i] + solution->nodal_controls[i + 1]);
  }
  FillElements(model.body(), element_controls, &solution->trajectory);
  solution->completed = true;
  solution->seconds = SecondsSince(start);
  return true;
}

}  // namespace ifd
