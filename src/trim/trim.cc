#include "ifd/trim/trim.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Eigen/LU"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "ifd/core/rotation.h"
#include "ifd/residuals/constraints/roll_angle_residual.h"
#include "ifd/residuals/constraints/symmetric_flight_residual.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

namespace {

void GuessFromProfile(const TrimProfile& profile,
                      const SteadyCondition& condition, Eigen::Vector4d* q,
                      Eigen::Vector4d* delta) {
  const Eigen::Vector3d& v = condition.v_i;
  const double heading = condition.heading_guess ? *condition.heading_guess
                                                 : std::atan2(v[1], v[0]);
  const double gamma =
      profile.pitch_along_path ? std::atan2(-v[2], std::hypot(v[0], v[1])) : 0;
  Euler321ToQuaternion(condition.roll_guess + profile.roll,
                       gamma + profile.pitch, heading, q->data());
  *delta = profile.controls;
}

// The trim by plain Newton on its square system (the equilibrium's 6 rows
// and the piloting condition's 1 against the attitude's 3 tangent and the
// 4 controls' unknowns), with backtracking on the residual norm: the
// same residuals and the same stop (scaled max-norm <= tolerance) as the
// Ceres solve below, without its per-problem set-up, which was 80 % of a
// trim (30 us each, 1.3 ms of the 61 trims of the straight roll at
// n = 61). With TrimOptions::newton (the square Newton solvers). False, with *q
// and *delta unchanged, where it does not converge (the system is not 7 x 7,
// singular, no decrease, too many iterations): the caller then solves by Ceres
// from the same start.
bool SolveTrimByNewton(const ceres::CostFunction& equilibrium,
                       const ceres::CostFunction& piloting,
                       const TrimOptions& options, Eigen::Vector4d* q,
                       Eigen::Vector4d* delta, int* iterations,
                       double* max_norm) {
  constexpr int kN = 7;
  if (equilibrium.num_residuals() + piloting.num_residuals() != kN ||
      piloting.num_residuals() != 1 ||
      equilibrium.parameter_block_sizes() != std::vector<int32_t>{4, 4} ||
      piloting.parameter_block_sizes() != std::vector<int32_t>{4}) {
    return false;
  }
  using Vector7 = Eigen::Matrix<double, kN, 1>;
  using Matrix7 = Eigen::Matrix<double, kN, kN>;
  const ceres::QuaternionManifold manifold;
  Eigen::Vector4d x_q = *q, x_d = *delta;
  // r (and, with j, the tangent Jacobian [d/d(dq) | d/d(delta)]).
  auto evaluate = [&](const Eigen::Vector4d& qv, const Eigen::Vector4d& dv,
                      Vector7* r, Matrix7* j) {
    const double* parameters[2] = {qv.data(), dv.data()};
    Eigen::Matrix<double, 6, 4, Eigen::RowMajor> e_q, e_d;
    Eigen::Matrix<double, 1, 4, Eigen::RowMajor> p_q;
    double* e_jacobians[2] = {e_q.data(), e_d.data()};
    double* p_jacobians[1] = {p_q.data()};
    if (!equilibrium.Evaluate(parameters, r->data(),
                              j ? e_jacobians : nullptr) ||
        !piloting.Evaluate(parameters, r->data() + 6,
                           j ? p_jacobians : nullptr)) {
      return false;
    }
    if (j != nullptr) {
      Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus;
      manifold.PlusJacobian(qv.data(), plus.data());
      j->block<6, 3>(0, 0) = e_q * plus;
      j->block<6, 4>(0, 3) = e_d;
      j->block<1, 3>(6, 0) = p_q * plus;
      j->block<1, 4>(6, 3).setZero();
    }
    return r->allFinite();
  };
  Vector7 r;
  Matrix7 j;
  if (!evaluate(x_q, x_d, &r, nullptr)) return false;
  for (int k = 0;; ++k) {
    if (r.lpNorm<Eigen::Infinity>() <= options.tolerance) {
      *q = x_q.normalized();
      *delta = x_d;
      *iterations = k;
      *max_norm = r.lpNorm<Eigen::Infinity>();
      return true;
    }
    if (k == options.max_iterations || !evaluate(x_q, x_d, &r, &j)) {
      return false;
    }
    const Eigen::PartialPivLU<Matrix7> lu(j);
    const Vector7 dx = lu.solve(-r);
    if (!dx.allFinite()) return false;
    const double norm = r.norm();
    bool accepted = false;
    for (double alpha = 1.0; alpha > 1e-3; alpha *= 0.5) {
      Eigen::Vector4d trial_q;
      const Eigen::Vector3d dq = alpha * dx.head<3>();
      if (!manifold.Plus(x_q.data(), dq.data(), trial_q.data())) break;
      const Eigen::Vector4d trial_d = x_d + alpha * dx.tail<4>();
      Vector7 trial_r;
      if (evaluate(trial_q, trial_d, &trial_r, nullptr) &&
          (trial_r.norm() <= (1.0 - 1e-4 * alpha) * norm ||
           trial_r.lpNorm<Eigen::Infinity>() <= options.tolerance)) {
        x_q = trial_q, x_d = trial_d, r = trial_r;
        accepted = true;
        break;
      }
    }
    if (!accepted) return false;
  }
}

}  // namespace

