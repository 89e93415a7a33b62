#include "ifd/periodic/node_blocks.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "ceres/manifold.h"
#include "ceres/product_manifold.h"
#include "glog/logging.h"
#include "ifd/periodic/periodic_scales.h"

namespace ifd {
namespace {

static_assert(offsetof(NodeState, pb) == offsetof(NodeState, q) + 4 * 8 &&
                  offsetof(NodeState, x) == offsetof(NodeState, pb) + 6 * 8,
              "a node's q, pb, x must be contiguous for its node block");
constexpr int kPbOffset = 4;  // within a node block
constexpr int kXOffset = 10;

// Where a block of the trajectory's own layout lies in the node-block
// layout: its block and the offset in it.
struct Place {
  double* block;
  int offset;
  bool in_node;  // block is a node block (offset 0: the attitude itself)
};

Place Locate(const Trajectory& trajectory, double* block) {
  const NodeMember m = FindNodeMember(trajectory, block);
  // x_n (node n) is a block of its own; so are the elements and any block
  // outside the trajectory.
  if (m.node < 0 || m.node == trajectory.num_elements()) {
    return {block, 0, false};
  }
  double* q = const_cast<double*>(trajectory.nodes[m.node].q.data());
  switch (m.part) {
    case NodePart::kAttitude:
      return {q, 0, true};
    case NodePart::kMomenta:
      return {q, kPbOffset, true};
    case NodePart::kPosition:
      return {q, kXOffset, true};
  }
  return {block, 0, false};
}

// A cost function on the trajectory's own blocks evaluated on the blocks
// that hold them: inner parameter k is outer parameter outer_[k] from
// offset_[k] on; the inner Jacobians are scattered into the outer ones
// (the columns of an outer block that no inner block covers are zero).
class NodeBlockResidual final : public ceres::CostFunction {
 public:
  NodeBlockResidual(ceres::CostFunction* inner, std::vector<int> outer,
                    std::vector<int> offset, std::vector<int32_t> outer_sizes)
      : inner_(inner), outer_(std::move(outer)), offset_(std::move(offset)) {
    set_num_residuals(inner->num_residuals());
    *mutable_parameter_block_sizes() = std::move(outer_sizes);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::vector<int32_t>& inner_sizes = inner_->parameter_block_sizes();
    const int num_inner = static_cast<int>(inner_sizes.size());
    constexpr int kMaxInner = 8;
    CHECK_LE(num_inner, kMaxInner);
    std::array<const double*, kMaxInner> inner_parameters{};
    for (int k = 0; k < num_inner; ++k) {
      inner_parameters[k] = parameters[outer_[k]] + offset_[k];
    }
    if (jacobians == nullptr) {
      return inner_->Evaluate(inner_parameters.data(), residuals, nullptr);
    }
    const int rows = num_residuals();
    std::array<double*, kMaxInner> inner_jacobians{};
    int scratch_size = 0;
    for (int k = 0; k < num_inner; ++k) {
      if (jacobians[outer_[k]] != nullptr) {
        scratch_size += rows * inner_sizes[k];
      }
    }
    scratch_.resize(scratch_size);
    double* next = scratch_.data();
    for (int k = 0; k < num_inner; ++k) {
      if (jacobians[outer_[k]] == nullptr) continue;
      inner_jacobians[k] = next;
      next += rows * inner_sizes[k];
    }
    if (!inner_->Evaluate(inner_parameters.data(), residuals,
                          inner_jacobians.data())) {
      return false;
    }
    const std::vector<int32_t>& outer_sizes = parameter_block_sizes();
    for (size_t p = 0; p < outer_sizes.size(); ++p) {
      if (jacobians[p] != nullptr) {
        std::fill(jacobians[p], jacobians[p] + rows * outer_sizes[p], 0.0);
      }
    }
    for (int k = 0; k < num_inner; ++k) {
      if (inner_jacobians[k] == nullptr) continue;
      const int width = outer_sizes[outer_[k]];
      for (int r = 0; r < rows; ++r) {
        const double* src = inner_jacobians[k] + r * inner_sizes[k];
        double* dst = jacobians[outer_[k]] + r * width + offset_[k];
        std::copy(src, src + inner_sizes[k], dst);
      }
    }
    return true;
  }

