// The direct problem (docs/method.md section 7): the element equations (a)-(e)
// with the controls given, marched element by element from a node state.
// On element i the unknowns are v_i, omega_i, h_i (the element block with
// its controls held) and alpha_{i+1}, x_{i+1}, pb_{i+1}: 21 equations, 21
// unknowns, solved by Newton (Ceres, dense QR) to `tolerance` in the scaled
// residual max-norm.
#ifndef IFD_DIRECT_DIRECT_H_
#define IFD_DIRECT_DIRECT_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ifd/core/trajectory.h"
#include "ifd/element/time_element.h"  // MakeNodeState
#include "ifd/model/aircraft_model.h"

namespace ifd {

struct DirectOptions {
  // Scaled residual max-norm per element. The stop is scale-aware: element
  // i stops at max(tolerance, RoundoffFloor(...)) so that round-off in terms
  // that grow over a long run (the position, in equation (c) divided by
  // V dt) cannot make an element unreachable.
  double tolerance = 1e-12;
  int max_iterations = 20;  // Newton iterations per element (or in all)
  // false: march element by element (a 21 x 21 Newton problem each, dense
  // QR). true: one assembled problem over all elements (node 1 held,
  // SPARSE_SCHUR with the element blocks eliminated) from the explicit
  // prediction, the same equations; the faster one is the default
  // (docs/performance.md section 4).
  bool assembled = false;
};

// The round-off floor of the scaled residuals of an element of length dt
// from `node`: kRoundoffUlps * eps * (size of the element's terms in scaled
// units: the largest of |x|_inf / (V dt), |lb| / (m V), |hb| / (J_ref V / c)).
inline constexpr double kRoundoffUlps = 64;
double RoundoffFloor(const Scales& scales, double dt, const NodeState& node);

struct DirectReport {
  int total_iterations = 0;
  int max_iterations = 0;        // on one element
  double max_residual_norm = 0;  // worst element, at convergence
  double max_tolerance = 0;      // largest per-element stop used
  double seconds = 0;
};

// Marches from `initial` over the grid `t` (n+1 times) with controls[i] on
// element i. Fills *trajectory (n elements, n+1 nodes). Returns false with
// *error naming the element and its residual if an element does not converge
// or the model cannot be evaluated.
bool SolveDirect(const AircraftModel& model, const std::vector<double>& t,
                 const std::vector<Eigen::Vector4d>& controls,
                 const NodeState& initial, const DirectOptions& options,
                 Trajectory* trajectory, DirectReport* report,
                 std::string* error);

}  // namespace ifd

#endif  // IFD_DIRECT_DIRECT_H_