void DefaultTrimGuess(const SteadyCondition& condition, Eigen::Vector4d* q,
                      Eigen::Vector4d* delta) {
  GuessFromProfile(TrimProfile(), condition, q, delta);
}

void DefaultTrimGuess(const AircraftModel& model,
                      const SteadyCondition& condition, Eigen::Vector4d* q,
                      Eigen::Vector4d* delta) {
  GuessFromProfile(model.trim_profile(), condition, q, delta);
}

bool SolveTrim(const AircraftModel& model, const SteadyCondition& condition,
               const TrimOptions& options, TrimResult* result,
               std::string* error) {
  CHECK(condition.make_piloting) << "steady condition without piloting";
  std::unique_ptr<ceres::CostFunction> equilibrium(
      model.CreateTrimEquilibrium(condition.v_i, condition.omega_i));
  std::unique_ptr<ceres::CostFunction> piloting(
      condition.make_piloting(model.scales()));
  std::string ceres_message;
  if (options.newton &&
      SolveTrimByNewton(*equilibrium, *piloting, options, &result->q,
                        &result->delta, &result->iterations,
                        &result->residual_max_norm)) {
    result->converged = true;
  } else {
    ceres::Problem problem;
    problem.AddParameterBlock(result->q.data(), 4,
                              new ceres::QuaternionManifold);
    problem.AddParameterBlock(result->delta.data(), 4);
    problem.AddResidualBlock(equilibrium.release(), nullptr, result->q.data(),
                             result->delta.data());
    problem.AddResidualBlock(piloting.release(), nullptr, result->q.data());

    ResidualMaxNormMonitor monitor(problem, options.tolerance, false);
    ceres_message =
        SolveSmallProblem(options.max_iterations, &problem, &monitor);

    result->q.normalize();
    result->iterations = monitor.iterations();
    result->residual_max_norm = monitor.last_max_norm();
    result->converged = monitor.converged();
    if (!result->converged) {
      std::ostringstream message;
      message << "trim not found for " << condition.description << ": "
              << monitor.DescribeStop() << " (" << ceres_message << ")";
      *error = message.str();
    }
  }

  // Derived quantities.
  const Eigen::Matrix3d alpha = QuaternionToMatrix(result->q.data());
  result->euler = QuaternionToEuler321(result->q.data());
  result->v_b = alpha.transpose() * condition.v_i;
  result->omega_b = alpha.transpose() * condition.omega_i;
  result->alpha_aoa = std::atan2(result->v_b[2], result->v_b[0]);
  // (At hover, v = 0, both angles are 0.)
  const double speed = result->v_b.norm();
  result->beta = speed > 0 ? std::asin(result->v_b[1] / speed) : 0.0;
  Eigen::Vector3d force_b, moment_b;
  if (model.BodyForces(result->v_b, result->omega_b, Eigen::Vector3d::Zero(),
                       result->delta, &force_b, &moment_b)) {
    result->load_factor =
        force_b.norm() / (model.body().mass * kStandardGravity);
  }
  return result->converged;
}

