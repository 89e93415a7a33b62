// The periodic inverse problem (docs/method.md sections 2-5 and 8): the time
// elements assembled over the maneuver period, node n+1 identified with
// node 1 for attitude and boundary momenta, x_1 held, the maneuver's
// constraints added, and the whole square nonlinear system solved by Newton
// (Ceres trust region, SPARSE_SCHUR with the element blocks eliminated) from
// the tentative solution obtained by trimming every node.
#ifndef IFD_INVERSE_INVERSE_H_
#define IFD_INVERSE_INVERSE_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/ordered_groups.h"
#include "ceres/problem.h"
#include "ceres/types.h"
#include "ifd/core/trajectory.h"
#include "ifd/element/time_element.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/periodic/boundary_conditions.h"
#include "ifd/periodic/least_squares.h"
#include "ifd/periodic/periodic_problem.h"
#include "ifd/periodic/problem_checks.h"
#include "ifd/solvers/newton_lu.h"
#include "ifd/solvers/solver_util.h"
#include "ifd/trim/tentative.h"
#include "ifd/trim/trim.h"

namespace ifd {

struct InverseOptions {
  double tolerance = 1e-10;  // scaled residual max-norm
  int max_iterations = 20;
  ceres::TrustRegionStrategyType trust_region = ceres::LEVENBERG_MARQUARDT;
  ceres::LinearSolverType linear_solver = ceres::SPARSE_SCHUR;
  ceres::SparseLinearAlgebraLibraryType sparse_library = ceres::SUITE_SPARSE;
  // Threads for the Jacobian and the Schur elimination; 0: automatic, two
  // (or the one core there is): the measured best at every n on the 2-core
  // reference machine (docs/performance.md).
  int threads = 0;
  bool print_iterations = true;
  TrimOptions trim;
  // The Ceres solve of the nominal form on the node-block layout of
  // src/periodic/node_blocks.h (one block per node); false: on the trajectory's
  // own blocks (an attitude, momenta and position block per node). Off by
  // default: measured, the layout does not make Ceres 2.1's Schur solve
  // faster and its wrapped Jacobians are slower (docs/performance.md). The
  // square Newton solvers and the soft form use the own blocks always.
  bool node_blocks = false;
  // Mesh sequencing: above this many elements the Newton start is the
  // solution on a grid about `coarsening` times coarser (itself solved the
  // same way), interpolated onto the fine grid, instead of the trims.
  // See SolveInverse. 0 disables it.
  int sequencing_above = 1001;
  int coarsening = 8;
  // The stop also needs the error of the scaled unknowns
  // (PeriodicStepScales) estimated from the last Newton steps at most
  // step_tolerance (see ResidualMaxNormMonitor); 0 turns the step test off.
  double step_tolerance = 1e-6;
  // The nonlinear solver, a row of PeriodicSolvers()
  // (src/inverse/periodic_solvers.h): "ceres" (the options above),
  // "newton_lu" (the square-system Newton with a sparse LU,
  // src/solvers/newton_lu.h; uses max_iterations, threads and sparse_lu) or
  // "newton_block" (the same Newton with the element-block elimination,
  // src/solvers/newton_block.h; sparse_lu where the problem does not fit
  // it).
  std::string solver = "ceres";
  SparseLu sparse_lu = SparseLu::kKlu;
  // The soft form's constrained Gauss-Newton stops when the
  // element equations are below `tolerance` and the scaled step below this.
  double soft_step_tolerance = 1e-9;
};

struct InverseSolution {
  TentativeSolution tentative;
  // Grid sizes of the mesh-sequencing levels solved before this one,
  // coarsest first (empty when the start was the trimmed solution).
  std::vector<int> sequence;
  double sequencing_seconds = 0;  // solving the coarser levels
  Trajectory trajectory;          // the dynamic solution
  std::vector<IterationRecord> history;
  // A two-point maneuver: how the linearization of its initial-value form
  // at the tentative solution carries a defect at the start
  // (MeasureBoundaryGrowth; not measured in the soft form), whose unstable
  // directions the split form conditions at the end; the same of the form
  // solved; and the solution's end states against the end trims.
  BoundaryGrowth initial_value_growth, growth;
  Eigen::MatrixXd unstable_directions;  // rows; empty: none
  bool split_measured = false;
  EndDeviation start_deviation, end_deviation;
  bool converged = false;
  int iterations = 0;
  double final_residual_max_norm = 0;
  double tentative_seconds = 0;  // trims + fill
  double solve_seconds = 0;      // the periodic Newton solve
  // From the Ceres summary of the periodic solve.
  double jacobian_seconds = 0;
  double linear_solver_seconds = 0;
  double residual_seconds = 0;
  int jacobian_evaluations = 0;
  int linear_solves = 0;
  double preprocessor_seconds = 0;
  int num_residuals = 0;
  int num_parameters = 0;
  std::string ceres_message;
  // Solved in the soft form (docs/method.md section 10; the
  // maneuver asks for it, or its limits made the nominal problem
  // infeasible: then `note` says so and nominal_iterations counts the
  // nominal attempt).
  bool soft = false;
  std::string note;
  int nominal_iterations = 0;
  int clamped_start_entries = 0;  // start controls moved inside the limits
  // Max-norm of the scaled element equations (a)-(e) at the solution (the
  // soft form keeps them by a weight, not exactly).
  double dynamics_residual_max_norm = 0;
  std::vector<OutputDeviation> outputs;  // per constraint
  // With limits: the rounds of the active set, and the cost's gradient
  // with respect to each element's controls at the solution.
  int active_set_rounds = 0;
  std::vector<Eigen::Vector4d> control_gradient;
};

// The periodic trajectory `coarse` interpolated onto the grid t (same
// period): attitudes by slerp, positions and boundary momenta linearly,
// element velocities and controls linearly between element mid-times
// (periodically; periodic false, a two-point grid: the end elements' values
// beyond the end mid-times), omega_i from the interpolated attitudes by the
// log map and h_i from (e), so that (d) and (e) hold exactly.
Trajectory InterpolatePeriodic(const Trajectory& coarse,
                               const std::vector<double>& t,
                               const Eigen::Matrix3d& inertia,
                               bool periodic = true);

// Solves the periodic inverse problem with n elements on [0, T].
// The Newton start is the tentative (trimmed) solution for n up to
// options.sequencing_above. Beyond it, the trims leave O(dt) defects while
// the controls still need an O(1) correction (the trims ignore the roll
// acceleration); the first full Newton step then leaves an n-independent
// second-order defect larger than the O(dt) start, Levenberg-Marquardt
// rejects it, and its damping stalls the near-null spurious mode whose
// singular value falls as 1/n. Solving a coarser grid first and
// interpolating (mesh sequencing) gives an O(dt_coarse^2) start from which
// Newton is quadratic at once. Returns
// false with *error on bad input or a failed trim. A solve that ends
// without reaching the tolerance returns true with converged = false (the
// caller decides); *solution holds the last iterate.
// The trims' options of a solve: options.trim, by plain Newton
// (TrimOptions::newton) where the periodic problem is solved by a square
// Newton (--solver=newton_lu|newton_block), by Ceres otherwise.
TrimOptions TrimOptionsOf(const InverseOptions& options);

// Step 3 of SolveInverse alone: the periodic problem over
// solution->trajectory (the start, on the maneuver's grid) solved by the
// chosen nonlinear solver; fills the rest of *solution. For callers with a
// start of their own (a sweep's solved neighbour).
bool SolvePeriodicFrom(const AircraftModel& model, const Maneuver& maneuver,
                       const InverseOptions& options, InverseSolution* solution,
                       std::string* error);

// A two-point maneuver's boundary analysis on solution->tentative: the
// initial-value form's growth and unstable directions, and the growth of
// the maneuver's own form (InverseSolution's fields; a warning where the
// initial-value form amplifies and options.print_iterations). False with
// *error if the problem cannot be posed.
bool MeasureTwoPoint(const AircraftModel& model, const Maneuver& maneuver,
                     const InverseOptions& options, InverseSolution* solution,
                     std::string* error);

bool SolveInverse(const AircraftModel& model, const Maneuver& maneuver, int n,
                  const InverseOptions& options, InverseSolution* solution,
                  std::string* error);

}  // namespace ifd

#endif  // IFD_INVERSE_INVERSE_H_
