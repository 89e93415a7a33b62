// The aircraft-model interface the solvers use: a rigid body plus a force
// law, type-erased so that the non-templated drivers (trim, direct, inverse)
// never name the law. This header names no law and no residual template: the
// templated adapter is src/model/aircraft_model_impl.h, and the laws are chosen
// by the aircraft file's `law:` key from the table of src/model/force_laws.h.
#ifndef IFD_MODEL_AIRCRAFT_MODEL_H_
#define IFD_MODEL_AIRCRAFT_MODEL_H_

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"

namespace ifd {

// One control of the aircraft: the CSV column, plot and console name, and
// its units. Controls are stored in SI (rad, or a fraction) and shown in
// display units: shown = value / display_scale.
struct ControlInfo {
  std::string name;          // e.g. "aileron"; a CSV column name
  std::string unit;          // SI unit of the stored value: "rad" or "-"
  std::string display_unit;  // "deg" or "" (a fraction)
  double display_scale = 1;  // kDegree for angles
  // The control's limits [SI] from the aircraft file's control_limits
  // (docs/method.md section 10); infinite where the file gives none. The
  // inverse problem applies them only when asked (--limits).
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool limited() const {
    return lower > -std::numeric_limits<double>::infinity() ||
           upper < std::numeric_limits<double>::infinity();
  }
  // The key of control_limits: "<name>_<display unit>" ("aileron_deg"), or
  // the name alone for a fraction ("throttle"); its value is in display
  // units.
  std::string LimitKey() const {
    return display_unit.empty() ? name : name + "_" + display_unit;
  }
};

// The controls of a fixed-wing aircraft: aileron, elevator, rudder [rad],
// throttle [-] (the order of the element block's delta).
std::vector<ControlInfo> AirplaneControls();

// What the trims need to know of an aircraft beyond its forces: the start
// of a trim without continuation (DefaultTrimGuess of src/trim/trim.h) and the
// range its result is checked in (--problem=trim). The defaults are a
// fixed-wing aircraft's; a helicopter's are set by its law's reader.
struct TrimProfile {
  // Start: pitch `pitch` [rad] above the flight path (pitch_along_path) or
  // above the horizon, roll the condition's roll guess plus `roll`, heading
  // along the velocity (or the condition's heading guess where it has
  // one), controls `controls`.
  double pitch = 4.0 * kDegree;
  bool pitch_along_path = true;
  double roll = 0;
  Eigen::Vector4d controls = Eigen::Vector4d(0.0, -1.0 * kDegree, 0.0, 0.3);
  // The force law holds at v = 0 (hover): steady conditions and maneuvers
  // through zero speed are accepted.
  bool hover = false;
  // Straight flight (--problem=trim --maneuver=level) is trimmed at zero
  // sideslip, the roll following (a helicopter), instead of wings level.
  bool level_zero_sideslip = false;
  // The range of --problem=trim: an airplane's TrimEnvelope (angle of
  // attack, sideslip, throttle), or else the control limits below [SI].
  bool airplane_envelope = true;
  Eigen::Vector4d control_min = Eigen::Vector4d::Constant(-1e300);
  Eigen::Vector4d control_max = Eigen::Vector4d::Constant(1e300);
};

class AircraftModel {
 public:
  AircraftModel(std::string name, const RigidBody& body, double reference_speed,
                double reference_length, std::vector<ControlInfo> controls)
      : name_(std::move(name)),
        body_(body),
        reference_speed_(reference_speed),
        reference_length_(reference_length),
        scales_(Scales::For(body, reference_speed, reference_length)),
        controls_(std::move(controls)) {}
  virtual ~AircraftModel() = default;

  const std::string& name() const { return name_; }
  const RigidBody& body() const { return body_; }
  const Scales& scales() const { return scales_; }
  double reference_speed() const { return reference_speed_; }    // [m/s]
  double reference_length() const { return reference_length_; }  // [m]
  // kNumControls entries, in the order of the element block's delta.
  const std::vector<ControlInfo>& controls() const { return controls_; }
  const TrimProfile& trim_profile() const { return trim_profile_; }
  void set_trim_profile(const TrimProfile& profile) { trim_profile_ = profile; }
  // Sets the limits of control k [SI], lower < upper (the loader checks).
  void SetControlLimits(int k, double lower, double upper) {
    controls_.at(k).lower = lower;
    controls_.at(k).upper = upper;
  }

  // Body force A_bar [N] and moment G_bar [N m] (no gravity), in doubles.
  virtual bool BodyForces(const Eigen::Vector3d& v_b,
                          const Eigen::Vector3d& omega_b,
                          const Eigen::Vector3d& vdot_b,
                          const Eigen::Vector4d& delta,
                          Eigen::Vector3d* force_b,
                          Eigen::Vector3d* moment_b) const = 0;

  // The same and its Jacobian (automatic differentiation of the law):
  // forces = [A_bar, G_bar] (6) and jacobian (6 x 13, row-major) the
  // derivatives with respect to [v_b (3), omega_b (3), vdot_b (3),
  // delta (4)]. For the hand-derived element Jacobian
  // (src/element/element_jacobian.h).
  virtual bool BodyForcesJacobian(const double* v_b, const double* omega_b,
                                  const double* vdot_b, const double* delta,
                                  double* forces, double* jacobian) const = 0;

  // Element equations (a), (b) with this model's law (see the residual).
  virtual ceres::CostFunction* CreateMomentumBalance(double dt) const = 0;
  // The same with the period an unknown parameter block: dt = fraction T
  // (residuals/dynamics/momentum_balance_residual.h,
  // MomentumBalancePeriodResidual).
  virtual ceres::CostFunction* CreateMomentumBalanceWithPeriod(
      double fraction) const = 0;

  // Steady-maneuver equilibrium at prescribed inertial v and omega.
  virtual ceres::CostFunction* CreateTrimEquilibrium(
      const Eigen::Vector3d& v_i, const Eigen::Vector3d& omega_i) const = 0;

  // The element's generalized force (f_i, m_i), inertial, in doubles.
  virtual bool ElementForce(double dt, const double* element, const double* q_i,
                            const double* pb_i, const double* pb_next,
                            Eigen::Vector3d* f, Eigen::Vector3d* m) const = 0;

 private:
  std::string name_;
  RigidBody body_;
  double reference_speed_;
  double reference_length_;
  Scales scales_;
  std::vector<ControlInfo> controls_;
  TrimProfile trim_profile_;
};

}  // namespace ifd

#endif  // IFD_MODEL_AIRCRAFT_MODEL_H_