bool CheckEnvelope(const SteadyCondition& condition, const TrimResult& trim,
                   const TrimEnvelope& envelope, std::string* error) {
  std::ostringstream message;
  message << "trim for " << condition.description
          << " lies outside the model's envelope: ";
  if (trim.alpha_aoa < envelope.alpha_min ||
      trim.alpha_aoa > envelope.alpha_max) {
    message << "angle of attack " << trim.alpha_aoa / kDegree
            << " deg is outside [" << envelope.alpha_min / kDegree << ", "
            << envelope.alpha_max / kDegree
            << "] deg where the linear lift law holds";
  } else if (std::abs(trim.beta) > envelope.beta_max) {
    message << "sideslip " << trim.beta / kDegree << " deg exceeds "
            << envelope.beta_max / kDegree << " deg";
  } else if (trim.delta[3] < envelope.throttle_min ||
             trim.delta[3] > envelope.throttle_max) {
    message << "throttle " << trim.delta[3] << " is outside ["
            << envelope.throttle_min << ", " << envelope.throttle_max
            << "] (thrust available)";
  } else {
    return true;
  }
  *error = message.str();
  return false;
}

bool CheckTrimRange(const AircraftModel& model,
                    const SteadyCondition& condition, const TrimResult& trim,
                    std::string* error) {
  const TrimProfile& profile = model.trim_profile();
  if (profile.airplane_envelope) {
    return CheckEnvelope(condition, trim, TrimEnvelope(), error);
  }
  for (int k = 0; k < kNumControls; ++k) {
    if (trim.delta[k] >= profile.control_min[k] &&
        trim.delta[k] <= profile.control_max[k]) {
      continue;
    }
    const ControlInfo& c = model.controls()[k];
    std::ostringstream message;
    message << "trim for " << condition.description << " needs the " << c.name
            << " at " << trim.delta[k] / c.display_scale << " "
            << c.display_unit << ", outside its range ["
            << profile.control_min[k] / c.display_scale << ", "
            << profile.control_max[k] / c.display_scale << "] "
            << c.display_unit;
    *error = message.str();
    return false;
  }
  return true;
}

namespace {

std::string Format(const char* format, double a, double b) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

SteadyCondition Turn(double speed, double turn_rate, std::string description) {
  SteadyCondition c;
  c.description = std::move(description);
  c.v_i = Eigen::Vector3d(speed, 0, 0);
  c.omega_i = Eigen::Vector3d(0, 0, turn_rate);
  const Eigen::Vector3d v = c.v_i;
  c.make_piloting = [v](const Scales& s) {
    return SymmetricFlightResidual::Create(v, s);
  };
  c.roll_guess = std::atan(turn_rate * speed / kStandardGravity);
  return c;
}

}  // namespace

SteadyCondition LevelFlight(double speed, double gamma) {
  SteadyCondition c;
  c.description =
      Format("wings-level flight at V = %.4g m/s, flight-path angle %.4g deg",
             speed, gamma / kDegree);
  c.v_i = speed * Eigen::Vector3d(std::cos(gamma), 0, -std::sin(gamma));
  c.make_piloting = [](const Scales& s) {
    return RollAngleResidual::Create(0.0, s);
  };
  return c;
}

SteadyCondition CoordinatedTurnFromBank(double speed, double bank) {
  return Turn(speed, kStandardGravity * std::tan(bank) / speed,
              Format("coordinated level turn at V = %.4g m/s, bank %.4g deg",
                     speed, bank / kDegree));
}

SteadyCondition CoordinatedTurnFromRate(double speed, double turn_rate) {
  return Turn(speed, turn_rate,
              Format("coordinated level turn at V = %.4g m/s, turn rate %.4g "
                     "deg/s",
                     speed, turn_rate / kDegree));
}

SteadyCondition CoordinatedTurnFromLoadFactor(double speed, double n) {
  const double tan_bank = std::sqrt(std::max(n * n - 1.0, 0.0));
  return Turn(speed, kStandardGravity * tan_bank / speed,
              Format("coordinated level turn at V = %.4g m/s, load factor "
                     "%.4g",
                     speed, n));
}

SteadyCondition SteadyRoll(double speed, double roll_rate, double phi) {
  SteadyCondition c;
  c.description =
      Format("steady roll about the velocity at V = %.4g m/s, p = %.4g deg/s",
             speed, roll_rate / kDegree);
  c.v_i = Eigen::Vector3d(speed, 0, 0);
  c.omega_i = Eigen::Vector3d(roll_rate, 0, 0);
  c.make_piloting = [phi](const Scales& s) {
    return RollAngleResidual::Create(phi, s);
  };
  c.roll_guess = phi;
  return c;
}

}  // namespace ifd
