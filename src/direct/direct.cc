#include "ifd/direct/direct.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "ceres/manifold.h"
#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "ifd/core/rotation.h"
#include "ifd/core/stopwatch.h"
#include "ifd/element/time_element.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

double RoundoffFloor(const Scales& scales, double dt, const NodeState& node) {
  const double terms =
      std::max({1.0, node.x.cwiseAbs().maxCoeff() / (scales.speed * dt),
                node.pb.segment<3>(MomentumLayout::kLinear).norm() /
                    scales.linear_momentum,
                node.pb.segment<3>(MomentumLayout::kAngular).norm() /
                    scales.angular_momentum});
  return kRoundoffUlps * std::numeric_limits<double>::epsilon() * terms;
}

namespace {

// Explicit predictor for element i from node i: v = lb/m, omega = J_i^{-1} hb,
// h = hb, then the next node from the kinematics and pb_{i+1} = pb_i + dt r.
void Predict(const AircraftModel& model, double dt, const NodeState& node,
             ElementVector* element, NodeState* next) {
  const RigidBody& body = model.body();
  const Eigen::Matrix3d alpha = QuaternionToMatrix(node.q.data());
  const Eigen::Vector3d hb = node.pb.segment<3>(MomentumLayout::kAngular);
  const Eigen::Vector3d v =
      node.pb.segment<3>(MomentumLayout::kLinear) / body.mass;
  const Eigen::Vector3d omega = alpha * NodeBodyRates(body, node);
  element->segment<3>(ElementLayout::kVelocity) = v;
  element->segment<3>(ElementLayout::kOmega) = omega;
  element->segment<3>(ElementLayout::kH) = hb;
  const Eigen::Vector3d rotation = omega * dt;
  Eigen::Vector4d q_step;
  ExpQuaternion(rotation.data(), q_step.data());
  ComposeQuaternions(q_step.data(), node.q.data(), next->q.data());
  next->x = node.x + dt * v;
  next->pb = node.pb;
  Eigen::Vector3d f, m;
  if (model.ElementForce(dt, element->data(), node.q.data(), node.pb.data(),
                         next->pb.data(), &f, &m)) {
    next->pb.segment<3>(MomentumLayout::kLinear) += dt * f;
    next->pb.segment<3>(MomentumLayout::kAngular) += dt * m;
  }
}

// The assembled direct problem: all elements at once from the chained
// explicit prediction, node 0 held.
bool SolveAssembled(const AircraftModel& model, const DirectOptions& options,
                    const std::vector<int>& control_indices,
                    Trajectory* trajectory, DirectReport* report,
                    TimePoint start, std::string* error) {
  const int n = trajectory->num_elements();
  std::vector<NodeState>& nodes = trajectory->nodes;
  for (int i = 0; i < n; ++i) {
    Predict(model, trajectory->dt(i), nodes[i], &trajectory->elements[i],
            &nodes[i + 1]);
  }
  // One stop for the assembled system: the largest element floor.
  double tolerance = options.tolerance;
  for (int i = 0; i < n; ++i) {
    tolerance = std::max(
        tolerance, RoundoffFloor(model.scales(), trajectory->dt(i), nodes[i]));
  }
  ceres::Problem problem;
  AddTrajectoryBlocks(
      trajectory, /*periodic=*/false,
      new ceres::SubsetManifold(ElementLayout::kSize, control_indices),
      &problem);
  AddAllElementEquations(model, trajectory, /*periodic=*/false, &problem);
  problem.SetParameterBlockConstant(nodes[0].q.data());
  problem.SetParameterBlockConstant(nodes[0].x.data());
  problem.SetParameterBlockConstant(nodes[0].pb.data());
  ceres::Solver::Options solver_options;
  SetNewtonOptions(options.max_iterations, &solver_options);
  solver_options.linear_solver_type = ceres::SPARSE_SCHUR;
  solver_options.linear_solver_ordering =
      MakeSchurOrdering(*trajectory, problem);
  ResidualMaxNormMonitor monitor(problem, tolerance, false);
  solver_options.callbacks.push_back(&monitor);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  if (!monitor.converged()) {
    std::ostringstream message;
    message << "direct problem (assembled, " << n
            << " elements) did not converge: " << monitor.DescribeStop() << " ("
            << summary.message << ")";
    *error = message.str();
    return false;
  }
  for (NodeState& node : nodes) node.q.normalize();
  report->total_iterations = monitor.iterations();
  report->max_iterations = monitor.iterations();
  report->max_residual_norm = monitor.last_max_norm();
  report->max_tolerance = tolerance;
  report->seconds = SecondsSince(start);
  return true;
}

}  // namespace

