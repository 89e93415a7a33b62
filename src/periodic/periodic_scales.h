// Reference scales of the unknowns of the periodic problem, for the step
// part of the stop (ResidualMaxNormMonitor::EnableStepTest).
#ifndef IFD_PERIODIC_PERIODIC_SCALES_H_
#define IFD_PERIODIC_PERIODIC_SCALES_H_

#include <vector>

#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

// One BlockScales per parameter block of PeriodicProblem over *trajectory
// (elements 0..n-1, attitudes and boundary momenta of nodes 0..n-1, positions
// of nodes 0..n), in the blocks' tangent spaces, with the model's Scales and
// the reference length c:
//   element  v: V_ref [m/s], omega: V_ref / c [rad/s] (the rate scale of
//            the angular-momentum scale J_ref V_ref / c), h: J_ref V_ref / c,
//            delta: 1 (rad for the surfaces, fraction of T_max for throttle)
//   node     attitude: 1 rad (the quaternion manifold's tangent, a
//            half-angle), lb: m V_ref, hb: J_ref V_ref / c, x: c [m]
// A scaled step of 1e-8 is then 1e-8 rad of control or attitude, 1e-8 of
// the reference speed, momentum or rate, 1e-8 c of position.
// periodic: node n shares node 0's attitude and momenta (false: a
// two-point problem's n+1 distinct nodes).
std::vector<BlockScales> PeriodicStepScales(const Trajectory& trajectory,
                                            const AircraftModel& model,
                                            bool periodic = true);

}  // namespace ifd

#endif  // IFD_PERIODIC_PERIODIC_SCALES_H_
