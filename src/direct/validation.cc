#include "ifd/direct/validation.h"

#include <algorithm>
#include <cmath>

#include "ifd/core/rotation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/direct/continuous_sim.h"
#include "ifd/direct/direct.h"
#include "ifd/element/time_element.h"

namespace ifd {
namespace {

double AngleBetween(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  // d = q_a conj(q_b) = (cos(theta/2), sin(theta/2) n): theta from atan2,
  // accurate at small angles (acos of the dot product is not), either sign.
  const Eigen::Vector4d qa = a.normalized();
  const Eigen::Vector4d qb_conj =
      Eigen::Vector4d(b[0], -b[1], -b[2], -b[3]).normalized();
  Eigen::Vector4d d;
  ComposeQuaternions(qa.data(), qb_conj.data(), d.data());
  return 2.0 * std::atan2(d.tail<3>().norm(), std::abs(d[0]));
}

}  // namespace

Deviation CompareNodes(const std::vector<NodeState>& a,
                       const std::vector<NodeState>& b) {
  CHECK_EQ(a.size(), b.size());
  Deviation d;
  for (size_t j = 0; j < a.size(); ++j) {
    d.max_position = std::max(d.max_position, (a[j].x - b[j].x).norm());
    d.max_attitude = std::max(d.max_attitude, AngleBetween(a[j].q, b[j].q));
  }
  return d;
}

bool ValidateByFlying(const AircraftModel& model, const Trajectory& solution,
                      ValidationReport* report, std::string* error) {
  const int n = solution.num_elements();
  std::vector<Eigen::Vector4d> controls(n);
  for (int i = 0; i < n; ++i) controls[i] = solution.controls(i);

  // 1. The direct problem, same element.
  auto start = Now();
  Trajectory flown;
  DirectReport direct_report;
  if (!SolveDirect(model, solution.t, controls, solution.nodes[0],
                   DirectOptions(), &flown, &direct_report, error)) {
    *error = "validation by the direct problem: " + *error;
    return false;
  }
  report->direct = CompareNodes(flown.nodes, solution.nodes);
  report->direct.seconds = SecondsSince(start);

  // 2. The continuous equations from the same node-1 state.
  start = Now();
  const RigidBody& body = model.body();
  const NodeState& node = solution.nodes[0];
  ContinuousState initial;
  initial.x = node.x;
  initial.q = node.q.normalized();
  initial.v_b = NodeBodyVelocity(body, node);
  initial.omega_b = NodeBodyRates(body, node);
  std::vector<ContinuousState> states;
  if (!SimulateContinuous(model, solution.t, controls, initial,
                          ContinuousOptions(), &states, error)) {
    *error = "validation by the continuous equations: " + *error;
    return false;
  }
  std::vector<NodeState> continuous_nodes(states.size());
  report->continuous_path.resize(states.size());
  for (size_t j = 0; j < states.size(); ++j) {
    continuous_nodes[j].x = states[j].x;
    continuous_nodes[j].q = states[j].q;
    report->continuous_path[j] = states[j].x;
  }
  report->continuous = CompareNodes(continuous_nodes, solution.nodes);
  report->continuous.seconds = SecondsSince(start);
  return true;
}

}  // namespace ifd
