#include "src/inverse.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <thread>

#include "Eigen/Geometry"
#include "ceres/manifold.h"
#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "residuals/angular_momentum_residual.h"
#include "residuals/node_position_residual.h"
#include "residuals/position_kinematics_residual.h"
#include "residuals/rotation_kinematics_residual.h"
#include "src/periodic_scales.h"
#include "src/rotation.h"

namespace ifd {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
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

// omega_i from the attitudes by the log map, (d) exactly, and h_i from
// (e): 1/2 (alpha_i^T + alpha_{i+1}^T) h = J_bar alpha_i^T omega.
void FillRotationFromAttitudes(const Eigen::Vector4d& q_i,
                               const Eigen::Vector4d& q_next, double dt,
                               const Eigen::Matrix3d& inertia,
                               ElementVector* element) {
  Eigen::Vector4d dq;
  const Eigen::Vector4d q_i_conj = Conjugate(q_i);
  ComposeQuaternions(q_next.data(), q_i_conj.data(), dq.data());
  const Eigen::Vector3d omega = LogQuaternion(dq) / dt;
  const Eigen::Matrix3d a_i = QuaternionToMatrix(q_i.data());
  const Eigen::Matrix3d a_n = QuaternionToMatrix(q_next.data());
  const Eigen::Matrix3d mean_t = 0.5 * (a_i.transpose() + a_n.transpose());
  element->segment<3>(ElementLayout::kOmega) = omega;
  element->segment<3>(ElementLayout::kH) =
      mean_t.partialPivLu().solve(inertia * (a_i.transpose() * omega));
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
      traj.nodes[j].x = traj.nodes[j - 1].x +
                        (t[j] - t[j - 1]) *
                            maneuver.ReferenceVelocity(0.5 * (t[j - 1] + t[j]));
    }
  }

  // 3. Elements from consecutive nodes.
  for (int i = 0; i < n; ++i) {
    const double dt = t[i + 1] - t[i];
    ElementVector& e = traj.elements[i];
    const Eigen::Vector3d v =
        path_prescribed
            ? Eigen::Vector3d((traj.nodes[i + 1].x - traj.nodes[i].x) / dt)
            : maneuver.ReferenceVelocity(0.5 * (t[i] + t[i + 1]));
    e.segment<3>(ElementLayout::kVelocity) = v;
    FillRotationFromAttitudes(traj.nodes[i].q, traj.nodes[i + 1].q, dt,
                              body.inertia, &e);
    e.segment<4>(ElementLayout::kDelta) =
        0.5 * (tentative->trims[i].delta + tentative->trims[(i + 1) % n].delta);
  }

  // 4. Boundary momenta: the mean of the adjacent element momenta,
  // pb_j = ([m v, h]_{j-1} + [m v, h]_j) / 2. The mean of the two estimates
  // from (a) of element j and (b) of element j-1 (l_j - dt/2 f_j and
  // l_{j-1} + dt/2 f_{j-1}) was measured to give the same Newton iterates
  // (pb enters the equations linearly, and the first step lands on the same
  // point); this one needs no force evaluation. What limits the trimmed
  // start at large n is the control correction, see SolveInverse.
  for (int j = 0; j < n; ++j) {
    const int prev = (j + n - 1) % n;
    const ElementVector mean = 0.5 * (traj.elements[prev] + traj.elements[j]);
    traj.nodes[j].pb << body.mass * mean.segment<3>(ElementLayout::kVelocity),
        mean.segment<3>(ElementLayout::kH);
  }
  traj.nodes[n].pb = traj.nodes[0].pb;
  tentative->fill_seconds = SecondsSince(fill_start);
  return true;
}

PeriodicProblem::PeriodicProblem(Trajectory* trajectory)
    : trajectory_(trajectory) {}

