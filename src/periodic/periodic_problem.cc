#include "ifd/periodic/periodic_problem.h"

#include <sstream>

#include "glog/logging.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/periodic/boundary_conditions.h"
#include "ifd/periodic/node_blocks.h"
#include "ifd/periodic/periodic_scales.h"
#include "ifd/periodic/problem_checks.h"
#include "ifd/residuals/dynamics/rotated_closure_residual.h"

namespace ifd {

PeriodicProblem::PeriodicProblem(Trajectory* trajectory)
    : trajectory_(trajectory) {}

ResidualAdder PeriodicProblem::AddBlocks(ProblemLayout layout) {
  layout_ = layout;
  Trajectory* trajectory = trajectory_;
  ceres::Problem& problem = problem_;
  // Translation gauge: x_1 is held (at the prescribed x(t_1), or the origin);
  // in the node-block layout by node 1's manifold, in the listed one by
  // ListedParameterBlocks.
  if (layout == ProblemLayout::kNodeBlocks) {
    AddNodeBlocks(trajectory, &problem);
    return [trajectory, &problem](ceres::CostFunction* cost,
                                  const std::vector<double*>& blocks) {
      return AddOnNodeBlocks(*trajectory, cost, blocks, &problem);
    };
  }
  if (layout == ProblemLayout::kListed) {
    ResidualList* list = &listed_;
    return
        [list](ceres::CostFunction* cost, const std::vector<double*>& blocks) {
          return list->Add(cost, blocks);
        };
  }
  AddTrajectoryBlocks(trajectory, shared_closure_, nullptr, &problem);
  problem.SetParameterBlockConstant(trajectory->nodes[0].x.data());
  return ResidualAdder();
}

void PeriodicProblem::AddPeriodBlock(bool unknown) {
  // An unknown period: one more parameter block, started at the grid's span
  // and kept positive (a bound far from any solution: it only stops a wild
  // first step from flipping time).
  period_unknown_ = unknown;
  period_ = trajectory_->t.back() - trajectory_->t.front();
  CHECK_GT(period_, 0.0);
  double* period = period_block();
  if (period != nullptr) {
    problem_.AddParameterBlock(period, 1);
    problem_.SetParameterLowerBound(period, 0, 1e-3 * period_);
  }
}

bool PeriodicProblem::AddConstraints(const AircraftModel& model,
                                     const Maneuver& maneuver, bool soft,
                                     const Trajectory* regularization_start,
                                     const ResidualAdder& add, int* equations,
                                     std::string* names, std::string* error) {
  const int n = trajectory_->num_elements();
  const double* period = period_unknown_ ? &period_ : nullptr;
  // With an unknown period the constraints' laws are laws of the phase, on
  // the maneuver's first-guess period.
  ConstraintBuilder builder(trajectory_, model.scales(), &problem_,
                            period != nullptr ? maneuver.period() : 0.0,
                            periodic_);
  builder.set_adder(add);
  std::vector<std::string> kinds;
  std::vector<const Constraint*> constraints;
  for (const std::unique_ptr<Constraint>& constraint : maneuver.constraints()) {
    constraints.push_back(constraint.get());
    kinds.push_back(constraint->name());
  }
  *names = Join(kinds);
  // The constraints as equations or weighted residuals and the
  // regularization (src/periodic/least_squares.h).
  const Specification& spec = maneuver.specification();
  if (!AddSpecifiedConstraints(constraints, soft ? &spec : nullptr,
                               model.scales(), maneuver.period() / n, &builder,
                               &outputs_, error)) {
    return false;
  }
  if (soft) {
    const Trajectory* reference =
        regularization_start != nullptr &&
                regularization_start->num_elements() == n
            ? regularization_start
            : trajectory_;
    AddControlRegularization(spec, *reference, &builder);
  }
  soft_blocks_ = builder.blocks();
  *equations = builder.equations();
  return true;
}

std::string PeriodicProblem::CountMessage(const Maneuver& maneuver,
                                          int equations,
                                          const std::string& names) const {
  const int n = trajectory_->num_elements();
  const bool period = period_unknown_;
  const int needed = kNumControls * n + (period ? 1 : 0);
  std::ostringstream message;
  if (!periodic_) {
    message << "maneuver " << maneuver.name() << " adds " << equations
            << " constraint equations for " << n << " elements and " << n + 1
            << " nodes (" << (names.empty() ? "no constraints" : names)
            << ") and " << boundary_rows_ << " boundary conditions of the "
            << BoundaryFormName(boundary_form_)
            << " form besides the held x_1; a two-point problem needs "
            << kNumControls << " x " << n << " + 9 = " << needed + 9
            << " in all (" << kNumControls
            << " per element and node, one per control, and the ends' 9)";
    return message.str();
  }
  message << "maneuver " << maneuver.name() << " adds " << equations
          << " constraint equations for " << n << " elements ("
          << (names.empty() ? "no constraints" : names)
          << "); a periodic problem needs exactly " << kNumControls
          << " per element and node (one per control)";
  if (period) {
    message << " and one more for the unknown period (a phase condition), "
               "i.e. "
            << kNumControls << " x " << n << " + 1 = " << needed;
  } else {
    message << ", i.e. " << needed;
  }
  return message.str();
}

std::unique_ptr<PeriodicProblem> PeriodicProblem::Create(
    const AircraftModel& model, const Maneuver& maneuver,
    Trajectory* trajectory, std::string* error, bool soft,
    const Trajectory* regularization_start, ProblemLayout layout,
    const TwoPointForm* two_point) {
  std::unique_ptr<PeriodicProblem> periodic(new PeriodicProblem(trajectory));
  const int n = trajectory->num_elements();
  CHECK_EQ(static_cast<int>(trajectory->nodes.size()), n + 1);
  CHECK(layout != ProblemLayout::kListed ||
        (!soft && !maneuver.period_unknown()))
      << "the listed layout is for the nominal form with a known period";
  periodic->periodic_ = maneuver.periodic();
  periodic->shared_closure_ = maneuver.closes_on_itself();
  CHECK(periodic->shared_closure_ || layout == ProblemLayout::kTrajectory)
      << "two-point and heading-change problems use the trajectory's own "
         "blocks";
  CHECK(periodic->periodic_ || !maneuver.period_unknown())
      << "a two-point problem has a known duration";
  if (!periodic->shared_closure_ && periodic->periodic_ &&
      !CheckHeadingChange(maneuver.heading_change(), n, error)) {
    return nullptr;
  }
  const ResidualAdder add = periodic->AddBlocks(layout);
  periodic->AddPeriodBlock(maneuver.period_unknown());
  double* period = periodic->period_block();
  periodic->element_equations_ =
      AddAllElementEquations(model, trajectory, periodic->shared_closure_,
                             &periodic->problem_, period, add);
  int equations = 0;
  std::string names;
  if (!periodic->AddConstraints(model, maneuver, soft, regularization_start,
                                add, &equations, &names, error)) {
    return nullptr;
  }
  int needed = kNumControls * n + (period != nullptr ? 1 : 0);
  if (periodic->periodic_ && !periodic->shared_closure_) {
    // Node n+1 is node 1 turned by the heading change: 9 closure rows.
    NodeState& first = trajectory->nodes[0];
    NodeState& last = trajectory->nodes[n];
    periodic->boundary_blocks_.push_back(periodic->problem_.AddResidualBlock(
        RotatedClosureResidual::Create(maneuver.heading_change(),
                                       model.scales()),
        nullptr, first.q.data(), first.pb.data(), last.q.data(),
        last.pb.data()));
    periodic->boundary_rows_ = 9;
    equations += 9;
    needed += 9;
  } else if (!periodic->periodic_) {
    // The ends of a two-point problem: the trims of the tentative solution
    // (regularization_start), or the trajectory's own ends.
    const Trajectory& ends = regularization_start != nullptr &&
                                     regularization_start->num_elements() == n
                                 ? *regularization_start
                                 : *trajectory;
    const TwoPointForm form = two_point != nullptr
                                  ? *two_point
                                  : TwoPointForm{maneuver.boundary(), nullptr};
    periodic->boundary_form_ = form.form;
    periodic->boundary_blocks_ = AddBoundaryConditions(
        model, form, soft, ends, periodic->soft_blocks_, trajectory,
        &periodic->problem_, &periodic->boundary_rows_);
    equations += periodic->boundary_rows_;
    needed += 9;
  }
  if (!soft && equations != needed) {
    *error = periodic->CountMessage(maneuver, equations, names);
    return nullptr;
  }
  return periodic;
}

std::vector<BlockScales> PeriodicProblem::StepScales(
    const AircraftModel& model) const {
  return layout_ == ProblemLayout::kNodeBlocks
             ? NodeBlockStepScales(*trajectory_, model)
             : PeriodicStepScales(*trajectory_, model, shared_closure_);
}

ceres::Problem& PeriodicProblem::problem() {
  CHECK(layout_ != ProblemLayout::kListed)
      << "the listed layout has no ceres::Problem";
  return problem_;
}

ResidualLookup PeriodicProblem::lookup() const {
  return layout_ == ProblemLayout::kListed ? listed_.Lookup()
                                           : LookupIn(problem_);
}

std::vector<ParameterBlockInfo> PeriodicProblem::ListedParameterBlocks() const {
  CHECK(layout_ == ProblemLayout::kListed && shared_closure_);
  Trajectory& traj = *trajectory_;
  const int n = traj.num_elements();
  std::vector<ParameterBlockInfo> blocks;
  blocks.reserve(4 * static_cast<size_t>(n) + 1);
  for (ElementVector& e : traj.elements) {
    blocks.push_back({e.data(), nullptr, ElementLayout::kSize, false});
  }
  // As AddTrajectoryBlocks with the cycle closed: node n's attitude and
  // momenta are node 0's; x_0 held.
  for (int j = 0; j < n; ++j) {
    blocks.push_back({traj.nodes[j].q.data(), &quaternion_, 4, false});
    blocks.push_back({traj.nodes[j].pb.data(), nullptr, 6, false});
  }
  for (int j = 0; j <= n; ++j) {
    blocks.push_back({traj.nodes[j].x.data(), nullptr, 3, j == 0});
  }
  return blocks;
}

std::shared_ptr<ceres::ParameterBlockOrdering> PeriodicProblem::MakeOrdering()
    const {
  return MakeSchurOrdering(*trajectory_, problem_);
}

std::vector<ceres::ResidualBlockId> PeriodicProblem::HardBlocks() const {
  std::vector<ceres::ResidualBlockId> ids;
  for (const ElementEquationIds& e : element_equations_) {
    for (ceres::ResidualBlockId id :
         {e.momentum, e.position, e.rotation, e.angular}) {
      if (id != nullptr) ids.push_back(id);
    }
  }
  ids.insert(ids.end(), boundary_blocks_.begin(), boundary_blocks_.end());
  return ids;
}

double PeriodicProblem::DynamicsResidualMaxNorm() const {
  return ifd::DynamicsResidualMaxNorm(lookup(), HardBlocks());
}

void PeriodicProblem::FinishSolution() {
  Trajectory& traj = *trajectory_;
  const int n = traj.num_elements();
  if (period_unknown_) {
    // The grid of the period found: t_j = t_0 + s_j T.
    ScaleGridToPeriod(period_, &traj.t);
  }
  if (shared_closure_) {
    traj.nodes[n].q = traj.nodes[0].q;
    traj.nodes[n].pb = traj.nodes[0].pb;
  }
  MakeQuaternionsContinuous(&traj);
}

}  // namespace ifd
