// The boundary conditions of a two-point problem (docs/method.md section 11).
// n elements and n+1 distinct nodes carry 12 more unknowns than the element
// equations and the constraints (4 per element and node, the node
// constraints posed at nodes 1..n+1 alike) fix: x_1 held (3) and, from the
// trims A (node 1) and B (node n+1),
//   split:         at node 1 the momentum lb (3), the attitude directions the
//                  constraints leave free (3 - k) and the rates of the k
//                  they prescribe (k); at node n+1 the attitude directions
//                  the constraints leave free there (3 - k);
//   initial value: at node 1 lb (3), the free attitude directions (3 - k)
//                  and the whole angular momentum hb (3);
//   soft:          both end states whole (the constraints then are the
//                  least-squares objective, not equations).
// k is the rank of the constraints' rows on the node's attitude (1 for a
// roll_angle or heading law, 0 for paths and velocities alone), found from
// their Jacobians at the trim.
#ifndef IFD_PERIODIC_BOUNDARY_CONDITIONS_H_
#define IFD_PERIODIC_BOUNDARY_CONDITIONS_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "ceres/problem.h"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/residuals/dynamics/boundary_state_residual.h"

namespace ifd {

// The orthonormal attitude directions (rows, in the attitudes' tangent
// space) that the residual blocks `constraints` fix at node j when the
// node's attitude is q (the blocks' other parameters at their values), and
// the complement they leave free: constrained.rows() + free.rows() = 3.
struct AttitudeDirections {
  Eigen::MatrixXd constrained;  // k x 3
  Eigen::MatrixXd free;         // (3 - k) x 3
};
AttitudeDirections ConstrainedAttitude(
    const ceres::Problem& problem,
    const std::vector<ceres::ResidualBlockId>& constraints, double* q_block,
    const Eigen::Vector4d& q);

// How a two-point problem is posed: its form, and for the split the
// attitude directions U (rows, m x 3, in body axes) conditioned at the end,
// the unstable directions of the zero dynamics
// (BoundaryGrowth::UnstableDirections of the initial-value form); none given:
// every direction the constraints leave free (the attitudes at both ends).
struct TwoPointForm {
  BoundaryForm form = BoundaryForm::kSplit;
  const Eigen::MatrixXd* unstable = nullptr;
};

// The rows P of the BoundaryStateResidual at the start (node 1) and at the
// end (node n+1; no rows where none) for `form` (soft: whole states). The
// split: at the start lb, the free attitude directions and the rates
// orthogonal to U; at the end the attitude along U. u_start, u_end: U in
// the inertial frame at the trims A and B (projected onto the free
// directions there; nullptr: all the free directions).
struct BoundaryRows {
  BoundaryStateResidual::Rows start, end;
};
BoundaryRows MakeBoundaryRows(BoundaryForm form, bool soft,
                              const AttitudeDirections& start,
                              const AttitudeDirections& end,
                              const Eigen::MatrixXd* u_start,
                              const Eigen::MatrixXd* u_end,
                              const Eigen::Matrix3d& rates_per_hb);

// Adds the boundary conditions of a two-point problem on `trajectory`'s
// blocks (node 0's position already held): the end trims are nodes 0 and n
// of `ends` (the tentative solution). The residual blocks are returned;
// *rows their count.
std::vector<ceres::ResidualBlockId> AddBoundaryConditions(
    const AircraftModel& model, const TwoPointForm& form, bool soft,
    const Trajectory& ends,
    const std::vector<ceres::ResidualBlockId>& constraints,
    Trajectory* trajectory, ceres::Problem* problem, int* rows);

// How far a node's state is from a trim's: the attitude angle, and the
// differences of the inertial velocity and angular velocity.
struct EndDeviation {
  double attitude_deg = 0, velocity_m_s = 0, rate_deg_s = 0;
};
EndDeviation EndStateDeviation(const RigidBody& body, const NodeState& node,
                               const NodeState& trim);

// How a two-point problem's linearization carries a defect at its start
// along the grid (docs/method.md section 11.2): the responses of the
// Newton system J dx = e to a unit defect e in each row of element 1's
// momentum equations (a)-(b); at each node the singular values
// sigma_1 >= sigma_2 >= sigma_3 of their attitude parts (3 x rows). rates:
// the least-squares slopes of ln sigma_i against t_j from node 2 to the
// end, or to where sigma_1 has grown by kGrowthGuard (beyond which the
// rounding of the largest swamps the others); directions: the attitude
// directions of the sigma_i there (rows, in the body axes of that node: the
// modes turn with the body); unstable: how many have grown there to more than
// kUnstableGrowth times sigma_1 at node 2. On the initial-value form these are
// the zero dynamics' unstable attitude directions (a saddle's lambda T, lambda
// its unstable eigenvalue), which the split form conditions at the end. ok
// false if J cannot be factored.
constexpr double kUnstableGrowth = 100;
constexpr double kGrowthGuard = 1e12;
struct BoundaryGrowth {
  bool ok = false;
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();  // [1/s]
  Eigen::Matrix3d directions = Eigen::Matrix3d::Identity();
  int unstable = 0;
  double rate = 0;          // rates[0]
  double log10_factor = 0;  // log10 e^(rate T)
  Eigen::MatrixXd UnstableDirections() const {
    return directions.topRows(unstable);
  }
};
BoundaryGrowth MeasureBoundaryGrowth(
    ceres::Problem* problem, const Trajectory& trajectory,
    ceres::ResidualBlockId first_element_momentum);

}  // namespace ifd

#endif  // IFD_PERIODIC_BOUNDARY_CONDITIONS_H_
