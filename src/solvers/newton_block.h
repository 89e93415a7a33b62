// The element-block Newton of the periodic problem: the square
// Newton of src/solvers/newton_lu.h with a linear solver that uses the
// problem's fixed block structure instead of a general sparse LU.
//
// Structure. Rows are grouped by element: group i holds the 21 element
// equations (a)-(e) of element i and the maneuver's 4 constraint rows that
// belong to it, and touches only the element block e_i (13 tangent
// unknowns) and the node unknowns z_i, z_{i+1} (12 each: attitude tangent,
// pb, x). The nodes are closed into a cycle of n: z_j = (q_j, pb_j, x_j)
// for j = 1..n-1 and z_0 = (q_0, pb_0, x_n) (x_0 is the held translation
// gauge, x_n the one position without a twin). A constraint on element i
// goes to group i, one on node j's attitude or momenta to group j, one on a
// position x_j alone to group j-1 (as its node i+1).
//
// Solve (per Newton iteration, O(n), dense fixed-size blocks):
//   1. per group, Gaussian elimination with partial pivoting of the 13
//      element columns of its 25 x 37 block: 13 rows give e_i from
//      (z_i, z_{i+1}); 12 rows remain, P_i z_i + Q_i z_{i+1} = s_i;
//   2. the cycle P_i z_i + Q_i z_{i+1} = s_i (z_n = z_0), block bidiagonal
//      and cyclic: z_1, ..., z_{n-1} are eliminated in turn, each from the
//      24 rows that touch it (partial pivoting), carrying a fill column to
//      z_0; the last 12 rows give z_0 (12 x 12 LU);
//   3. back substitution: z_{n-1}, ..., z_1, then every e_i.
// Steps 1 and 2 run inside the linearization, group by group, with -r as
// the right-hand side: each group's 25 x 38 block is evaluated into a
// buffer that stays in cache (the element equations (a)-(e) by the
// hand-derived ElementEquationsJacobian, the constraints from their cost
// functions, quaternion columns through the manifold's PlusJacobian;
// residual values from the problem's cost functions), eliminated, and
// its pivot rows are solved into the two maps of the back substitution,
// e_i = a_i - A_i z_i - B_i z_{i+1} and z_i = b_i - C_i z_{i+1} - D_i z_0
// (13 x 25 + 12 x 25 doubles, 5 kB per element), which alone are stored.
// Solve then checks that its b is that -r and applies the maps (one solve
// per linearization, the Newton step). The linearization is
// sequential (one thread); residual-only evaluations use the threads.
#ifndef IFD_SOLVERS_NEWTON_BLOCK_H_
#define IFD_SOLVERS_NEWTON_BLOCK_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/problem.h"
#include "ceres/solver.h"
#include "ifd/core/trajectory.h"
#include "ifd/element/time_element.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/solvers/newton_lu.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

// The periodic problem as the block solver needs to know it: the
// trajectory whose values are the unknowns (elements 0..n-1, nodes 0..n,
// node n sharing attitude and momenta with node 0), the problem over it -
// a ceres::Problem, or a ResidualList over the trajectory's own blocks
// (the attitudes on the quaternion manifold and x_0 held by construction:
// ProblemLayout::kListed of src/inverse/inverse.h) - and the residual blocks of
// each element's equations (a)-(e).
struct PeriodicStructure {
  Trajectory* trajectory = nullptr;
  ceres::Problem* problem = nullptr;
  const ResidualList* listed = nullptr;  // where problem is nullptr
  const std::vector<ElementEquationIds>* element_equations = nullptr;
};

// Builds the element-block system of `structure`, or returns nullptr with
// *reason saying which part of the problem does not fit the structure above
// (a parameter block that is not the trajectory's, a held block other than
// x_0, a manifold other than the quaternion's on the attitudes, a residual
// block that spans more than one element or its two nodes, a group that
// does not get exactly 25 rows).
std::unique_ptr<SquareNewtonSystem> MakeElementBlockSystem(
    const AircraftModel& model, const PeriodicStructure& structure,
    int num_threads, std::string* reason);

// Newton on the element-block system (SolveSquareNewton, with options'
// iteration limit, backtracking and threads for the Jacobian); where the
// problem does not fit, SolveNewtonLu with options.library instead, and
// *fallback (if not null) gets the reason (else it is cleared). Returns
// false only when the solve cannot start, as SolveNewtonLu, or when a
// listed problem does not fit (there is no ceres::Problem for newton_lu:
// *fallback says why, and nothing has moved).
bool SolveNewtonBlock(const NewtonLuOptions& options,
                      const AircraftModel& model,
                      const PeriodicStructure& structure,
                      ResidualMaxNormMonitor* monitor,
                      ceres::Solver::Summary* summary, std::string* fallback);

}  // namespace ifd

#endif  // IFD_SOLVERS_NEWTON_BLOCK_H_
