#include "ifd/baselines/integration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Eigen/QR"
#include "ifd/core/rotation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/direct/continuous_sim.h"
#include "ifd/element/time_element.h"

namespace ifd {
namespace {

constexpr double kControlStep = 1e-6;  // central differences [rad] / [-]

// One grid step at held controls and its scaled output error (header).
class StepOutputs {
 public:
  StepOutputs(const AircraftModel& model, const Maneuver& maneuver,
              const ContinuousState& state, double t_next, double dt,
              int substeps)
      : model_(&model),
        maneuver_(&maneuver),
        state_(state),
        t_next_(t_next),
        dt_(dt),
        substeps_(substeps),
        path_(maneuver.reference().Position(t_next)) {}

  int size() const { return 4; }

  bool Evaluate(const Eigen::Vector4d& u, Eigen::Vector4d* y,
                ContinuousState* end, std::string* error) const {
    std::vector<ContinuousState> states;
    if (!SimulateRk4(*model_, dt_ / substeps_, substeps_, u, state_, &states,
                     error)) {
      return false;
    }
    *end = states.back();
    const Scales& s = model_->scales();
    if (path_) {
      y->head<3>() = (end->x - *path_) / (s.speed * dt_);
    } else {
      const Eigen::Matrix3d alpha = QuaternionToMatrix(end->q.data());
      y->head<3>() =
          (alpha * end->v_b - maneuver_->reference().Velocity(t_next_)) /
          s.speed;
    }
    (*y)[3] = PilotingResidual(*maneuver_, t_next_, s, end->q);
    if (!y->allFinite()) {
      *error = "non-finite output error";
      return false;
    }
    return true;
  }

 private:
  const AircraftModel* model_;
  const Maneuver* maneuver_;
  ContinuousState state_;
  double t_next_, dt_;
  int substeps_;
  std::optional<Eigen::Vector3d> path_;
};

// Newton-Raphson on the step's output error: the controls held on the step
// (*u, updated) such that the outputs at its end vanish; the Jacobian by
// central differences through the one-step integration, minimum-norm
// updates. False with *why when the integration fails; a stall returns
// true with *norm above the tolerance.
bool NewtonOnStep(const StepOutputs& outputs, const MarchingOptions& options,
                  Eigen::Vector4d* u, ContinuousState* end, int* iterations,
                  double* norm, std::string* why) {
  Eigen::Vector4d y;
  for (*iterations = 0;; ++*iterations) {
    if (!outputs.Evaluate(*u, &y, end, why)) {
      *why = "the one-step integration failed at Newton iteration " +
             std::to_string(*iterations) + " (times within the step): " + *why;
      return false;
    }
    *norm = y.cwiseAbs().maxCoeff();
    if (*norm <= options.tolerance || *iterations == options.max_iterations) {
      return true;
    }
    Eigen::Matrix4d J;
    for (int c = 0; c < 4; ++c) {
      Eigen::Vector4d up = *u, down = *u, y_up, y_down;
      up[c] += kControlStep;
      down[c] -= kControlStep;
      ContinuousState ignored;
      if (!outputs.Evaluate(up, &y_up, &ignored, why) ||
          !outputs.Evaluate(down, &y_down, &ignored, why)) {
        *why =
            "the one-step integration failed in the Jacobian at Newton "
            "iteration " +
            std::to_string(*iterations) + ": " + *why;
        return false;
      }
      J.col(c) = (y_up - y_down) / (2.0 * kControlStep);
    }
    *u -= J.completeOrthogonalDecomposition().solve(y);
  }
}

}  // namespace

bool SolveIntegration(const AircraftModel& model, const Maneuver& maneuver,
                      int n, const MarchingOptions& options,
                      MarchingSolution* solution, std::string* error) {
  const auto start = Now();
  if (!CheckMarchable(maneuver, n, model.scales(), error)) return false;
  if (!(options.max_substep > 0)) {
    *error = "the integration method's max_substep must be positive";
    return false;
  }
  if (!StartMarch(model, maneuver, n, options, "integration", solution,
                  error)) {
    return false;
  }
  const TrimResult& trim = solution->initial_trim;
  const RigidBody& body = model.body();
  const double dt = maneuver.period() / n;
  const int substeps =
      std::max(1, static_cast<int>(std::ceil(dt / options.max_substep - 1e-9)));
  Trajectory& traj = solution->trajectory;
  ContinuousState state;
  state.x = traj.nodes[0].x;
  state.q = trim.q;
  state.v_b = trim.v_b;
  state.omega_b = trim.omega_b;

  Eigen::Vector4d u = trim.delta;
  std::vector<Eigen::Vector4d> element_controls;
  auto stop = [&](int k, double t, const std::string& what) {
    StopMarch(k, t, what, solution);
    solution->seconds = SecondsSince(start);
    return true;
  };
  for (int k = 1; k <= n; ++k) {
    const double t = traj.t[k];
    const StepOutputs outputs(model, maneuver, state, t, dt, substeps);
    ContinuousState end;
    std::string why;
    int iterations = 0;
    double norm = 0;
    if (!NewtonOnStep(outputs, options, &u, &end, &iterations, &norm, &why)) {
      return stop(k, t, why);
    }
    solution->iterations.push_back(iterations);
    solution->total_iterations += iterations;
    solution->max_iterations = std::max(solution->max_iterations, iterations);
    if (!WithinGuard(options, k, t, u, end.v_b, solution->nodal_controls,
                     &solution->failure)) {
      solution->seconds = SecondsSince(start);
      return true;
    }
    if (norm > options.tolerance) {
      char what[256];
      std::snprintf(what, sizeof(what),
                    "Newton stalled: scaled output error %.3g > tolerance "
                    "%.1g after %d iterations",
                    norm, options.tolerance, iterations);
      return stop(k, t, what);
    }
    solution->max_residual = std::max(solution->max_residual, norm);
    state = end;
    if (state.q.dot(traj.nodes.back().q) < 0) state.q = -state.q;
    traj.nodes.push_back(
        MakeNodeState(body, state.q, state.x, state.v_b, state.omega_b));
    solution->nodal_controls.push_back(u);
    element_controls.push_back(u);
  }
  FillElements(body, element_controls, &traj);
  solution->completed = true;
  solution->seconds = SecondsSince(start);
  return true;
}

}  // namespace ifd
