#include "src/inverse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "ceres/manifold.h"
#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "residuals/angular_momentum_residual.h"
#include "residuals/node_position_residual.h"
#include "residuals/position_kinematics_residual.h"
#include "residuals/rotation_kinematics_residual.h"
#include "src/rotation.h"

namespace ifd {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start)
      .count();
}

Eigen::Vector4d Conjugate(const Eigen::Vector4d& q) {
  return Eigen::Vector4d(q[0], -q[1], -q[2], -q[3]);
}

// Makes the stored quaternions continuous along the grid (q_j . q_{j-1} >= 0)
// and normalizes them; rotations are unchanged.
void MakeQuaternionsContinuous(Trajectory* trajectory) {
  for (size_t j = 0; j < trajectory->nodes.size(); ++j) {
    Eigen::Vector4d& q = trajectory->nodes[j].q;
    q.normalize();
    if (j > 0 && q.dot(trajectory->nodes[j - 1].q) < 0.0) q = -q;
  }
}

}  // namespace

bool CheckPeriodicGrid(int n, double period, std::string* error) {
  std::ostringstream message;
  if (!(period > 0.0) || !std::isfinite(period)) {
    message << "period " << period << " s: the period of a periodic "
            << "maneuver must be a positive number of seconds";
  } else if (n < 3) {
    message << "elements " << n << ": a periodic problem needs at least 3 "
            << "elements";
  } else if (n % 2 == 0) {
    message << "elements " << n << ": a periodic problem needs an odd number "
            << "of elements. With constant force interpolation the nodal "
            << "momenta enter only through the averages pb_i + pb_{i+1} = "
            << "2 p_i; around a cycle of even length these equations are "
            << "singular (an alternating spurious mode). Use " << (n - 1)
            << " or " << (n + 1) << ".";
  } else {
    return true;
  }
  *error = message.str();
  return false;
}

