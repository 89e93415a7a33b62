// The node-block layout of the periodic problem on Ceres: fewer,
// larger parameter blocks for the Schur elimination of the default solver.
//
//   element i   [v, omega, h, delta] (13), as in src/element/time_element.h;
//   node j      [q, pb, x] (13 ambient, 12 tangent: attitude, momenta,
//               position) for the distinct nodes j = 0..n-1, on
//               ceres::ProductManifold<QuaternionManifold,
//               EuclideanManifold<9>>; node 0's position x_0 (the
//               translation gauge) is held by a SubsetManifold in the
//               product (tangent 9);
//   x_n         the one position without a twin (3).
//
// Each element's rows then touch its element block and two node blocks
// (and x_n for the last), instead of up to six attitude, momenta and
// position blocks: the reduced Schur system has 12 x 12 blocks, three
// pairs per element instead of 21 (measured in docs/performance.md).
//
// The residual functors keep their own blocks (q, pb, x): NodeBlockResidual
// evaluates a cost function written on them on the node blocks that hold
// them (its Jacobian columns scattered into the node block's), so every
// equation stays in its own header. NodeState keeps q, pb, x contiguous in
// that order for this (src/core/trajectory.h).
#ifndef IFD_PERIODIC_NODE_BLOCKS_H_
#define IFD_PERIODIC_NODE_BLOCKS_H_

#include <vector>

#include "ceres/cost_function.h"
#include "ceres/problem.h"
#include "ifd/core/trajectory.h"
#include "ifd/model/aircraft_model.h"
#include "ifd/solvers/solver_util.h"

namespace ifd {

// Ambient size of a node block.
constexpr int kNodeBlockSize = 13;

// Adds the layout's parameter blocks (elements, nodes 0..n-1, x_n) of the
// periodic trajectory to `problem` (which takes the manifolds).
void AddNodeBlocks(Trajectory* trajectory, ceres::Problem* problem);

// Adds `cost`, written on the trajectory's own blocks `blocks` (elements,
// attitudes, momenta, positions as BlocksOfElement gives them for a
// periodic grid; any other block, such as an unknown period, as it is), to
// a problem laid out by AddNodeBlocks. The problem takes `cost` (wrapped in
// a NodeBlockResidual where a block lies inside a node block).
ceres::ResidualBlockId AddOnNodeBlocks(const Trajectory& trajectory,
                                       ceres::CostFunction* cost,
                                       const std::vector<double*>& blocks,
                                       ceres::Problem* problem);

// The step test's scales of the layout: PeriodicStepScales's, per node
// block [attitude, momenta, position] (node 0 without its held position).
std::vector<BlockScales> NodeBlockStepScales(const Trajectory& trajectory,
                                             const AircraftModel& model);

}  // namespace ifd

#endif  // IFD_PERIODIC_NODE_BLOCKS_H_