std::unique_ptr<PeriodicProblem> PeriodicProblem::Create(
    const AircraftModel& model, const Maneuver& maneuver,
    Trajectory* trajectory, std::string* error) {
  std::unique_ptr<PeriodicProblem> periodic(new PeriodicProblem(trajectory));
  Trajectory& traj = *trajectory;
  const int n = traj.num_elements();
  CHECK_EQ(static_cast<int>(traj.nodes.size()), n + 1);
  const std::vector<double>& t = traj.t;
  const Scales& scales = model.scales();
  ceres::Problem& problem = periodic->problem_;

  // Parameter blocks; node n shares attitude and momenta with node 0.
  auto q_block = [&](int j) { return traj.nodes[j % n].q.data(); };
  auto pb_block = [&](int j) { return traj.nodes[j % n].pb.data(); };
  auto x_block = [&](int j) { return traj.nodes[j].x.data(); };
  auto element_block = [&](int i) { return traj.elements[i].data(); };

  ceres::Manifold* quaternion_manifold = new ceres::QuaternionManifold;
  for (int i = 0; i < n; ++i) {
    problem.AddParameterBlock(element_block(i), ElementLayout::kSize);
  }
  for (int j = 0; j < n; ++j) {
    problem.AddParameterBlock(q_block(j), 4, quaternion_manifold);
    problem.AddParameterBlock(pb_block(j), MomentumLayout::kSize);
  }
  for (int j = 0; j <= n; ++j) problem.AddParameterBlock(x_block(j), 3);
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
      ceres::CostFunction* c =
          NodePositionResidual::Create(*x_ref, scales.speed * dt);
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
    return nullptr;
  }
  return periodic;
}

std::shared_ptr<ceres::ParameterBlockOrdering> PeriodicProblem::MakeOrdering()
    const {
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  Trajectory& traj = *trajectory_;
  const int n = traj.num_elements();
  for (int i = 0; i < n; ++i) {
    ordering->AddElementToGroup(traj.elements[i].data(), 0);
  }
  for (int j = 0; j < n; ++j) {
    ordering->AddElementToGroup(traj.nodes[j].q.data(), 1);
    ordering->AddElementToGroup(traj.nodes[j].pb.data(), 1);
  }
  for (int j = 0; j <= n; ++j) {
    ordering->AddElementToGroup(traj.nodes[j].x.data(), 1);
  }
  return ordering;
}

void PeriodicProblem::FinishSolution() {
  Trajectory& traj = *trajectory_;
  const int n = traj.num_elements();
  traj.nodes[n].q = traj.nodes[0].q;
  traj.nodes[n].pb = traj.nodes[0].pb;
  MakeQuaternionsContinuous(&traj);
}

Trajectory InterpolatePeriodic(const Trajectory& coarse,
                               const std::vector<double>& t,
                               const Eigen::Matrix3d& inertia) {
  const int nc = coarse.num_elements();
  const int n = static_cast<int>(t.size()) - 1;
  const double period = coarse.t.back() - coarse.t.front();
  CHECK_GE(nc, 1);
  CHECK_NEAR(t.back() - t.front(), period, 1e-9 * period);
  Trajectory fine;
  fine.t = t;
  fine.nodes.resize(n + 1);
  fine.elements.resize(n);
  // Nodes.
  int k = 0;
  for (int j = 0; j <= n; ++j) {
    while (k < nc - 1 && t[j] > coarse.t[k + 1]) ++k;
    const double s = (t[j] - coarse.t[k]) / coarse.dt(k);
    const NodeState& a = coarse.nodes[k];
    const NodeState& b = coarse.nodes[k + 1];
    Eigen::Quaterniond qa(a.q[0], a.q[1], a.q[2], a.q[3]);
    Eigen::Quaterniond qb(b.q[0], b.q[1], b.q[2], b.q[3]);
    const Eigen::Quaterniond q = qa.normalized().slerp(s, qb.normalized());
    fine.nodes[j].q << q.w(), q.x(), q.y(), q.z();
    fine.nodes[j].x = (1 - s) * a.x + s * b.x;
    fine.nodes[j].pb = (1 - s) * a.pb + s * b.pb;
  }
  MakeQuaternionsContinuous(&fine);
  // Elements: v and delta between coarse mid-times, periodically.
  auto mid = [&](int e) { return 0.5 * (coarse.t[e] + coarse.t[e + 1]); };
  for (int i = 0; i < n; ++i) {
    const double tm = 0.5 * (t[i] + t[i + 1]);
    int e0, e1;
    double m0, m1;
    if (tm < mid(0)) {
      e0 = nc - 1, e1 = 0, m0 = mid(nc - 1) - period, m1 = mid(0);
    } else if (tm >= mid(nc - 1)) {
      e0 = nc - 1, e1 = 0, m0 = mid(nc - 1), m1 = mid(0) + period;
    } else {
      e0 = 0;
      while (tm >= mid(e0 + 1)) ++e0;
      e1 = e0 + 1, m0 = mid(e0), m1 = mid(e1);
    }
    const double s = (tm - m0) / (m1 - m0);
    ElementVector& e = fine.elements[i];
    e = (1 - s) * coarse.elements[e0] + s * coarse.elements[e1];
    FillRotationFromAttitudes(fine.nodes[i].q, fine.nodes[i + 1].q,
                              t[i + 1] - t[i], inertia, &e);
  }
  return fine;
}

