#include "src/trim.h"

#include <cmath>
#include <sstream>

#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "ceres/solver.h"
#include "residuals/roll_angle_residual.h"
#include "residuals/symmetric_flight_residual.h"
#include "src/rotation.h"
#include "src/solver_util.h"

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
  ceres::Problem problem;
  problem.AddParameterBlock(result->q.data(), 4, new ceres::QuaternionManifold);
  problem.AddParameterBlock(result->delta.data(), 4);
  problem.AddResidualBlock(
      model.CreateTrimEquilibrium(condition.v_i, condition.omega_i), nullptr,
      result->q.data(), result->delta.data());
  problem.AddResidualBlock(condition.make_piloting(model.scales()), nullptr,
                           result->q.data());

  ResidualMaxNormMonitor monitor(problem, options.tolerance, false);
  const std::string ceres_message =
      SolveSmallProblem(options.max_iterations, &problem, &monitor);

  result->q.normalize();
  result->iterations = monitor.iterations();
  result->residual_max_norm = monitor.last_max_norm();
  result->converged = monitor.converged();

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
  if (!result->converged) {
    std::ostringstream message;
    message << "trim not found for " << condition.description << ": "
            << monitor.DescribeStop() << " (" << ceres_message << ")";
    *error = message.str();
    return false;
  }
  return true;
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
