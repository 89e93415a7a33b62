// The templated adapter from a force law (the interface of
// src/model/linear_aero_law.h) to the AircraftModel interface. Only the files
// that make a model include it (src/model/force_laws.cc, tests, user projects
// that plug in their own law), so that the drivers never instantiate the
// residual templates.
#ifndef IFD_MODEL_AIRCRAFT_MODEL_IMPL_H_
#define IFD_MODEL_AIRCRAFT_MODEL_IMPL_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ceres/jet.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/residuals/dynamics/momentum_balance_residual.h"
#include "ifd/residuals/dynamics/trim_equilibrium_residual.h"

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

  bool BodyForcesJacobian(const double* v_b, const double* omega_b,
                          const double* vdot_b, const double* delta,
                          double* forces, double* jacobian) const override {
    // 13 derivatives, carried in a Jet of 16 (a multiple of the vector
    // width: measured 25 % faster than 13).
    using Jet = ceres::Jet<double, 16>;
    Jet in[13], out[6];
    const double* const parts[4] = {v_b, omega_b, vdot_b, delta};
    const int sizes[4] = {3, 3, 3, 4};
    for (int p = 0, k = 0; p < 4; ++p) {
      for (int j = 0; j < sizes[p]; ++j, ++k) in[k] = Jet(parts[p][j], k);
    }
    if (!law_(in, in + 3, in + 6, in + 9, out, out + 3)) return false;
    for (int r = 0; r < 6; ++r) {
      forces[r] = out[r].a;
      for (int k = 0; k < 13; ++k) jacobian[13 * r + k] = out[r].v[k];
    }
    return true;
  }

  ceres::CostFunction* CreateMomentumBalance(double dt) const override {
    return MomentumBalanceResidual<Law>::Create(law_, body(), dt, scales());
  }

  ceres::CostFunction* CreateMomentumBalanceWithPeriod(
      double fraction) const override {
    return MomentumBalancePeriodResidual<Law>::Create(law_, body(), fraction,
                                                      scales());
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

#endif  // IFD_MODEL_AIRCRAFT_MODEL_IMPL_H_