bool SolveInverse(const AircraftModel& model, const Maneuver& maneuver, int n,
                  const InverseOptions& options, InverseSolution* solution,
                  std::string* error) {
  if (!CheckPeriodicGrid(n, maneuver.period(), error)) return false;
  *solution = InverseSolution();
  const std::vector<double> t = UniformGrid(maneuver.period(), n);
  const auto tentative_start = std::chrono::steady_clock::now();
  if (!BuildTentativeSolution(model, maneuver, t, options.trim,
                              &solution->tentative, error)) {
    return false;
  }
  solution->tentative_seconds = SecondsSince(tentative_start);

  Trajectory& traj = solution->trajectory;
  if (options.sequencing_above > 0 && n > options.sequencing_above) {
    const auto sequencing_start = std::chrono::steady_clock::now();
    int nc = n / std::max(options.coarsening, 2);
    if (nc % 2 == 0) ++nc;
    nc = std::max(nc, 3);
    InverseOptions coarse_options = options;
    coarse_options.print_iterations = false;
    InverseSolution coarse;
    if (!SolveInverse(model, maneuver, nc, coarse_options, &coarse, error)) {
      return false;
    }
    if (!coarse.converged) {
      *error = "mesh sequencing: the coarse grid of " + std::to_string(nc) +
               " elements did not converge (" + coarse.ceres_message + ")";
      return false;
    }
    solution->sequence = coarse.sequence;
    solution->sequence.push_back(nc);
    traj = InterpolatePeriodic(coarse.trajectory, t, model.body().inertia);
    solution->sequencing_seconds = SecondsSince(sequencing_start);
  } else {
    traj = solution->tentative.trajectory;
  }
  const auto solve_start = std::chrono::steady_clock::now();
  std::unique_ptr<PeriodicProblem> periodic =
      PeriodicProblem::Create(model, maneuver, &traj, error);
  if (periodic == nullptr) return false;
  ceres::Problem& problem = periodic->problem();

  ceres::Solver::Options solver_options;
  SetNewtonOptions(options.max_iterations, &solver_options);
  solver_options.trust_region_strategy_type = options.trust_region;
  solver_options.linear_solver_type = options.linear_solver;
  solver_options.sparse_linear_algebra_library_type = options.sparse_library;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  solver_options.num_threads =
      options.threads > 0 ? options.threads : std::max(1, std::min(2, cores));
  solver_options.linear_solver_ordering = periodic->MakeOrdering();
  ResidualMaxNormMonitor monitor(problem, options.tolerance,
                                 options.print_iterations);
  solver_options.callbacks.push_back(&monitor);
  std::string options_error;
  if (!solver_options.IsValid(&options_error)) {
    *error = "solver options: " + options_error;
    return false;
  }
  ceres::Solver::Summary summary;
  // Issue 15 hook: the step test of the stop, and the nonlinear solver.
  if (options.step_tolerance > 0.0) {
    monitor.EnableStepTest(PeriodicStepScales(traj, model),
                           options.step_tolerance);
  }
  if (options.solver == NonlinearSolver::kNewtonLu) {
    NewtonLuOptions lu_options;
    lu_options.max_iterations = options.max_iterations;
    lu_options.num_threads = solver_options.num_threads;
    lu_options.library = options.sparse_lu;
    if (!SolveNewtonLu(lu_options, &problem, &monitor, &summary)) {
      *error = summary.message;
      return false;
    }
  } else {
    ceres::Solve(solver_options, &problem, &summary);
  }

  periodic->FinishSolution();

  solution->history = monitor.history();
  solution->converged = monitor.converged();
  solution->iterations = monitor.iterations();
  solution->final_residual_max_norm = monitor.last_max_norm();
  solution->solve_seconds = SecondsSince(solve_start);
  solution->jacobian_seconds = summary.jacobian_evaluation_time_in_seconds;
  solution->linear_solver_seconds = summary.linear_solver_time_in_seconds;
  solution->residual_seconds = summary.residual_evaluation_time_in_seconds;
  solution->jacobian_evaluations = summary.num_jacobian_evaluations;
  solution->linear_solves = summary.num_linear_solves;
  solution->preprocessor_seconds = summary.preprocessor_time_in_seconds;
  solution->num_residuals = summary.num_residuals_reduced;
  solution->num_parameters = summary.num_effective_parameters_reduced;
  solution->ceres_message = summary.message;
  return true;
}

}  // namespace ifd
