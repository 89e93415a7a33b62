#include "ifd/baselines/marching.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "ifd/core/rotation.h"
#include "ifd/element/time_element.h"
#include "ifd/trim/tentative.h"

namespace ifd {

bool CheckMarchable(const Maneuver& maneuver, int n, const Scales& scales,
                    std::string* error) {
  if (n < 1) {
    *error =
        "a march needs at least one step (got n = " + std::to_string(n) + ")";
    return false;
  }
  if (!(maneuver.period() > 0)) {
    *error = "maneuver " + maneuver.name() + " has no positive period";
    return false;
  }
  std::unique_ptr<ceres::CostFunction> piloting(
      maneuver.CreatePilotingResidual(0.0, scales));
  if (piloting == nullptr) {
    *error = "maneuver " + maneuver.name() +
             " prescribes no piloting condition (a constraint on the "
             "attitude such as roll_angle or wing_axis): the marching "
             "methods need one equation on the attitude besides the "
             "prescribed velocity or path";
    return false;
  }
  if (piloting->num_residuals() != 1 ||
      piloting->parameter_block_sizes().size() != 1 ||
      piloting->parameter_block_sizes()[0] != kQuaternionSize) {
    *error = "maneuver " + maneuver.name() +
             ": the piloting condition must be one residual on the "
             "quaternion";
    return false;
  }
  return true;
}

bool TrimAtStart(const AircraftModel& model, const Maneuver& maneuver,
                 const MarchingOptions& options, TrimResult* trim,
                 std::string* error) {
  const SteadyCondition condition = SteadyConditionOf(maneuver, 0.0);
  DefaultTrimGuess(condition, &trim->q, &trim->delta);
  TrimOptions trim_options;
  trim_options.tolerance = options.tolerance;
  if (!SolveTrim(model, condition, trim_options, trim, error)) {
    *error = "the marching start: " + *error;
    return false;
  }
  return true;
}

bool StartMarch(const AircraftModel& model, const Maneuver& maneuver, int n,
                const MarchingOptions& options, const std::string& method,
                MarchingSolution* solution, std::string* error) {
  *solution = MarchingSolution();
  solution->method = method;
  const TrimResult& trim = solution->initial_trim;
  if (!TrimAtStart(model, maneuver, options, &solution->initial_trim, error)) {
    return false;
  }
  Trajectory& traj = solution->trajectory;
  traj.t = UniformGrid(maneuver.period(), n);
  const std::optional<Eigen::Vector3d> x0 = maneuver.reference().Position(0.0);
  traj.nodes.push_back(MakeNodeState(model.body(), trim.q,
                                     x0 ? *x0 : Eigen::Vector3d::Zero(),
                                     trim.v_b, trim.omega_b));
  solution->nodal_controls.push_back(trim.delta);
  return true;
}

void StopMarch(int k, double t, const std::string& what,
               MarchingSolution* solution) {
  MarchingFailure& failure = solution->failure;
  failure.step = k;
  failure.time = t;
  failure.what = what;
  MeasureGrowth(solution->nodal_controls, &failure);
}

void MeasureGrowth(const std::vector<Eigen::Vector4d>& history,
                   MarchingFailure* failure) {
  failure->max_surface = 0;
  for (const Eigen::Vector4d& u : history) {
    failure->max_surface =
        std::max(failure->max_surface, u.head<3>().cwiseAbs().maxCoeff());
  }
  // d_k = |u_k - u_{k-1}|_inf over the surfaces, for the last 6 entries.
  std::vector<double> d;
  const int size = static_cast<int>(history.size());
  for (int k = std::max(1, size - 6); k < size; ++k) {
    d.push_back((history[k] - history[k - 1]).head<3>().cwiseAbs().maxCoeff());
  }
  failure->growth_per_step = 0;
  if (d.size() >= 2 && d.front() > 0) {
    failure->growth_per_step =
        std::pow(d.back() / d.front(), 1.0 / (d.size() - 1));
  }
}

bool WithinGuard(const MarchingOptions& options, int k, double t,
                 const Eigen::Vector4d& delta, const Eigen::Vector3d& v_b,
                 const std::vector<Eigen::Vector4d>& history,
                 MarchingFailure* failure) {
  const double alpha_aoa = std::atan2(v_b[2], v_b[0]);
  const double beta = std::asin(v_b[1] / v_b.norm());
  char what[256];
  what[0] = '\0';
  if (!delta.allFinite() || !v_b.allFinite()) {
    std::snprintf(what, sizeof(what), "diverged: non-finite controls or state");
  } else if (delta.head<3>().cwiseAbs().maxCoeff() > options.max_surface) {
    std::snprintf(what, sizeof(what),
                  "diverged: a surface reached %.1f deg (guard +/- %.1f deg)",
                  delta.head<3>().cwiseAbs().maxCoeff() / kDegree,
                  options.max_surface / kDegree);
  } else if (delta[3] < options.throttle_min ||
             delta[3] > options.throttle_max) {
    std::snprintf(what, sizeof(what),
                  "diverged: throttle %.3g outside the guard [%g, %g]",
                  delta[3], options.throttle_min, options.throttle_max);
  } else if (std::abs(alpha_aoa) > options.max_flow_angle ||
             std::abs(beta) > options.max_flow_angle) {
    std::snprintf(what, sizeof(what),
                  "diverged: angle of attack %.1f deg, sideslip %.1f deg "
                  "(guard +/- %.1f deg)",
                  alpha_aoa / kDegree, beta / kDegree,
                  options.max_flow_angle / kDegree);
  } else {
    return true;
  }
  failure->step = k;
  failure->time = t;
  failure->what = what;
  std::vector<Eigen::Vector4d> with_last = history;
  with_last.push_back(delta);
  MeasureGrowth(with_last, failure);
  return false;
}

std::string FailureMessage(const MarchingSolution& s) {
  const MarchingFailure& f = s.failure;
  const int n = static_cast<int>(s.trajectory.t.size()) - 1;
  char where[160], growth[200];
  std::snprintf(where, sizeof(where),
                "the %s method stopped at step %d of %d (t = %.4f s, dt = "
                "%.4g s): ",
                s.method.c_str(), f.step, n, f.time,
                n > 0 ? s.trajectory.dt(0) : 0.0);
  std::snprintf(growth, sizeof(growth),
                "; the surfaces' step-to-step change grew by %.3g per step "
                "over the last steps, largest surface deflection %.3g deg",
                f.growth_per_step, f.max_surface / kDegree);
  return where + f.what + growth;
}

double PilotingResidual(const Maneuver& maneuver, double t,
                        const Scales& scales, const Eigen::Vector4d& q) {
  std::unique_ptr<ceres::CostFunction> cost(
      maneuver.CreatePilotingResidual(t, scales));
  CHECK(cost != nullptr);
  const double* blocks[] = {q.data()};
  double r = 0;
  if (!cost->Evaluate(blocks, &r, nullptr)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

Eigen::Vector3d ReferenceAcceleration(const ReferenceMotion& reference,
                                      double t) {
  const double h = kAccelerationStep;
  return (reference.Velocity(t + h) - reference.Velocity(t - h)) / (2.0 * h);
}

void FillElements(const RigidBody& body,
                  const std::vector<Eigen::Vector4d>& controls,
                  Trajectory* trajectory) {
  const int n = static_cast<int>(trajectory->t.size()) - 1;
  CHECK_EQ(static_cast<int>(controls.size()), n);
  trajectory->elements.assign(n, ElementVector::Zero());
  for (int i = 0; i < n; ++i) {
    const NodeState& a = trajectory->nodes[i];
    const NodeState& b = trajectory->nodes[i + 1];
    ElementVector& e = trajectory->elements[i];
    e.segment<3>(ElementLayout::kVelocity) =
        0.5 * (a.pb.head<3>() + b.pb.head<3>()) / body.mass;
    FillRotationFromAttitudes(a.q, b.q, trajectory->dt(i), body.inertia, &e);
    e.segment<kNumControls>(ElementLayout::kDelta) = controls[i];
  }
}

}  // namespace ifd
