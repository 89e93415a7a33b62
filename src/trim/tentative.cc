#include "ifd/trim/tentative.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Eigen/Geometry"
#include "glog/logging.h"
#include "ifd/core/rotation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/element/time_element.h"

namespace ifd {
namespace {

// Which end trim node j of a two-point grid of n elements is ("" inside).
std::string EndTrimName(int j, int n) {
  if (j == 0) return "the start trim (trim A, t = 0)";
  if (j == n) return "the end trim (trim B, t = T)";
  return "";
}

// Step 1: the trims of the distinct nodes t_0..t_{n-1} (a two-point
// maneuver's t_0..t_n), by continuation (the first from the model's
// DefaultTrimGuess), into tentative->trims and the node attitudes.
bool TrimNodes(const AircraftModel& model, const Maneuver& maneuver,
               const std::vector<double>& t, const TrimOptions& options,
               TentativeSolution* tentative, std::string* error) {
  const int n = static_cast<int>(t.size()) - 1;
  const int distinct = maneuver.periodic() ? n : n + 1;
  const ReferenceMotion& reference = maneuver.reference();
  Trajectory& traj = tentative->trajectory;
  int iterations_sum = 0;
  for (int j = 0; j < distinct; ++j) {
    const SteadyCondition condition = SteadyConditionOf(maneuver, t[j]);
    TrimResult& trim = tentative->trims[j];
    if (j == 0) {
      DefaultTrimGuess(model, condition, &trim.q, &trim.delta);
    } else {
      const TrimResult& previous = tentative->trims[j - 1];
      const Eigen::Vector3d rotation =
          reference.AngularVelocity(0.5 * (t[j - 1] + t[j])) *
          (t[j] - t[j - 1]);
      Eigen::Vector4d q_step;
      ExpQuaternion(rotation.data(), q_step.data());
      ComposeQuaternions(q_step.data(), previous.q.data(), trim.q.data());
      trim.delta = previous.delta;
    }
    std::string trim_error;
    if (!SolveTrim(model, condition, options, &trim, &trim_error)) {
      const std::string end =
          maneuver.periodic() ? std::string() : EndTrimName(j, n);
      *error = "tentative solution: node " + std::to_string(j + 1) +
               (end.empty() ? "" : " (" + end + ")") + ": " + trim_error;
      return false;
    }
    iterations_sum += trim.iterations;
    tentative->trim_iterations_max =
        std::max(tentative->trim_iterations_max, trim.iterations);
    traj.nodes[j].q = trim.q;
  }
  tentative->trim_iterations_mean =
      static_cast<double>(iterations_sum) / distinct;
  if (maneuver.periodic()) {
    // Node n is node 0, turned by a heading change about i_3.
    const double half = 0.5 * maneuver.heading_change();
    const Eigen::Vector4d turn(std::cos(half), 0.0, 0.0, std::sin(half));
    ComposeQuaternions(turn.data(), traj.nodes[0].q.data(),
                       traj.nodes[n].q.data());
  }
  MakeQuaternionsContinuous(&traj);

  return true;
}

// Steps 2-4: positions, elements and boundary momenta from the trims.
void FillFromTrims(const RigidBody& body, const ReferenceMotion& reference,
                   bool periodic, double heading_change,
                   TentativeSolution* tentative) {
  Trajectory& traj = tentative->trajectory;
  const std::vector<double>& t = traj.t;
  const int n = traj.num_elements();
  // 2. Positions: the prescribed path, else the integral of the velocity.
  const bool path_prescribed = reference.Position(t[0]).has_value();
  for (int j = 0; j <= n; ++j) {
    if (path_prescribed) {
      traj.nodes[j].x = *reference.Position(t[j]);
    } else if (j > 0) {
      traj.nodes[j].x =
          traj.nodes[j - 1].x +
          (t[j] - t[j - 1]) * reference.Velocity(0.5 * (t[j - 1] + t[j]));
    }
  }

  // 3. Elements from consecutive nodes.
  for (int i = 0; i < n; ++i) {
    const double dt = t[i + 1] - t[i];
    ElementVector& e = traj.elements[i];
    const Eigen::Vector3d v =
        path_prescribed
            ? Eigen::Vector3d((traj.nodes[i + 1].x - traj.nodes[i].x) / dt)
            : reference.Velocity(0.5 * (t[i] + t[i + 1]));
    e.segment<3>(ElementLayout::kVelocity) = v;
    FillRotationFromAttitudes(traj.nodes[i].q, traj.nodes[i + 1].q, dt,
                              body.inertia, &e);
    const int next = periodic ? (i + 1) % n : i + 1;
    e.segment<4>(ElementLayout::kDelta) =
        0.5 * (tentative->trims[i].delta + tentative->trims[next].delta);
  }

  // 4. Boundary momenta: the mean of the adjacent element momenta,
  // pb_j = ([m v, h]_{j-1} + [m v, h]_j) / 2. The mean of the two estimates
  // from (a) of element j and (b) of element j-1 (l_j - dt/2 f_j and
  // l_{j-1} + dt/2 f_{j-1}) was measured to give the same Newton iterates
  // (pb enters the equations linearly, and the first step lands on the same
  // point); this one needs no force evaluation. What limits the trimmed
  // start at large n is the control correction, see SolveInverse.
  // A heading change: node n is node 0 turned by R = R_3(dpsi), so element
  // n-1 seen from node 0 is turned back by R^T (v and h are inertial).
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(heading_change, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  for (int j = periodic ? 0 : 1; j < n; ++j) {
    const int prev = (j + n - 1) % n;
    ElementVector before = traj.elements[prev];
    if (j == 0) {
      before.segment<3>(ElementLayout::kVelocity) =
          turn.transpose() * before.segment<3>(ElementLayout::kVelocity);
      before.segment<3>(ElementLayout::kH) =
          turn.transpose() * before.segment<3>(ElementLayout::kH);
    }
    const ElementVector mean = 0.5 * (before + traj.elements[j]);
    traj.nodes[j].pb << body.mass * mean.segment<3>(ElementLayout::kVelocity),
        mean.segment<3>(ElementLayout::kH);
  }
  if (periodic) {
    traj.nodes[n].pb << turn * traj.nodes[0].pb.segment<3>(0),
        turn * traj.nodes[0].pb.segment<3>(3);
    return;
  }
  // A two-point maneuver's ends: the end trims' own momenta, the trim's
  // velocity and angular velocity at t_0 and t_n (lb = m v, hb = alpha J_bar
  // alpha^T omega), the states the boundary conditions hold.
  for (int j : {0, n}) {
    NodeState& node = traj.nodes[j];
    const Eigen::Matrix3d alpha = QuaternionToMatrix(node.q.data());
    node = MakeNodeState(body, node.q, node.x,
                         alpha.transpose() * reference.Velocity(t[j]),
                         alpha.transpose() * reference.AngularVelocity(t[j]));
  }
}

}  // namespace

SteadyCondition SteadyConditionOf(const Maneuver& maneuver, double t) {
  SteadyCondition c;
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "%s at t = %.6g s",
                maneuver.name().c_str(), t);
  c.description = buffer;
  const ReferenceMotion& reference = maneuver.reference();
  c.v_i = reference.Velocity(t);
  c.omega_i = reference.AngularVelocity(t);
  const Maneuver* m = &maneuver;
  c.make_piloting = [m, t](const Scales& s) {
    return m->CreatePilotingResidual(t, s);
  };
  c.roll_guess = reference.RollGuess(t);
  c.heading_guess = reference.HeadingGuess(t);
  return c;
}

bool BuildTentativeSolution(const AircraftModel& model,
                            const Maneuver& maneuver,
                            const std::vector<double>& t,
                            const TrimOptions& options,
                            TentativeSolution* tentative, std::string* error) {
  const auto start = Now();
  const int n = static_cast<int>(t.size()) - 1;
  CHECK_GE(n, 1);
  const RigidBody& body = model.body();
  const ReferenceMotion& reference = maneuver.reference();
  {
    ceres::CostFunction* piloting =
        maneuver.CreatePilotingResidual(t[0], model.scales());
    if (piloting == nullptr) {
      *error = "maneuver " + maneuver.name() +
               " has no piloting condition for the trims (a constraint on "
               "the attitude such as roll_angle or wing_axis)";
      return false;
    }
    delete piloting;
  }
  *tentative = TentativeSolution();
  Trajectory& traj = tentative->trajectory;
  traj.t = t;
  traj.nodes.resize(n + 1);
  traj.elements.resize(n);
  tentative->trims.resize(maneuver.periodic() ? n : n + 1);

  // 1. Trim every distinct node (periodic: node n is node 0), by
  // continuation.
  if (!TrimNodes(model, maneuver, t, options, tentative, error)) return false;
  tentative->trim_seconds = SecondsSince(start);
  const auto fill_start = Now();
  FillFromTrims(body, reference, maneuver.periodic(), maneuver.heading_change(),
                tentative);
  tentative->fill_seconds = SecondsSince(fill_start);
  return true;
}

}  // namespace ifd