 private:
  std::unique_ptr<ceres::CostFunction> inner_;
  std::vector<int> outer_, offset_;
  // Ceres evaluates a residual block from one thread at a time.
  mutable std::vector<double> scratch_;
};

}  // namespace

void AddNodeBlocks(Trajectory* trajectory, ceres::Problem* problem) {
  const int n = trajectory->num_elements();
  CHECK_EQ(static_cast<int>(trajectory->nodes.size()), n + 1);
  for (int i = 0; i < n; ++i) {
    problem->AddParameterBlock(trajectory->elements[i].data(),
                               ElementLayout::kSize);
  }
  using Node = ceres::ProductManifold<ceres::QuaternionManifold,
                                      ceres::EuclideanManifold<9>>;
  using HeldNode =
      ceres::ProductManifold<ceres::QuaternionManifold, ceres::SubsetManifold>;
  problem->AddParameterBlock(
      trajectory->nodes[0].q.data(), kNodeBlockSize,
      new HeldNode(ceres::QuaternionManifold(),
                   ceres::SubsetManifold(
                       9, {kXOffset - kPbOffset, kXOffset - kPbOffset + 1,
                           kXOffset - kPbOffset + 2})));
  ceres::Manifold* node = new Node;
  for (int j = 1; j < n; ++j) {
    problem->AddParameterBlock(trajectory->nodes[j].q.data(), kNodeBlockSize,
                               node);
  }
  problem->AddParameterBlock(trajectory->nodes[n].x.data(), 3);
}

ceres::ResidualBlockId AddOnNodeBlocks(const Trajectory& trajectory,
                                       ceres::CostFunction* cost,
                                       const std::vector<double*>& blocks,
                                       ceres::Problem* problem) {
  std::vector<double*> outer_blocks;
  std::vector<int32_t> outer_sizes;
  std::vector<int> outer, offset;
  bool moved = false;
  for (size_t k = 0; k < blocks.size(); ++k) {
    const Place place = Locate(trajectory, blocks[k]);
    moved = moved || place.in_node;
    const auto it =
        std::find(outer_blocks.begin(), outer_blocks.end(), place.block);
    outer.push_back(static_cast<int>(it - outer_blocks.begin()));
    offset.push_back(place.offset);
    if (it == outer_blocks.end()) {
      outer_blocks.push_back(place.block);
      outer_sizes.push_back(place.in_node ? kNodeBlockSize
                                          : cost->parameter_block_sizes()[k]);
    }
  }
  if (!moved) return problem->AddResidualBlock(cost, nullptr, blocks);
  return problem->AddResidualBlock(
      new NodeBlockResidual(cost, outer, offset, outer_sizes), nullptr,
      outer_blocks);
}

std::vector<BlockScales> NodeBlockStepScales(const Trajectory& trajectory,
                                             const AircraftModel& model) {
  const std::vector<BlockScales> own = PeriodicStepScales(trajectory, model);
  const int n = trajectory.num_elements();
  std::vector<BlockScales> scales(own.begin(), own.begin() + n);  // elements
  // PeriodicStepScales's order: per node q, pb, then the positions.
  for (int j = 0; j < n; ++j) {
    const NodeState& node = trajectory.nodes[j];
    CHECK(own[n + 2 * j].block == node.q.data() &&
          own[n + 2 * j + 1].block == node.pb.data() &&
          own[3 * n + j].block == node.x.data())
        << "PeriodicStepScales changed its order";
    BlockScales s;
    s.block = node.q.data();
    s.tangent = own[n + 2 * j].tangent;
    const std::vector<double>& pb = own[n + 2 * j + 1].tangent;
    s.tangent.insert(s.tangent.end(), pb.begin(), pb.end());
    if (j > 0) {
      const std::vector<double>& x = own[3 * n + j].tangent;
      s.tangent.insert(s.tangent.end(), x.begin(), x.end());
    }
    scales.push_back(std::move(s));
  }
  CHECK(own[4 * n].block == trajectory.nodes[n].x.data());
  scales.push_back(own[4 * n]);
  return scales;
}

}  // namespace ifd