bool BuildTentativeSolution(const AircraftModel& model,
                            const Maneuver& maneuver,
                            const std::vector<double>& t,
                            const TrimOptions& options,
                            TentativeSolution* tentative, std::string* error) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(t.size()) - 1;
  CHECK_GE(n, 1);
  const RigidBody& body = model.body();
  *tentative = TentativeSolution();
  Trajectory& traj = tentative->trajectory;
  traj.t = t;
  traj.nodes.resize(n + 1);
  traj.elements.resize(n);
  tentative->trims.resize(n);

  // 1. Trim every distinct node (node n is node 0), by continuation.
  int iterations_sum = 0;
  for (int j = 0; j < n; ++j) {
    const SteadyCondition condition = maneuver.SteadyConditionAt(t[j]);
    TrimResult& trim = tentative->trims[j];
    if (j == 0) {
      DefaultTrimGuess(condition, &trim.q, &trim.delta);
    } else {
      const TrimResult& previous = tentative->trims[j - 1];
      const Eigen::Vector3d rotation =
          maneuver.ReferenceAngularVelocity(0.5 * (t[j - 1] + t[j])) *
          (t[j] - t[j - 1]);
      Eigen::Vector4d q_step;
      ExpQuaternion(rotation.data(), q_step.data());
      ComposeQuaternions(q_step.data(), previous.q.data(), trim.q.data());
      trim.delta = previous.delta;
    }
    std::string trim_error;
    if (!SolveTrim(model, condition, options, &trim, &trim_error)) {
      *error = "tentative solution: node " + std::to_string(j + 1) + ": " +
               trim_error;
      return false;
    }
    iterations_sum += trim.iterations;
    tentative->trim_iterations_max =
        std::max(tentative->trim_iterations_max, trim.iterations);
    traj.nodes[j].q = trim.q;
  }
  tentative->trim_iterations_mean = static_cast<double>(iterations_sum) / n;
  traj.nodes[n].q = traj.nodes[0].q;
  MakeQuaternionsContinuous(&traj);
  tentative->trim_seconds = SecondsSince(start);
  const auto fill_start = std::chrono::steady_clock::now();

  // 2. Positions: the prescribed path, else the integral of the velocity.
  const bool path_prescribed = maneuver.PrescribedPosition(t[0]).has_value();
  for (int j = 0; j <= n; ++j) {
    if (path_prescribed) {
      traj.nodes[j].x = *maneuver.PrescribedPosition(t[j]);
    } else if (j > 0) {
      traj.nodes[j].x =
          traj.nodes[j - 1].x +
          (t[j] - t[j - 1]) * maneuver.ReferenceVelocity(0.5 * (t[j - 1] + t[j]));
    }
  }

  // 3. Elements from consecutive nodes.
  for (int i = 0; i < n; ++i) {
    const double dt = t[i + 1] - t[i];
    ElementVector& e = traj.elements[i];
    const Eigen::Vector3d v =
        path_prescribed ? Eigen::Vector3d((traj.nodes[i + 1].x -
                                           traj.nodes[i].x) / dt)
                        : maneuver.ReferenceVelocity(0.5 * (t[i] + t[i + 1]));
    Eigen::Vector4d dq;
    const Eigen::Vector4d q_i_conj = Conjugate(traj.nodes[i].q);
    ComposeQuaternions(traj.nodes[i + 1].q.data(), q_i_conj.data(), dq.data());
    const Eigen::Vector3d omega = LogQuaternion(dq) / dt;
    const Eigen::Matrix3d a_i = QuaternionToMatrix(traj.nodes[i].q.data());
    const Eigen::Matrix3d a_n = QuaternionToMatrix(traj.nodes[i + 1].q.data());
    const Eigen::Matrix3d mean_t = 0.5 * (a_i.transpose() + a_n.transpose());
    const Eigen::Vector3d h =
        mean_t.partialPivLu().solve(body.inertia * (a_i.transpose() * omega));
    e.segment<3>(ElementLayout::kVelocity) = v;
    e.segment<3>(ElementLayout::kOmega) = omega;
    e.segment<3>(ElementLayout::kH) = h;
    e.segment<4>(ElementLayout::kDelta) =
        0.5 * (tentative->trims[i].delta + tentative->trims[(i + 1) % n].delta);
  }

  // 4. Boundary momenta from (a) and (b): start from the element momenta,
  // then average the two estimates of each node (two passes, as the force
  // depends on pb through the body acceleration).
  for (int j = 0; j <= n; ++j) {
    const ElementVector& e = traj.elements[std::min(j, n - 1)];
    traj.nodes[j].pb.segment<3>(MomentumLayout::kLinear) =
        body.mass * e.segment<3>(ElementLayout::kVelocity);
    traj.nodes[j].pb.segment<3>(MomentumLayout::kAngular) =
        e.segment<3>(ElementLayout::kH);
  }
  std::vector<MomentumVector> impulse(n);  // dt/2 [f_i, m_i]
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d f, m;
      if (!model.ElementForce(traj.dt(i), traj.elements[i].data(),
                              traj.nodes[i].q.data(), traj.nodes[i].pb.data(),
                              traj.nodes[i + 1].pb.data(), &f, &m)) {
        *error = "tentative solution: the force model cannot be evaluated "
                 "on element " + std::to_string(i + 1);
        return false;
      }
      impulse[i] << 0.5 * traj.dt(i) * f, 0.5 * traj.dt(i) * m;
    }
    for (int j = 0; j < n; ++j) {
      const int prev = (j + n - 1) % n;  // periodic: element before node 0
      MomentumVector p_next, p_prev;
      p_next << body.mass *
                    traj.elements[j].segment<3>(ElementLayout::kVelocity),
          traj.elements[j].segment<3>(ElementLayout::kH);
      p_prev << body.mass *
                    traj.elements[prev].segment<3>(ElementLayout::kVelocity),
          traj.elements[prev].segment<3>(ElementLayout::kH);
      traj.nodes[j].pb =
          0.5 * ((p_next - impulse[j]) + (p_prev + impulse[prev]));
    }
    traj.nodes[n].pb = traj.nodes[0].pb;
  }
  tentative->fill_seconds = SecondsSince(fill_start);
  return true;
}