namespace {

// The grid and the controls of a direct problem: n >= 1 elements, finite,
// strictly increasing times, finite controls.
bool CheckDirectInputs(const std::vector<double>& t,
                       const std::vector<Eigen::Vector4d>& controls,
                       std::string* error) {
  const int n = static_cast<int>(t.size()) - 1;
  if (n < 1 || static_cast<int>(controls.size()) != n) {
    *error = "direct problem: " + std::to_string(t.size()) +
             " node times need " + std::to_string(std::max(n, 0)) +
             " control rows, got " + std::to_string(controls.size());
    return false;
  }
  for (int j = 0; j <= n; ++j) {
    if (!std::isfinite(t[j])) {
      *error = "direct problem: node times must be finite numbers; t[" +
               std::to_string(j) + "] is not";
      return false;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!(t[i + 1] > t[i]) || !std::isfinite(t[i + 1] - t[i])) {
      *error = "direct problem: node times must increase strictly; t[" +
               std::to_string(i) + "] = " + std::to_string(t[i]) + ", t[" +
               std::to_string(i + 1) + "] = " + std::to_string(t[i + 1]);
      return false;
    }
    if (!controls[i].allFinite()) {
      *error = "direct problem: controls of element " + std::to_string(i + 1) +
               " are not finite";
      return false;
    }
  }
  return true;
}

// Element i of the march: from node i (held) to node i+1, (a)-(e) solved by
// Newton (dense QR) with the controls held by the subset manifold.
bool MarchElement(const AircraftModel& model, const DirectOptions& options,
                  const std::vector<int>& control_indices, int i,
                  Trajectory* trajectory, DirectReport* report,
                  std::string* error) {
  const int n = trajectory->num_elements();
  const double dt = trajectory->dt(i);
  NodeState& node = trajectory->nodes[i];
  NodeState& next = trajectory->nodes[i + 1];
  ElementVector& element = trajectory->elements[i];
  Predict(model, dt, node, &element, &next);

  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddParameterBlock(
      element.data(), ElementLayout::kSize,
      new ceres::SubsetManifold(ElementLayout::kSize, control_indices));
  problem.AddParameterBlock(node.q.data(), 4, new ceres::QuaternionManifold);
  problem.AddParameterBlock(next.q.data(), 4, new ceres::QuaternionManifold);
  AddElementEquations(
      model, dt, BlocksOfElement(trajectory, i, /*periodic=*/false), &problem);
  problem.SetParameterBlockConstant(node.q.data());
  problem.SetParameterBlockConstant(node.x.data());
  problem.SetParameterBlockConstant(node.pb.data());

  const double tolerance =
      std::max(options.tolerance, RoundoffFloor(model.scales(), dt, node));
  ResidualMaxNormMonitor monitor(problem, tolerance, false);
  const std::string ceres_message =
      SolveSmallProblem(options.max_iterations, &problem, &monitor);
  if (!monitor.converged()) {
    std::ostringstream message;
    message << "direct problem: element " << (i + 1) << " of " << n
            << " (t = " << trajectory->t[i] << " .. " << trajectory->t[i + 1]
            << " s) did not converge: " << monitor.DescribeStop() << " ("
            << ceres_message << ")";
    *error = message.str();
    return false;
  }
  next.q.normalize();
  report->total_iterations += monitor.iterations();
  report->max_iterations =
      std::max(report->max_iterations, monitor.iterations());
  report->max_residual_norm =
      std::max(report->max_residual_norm, monitor.last_max_norm());
  report->max_tolerance = std::max(report->max_tolerance, tolerance);
  return true;
}

}  // namespace

bool SolveDirect(const AircraftModel& model, const std::vector<double>& t,
                 const std::vector<Eigen::Vector4d>& controls,
                 const NodeState& initial, const DirectOptions& options,
                 Trajectory* trajectory, DirectReport* report,
                 std::string* error) {
  const auto start = Now();
  if (!CheckDirectInputs(t, controls, error)) return false;
  const int n = static_cast<int>(t.size()) - 1;
  *trajectory = Trajectory();
  *report = DirectReport();
  trajectory->t = t;
  trajectory->elements.resize(n);
  trajectory->nodes.resize(n + 1);
  trajectory->nodes[0] = initial;
  trajectory->nodes[0].q.normalize();

  // Controls are fixed: a subset manifold holds the last four entries.
  std::vector<int> control_indices;
  for (int k = 0; k < kNumControls; ++k) {
    control_indices.push_back(ElementLayout::kDelta + k);
  }
  for (int i = 0; i < n; ++i) {
    trajectory->elements[i].segment<kNumControls>(ElementLayout::kDelta) =
        controls[i];
  }
  if (options.assembled) {
    return SolveAssembled(model, options, control_indices, trajectory, report,
                          start, error);
  }
  for (int i = 0; i < n; ++i) {
    if (!MarchElement(model, options, control_indices, i, trajectory, report,
                      error)) {
      return false;
    }
  }
  report->seconds = SecondsSince(start);
  return true;
}

}  // namespace ifd
