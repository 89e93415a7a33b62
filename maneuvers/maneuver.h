// A maneuver: a name, a period, the prescribed motion (ReferenceMotion, which
// seeds the trims) and the constraints that pose the periodic problem
// (docs/method.md section 5). In the nominal case the constraints add
// exactly kNumControls = 4 equations per element and node, one per control;
// the problem assembly checks the count.
//
// Adding a maneuver: its reference motion and a factory (one .h/.cc pair
// here), one row in registry.cc, one test; or, from a user's project, any
// Maneuver built from a ReferenceMotion and Constraints.
#ifndef IFD_MANEUVERS_MANEUVER_H_
#define IFD_MANEUVERS_MANEUVER_H_

#include <memory>
#include <string>
#include <vector>

#include "ceres/cost_function.h"
#include "ifd/core/rigid_body.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/maneuvers/reference_motion.h"

namespace ifd {

// How the ends of the maneuver are posed (docs/method.md section 11). A
// periodic maneuver closes on itself: node n+1 is node 1 in attitude and
// momenta. A two-point maneuver runs from trim A (the trim at t = 0) to
// trim B (the trim at t = T) on n+1 distinct nodes, with 12 boundary
// conditions: x_1 held and, in the split form, the rest of trim A at node 1
// except the rates that the constraints leave free, and trim B's attitude at
// node n+1 where the constraints do not prescribe it; in the initial-value
// form the whole of trim A at node 1 and nothing at the end. The soft form
// of a two-point maneuver holds both end states exactly.
enum class BoundaryForm { kPeriodic, kSplit, kInitialValue };

// "periodic", "split", "initial_value".
const char* BoundaryFormName(BoundaryForm form);

// Why a periodic maneuver cannot close up to the heading change dpsi
// [rad] ("" if it can): at 180 deg (mod 360) the alternating mode of the
// boundary momenta, (-1)^n c = R_3(dpsi) c, closes in the horizontal for
// odd n (docs/method.md section 11.6).
std::string HeadingChangeSingularity(double dpsi);

class Maneuver {
 public:
  Maneuver(std::string name, double period,
           std::unique_ptr<ReferenceMotion> reference);

  const std::string& name() const { return name_; }
  double period() const { return period_; }  // T [s] (or its first guess)

  // An unknown period (docs/method.md section 4.3): period() is the first
  // guess, the period is an unknown of the periodic problem, and the
  // constraints need one more equation (a phase condition) to fix it. Their
  // laws of t are then laws of the phase: evaluated at s T_0 for the node
  // (or element) at the fraction s of the period, whatever T is found.
  bool period_unknown() const { return period_unknown_; }
  void SetPeriodUnknown(bool unknown) { period_unknown_ = unknown; }
  const ReferenceMotion& reference() const { return *reference_; }

  // The ends (default: periodic). A two-point maneuver has a known period
  // (its duration T).
  BoundaryForm boundary() const { return boundary_; }
  void set_boundary(BoundaryForm form) { boundary_ = form; }
  bool periodic() const { return boundary_ == BoundaryForm::kPeriodic; }
  // A periodic maneuver up to a heading change (docs/method.md section
  // 11.6): node n+1 is node 1 turned by heading_change [rad] about the
  // vertical (0: plain periodic). Then the n+1 nodes are distinct blocks
  // closed by RotatedClosureResidual.
  double heading_change() const { return heading_change_; }
  void set_heading_change(double dpsi) { heading_change_ = dpsi; }
  // Whether node n+1 is the same block as node 1 (periodic, no heading
  // change).
  bool closes_on_itself() const { return periodic() && heading_change_ == 0; }

  // The constraints, in the order they are added to the problem.
  void AddConstraint(std::unique_ptr<Constraint> constraint);
  const std::vector<std::unique_ptr<Constraint>>& constraints() const {
    return constraints_;
  }

  // Limits and the soft form (maneuver files; default: nominal, no limits).
  const Specification& specification() const { return specification_; }
  void set_specification(const Specification& s) { specification_ = s; }

  // The trim's piloting condition at time t: the residual of the (first)
  // constraint that gives one, or nullptr if none does.
  ceres::CostFunction* CreatePilotingResidual(double t,
                                              const Scales& scales) const;

 private:
  std::string name_;
  double period_;
  bool period_unknown_ = false;
  BoundaryForm boundary_ = BoundaryForm::kPeriodic;
  double heading_change_ = 0;
  std::unique_ptr<ReferenceMotion> reference_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  Specification specification_;
};

}  // namespace ifd

#endif  // IFD_MANEUVERS_MANEUVER_H_
