#include "ifd/periodic/least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "ceres/manifold.h"
#include "glog/logging.h"
#include "ifd/core/text.h"
#include "ifd/residuals/constraints/fixed_control_residual.h"
#include "ifd/residuals/soft/control_rate_residual.h"
#include "ifd/residuals/soft/weighted_residual.h"

namespace ifd {
bool AddSpecifiedConstraints(const std::vector<const Constraint*>& constraints,
                             const Specification* soft, const Scales& scales,
                             double dt, ConstraintBuilder* builder,
                             std::vector<OutputBlocks>* outputs,
                             std::string* error) {
  outputs->clear();
  for (size_t c = 0; c < constraints.size(); ++c) {
    OutputBlocks out;
    out.name = constraints[c]->name();
    out.unit = FindSoftFormUnit(out.name);
    if (soft != nullptr && out.unit == nullptr) {
      *error = "constraint " + out.name +
               " has no soft form (no reference unit for its output); the "
               "soft form takes: " +
               SoftFormTypes();
      return false;
    }
    const double unit =
        out.unit != nullptr ? out.unit->residual_unit(scales, dt) : 1.0;
    out.reference = out.unit != nullptr ? out.unit->default_reference : 1.0;
    if (soft != nullptr && c < soft->references.size() &&
        soft->references[c] != 0.0) {
      out.reference = soft->references[c];
    }
    if (!(out.reference > 0.0) || !std::isfinite(out.reference)) {
      *error = "constraint " + out.name + ": the reference " +
               FormatNumber(out.reference) + " must be positive";
      return false;
    }
    double weight = 1.0;
    if (soft != nullptr) {
      weight = unit / out.reference;
      out.si_per_residual = out.reference;
    } else {
      out.si_per_residual = unit;
    }
    const size_t first = builder->blocks().size();
    builder->set_weight(weight);
    constraints[c]->AddTo(builder);
    builder->set_weight(1.0);
    out.blocks.assign(builder->blocks().begin() + first,
                      builder->blocks().end());
    outputs->push_back(std::move(out));
  }
  return true;
}

void AddControlRegularization(const Specification& soft,
                              const Trajectory& start,
                              ConstraintBuilder* builder) {
  for (int k = 0; k < kNumControls; ++k) {
    const double ref = soft.regularization[k];
    if (!(ref > 0.0)) continue;
    builder->set_weight(1.0 / ref);
    for (int i = 0; i < builder->num_elements(); ++i) {
      builder->AddOnElement(
          i, FixedControlResidual::Create(k, start.controls(i)[k]));
    }
    builder->set_weight(1.0);
  }
  const int n = builder->num_elements();
  for (int k = 0; k < kNumControls; ++k) {
    const double rate = soft.rate_regularization[k];
    if (!(rate > 0.0)) continue;
    for (int i = 0; i < n; ++i) {
      const int next = (i + 1) % n;
      // Mid-times dt apart; across the period's end the same by
      // periodicity.
      const double t = builder->t()[i], t1 = builder->t()[i + 1];
      const double t2 = next > i ? builder->t()[next + 1] : t1 + (t1 - t);
      const double dt = 0.5 * (t2 - t);
      builder->Add(ControlRateResidual::Create(k, dt, rate),
                   {builder->element(i), builder->element(next)});
    }
  }
}

void HoldControls(const ControlHolds& holds, Trajectory* trajectory,
                  ceres::Problem* problem, std::vector<BlockScales>* scales) {
  std::map<const double*, BlockScales*> by_block;
  for (BlockScales& b : *scales) by_block[b.block] = &b;
  for (int i = 0; i < trajectory->num_elements(); ++i) {
    std::vector<int> constant;
    for (int k = 0; k < kNumControls; ++k) {
      if (holds[i][k] != 0) constant.push_back(ElementLayout::kDelta + k);
    }
    if (constant.empty()) continue;
    double* block = trajectory->elements[i].data();
    problem->SetManifold(
        block, new ceres::SubsetManifold(ElementLayout::kSize, constant));
    const auto it = by_block.find(block);
    if (it == by_block.end()) continue;
    std::vector<double>& tangent = it->second->tangent;
    for (auto k = constant.rbegin(); k != constant.rend(); ++k) {
      tangent.erase(tangent.begin() + *k);
    }
  }
}

ControlBounds BoundsOf(const AircraftModel& model,
                       const std::array<bool, kNumControls>& limits) {
  ControlBounds b;
  for (int k = 0; k < kNumControls; ++k) {
    b.on[k] = limits[k];
    b.lower[k] = model.controls()[k].lower;
    b.upper[k] = model.controls()[k].upper;
  }
  return b;
}

int HoldViolations(const ControlBounds& bounds, Trajectory* trajectory,
                   ControlHolds* holds) {
  int held = 0;
  for (int i = 0; i < trajectory->num_elements(); ++i) {
    for (int k = 0; k < kNumControls; ++k) {
      if (!bounds.on[k]) continue;
      double& value = trajectory->elements[i][ElementLayout::kDelta + k];
      int& side = (*holds)[i][k];
      if (side != 0) {
        value = side > 0 ? bounds.upper[k] : bounds.lower[k];
      } else if (value > bounds.upper[k]) {
        value = bounds.upper[k];
        side = 1;
        ++held;
      } else if (value < bounds.lower[k]) {
        value = bounds.lower[k];
        side = -1;
        ++held;
      }
    }
  }
  return held;
}

int ReleaseHolds(const std::vector<Eigen::Vector4d>& gradient,
                 ControlHolds* holds) {
  int released = 0;
  for (size_t i = 0; i < holds->size(); ++i) {
    for (int k = 0; k < kNumControls; ++k) {
      const int side = (*holds)[i][k];
      if (side != 0 && side * gradient[i][k] > 0.0) {
        (*holds)[i][k] = 0;
        ++released;
      }
    }
  }
  return released;
}

std::vector<OutputDeviation> EvaluateOutputDeviations(
    const ResidualLookup& lookup, const Trajectory& trajectory,
    const std::vector<OutputBlocks>& outputs) {
  // The time of a residual block from its first parameter block: an element
  // (its mid-time) or a node's attitude or position (0 otherwise), located
  // by address in the trajectory's arrays.
  const int n = trajectory.num_elements();
  auto time_of = [&](const double* block) {
    if (block == nullptr || n == 0) return 0.0;
    const std::ptrdiff_t e = block - trajectory.elements[0].data();
    if (e >= 0 && e < static_cast<std::ptrdiff_t>(n) * ElementLayout::kSize &&
        e % ElementLayout::kSize == 0) {
      const int i = static_cast<int>(e / ElementLayout::kSize);
      return 0.5 * (trajectory.t[i] + trajectory.t[i + 1]);
    }
    const NodeMember m = FindNodeMember(trajectory, block);
    return m.node >= 0 && m.part != NodePart::kMomenta ? trajectory.t[m.node]
                                                       : 0.0;
  };
  std::vector<OutputDeviation> result;
  std::vector<double> r;
  for (const OutputBlocks& out : outputs) {
    OutputDeviation d;
    d.name = out.name;
    if (out.unit != nullptr) {
      d.display_unit = out.unit->display_unit;
      d.display_scale = out.unit->display_scale;
    }
    d.reference = out.reference;
    double sum2 = 0;
    ResidualBlockView view;
    for (ceres::ResidualBlockId id : out.blocks) {
      lookup(id, &view);
      r.assign(view.cost->num_residuals(), 0.0);
      double norm = std::numeric_limits<double>::infinity();
      if (view.cost->Evaluate(view.parameters.data(), r.data(), nullptr)) {
        double s = 0;
        for (double v : r) s += v * v;
        norm = std::sqrt(s) * out.si_per_residual;
      }
      d.t.push_back(
          time_of(view.parameters.empty() ? nullptr : view.parameters[0]));
      d.value.push_back(norm);
      d.max = std::max(d.max, norm);
      sum2 += norm * norm;
    }
    if (!d.value.empty()) d.rms = std::sqrt(sum2 / d.value.size());
    result.push_back(std::move(d));
  }
  return result;
}

std::vector<ControlLimitUse> FindControlLimitUse(
    const AircraftModel& model, const std::array<bool, kNumControls>& limits,
    const Trajectory& trajectory) {
  std::vector<ControlLimitUse> use(kNumControls);
  const int n = trajectory.num_elements();
  for (int k = 0; k < kNumControls; ++k) {
    const ControlInfo& c = model.controls()[k];
    ControlLimitUse& u = use[k];
    u.applied = limits[k] && c.limited();
    u.lower = c.lower;
    u.upper = c.upper;
    u.on_limit.assign(n, false);
    if (!u.applied) continue;
    const double span =
        std::isfinite(c.upper - c.lower) ? c.upper - c.lower : 1.0;
    const double tolerance = 1e-9 * span;
    for (int i = 0; i < n; ++i) {
      const double value = trajectory.controls(i)[k];
      if (value <= c.lower + tolerance) {
        u.seconds_on_lower += trajectory.dt(i);
        u.on_limit[i] = true;
      } else if (value >= c.upper - tolerance) {
        u.seconds_on_upper += trajectory.dt(i);
        u.on_limit[i] = true;
      }
    }
  }
  return use;
}

double DynamicsResidualMaxNorm(
    const ResidualLookup& lookup,
    const std::vector<ceres::ResidualBlockId>& element_blocks) {
  double max_norm = 0;
  std::vector<double> r;
  ResidualBlockView view;
  for (ceres::ResidualBlockId id : element_blocks) {
    lookup(id, &view);
    r.assign(view.cost->num_residuals(), 0.0);
    if (!view.cost->Evaluate(view.parameters.data(), r.data(), nullptr)) {
      return std::numeric_limits<double>::infinity();
    }
    for (double v : r) max_norm = std::max(max_norm, std::abs(v));
  }
  return max_norm;
}

}  // namespace ifd
