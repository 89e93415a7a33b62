#include "ifd/maneuvers/constraints/constraint_kinds.h"

#include <cmath>

#include "glog/logging.h"
#include "ifd/core/name_table.h"
#include "ifd/residuals/constraints/airspeed_residual.h"
#include "ifd/residuals/constraints/altitude_residual.h"
#include "ifd/residuals/constraints/element_velocity_residual.h"
#include "ifd/residuals/constraints/fixed_control_residual.h"
#include "ifd/residuals/constraints/flight_path_angle_residual.h"
#include "ifd/residuals/constraints/heading_angle_residual.h"
#include "ifd/residuals/constraints/node_position_residual.h"
#include "ifd/residuals/constraints/roll_angle_residual.h"
#include "ifd/residuals/constraints/sideslip_residual.h"
#include "ifd/residuals/constraints/symmetric_flight_residual.h"
#include "ifd/residuals/constraints/wing_axis_residual.h"

namespace ifd {

void NodeAttitudeConstraint::AddTo(ConstraintBuilder* builder) const {
  for (int j = 0; j < builder->num_elements(); ++j) {
    builder->AddOnAttitude(j, make_(builder->t()[j], builder->scales()));
  }
}

ceres::CostFunction* NodeAttitudeConstraint::CreatePilotingResidual(
    double t, const Scales& scales) const {
  return piloting_ ? make_(t, scales) : nullptr;
}

void ElementBlockConstraint::AddTo(ConstraintBuilder* builder) const {
  const std::vector<double>& t = builder->t();
  for (int i = 0; i < builder->num_elements(); ++i) {
    builder->AddOnElement(i, make_(t[i], t[i + 1], builder->scales()));
  }
}

void NodePositionConstraint::AddTo(ConstraintBuilder* builder) const {
  const std::vector<double>& t = builder->t();
  for (int j = 1; j <= builder->num_elements(); ++j) {
    builder->AddOnPosition(j, make_(t[j], t[j] - t[j - 1], builder->scales()));
  }
}

void NodeStateConstraint::AddTo(ConstraintBuilder* builder) const {
  for (int j = 0; j < builder->num_elements(); ++j) {
    builder->Add(make_(builder->t()[j], builder->scales()),
                 {builder->attitude(j), builder->momenta(j)});
  }
}

ceres::CostFunction* NodeStateConstraint::CreatePilotingResidual(
    double t, const Scales& scales) const {
  return piloting_ ? piloting_(t, scales) : nullptr;
}

void PhaseConstraint::AddTo(ConstraintBuilder* builder) const {
  CHECK(CheckGrid(builder->num_elements()).empty())
      << CheckGrid(builder->num_elements());
  builder->AddOnAttitude(node_,
                         HeadingAngleResidual::Create(psi_, builder->scales()));
}

std::string PhaseConstraint::CheckGrid(int num_elements) const {
  if (node_ >= 0 && node_ < num_elements) return "";
  return (origin_.empty() ? std::string("phase") : origin_) + ": node " +
         std::to_string(node_ + 1) + " is not a distinct node of a grid of " +
         std::to_string(num_elements) + " elements (nodes 1.." +
         std::to_string(num_elements) + "; node n+1 is node 1)";
}

namespace {

std::unique_ptr<Constraint> MakeRollAngle(const ConstraintLaws& laws) {
  CHECK(laws.scalar);
  const std::function<double(double)> phi = laws.scalar;
  return std::make_unique<NodeAttitudeConstraint>(
      "roll_angle",
      [phi](double t, const Scales& s) {
        return RollAngleResidual::Create(phi(t), s);
      },
      /*piloting=*/true);
}

std::unique_ptr<Constraint> MakeWingAxis(const ConstraintLaws& laws) {
  CHECK(laws.vector);
  const std::function<Eigen::Vector3d(double)> e0 = laws.vector;
  return std::make_unique<NodeAttitudeConstraint>(
      "wing_axis",
      [e0](double t, const Scales&) { return WingAxisResidual::Create(e0(t)); },
      /*piloting=*/true);
}

std::unique_ptr<Constraint> MakeElementVelocity(const ConstraintLaws& laws) {
  CHECK(laws.vector);
  const std::function<Eigen::Vector3d(double)> v = laws.vector;
  return std::make_unique<ElementBlockConstraint>(
      "element_velocity", [v](double t0, double t1, const Scales& s) {
        return ElementVelocityResidual::Create(v(0.5 * (t0 + t1)), s);
      });
}

std::unique_ptr<Constraint> MakePath(const ConstraintLaws& laws) {
  CHECK(laws.vector);
  const std::function<Eigen::Vector3d(double)> x = laws.vector;
  return std::make_unique<NodePositionConstraint>(
      "path", [x](double t, double dt, const Scales& s) {
        return NodePositionResidual::Create(x(t), s.speed * dt);
      });
}

std::unique_ptr<Constraint> MakeHeading(const ConstraintLaws& laws) {
  CHECK(laws.scalar);
  const std::function<double(double)> psi = laws.scalar;
  return std::make_unique<NodeAttitudeConstraint>(
      "heading",
      [psi](double t, const Scales& s) {
        return HeadingAngleResidual::Create(psi(t), s);
      },
      /*piloting=*/true);
}

std::unique_ptr<Constraint> MakeSymmetricFlight(const ConstraintLaws& laws) {
  CHECK(laws.vector);
  const std::function<Eigen::Vector3d(double)> v = laws.vector;
  return std::make_unique<NodeAttitudeConstraint>(
      "symmetric_flight",
      [v](double t, const Scales& s) {
        return SymmetricFlightResidual::Create(v(t), s);
      },
      /*piloting=*/true);
}

std::unique_ptr<Constraint> MakeAltitude(const ConstraintLaws& laws) {
  CHECK(laws.scalar);
  const std::function<double(double)> h = laws.scalar;
  return std::make_unique<NodePositionConstraint>(
      "altitude", [h](double t, double dt, const Scales& s) {
        return AltitudeResidual::Create(h(t), s.speed * dt);
      });
}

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

std::unique_ptr<Constraint> MakeAirspeed(const ConstraintLaws& laws) {
  CHECK(laws.scalar);
  const std::function<double(double)> speed = laws.scalar;
  return std::make_unique<ElementBlockConstraint>(
      "airspeed", [speed](double t0, double t1, const Scales& s) {
        return AirspeedResidual::Create(speed(0.5 * (t0 + t1)), s);
      });
}

std::unique_ptr<Constraint> MakeFlightPathAngle(const ConstraintLaws& laws) {
  CHECK(laws.scalar);
  const std::function<double(double)> gamma = laws.scalar;
  return std::make_unique<ElementBlockConstraint>(
      "flight_path_angle", [gamma](double t0, double t1, const Scales& s) {
        return FlightPathAngleResidual::Create(gamma(0.5 * (t0 + t1)), s);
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

}  // namespace

const std::vector<ConstraintKind>& ConstraintKinds() {
  static const std::vector<ConstraintKind> table = {
      {"roll_angle",
       "3-2-1 roll angle of every node = phi(t_j), wrap-safe (1 per node)",
       &MakeRollAngle},
      {"wing_axis", "e_2 . e_0(t_j) = 0 at every node (1 per node)",
       &MakeWingAxis},
      {"element_velocity", "v_i = v(t_mid) on every element (3 per element)",
       &MakeElementVelocity},
      {"path", "x_j = x(t_j) at nodes 2..n+1 (3 per node)", &MakePath},
      {"heading",
       "3-2-1 yaw angle of every node = psi(t_j), wrap-safe (1 per node)",
       &MakeHeading},
      {"symmetric_flight",
       "zero sideslip v(t_j) . e_2 = 0 at every node (1 per node)",
       &MakeSymmetricFlight},
      {"altitude", "-x_j,3 = h(t_j) at nodes 2..n+1 (1 per node)",
       &MakeAltitude},
      {"fixed_control",
       "one control delta_i[k] = a constant on every element (1 per element)",
       &MakeFixedControl},
      {"airspeed", "|v_i| = V(t_mid) on every element, no wind (1 per element)",
       &MakeAirspeed},
      {"flight_path_angle",
       "asin(-v_i,3 / |v_i|) = gamma(t_mid) on every element (1 per element)",
       &MakeFlightPathAngle},
      {"sideslip",
       "sideslip of every node's own velocity alpha_j^T lb_j / m = beta(t_j) "
       "(1 per node)",
       &MakeSideslip},
      {"phase",
       "3-2-1 yaw angle of one node (default node 1) = psi, wrap-safe (1 in "
       "all: the phase condition of an unknown period)",
       &MakePhase},
  };
  return table;
}

const ConstraintKind* FindConstraintKind(const std::string& name) {
  return FindByName(ConstraintKinds(), name);
}

}  // namespace ifd
