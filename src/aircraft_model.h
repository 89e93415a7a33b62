// The aircraft-model interface the solvers use: a rigid body plus a force law
// (linear_aero_law.h), type-erased so that the non-templated drivers
// (trim, direct, inverse) never name the law. A new force law plugs in by
// writing a templated law struct and wrapping it with MakeAircraftModel().
#ifndef IFD_SRC_AIRCRAFT_MODEL_H_
#define IFD_SRC_AIRCRAFT_MODEL_H_

#include <memory>
#include <string>
#include <utility>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "residuals/momentum_balance_residual.h"
#include "residuals/trim_equilibrium_residual.h"
#include "src/aircraft.h"
#include "src/linear_aero_law.h"
#include "src/rigid_body.h"

namespace ifd {

class AircraftModel {
 public:
  AircraftModel(std::string name, const RigidBody& body, double reference_speed,
                double reference_length)
      : name_(std::move(name)),
        body_(body),
        reference_speed_(reference_speed),
        reference_length_(reference_length),
        scales_(Scales::For(body, reference_speed, reference_length)) {}
  virtual ~AircraftModel() = default;

  const std::string& name() const { return name_; }
  const RigidBody& body() const { return body_; }
  const Scales& scales() const { return scales_; }
  double reference_speed() const { return reference_speed_; }    // [m/s]
  double reference_length() const { return reference_length_; }  // [m]

  // Body force A_bar [N] and moment G_bar [N m] (no gravity), in doubles.
  virtual bool BodyForces(const Eigen::Vector3d& v_b,
                          const Eigen::Vector3d& omega_b,
                          const Eigen::Vector3d& vdot_b,
                          const Eigen::Vector4d& delta,
                          Eigen::Vector3d* force_b,
                          Eigen::Vector3d* moment_b) const = 0;

  // Element equations (a), (b) with this model's law (see the residual).
  virtual ceres::CostFunction* CreateMomentumBalance(double dt) const = 0;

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
};

template <typename Law>
class AircraftModelWithLaw final : public AircraftModel {
 public:
  AircraftModelWithLaw(std::string name, const RigidBody& body, const Law& law,
                       double reference_speed, double reference_length)
      : AircraftModel(std::move(name), body, reference_speed, reference_length),
        law_(law) {}

  const Law& law() const { return law_; }

  bool BodyForces(const Eigen::Vector3d& v_b, const Eigen::Vector3d& omega_b,
                  const Eigen::Vector3d& vdot_b, const Eigen::Vector4d& delta,
                  Eigen::Vector3d* force_b,
                  Eigen::Vector3d* moment_b) const override {
    return law_(v_b.data(), omega_b.data(), vdot_b.data(), delta.data(),
                force_b->data(), moment_b->data());
  }

  ceres::CostFunction* CreateMomentumBalance(double dt) const override {
    return MomentumBalanceResidual<Law>::Create(law_, body(), dt, scales());
  }

  ceres::CostFunction* CreateTrimEquilibrium(
      const Eigen::Vector3d& v_i,
      const Eigen::Vector3d& omega_i) const override {
    return TrimEquilibriumResidual<Law>::Create(law_, body(), v_i, omega_i,
                                                scales());
  }

  bool ElementForce(double dt, const double* element, const double* q_i,
                    const double* pb_i, const double* pb_next,
                    Eigen::Vector3d* f, Eigen::Vector3d* m) const override {
    return ElementGeneralizedForce(law_, body(), dt, element, q_i, pb_i,
                                   pb_next, f, m);
  }

 private:
  Law law_;
};

template <typename Law>
std::unique_ptr<AircraftModel> MakeAircraftModel(std::string name,
                                                 const RigidBody& body,
                                                 const Law& law,
                                                 double reference_speed,
                                                 double reference_length) {
  return std::make_unique<AircraftModelWithLaw<Law>>(
      std::move(name), body, law, reference_speed, reference_length);
}

// The aircraft of a data file with the linear force law; reference speed
// and length are the file's airspeed and mean chord.
inline std::unique_ptr<AircraftModel> MakeLinearAircraftModel(
    const AircraftData& aircraft) {
  RigidBody body;
  body.mass = aircraft.mass;
  body.inertia = aircraft.inertia;
  body.gravity = kStandardGravity;
  return MakeAircraftModel(aircraft.name, body,
                           LinearAeroLaw::FromAircraft(aircraft),
                           aircraft.airspeed, aircraft.chord);
}

}  // namespace ifd

#endif  // IFD_SRC_AIRCRAFT_MODEL_H_
