// Trim: steady (helicoidal) maneuvers, paper eqs. 14-17, docs/method.md
// section 6. Given the inertial velocity v and angular velocity omega of a
// steady maneuver (the most general one is a helix about the omega axis) and
// one piloting condition on the orientation, find alpha (SO(3), 3 unknowns) and
// the 4 controls from the 6 equilibrium equations in body components plus
// the piloting condition: 7 equations, 7 unknowns, Newton (Ceres) to 1e-10.
#ifndef IFD_TRIM_TRIM_H_
#define IFD_TRIM_TRIM_H_

#include <functional>
#include <optional>
#include <string>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// A steady flight condition: what the trim is asked to hold.
struct SteadyCondition {
  std::string description;
  Eigen::Vector3d v_i = Eigen::Vector3d::Zero();      // inertial [m/s]
  Eigen::Vector3d omega_i = Eigen::Vector3d::Zero();  // inertial [rad/s]
  // Makes the piloting-condition residual on q (one equation).
  std::function<ceres::CostFunction*(const Scales&)> make_piloting;
  double roll_guess = 0;  // [rad], for a start without continuation
  // The heading to start from [rad], where the condition knows it (a
  // heading law, a hover); none: along the velocity.
  std::optional<double> heading_guess;
};

struct TrimOptions {
  double tolerance = 1e-10;  // scaled residual max-norm
  int max_iterations = 30;
  // Solve by plain Newton on the square 7 x 7 system first (the square
  // Newton solvers' trims, --solver=newton_lu|newton_block), and by Ceres's
  // Levenberg-Marquardt only where that does not converge; false: by Ceres
  // (the design's solver, the default).
  bool newton = false;
};

// The range in which the linear force law and the aircraft make sense; a
// trim outside it is reported as not found.
struct TrimEnvelope {
  double alpha_min = -10 * kDegree, alpha_max = 20 * kDegree;  // [rad]
  double beta_max = 30 * kDegree;                              // |beta| [rad]
  double throttle_min = 0.0, throttle_max = 1.0;               // [-]
};

struct TrimResult {
  Eigen::Vector4d q = Eigen::Vector4d(1, 0, 0, 0);  // q_ib
  Eigen::Vector4d delta = Eigen::Vector4d::Zero();  // controls
  int iterations = 0;
  double residual_max_norm = 0;
  bool converged = false;
  // Derived, for reports:
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();    // (phi, theta, psi)
  Eigen::Vector3d v_b = Eigen::Vector3d::Zero();      // (u, v, w)
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();  // (p, q, r)
  double alpha_aoa = 0, beta = 0;                     // [rad]
  double load_factor = 0;  // |A_bar| / (m g): aerodynamic + thrust force
};

// A start for a trim: level-flight attitude along v with a few degrees of
// angle of attack, the condition's roll guess, mid controls (the start of
// a fixed-wing aircraft, TrimProfile's defaults).
void DefaultTrimGuess(const SteadyCondition& condition, Eigen::Vector4d* q,
                      Eigen::Vector4d* delta);
// The start `model`'s TrimProfile gives: as above for an airplane; for a
// helicopter the attitude of its profile (pitch above the horizon) and its
// mid-range controls, the nose on the condition's heading guess if any.
void DefaultTrimGuess(const AircraftModel& model,
                      const SteadyCondition& condition, Eigen::Vector4d* q,
                      Eigen::Vector4d* delta);

// Solves the trim from the start (q, delta) in *result (use
// DefaultTrimGuess or a neighbouring trim). Returns false with *error naming
// the condition and the final residual when it does not converge.
bool SolveTrim(const AircraftModel& model, const SteadyCondition& condition,
               const TrimOptions& options, TrimResult* result,
               std::string* error);

// Checks a converged trim against the envelope; false with *error naming the
// violated quantity.
bool CheckEnvelope(const SteadyCondition& condition, const TrimResult& trim,
                   const TrimEnvelope& envelope, std::string* error);

// The range check of `model`'s TrimProfile: CheckEnvelope with the default
// TrimEnvelope for an airplane, else the profile's control limits (the
// message names the control and its limits in display units).
bool CheckTrimRange(const AircraftModel& model,
                    const SteadyCondition& condition, const TrimResult& trim,
                    std::string* error);

// Ready-made steady conditions at speed V [m/s]:
// wings-level flight at flight-path angle gamma (climb positive), heading 0.
SteadyCondition LevelFlight(double speed, double gamma);
// Coordinated level turn (zero sideslip, the rudder coordinates) at turn
// rate Omega = g tan(phi)/V about i_3 (positive: right turn). From bank:
SteadyCondition CoordinatedTurnFromBank(double speed, double bank);
SteadyCondition CoordinatedTurnFromRate(double speed, double turn_rate);
SteadyCondition CoordinatedTurnFromLoadFactor(double speed, double n);
// Steady roll about the velocity vector V i_1 at roll rate p [rad/s], at the
// instant the roll angle is phi.
SteadyCondition SteadyRoll(double speed, double roll_rate, double phi);

}  // namespace ifd

#endif  // IFD_TRIM_TRIM_H_
