// The differentiation method of inverse simulation (Kato & Sugiura, JGCD
// 9(2), 1986), the baseline the paper compares with (Figs. 3-5), in its
// generic form for any force law of the AircraftModel interface: a march
// over the grid t_k = k T / n, with no Newton over the whole maneuver.
//
// At every step k = 1..n the unknowns are the attitude q_k (SO(3), 3) and
// the controls delta_k (4); the 7 equations are, in body components with
// alpha_k = R(q_k),
//   v_b        = alpha_k^T v(t_k)                  (prescribed velocity)
//   a_b        = alpha_k^T a(t_k),  a = central difference of v(t), h = 1e-4 s
//   omega_b, omegadot_b  backward differences of the attitude history
//                        q_{k-3}, .., q_{k-1}, q_k (implicit in q_k), in the
//                        chart psi_j = log(q_k^* q_j) (body rotation vector,
//                        psi_k = 0, psi' = omega_b and psi'' = omegadot_b at
//                        t_k exactly):
//       order 1: omega_b = -psi_{k-1}/dt,  omegadot_b = (-2 psi_{k-1}
//                + psi_{k-2})/dt^2
//       order 2: omega_b = (-4 psi_{k-1} + psi_{k-2})/(2 dt),
//                omegadot_b = (-5 psi_{k-1} + 4 psi_{k-2} - psi_{k-3})/dt^2
//   vdot_b     = a_b - omega_b x v_b               (corotational derivative)
//   m a_b      = A_bar(v_b, omega_b, vdot_b, delta_k) + m alpha_k^T g i_3   (3)
//   J_bar omegadot_b + omega_b x J_bar omega_b = G_bar(...)               (3)
//   the maneuver's piloting condition on q_k at t_k                        (1)
// solved by Newton (Ceres, as the trim; Jacobian by central differences of
// the double-valued force law) from the previous step. The controls' own
// direct forces (C_L_de, C_Y_dr, C_Y_da of the linear law) therefore enter
// at the current step, fully implicitly: no lag, no fixed-point loop. The
// history before t_0 is the steady rotation of the initial trim,
// q_{-j} = q_0 exp(-omega_b0 j dt).
//
// Nodes: q_k; x_k the prescribed path where there is one, else the
// trapezoidal integral of v from x_0 = 0; nodal momenta from v_b and the
// differenced omega_b. Element i carries the mean of the nodal controls of
// its two nodes (the mid-step value, for a zero-order-hold flight).
#ifndef IFD_BASELINES_DIFFERENTIATION_H_
#define IFD_BASELINES_DIFFERENTIATION_H_

#include <string>

#include "ifd/baselines/marching.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"

namespace ifd {

// Marches the maneuver over n steps. Returns false with *error on bad input
// (CheckMarchable) or a failed start trim; true otherwise, with
// solution->completed false and solution->failure set when the march
// stopped (divergence guard or a step whose Newton did not converge).
bool SolveDifferentiation(const AircraftModel& model, const Maneuver& maneuver,
                          int n, const MarchingOptions& options,
                          MarchingSolution* solution, std::string* error);

}  // namespace ifd

#endif  // IFD_BASELINES_DIFFERENTIATION_H_
