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
#include "ifd/inverse/least_squares.h"
#include "ifd/inverse/problem_checks.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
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
  // reference machine (README, Performance).
  int threads = 0;
  bool print_iterations = true;
  TrimOptions trim;
  // The Ceres solve of the nominal form on the node-block layout of
  // src/inverse/node_blocks.h (one block per node); false: on the trajectory's
  // own blocks (an attitude, momenta and position block per node). Off by
  // default: measured, the layout does not make Ceres 2.1's Schur solve
  // faster and its wrapped Jacobians are slower (README, issue 15). The
  // square Newton solvers and the soft form use the own blocks always.
  bool node_blocks = false;
  // Mesh sequencing: above this many elements the Newton start is the
  // solution on a grid about `coarsening` times coarser (itself solved the
  // same way), interpolated onto the fine grid, instead of the trims.
  // See SolveInverse. 0 disables it.
  int sequencing_above = 1001;
  int coarsening = 8;
  // Issue 15. The stop also needs the error of the scaled unknowns
  // (PeriodicStepScales) estimated from the last Newton steps at most
  // step_tolerance (see ResidualMaxNormMonitor); 0 turns the step test off.
  double step_tolerance = 1e-6;
  // The nonlinear solver: Ceres (the options above), the square-system
  // Newton with a sparse LU (src/solvers/newton_lu.h; uses max_iterations,
  // threads and sparse_lu), or the same Newton with the element-block
  // elimination (src/solvers/newton_block.h; sparse_lu where the problem does
  // not fit it).
  NonlinearSolver solver = NonlinearSolver::kCeres;
  SparseLu sparse_lu = SparseLu::kKlu;
  // Issue 11: the soft form's constrained Gauss-Newton stops when the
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
  // Issue 11 (docs/method.md section 10). Solved in the soft form (the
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

// How the periodic problem's unknowns are laid out: the trajectory's own
// blocks (attitude, momenta, position per node) in a ceres::Problem; one
// block per node on a product manifold (src/inverse/node_blocks.h; the Ceres
// solve of the nominal form); or the trajectory's own blocks with the residual
// blocks in a ResidualList and no ceres::Problem (the element-block
// Newton's path, src/solvers/newton_block.h: the attitudes on the quaternion
// manifold and x_0 held by construction).
enum class ProblemLayout { kTrajectory, kNodeBlocks, kListed };

// The assembled periodic problem over a trajectory (n elements, n+1 nodes)
// whose values are the unknowns, updated in place by a solve. Node n shares
// its attitude and momenta blocks with node 0; x_0 is held constant.
class PeriodicProblem {
 public:
  // The blocks and equations (a)-(e) of src/element/time_element.h with the
  // cycle closed, x_1 held, and the maneuver's constraints added through a
  // ConstraintBuilder. Returns nullptr with *error if the constraints do not
  // add exactly kNumControls equations per element and node (and one more,
  // the phase condition, when the maneuver's period is unknown: then the
  // period is a parameter block of its own, docs/method.md section 4.3).
  // soft: the maneuver's constraints as weighted residuals (its
  // specification's references and any count), and its regularization
  // towards the controls of `regularization_start` (the trims; nullptr:
  // the trajectory's own).
  // layout: see ProblemLayout (kListed: nominal form and known period
  // only, CHECKed).
  static std::unique_ptr<PeriodicProblem> Create(
      const AircraftModel& model, const Maneuver& maneuver,
      Trajectory* trajectory, std::string* error, bool soft = false,
      const Trajectory* regularization_start = nullptr,
      ProblemLayout layout = ProblemLayout::kTrajectory);

  // The Ceres problem (not of the listed layout, CHECKed).
  ceres::Problem& problem();
  // The residual blocks of the listed layout (nullptr otherwise).
  const ResidualList* listed() const {
    return layout_ == ProblemLayout::kListed ? &listed_ : nullptr;
  }
  // The residual blocks' cost functions and parameters by id, either layout.
  ResidualLookup lookup() const;
  // The parameter blocks (the listed layout's, from the trajectory: for the
  // step test of a monitor on listed blocks).
  std::vector<ParameterBlockInfo> ListedParameterBlocks() const;
  Trajectory* trajectory() { return trajectory_; }
  // The residual blocks of (a)-(e), by element.
  const std::vector<ElementEquationIds>& element_equations() const {
    return element_equations_;
  }
  // The constraints' residual blocks, per constraint.
  const std::vector<OutputBlocks>& outputs() const { return outputs_; }
  // Max-norm of (a)-(e) at the current values.
  double DynamicsResidualMaxNorm() const;
  // The residual blocks of (a)-(e), element by element; those of the
  // constraints (and the soft form's regularization), as added.
  std::vector<ceres::ResidualBlockId> HardBlocks() const;
  const std::vector<ceres::ResidualBlockId>& soft_blocks() const {
    return soft_blocks_;
  }
  // The step test's scales of the problem's layout (PeriodicStepScales or
  // NodeBlockStepScales).
  std::vector<BlockScales> StepScales(const AircraftModel& model) const;
  // MakeSchurOrdering: group 0 all element blocks, group 1 the rest.
  std::shared_ptr<ceres::ParameterBlockOrdering> MakeOrdering() const;
  // After a solve: node n copies node 0, quaternions made continuous, and
  // with an unknown period the grid scaled to the period found.
  void FinishSolution();

  // The period's parameter block (1 value, T [s], started at the span of
  // the trajectory's grid) when the maneuver's period is unknown; nullptr
  // when it is known.
  double* period_block() { return period_unknown_ ? &period_ : nullptr; }
  // The period: the unknown's current value, or the grid's span.
  double period() const { return period_; }

 private:
  explicit PeriodicProblem(Trajectory* trajectory);
  Trajectory* trajectory_;
  ProblemLayout layout_ = ProblemLayout::kTrajectory;
  bool period_unknown_ = false;
  double period_ = 0;
  ceres::Problem problem_;
  ResidualList listed_;
  ceres::QuaternionManifold quaternion_;  // the listed layout's attitudes
  std::vector<ElementEquationIds> element_equations_;
  std::vector<OutputBlocks> outputs_;
  std::vector<ceres::ResidualBlockId> soft_blocks_;
};

// The periodic trajectory `coarse` interpolated onto the grid t (same
// period): attitudes by slerp, positions and boundary momenta linearly,
// element velocities and controls linearly between element mid-times
// (periodically), omega_i from the interpolated attitudes by the log map and
// h_i from (e), so that (d) and (e) hold exactly.
Trajectory InterpolatePeriodic(const Trajectory& coarse,
                               const std::vector<double>& t,
                               const Eigen::Matrix3d& inertia);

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

bool SolveInverse(const AircraftModel& model, const Maneuver& maneuver, int n,
                  const InverseOptions& options, InverseSolution* solution,
                  std::string* error);

}  // namespace ifd

#endif  // IFD_INVERSE_INVERSE_H_
