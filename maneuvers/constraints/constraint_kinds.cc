#include "ifd/maneuvers/constraints/constraint_kinds.h"

#include <cmath>
#include <type_traits>

#include "glog/logging.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/residuals/constraints/airspeed_residual.h"
#include "ifd/residuals/constraints/altitude_residual.h"
#include "ifd/residuals/constraints/climb_rate_residual.h"
#include "ifd/residuals/constraints/element_velocity_residual.h"
#include "ifd/residuals/constraints/fixed_control_residual.h"
#include "ifd/residuals/constraints/flight_path_angle_residual.h"
#include "ifd/residuals/constraints/heading_angle_residual.h"
#include "ifd/residuals/constraints/node_position_residual.h"
#include "ifd/residuals/constraints/pitch_angle_residual.h"
#include "ifd/residuals/constraints/roll_angle_residual.h"
#include "ifd/residuals/constraints/sideslip_residual.h"
#include "ifd/residuals/constraints/symmetric_flight_residual.h"
#include "ifd/residuals/constraints/wing_axis_residual.h"

namespace ifd {
namespace {

// --- The soft-form units ---------------------------------------------------

double PositionUnit(const Scales& s, double dt) { return s.speed * dt; }
double SpeedUnit(const Scales& s, double) { return s.speed; }
double AngleUnit(const Scales& s, double) { return s.angle; }
double One(const Scales&, double) { return 1.0; }

// path, altitude: a position [m], the residual divided by V_s dt.
constexpr SoftFormUnit kMetres = {"m", 1.0, 1.0, &PositionUnit};
constexpr SoftFormUnit kMetresPerSecond = {"m/s", 1.0, 1.0, &SpeedUnit};
constexpr SoftFormUnit kDegrees = {"deg", kDegree, kDegree, &AngleUnit};
// wing_axis: e_2 . e_0, the sine of the wing's tilt out of the prescribed
// plane; symmetric_flight: (v . e_2) / V_ref = sin(beta) |v| / V_ref; both
// read as an angle [rad] (small, and |v| ~ V_ref); sideslip: e_2 . lb / (m
// V_ref) - sin(beta) |lb| / (m V_ref), read as an angle [rad] the same way.
constexpr SoftFormUnit kSineDegrees = {"deg", kDegree, kDegree, &One};
// fixed_control: the control's SI unit (rad, or a fraction).
constexpr SoftFormUnit kControlUnit = {"", 1.0, kDegree, &One};

// --- Makes: the shapes of constraint_shapes.h ------------------------------

constexpr bool kPiloting = true;

// The law of `laws` that a residual of a `Value` (double or
// Eigen::Vector3d) takes.
template <typename Value>
std::function<Value(double)> LawOf(const ConstraintLaws& laws) {
  if constexpr (std::is_same_v<Value, double>) {
    CHECK(laws.scalar);
    return laws.scalar;
  } else {
    CHECK(laws.vector);
    return laws.vector;
  }
}

// create(law(t_j), scales) on the attitude of every distinct node; the
// trims' piloting condition if `piloting`.
template <typename Value, typename Create>
ConstraintMaker OnNodeAttitudes(std::string name, bool piloting,
                                Create create) {
  return [name, piloting,
          create](const ConstraintLaws& laws) -> std::unique_ptr<Constraint> {
    const std::function<Value(double)> law = LawOf<Value>(laws);
    return std::make_unique<NodeAttitudeConstraint>(
        name,
        [law, create](double t, const Scales& s) { return create(law(t), s); },
        piloting);
  };
}

// create(law(t_mid), scales) on every element block, t_mid the element's
// mid-time.
template <typename Value, typename Create>
ConstraintMaker OnElements(std::string name, Create create) {
  return [name, create](const ConstraintLaws& laws) {
    const std::function<Value(double)> law = LawOf<Value>(laws);
    return std::make_unique<ElementBlockConstraint>(
        name, [law, create](double t0, double t1, const Scales& s) {
          return create(law(0.5 * (t0 + t1)), s);
        });
  };
}

// create(law(t_j), V_s dt) on the position of every node but the first
// (dt: the length of the element that ends there).
template <typename Value, typename Create>
ConstraintMaker OnNodePositions(std::string name, Create create) {
  return [name, create](const ConstraintLaws& laws) {
    const std::function<Value(double)> law = LawOf<Value>(laws);
    return std::make_unique<NodePositionConstraint>(
        name, [law, create](double t, double dt, const Scales& s) {
          return create(law(t), s.speed * dt);
        });
  };
}

// fixed_control: index, scalar value (a constant).
std::unique_ptr<Constraint> MakeFixedControl(const ConstraintLaws& laws) {
  CHECK(laws.scalar);
  CHECK(laws.index >= 0 && laws.index < kNumControls) << laws.index;
  const int index = laws.index;
  const double value = laws.scalar(0.0);
  return std::make_unique<ElementBlockConstraint>(
      "fixed_control", [index, value](double, double, const Scales&) {
        return FixedControlResidual::Create(index, value);
      });
}

// sideslip: scalar beta(t) [rad], vector v(t) (the trims' velocity).
std::unique_ptr<Constraint> MakeSideslip(const ConstraintLaws& laws) {
  CHECK(laws.scalar && laws.vector);
  const std::function<double(double)> beta = laws.scalar;
  const std::function<Eigen::Vector3d(double)> v = laws.vector;
  return std::make_unique<NodeStateConstraint>(
      "sideslip",
      [beta](double t, const Scales& s) {
        return SideslipResidual::Create(beta(t), s);
      },
      [beta, v](double t, const Scales& s) {
        return SideslipAtVelocityResidual::Create(v(t), beta(t), s);
      });
}

std::unique_ptr<Constraint> MakePhase(const ConstraintLaws& laws) {
  const int node = laws.index < 0 ? 0 : laws.index;
  const double psi = laws.scalar ? laws.scalar(0.0) : 0.0;
  CHECK(std::isfinite(psi)) << psi;
  return std::make_unique<PhaseConstraint>(node, psi, laws.origin);
}

// --- Bindings: the laws from the motion and the parameters -----------------

// Whether the maneuver gives the motion law `law` that the type needs;
// reported against the type where not (`key`: the law's key in a maneuver
// file's motion section).
bool Needs(ConstraintSource* source, const ScalarLawFunction& law,
           const char* key) {
  if (law) return true;
  source->Fail("type", source->type() + " needs the law motion." + key);
  return false;
}

// The motion's scalar law `law` (the roll or heading law, motion.<key>).
ConstraintBinding MotionScalar(ScalarLawFunction MotionLaws::*law,
                               const char* key) {
  return [law, key](ConstraintSource* source, ConstraintLaws* laws) {
    if (!Needs(source, source->motion().*law, key)) return false;
    laws->scalar = source->motion().*law;
    return true;
  };
}

// The motion's vector law `law` (the position or the velocity).
ConstraintBinding MotionVector(VectorLawFunction MotionLaws::*law) {
  return [law](ConstraintSource* source, ConstraintLaws* laws) {
    laws->vector = source->motion().*law;
    return true;
  };
}

// The number-or-law parameter `key` times `unit` [SI per unit of the key]
// as the scalar law where the constraint states it, else `fallback` of the
// motion; checked, once the motion is known, to lie in [lower, upper] [SI]
// and to be periodic (its problems reported against the key, or against
// the type for the fallback).
ConstraintBinding LawParameter(const char* key, double unit, double lower,
                               double upper,
                               double (*fallback)(const MotionLaws& motion,
                                                  double t)) {
  return [=](ConstraintSource* source, ConstraintLaws* laws) {
    const bool given = source->Has(key);
    ScalarLawFunction law;
    if (given && !source->NumberOrLaw(key, &law)) return false;
    if (given) {
      laws->scalar = [law, unit](double t) { return law(t) * unit; };
    } else {
      laws->scalar = [motion = source->motion(), fallback](double t) {
        return fallback(motion, t);
      };
    }
    source->CheckLaw(given ? key : "type", laws->scalar, lower, upper);
    return true;
  };
}

// The path's speed |x_dot(t)| [m/s] and climb angle atan2(-z_dot, |x_dot_h|)
// [rad], i_3 down.
double PathSpeed(const MotionLaws& motion, double t) {
  return motion.velocity(t).norm();
}
double PathClimbAngle(const MotionLaws& motion, double t) {
  const Eigen::Vector3d v = motion.velocity(t);
  return std::atan2(-v[2], std::hypot(v[0], v[1]));
}
double Zero(const MotionLaws&, double) { return 0.0; }

// wing_axis: e_0 = R(chi i_1) i_3 with chi the roll law.
bool BindWingAxis(ConstraintSource* source, ConstraintLaws* laws) {
  const ScalarLawFunction chi = source->motion().roll;
  if (!Needs(source, chi, "roll_deg")) return false;
  laws->vector = [chi](double t) {
    const double angle = chi(t);
    return Eigen::Vector3d(0.0, -std::sin(angle), std::cos(angle));
  };
  return true;
}

// path: the position law, which the trims then fly too.
bool BindPath(ConstraintSource* source, ConstraintLaws* laws) {
  laws->vector = source->motion().position;
  source->PrescribePath();
  return true;
}

// altitude: h = -z of the position law.
bool BindAltitude(ConstraintSource* source, ConstraintLaws* laws) {
  laws->scalar = [x = source->motion().position](double t) { return -x(t)[2]; };
  return true;
}

// fixed_control: `control` a control name of the aircraft, `value` in its
// display unit.
bool BindFixedControl(ConstraintSource* source, ConstraintLaws* laws) {
  std::string name;
  double value = 0;
  if (!source->String("control", &name) || !source->Number("value", &value)) {
    return false;
  }
  const AircraftModel& aircraft = source->aircraft();
  const ControlInfo* control = FindByName(aircraft.controls(), name);
  if (control == nullptr) {
    source->Fail("control",
                 "unknown control '" + name + "' of " + aircraft.name() +
                     " (known: " + NamesOf(aircraft.controls()) + ")");
    return false;
  }
  laws->index = static_cast<int>(control - aircraft.controls().data());
  laws->scalar = [value, scale = control->display_scale](double) {
    return value * scale;
  };
  return true;
}

// sideslip: beta_deg (a number or a law, default 0); the trims' velocity is
// the path's rate.
bool BindSideslip(ConstraintSource* source, ConstraintLaws* laws) {
  laws->vector = source->motion().velocity;
  return LawParameter("beta_deg", kDegree, -0.5 * kPi, 0.5 * kPi, &Zero)(source,
                                                                         laws);
}

// phase: node (1..n, default 1) and heading_deg (a number, default 0).
bool BindPhase(ConstraintSource* source, ConstraintLaws* laws) {
  laws->index = 0;
  laws->scalar = [](double) { return 0.0; };
  if (source->Has("node")) {
    double node = 0;
    if (!source->Number("node", &node)) return false;
    if (!(node >= 1 && node <= limits::kMaxElements &&
          node == std::floor(node))) {
      source->Fail("node", "must be a whole number in [1, n], got " +
                               FormatNumber(node, 10) +
                               " (node 1 is the first)");
      return false;
    }
    laws->index = static_cast<int>(node) - 1;
    laws->origin = source->Where("node");
  }
  if (source->Has("heading_deg")) {
    double psi = 0;
    if (!source->Number("heading_deg", &psi)) return false;
    laws->scalar = [psi](double) { return psi * kDegree; };
  }
  return true;
}

// Residuals whose Create takes no scales.
ceres::CostFunction* WingAxisCreate(const Eigen::Vector3d& e0, const Scales&) {
  return WingAxisResidual::Create(e0);
}

}  // namespace

// One row per type: its name, summary, parameters, binding, make and
// soft-form unit (constraint_kinds.h). A new type: its residual header's
// include above and its row here.
const std::vector<ConstraintKind>& ConstraintKinds() {
  using Keys = std::vector<std::string>;
  using Vector = Eigen::Vector3d;
  static const std::vector<ConstraintKind> table = {
      {"roll_angle",
       "3-2-1 roll angle of every node = phi(t_j), wrap-safe (1 per node)",
       Keys(), MotionScalar(&MotionLaws::roll, "roll_deg"),
       OnNodeAttitudes<double>("roll_angle", kPiloting,
                               &RollAngleResidual::Create),
       kDegrees},
      {"wing_axis", "e_2 . e_0(t_j) = 0 at every node (1 per node)", Keys(),
       &BindWingAxis,
       OnNodeAttitudes<Vector>("wing_axis", kPiloting, &WingAxisCreate),
       kSineDegrees},
      {"element_velocity", "v_i = v(t_mid) on every element (3 per element)",
       Keys(), MotionVector(&MotionLaws::velocity),
       OnElements<Vector>("element_velocity", &ElementVelocityResidual::Create),
       kMetresPerSecond},
      {"path", "x_j = x(t_j) at nodes 2..n+1 (3 per node)", Keys(), &BindPath,
       OnNodePositions<Vector>("path", &NodePositionResidual::Create), kMetres},
      {"heading",
       "3-2-1 yaw angle of every node = psi(t_j), wrap-safe (1 per node)",
       Keys(), MotionScalar(&MotionLaws::heading, "heading_deg"),
       OnNodeAttitudes<double>("heading", kPiloting,
                               &HeadingAngleResidual::Create),
       kDegrees},
      {"symmetric_flight",
       "zero sideslip v(t_j) . e_2 = 0 at every node (1 per node)", Keys(),
       MotionVector(&MotionLaws::velocity),
       OnNodeAttitudes<Vector>("symmetric_flight", kPiloting,
                               &SymmetricFlightResidual::Create),
       kSineDegrees},
      {"altitude", "-x_j,3 = h(t_j) at nodes 2..n+1 (1 per node)", Keys(),
       &BindAltitude,
       OnNodePositions<double>("altitude", &AltitudeResidual::Create), kMetres},
      {"fixed_control",
       "one control delta_i[k] = a constant on every element (1 per element)",
       Keys{"control", "value"}, &BindFixedControl, &MakeFixedControl,
       kControlUnit},
      {"climb_rate", "-v_i,3 = hdot(t_mid) on every element (1 per element)",
       Keys{"climb_rate_m_s"},
       LawParameter("climb_rate_m_s", 1.0, -limits::kMaxSpeed,
                    limits::kMaxSpeed,
                    [](const MotionLaws& motion, double t) {
                      return -motion.velocity(t)[2];
                    }),
       OnElements<double>("climb_rate", &ClimbRateResidual::Create),
       kMetresPerSecond},
      {"airspeed", "|v_i| = V(t_mid) on every element, no wind (1 per element)",
       Keys{"speed_m_s"},
       LawParameter("speed_m_s", 1.0, limits::kMinSpeed, limits::kMaxSpeed,
                    &PathSpeed),
       OnElements<double>("airspeed", &AirspeedResidual::Create),
       kMetresPerSecond},
      {"flight_path_angle",
       "asin(-v_i,3 / |v_i|) = gamma(t_mid) on every element (1 per element)",
       Keys{"gamma_deg"},
       LawParameter("gamma_deg", kDegree, -0.5 * kPi, 0.5 * kPi,
                    &PathClimbAngle),
       OnElements<double>("flight_path_angle",
                          &FlightPathAngleResidual::Create),
       kDegrees},
      {"sideslip",
       "sideslip of every node's own velocity alpha_j^T lb_j / m = beta(t_j) "
       "(1 per node)",
       Keys{"beta_deg"}, &BindSideslip, &MakeSideslip, kSineDegrees},
      {"phase",
       "3-2-1 yaw angle of one node (default node 1) = psi, wrap-safe (1 in "
       "all: the phase condition of an unknown period)",
       Keys{"node", "heading_deg"}, &BindPhase, &MakePhase, kDegrees},
      {"pitch_angle",
       "3-2-1 pitch angle of every node = theta(t_j) (1 per node; flight "
       "records only, not a piloting condition)",
       Keys(), nullptr,
       OnNodeAttitudes<double>("pitch_angle", !kPiloting,
                               &PitchAngleResidual::Create),
       kDegrees},
  };
  return table;
}

const ConstraintKind* FindConstraintKind(const std::string& name) {
  return FindByName(ConstraintKinds(), name);
}

const SoftFormUnit* FindSoftFormUnit(const std::string& name) {
  const ConstraintKind* kind = FindConstraintKind(name);
  if (kind == nullptr || kind->soft.residual_unit == nullptr) return nullptr;
  return &kind->soft;
}

std::string SoftFormTypes() {
  std::vector<std::string> names;
  for (const ConstraintKind& kind : ConstraintKinds()) {
    if (kind.soft.residual_unit != nullptr) names.push_back(kind.name);
  }
  return Join(names);
}

}  // namespace ifd
