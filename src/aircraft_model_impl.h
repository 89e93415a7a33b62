// The templated adapter from a force law (the interface of
// src/linear_aero_law.h) to the AircraftModel interface. Only the files that
// make a model include it (src/force_laws.cc, tests, user projects that plug
// in their own law), so that the drivers never instantiate the residual
// templates.
#ifndef IFD_SRC_AIRCRAFT_MODEL_IMPL_H_
#define IFD_SRC_AIRCRAFT_MODEL_IMPL_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "residuals/momentum_balance_residual.h"
#include "residuals/trim_equilibrium_residual.h"
#include "src/aircraft_model.h"

namespace ifd {

template <typename Law>
class AircraftModelWithLaw final : public AircraftModel {
 public:
  AircraftModelWithLaw(std::string name, const RigidBody& body, const Law& law,
                       double reference_speed, double reference_length,
                       std::vector<ControlInfo> controls)
      : AircraftModel(std::move(name), body, reference_speed, reference_length,
                      std::move(controls)),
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

// A model of `law` on `body`; the controls default to an airplane's.
template <typename Law>
std::unique_ptr<AircraftModel> MakeAircraftModel(
    std::string name, const RigidBody& body, const Law& law,
    double reference_speed, double reference_length,
    std::vector<ControlInfo> controls = AirplaneControls()) {
  return std::make_unique<AircraftModelWithLaw<Law>>(
      std::move(name), body, law, reference_speed, reference_length,
      std::move(controls));
}

}  // namespace ifd

#endif  // IFD_SRC_AIRCRAFT_MODEL_IMPL_H_
