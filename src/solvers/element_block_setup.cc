// The set-up of newton_block's element-block system: the periodic
// problem's residual blocks classified into one group per element, each
// group's terms with their columns and rows (src/solvers/
// element_block_system.h).
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "glog/logging.h"
#include "ifd/core/trajectory.h"
#include "ifd/solvers/element_block_system.h"

namespace ifd {
namespace internal {

ElementBlockSystem::Where ElementBlockSystem::Locate(
    const double* block) const {
  const Trajectory& traj = *trajectory_;
  const double* element_base = traj.elements[0].data();
  const std::ptrdiff_t e = block - element_base;
  if (e >= 0 && e < static_cast<std::ptrdiff_t>(n_) * kElementSize &&
      e % kElementSize == 0) {
    return {kElement, static_cast<int>(e / kElementSize)};
  }
  const NodeMember m = FindNodeMember(traj, block);
  if (m.node < 0) return {kNone, -1};
  if (m.part == NodePart::kPosition) return {kPosition, m.node};
  if (m.node == n_) return {kNone, -1};  // node n's are node 0's
  return {m.part == NodePart::kAttitude ? kAttitude : kMomenta, m.node};
}

int ElementBlockSystem::ColumnIn(int i, const Where& w) const {
  const int next = (i + 1) % n_;
  if (w.kind == kElement) return w.index == i ? C::kElement : -2;
  if (w.kind == kPosition) {
    if (w.index == 0) return i == 0 ? -1 : -2;
    if (w.index == i) return C::kNode + C::kPosition;
    if (w.index == i + 1) return C::kNextNode + C::kPosition;
    return -2;
  }
  const int offset = w.kind == kAttitude ? C::kAttitude : C::kMomenta;
  if (w.index == i) return C::kNode + offset;
  if (w.index == next) return C::kNextNode + offset;
  return -2;
}

bool ElementBlockSystem::CheckProblemBlocks(ceres::Problem* problem,
                                            std::string* reason) {
  std::vector<double*> blocks;
  problem->GetParameterBlocks(&blocks);
  // Every grid block once: e_i, q_i, pb_i for i < n and x_0..x_n.
  if (static_cast<int>(blocks.size()) != 4 * n_ + 1) {
    *reason = "the problem has parameter blocks that are not the grid's";
    return false;
  }
  for (double* block : blocks) {
    const Where w = Locate(block);
    if (w.kind == kNone) {
      *reason = "a parameter block is not one of the grid's";
      return false;
    }
    const bool held = w.kind == kPosition && w.index == 0;
    if (problem->IsParameterBlockConstant(block) != held) {
      *reason = held ? "x_0 (the translation gauge) is not held"
                     : "a parameter block other than x_0 is held";
      return false;
    }
    const ceres::Manifold* manifold = problem->GetManifold(block);
    if (w.kind == kAttitude) {
      if (dynamic_cast<const ceres::QuaternionManifold*>(manifold) == nullptr) {
        *reason = "an attitude is not on ceres::QuaternionManifold";
        return false;
      }
      quaternion_manifold_ = manifold;
    } else if (manifold != nullptr) {
      *reason = "a block other than the attitudes has a manifold";
      return false;
    }
  }
  return true;
}

bool ElementBlockSystem::MakeTerm(int i, const ResidualLookup& lookup,
                                  ceres::ResidualBlockId id,
                                  ResidualBlockView* view, Term* term) const {
  lookup(id, view);
  const std::vector<double*>& parameters = view->parameters;
  term->cost = view->cost;
  if (term->cost->num_residuals() > kGroupRows) return false;
  term->num_residuals = static_cast<int8_t>(term->cost->num_residuals());
  if (static_cast<int>(parameters.size()) > kMaxBlocks) return false;
  term->num_parameters = static_cast<int8_t>(parameters.size());
  for (int p = 0; p < term->num_parameters; ++p) {
    const Where w = Locate(parameters[p]);
    term->parameters[p] = parameters[p];
    term->column[p] = static_cast<int8_t>(ColumnIn(i, w));
    term->size[p] = static_cast<int8_t>(term->cost->parameter_block_sizes()[p]);
    term->quaternion[p] = w.kind == kAttitude;
    if (term->column[p] == -2) return false;
  }
  return true;
}

bool ElementBlockSystem::GroupConstraints(const PeriodicStructure& s,
                                          const ResidualLookup& lookup,
                                          GroupedIds* constraints,
                                          std::vector<int>* count,
                                          std::string* reason) const {
  std::vector<ceres::ResidualBlockId> element_ids;
  element_ids.reserve(4 * static_cast<size_t>(n_));
  for (const ElementEquationIds& e : *s.element_equations) {
    for (ceres::ResidualBlockId id :
         {e.momentum, e.position, e.rotation, e.angular}) {
      if (id == nullptr) {
        *reason = "the element equations do not match the grid";
        return false;
      }
      element_ids.push_back(id);
    }
  }
  std::sort(element_ids.begin(), element_ids.end());
  std::vector<ceres::ResidualBlockId> ids;
  if (s.problem != nullptr) {
    s.problem->GetResidualBlocks(&ids);
  } else {
    ids.resize(s.listed->blocks().size());
    for (size_t k = 0; k < ids.size(); ++k) ids[k] = s.listed->IdOf(k);
  }
  constraints->reserve(ids.size() - std::min(ids.size(), element_ids.size()));
  count->assign(n_, kElementTerms);
  ResidualBlockView view;
  for (ceres::ResidualBlockId id : ids) {
    if (std::binary_search(element_ids.begin(), element_ids.end(), id)) {
      continue;
    }
    lookup(id, &view);
    // The group: the element's, else the node's (a position alone: the
    // group that has it as node i+1).
    int group = -1;
    bool positions_only = true;
    int node = -1;
    bool one_node = true;
    for (double* p : view.parameters) {
      const Where w = Locate(p);
      if (w.kind == kElement) group = w.index;
      if (w.kind != kPosition) positions_only = false;
      if (node >= 0 && w.index != node) one_node = false;
      node = w.index;
    }
    if (group < 0) {
      if (view.parameters.empty() || !one_node) {
        *reason = "a constraint spans more than one node and no element";
        return false;
      }
      group = positions_only ? node - 1 : node;
      if (group < 0 || group >= n_) {
        *reason = "a constraint acts on the held position x_0 alone";
        return false;
      }
    }
    constraints->emplace_back(id, group);
    ++(*count)[group];
  }
  return true;
}

bool ElementBlockSystem::FillTerms(const PeriodicStructure& s,
                                   const ResidualLookup& lookup,
                                   const GroupedIds& constraints,
                                   std::vector<int> count,
                                   std::string* reason) {
  group_begin_.assign(n_ + 1, 0);
  for (int i = 0; i < n_; ++i) {
    group_begin_[i + 1] = group_begin_[i] + count[i];
  }
  terms_.assign(group_begin_[n_], Term());
  ResidualBlockView view;
  for (int i = 0; i < n_; ++i) {
    const ElementEquationIds& e = (*s.element_equations)[i];
    int k = group_begin_[i];
    for (ceres::ResidualBlockId id :
         {e.momentum, e.position, e.rotation, e.angular}) {
      if (!MakeTerm(i, lookup, id, &view, &terms_[k++])) {
        *reason = "the element equations do not match the grid";
        return false;
      }
    }
    count[i] = kElementTerms;  // now the next free slot of the group
  }
  for (const auto& [id, group] : constraints) {
    if (!MakeTerm(group, lookup, id, &view,
                  &terms_[group_begin_[group] + count[group]++])) {
      *reason = "a constraint spans more than one element and its two nodes";
      return false;
    }
  }
  return true;
}

bool ElementBlockSystem::AssignRows(std::string* reason) {
  for (int i = 0; i < n_; ++i) {
    const int begin = group_begin_[i];
    int row = 0;
    for (int k = begin; k < group_begin_[i + 1]; ++k) {
      terms_[k].row = static_cast<int8_t>(row);
      row += terms_[k].num_residuals;
    }
    if (terms_[begin + 3].row + terms_[begin + 3].num_residuals !=
        kElementEquationRows) {
      *reason = "the element equations do not have 21 rows";
      return false;
    }
    if (row != kGroupRows) {
      *reason = "element " + std::to_string(i) + " gets " +
                std::to_string(row) +
                " rows (equations and constraints), not 25";
      return false;
    }
  }
  return true;
}

bool ElementBlockSystem::Init(const PeriodicStructure& s, std::string* reason) {
  const Trajectory& traj = *trajectory_;
  if (static_cast<int>(traj.nodes.size()) != n_ + 1 || n_ < 3) {
    *reason = "the trajectory is not a periodic grid";
    return false;
  }
  // A ceres::Problem's parameter blocks must be the grid's, with the
  // layout above; a listed problem has that layout by construction.
  if (s.problem != nullptr) {
    if (!CheckProblemBlocks(s.problem, reason)) return false;
  } else {
    CHECK(s.listed != nullptr) << "a periodic structure without a problem";
    quaternion_manifold_ = &own_quaternion_;
  }
  if (s.element_equations == nullptr ||
      static_cast<int>(s.element_equations->size()) != n_) {
    *reason = "the element equations are not listed";
    return false;
  }
  const ResidualLookup lookup =
      s.problem != nullptr ? LookupIn(*s.problem) : s.listed->Lookup();
  // The constraints' groups first (in the order added), then every term
  // written in place, then the rows.
  GroupedIds constraints;
  std::vector<int> count;
  return GroupConstraints(s, lookup, &constraints, &count, reason) &&
         FillTerms(s, lookup, constraints, count, reason) && AssignRows(reason);
}

}  // namespace internal
}  // namespace ifd
