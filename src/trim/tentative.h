// The tentative solution of a periodic problem (docs/method.md section 6):
// the trim of every node along the maneuver's reference motion, with its
// piloting condition, and the element unknowns filled from the trims.
#ifndef IFD_TRIM_TENTATIVE_H_
#define IFD_TRIM_TENTATIVE_H_

#include <string>
#include <vector>

#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/trim/trim.h"

namespace ifd {

// Tentative solution: trims at the nodes and the elements filled from them.
struct TentativeSolution {
  Trajectory trajectory;
  std::vector<TrimResult> trims;  // one per distinct node (n for periodic)
  double trim_iterations_mean = 0;
  int trim_iterations_max = 0;
  double trim_seconds = 0;  // the nodal trims
  double fill_seconds = 0;  // filling the element unknowns
};

// The steady condition the trim at time t of the maneuver solves: the
// reference velocity and angular velocity at t and the maneuver's piloting
// condition.
SteadyCondition SteadyConditionOf(const Maneuver& maneuver, double t);

// Trims every node t_j, j = 1..n, with the maneuver's reference and piloting
// condition (continuation from the previous node; the first from the
// model's DefaultTrimGuess: an airplane's or a helicopter's start, by its
// TrimProfile), then fills the elements:
// v_i from the reference at mid-element (the path chord where the path is
// prescribed), omega_i = log(alpha_{i+1} alpha_i^T)/dt, delta_i the mean of
// the two nodal trims, h_i from (e), pb_j the mean of the momenta of the two
// adjacent elements (see the .cc for why not the (a)/(b) estimates), x_j the
// prescribed path or the integral of v. Returns false with *error if a trim
// fails (it names the node) or the maneuver has no piloting condition.
bool BuildTentativeSolution(const AircraftModel& model,
                            const Maneuver& maneuver,
                            const std::vector<double>& t,
                            const TrimOptions& options,
                            TentativeSolution* tentative, std::string* error);

}  // namespace ifd

#endif  // IFD_TRIM_TENTATIVE_H_
