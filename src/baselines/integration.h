// The integration method of inverse simulation (Hess, Gao & Wang, JGCD
// 14(5), 1991), the route most users of inverse simulation run today, in
// its generic form for any force law of the AircraftModel interface.
//
// March from the trimmed state at t = 0. On step k (t_k -> t_{k+1}) the
// controls u_k are held constant; the continuous 6-DOF equations of
// src/direct/continuous_sim.h are integrated over the step by classical RK4 in
// ceil(dt / max_substep) sub-steps (SimulateRk4, the same right-hand side as
// the validation); Newton-Raphson adjusts u_k until the outputs at t_{k+1}
// match the maneuver's:
//   y(u) = [ x(t_{k+1}) - x_ref(t_{k+1}) ] / (V_ref dt)   if the maneuver
//                                                          prescribes a path
//          [ v_i(t_{k+1}) - v_ref(t_{k+1}) ] / V_ref       otherwise  (3)
//          piloting residual of the maneuver at t_{k+1} on q(t_{k+1})  (1)
// (the velocity is inertial, alpha v_b). The Jacobian dy/du is taken by
// central differences through the one-step integrator (step 1e-6 in each
// control), and the update is the minimum-norm least-squares solution
// du = -J^+ y (complete orthogonal decomposition), which is Newton when the
// outputs and controls agree in number (4 and 4 for both paper maneuvers).
// The first guess of u_k is u_{k-1} (the trim for k = 0).
//
// Nodes: the integrated states at t_k; element k carries u_k, and
// nodal_controls[k + 1] = u_k.
#ifndef IFD_BASELINES_INTEGRATION_H_
#define IFD_BASELINES_INTEGRATION_H_

#include <string>

#include "ifd/baselines/marching.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// Marches the maneuver over n steps. Returns false with *error on bad input
// or a failed start trim; true otherwise, with solution->completed false and
// solution->failure set when the march stopped (divergence guard, a step
// whose Newton did not converge, or an integration that failed).
bool SolveIntegration(const AircraftModel& model, const Maneuver& maneuver,
                      int n, const MarchingOptions& options,
                      MarchingSolution* solution, std::string* error);

}  // namespace ifd

#endif  // IFD_BASELINES_INTEGRATION_H_