bool SolveInverse(const AircraftModel& model, const Maneuver& maneuver, int n,
                  const InverseOptions& options, InverseSolution* solution,
                  std::string* error) {
  if (!CheckPeriodicGrid(n, maneuver.period(), error)) return false;
  *solution = InverseSolution();
  const std::vector<double> t = UniformGrid(maneuver.period(), n);
  const Scales& scales = model.scales();

  const auto tentative_start = std::chrono::steady_clock::now();
  if (!BuildTentativeSolution(model, maneuver, t, options.trim,
                              &solution->tentative, error)) {
    return false;
  }
  solution->tentative_seconds = SecondsSince(tentative_start);

  const auto solve_start = std::chrono::steady_clock::now();
  Trajectory& traj = solution->trajectory;
  traj = solution->tentative.trajectory;

  // Parameter blocks; node n shares attitude and momenta with node 0.
  auto q_block = [&](int j) { return traj.nodes[j % n].q.data(); };
  auto pb_block = [&](int j) { return traj.nodes[j % n].pb.data(); };
  auto x_block = [&](int j) { return traj.nodes[j].x.data(); };
  auto element_block = [&](int i) { return traj.elements[i].data(); };

  ceres::Problem problem;
  auto* ordering = new ceres::ParameterBlockOrdering;
  ceres::Manifold* quaternion_manifold = new ceres::QuaternionManifold;
  for (int i = 0; i < n; ++i) {
    problem.AddParameterBlock(element_block(i), ElementLayout::kSize);
    ordering->AddElementToGroup(element_block(i), 0);
  }
  for (int j = 0; j < n; ++j) {
    problem.AddParameterBlock(q_block(j), 4, quaternion_manifold);
    problem.AddParameterBlock(pb_block(j), MomentumLayout::kSize);
    ordering->AddElementToGroup(q_block(j), 1);
    ordering->AddElementToGroup(pb_block(j), 1);
  }
  for (int j = 0; j <= n; ++j) {
    problem.AddParameterBlock(x_block(j), 3);
    ordering->AddElementToGroup(x_block(j), 1);
  }
  // Translation gauge: x_1 is held (at the prescribed x(t_1), or the origin).
  problem.SetParameterBlockConstant(x_block(0));

  // Element equations (a)-(e).
  int constraint_equations = 0;
  for (int i = 0; i < n; ++i) {
    const double dt = t[i + 1] - t[i];
    problem.AddResidualBlock(model.CreateMomentumBalance(dt), nullptr,
                             element_block(i), q_block(i), pb_block(i),
                             pb_block(i + 1));
    problem.AddResidualBlock(PositionKinematicsResidual::Create(dt, scales),
                             nullptr, element_block(i), x_block(i),
                             x_block(i + 1));
    problem.AddResidualBlock(RotationKinematicsResidual::Create(dt, scales),
                             nullptr, element_block(i), q_block(i),
                             q_block(i + 1));
    problem.AddResidualBlock(
        AngularMomentumResidual::Create(model.body().inertia, scales), nullptr,
        element_block(i), q_block(i), q_block(i + 1));
    // Maneuver constraints of element i and node i+1 (attitude of nodes
    // 1..n, i.e. all distinct ones; positions of nodes 2..n+1).
    if (ceres::CostFunction* c =
            maneuver.CreateElementConstraint(t[i], t[i + 1], scales)) {
      constraint_equations += c->num_residuals();
      problem.AddResidualBlock(c, nullptr, element_block(i));
    }
    ceres::CostFunction* attitude =
        maneuver.CreateAttitudeConstraint(t[i], scales);
    constraint_equations += attitude->num_residuals();
    problem.AddResidualBlock(attitude, nullptr, q_block(i));
    if (const auto x_ref = maneuver.PrescribedPosition(t[i + 1])) {
      const double length_scale = scales.speed * dt;
      ceres::CostFunction* c = NodePositionResidual::Create(*x_ref, length_scale);
      constraint_equations += c->num_residuals();
      problem.AddResidualBlock(c, nullptr, x_block(i + 1));
    }
  }
  if (constraint_equations != kNumControls * n) {
    std::ostringstream message;
    message << "maneuver " << maneuver.name() << " adds "
            << constraint_equations << " constraint equations for " << n
            << " elements; a periodic problem needs exactly " << kNumControls
            << " per element and node (one per control)";
    *error = message.str();
    delete ordering;
    return false;
  }

  ceres::Solver::Options solver_options;
  SetNewtonOptions(options.max_iterations, &solver_options);
  solver_options.trust_region_strategy_type = options.trust_region;
  solver_options.linear_solver_type = options.linear_solver;
  solver_options.sparse_linear_algebra_library_type = options.sparse_library;
  solver_options.num_threads = options.threads;
  solver_options.linear_solver_ordering.reset(ordering);
  ResidualMaxNormMonitor monitor(problem, options.tolerance,
                                 options.print_iterations);
  solver_options.callbacks.push_back(&monitor);
  std::string options_error;
  if (!solver_options.IsValid(&options_error)) {
    *error = "solver options: " + options_error;
    return false;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  traj.nodes[n].q = traj.nodes[0].q;
  traj.nodes[n].pb = traj.nodes[0].pb;
  MakeQuaternionsContinuous(&traj);

  solution->history = monitor.history();
  solution->converged = monitor.converged();
  solution->iterations = monitor.iterations();
  solution->final_residual_max_norm = monitor.last_max_norm();
  solution->solve_seconds = SecondsSince(solve_start);
  solution->jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
  solution->linear_solver_seconds = summary.linear_solver_time_in_seconds;
  solution->residual_seconds = summary.residual_evaluation_time_in_seconds;
  solution->num_residuals = summary.num_residuals;
  solution->num_parameters = summary.num_effective_parameters;
  solution->ceres_message = summary.message;
  return true;
}

}  // namespace ifd
