// The discrete trajectory: the unknowns of docs/method.md section 2 on a time
// grid, the common currency of the trim (tentative), inverse and direct
// drivers and of the output files.
#ifndef IFD_CORE_TRAJECTORY_H_
#define IFD_CORE_TRAJECTORY_H_

#include <cstddef>
#include <vector>

#include "Eigen/Core"
#include "ifd/core/notation.h"

namespace ifd {

using ElementVector = Eigen::Matrix<double, ElementLayout::kSize, 1>;
using MomentumVector = Eigen::Matrix<double, MomentumLayout::kSize, 1>;

// State of one node: orientation, boundary momenta, position; contiguous
// in this order (13 doubles from q), the node block of
// src/periodic/node_blocks.h.
struct NodeState {
  Eigen::Vector4d q = Eigen::Vector4d(1, 0, 0, 0);  // q_ib [w, x, y, z]
  MomentumVector pb = MomentumVector::Zero();       // [lb, hb] inertial
  Eigen::Vector3d x = Eigen::Vector3d::Zero();      // inertial [m]
};

// n elements, n+1 nodes. For a periodic solution node n repeats node 0 in
// attitude (as the same rotation; the stored quaternion keeps the sign that
// makes the node sequence continuous) and boundary momenta.
struct Trajectory {
  std::vector<double> t;                // node times, n+1 [s]
  std::vector<ElementVector> elements;  // [v, omega, h, delta], n
  std::vector<NodeState> nodes;         // n+1

  int num_elements() const { return static_cast<int>(elements.size()); }
  double dt(int i) const { return t[i + 1] - t[i]; }
  Eigen::Vector4d controls(int i) const {
    return elements[i].segment<kNumControls>(ElementLayout::kDelta);
  }
};

// Which node's attitude, momenta or position `block` is (by its address in
// trajectory.nodes), for the solvers that regroup the trajectory's blocks
// (src/solvers/newton_block.h, src/periodic/node_blocks.h); node -1: none.
enum class NodePart { kAttitude, kMomenta, kPosition };
struct NodeMember {
  int node = -1;
  NodePart part = NodePart::kAttitude;
};
inline NodeMember FindNodeMember(const Trajectory& trajectory,
                                 const double* block) {
  const char* base = reinterpret_cast<const char*>(trajectory.nodes.data());
  const std::ptrdiff_t bytes = reinterpret_cast<const char*>(block) - base;
  if (bytes < 0 || bytes >= static_cast<std::ptrdiff_t>(
                                trajectory.nodes.size() * sizeof(NodeState))) {
    return {};
  }
  const int j = static_cast<int>(bytes / sizeof(NodeState));
  const NodeState& node = trajectory.nodes[j];
  if (block == node.q.data()) return {j, NodePart::kAttitude};
  if (block == node.pb.data()) return {j, NodePart::kMomenta};
  if (block == node.x.data()) return {j, NodePart::kPosition};
  return {};
}

// Uniform grid of n elements on [0, period].
inline std::vector<double> UniformGrid(double period, int n) {
  std::vector<double> t(n + 1);
  for (int j = 0; j <= n; ++j) t[j] = period * j / n;
  return t;
}

// The grid *t scaled in time about t_0 so that it spans `period`:
// t_j = t_0 + (t_j - t_0) period / (t_n - t_0), the last exactly
// t_0 + period (an unknown period's grid, docs/method.md section 4.3).
inline void ScaleGridToPeriod(double period, std::vector<double>* t) {
  const double t0 = t->front(), span = t->back() - t0;
  for (double& tj : *t) tj = t0 + (tj - t0) * (period / span);
  t->back() = t0 + period;
}

}  // namespace ifd

#endif  // IFD_CORE_TRAJECTORY_H_
