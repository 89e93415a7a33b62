#include "ifd/maneuvers/files/constraint_reader.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ceres/problem.h"
#include "ifd/core/name_table.h"
#include "ifd/core/text.h"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/constraints/constraint_source.h"

namespace ifd {
namespace {

// The keys of a constraint: its type, every parameter of the types of
// maneuver files (in the table's order, once) and the soft form's
// reference (docs/maneuvers.md), a key of every type.
const std::vector<std::string>& ConstraintKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all = {"type"};
    for (const ConstraintKind& kind : ConstraintKinds()) {
      if (!kind.bind) continue;
      for (const std::string& key : kind.parameters) {
        if (std::find(all.begin(), all.end(), key) == all.end()) {
          all.push_back(key);
        }
      }
    }
    all.push_back("reference");
    return all;
  }();
  return keys;
}

// The types of maneuver files (the rows with a binding), for messages.
std::string FileTypes() {
  std::vector<std::string> names;
  for (const ConstraintKind& kind : ConstraintKinds()) {
    if (kind.bind) names.push_back(kind.name);
  }
  return Join(names);
}

// One constraint of the list, its entries `e` (the mapping at `p`, written
// at `item_mark`), as the source its type's binding reads.
class FileConstraintSource final : public ConstraintSource {
 public:
  FileConstraintSource(const ConstraintKind& kind, const YamlEntries& e,
                       const YAML::Mark& item_mark, std::string p,
                       const MotionLaws& motion, const AircraftModel& aircraft,
                       const std::string& file, LawReader* laws,
                       FileConstraints* out)
      : kind_(kind),
        e_(e),
        item_mark_(item_mark),
        p_(std::move(p)),
        motion_(motion),
        aircraft_(aircraft),
        file_(file),
        laws_(*laws),
        r_(*laws->reader()),
        out_(*out) {}

  const std::string& type() const override { return kind_.name; }
  const MotionLaws& motion() const override { return motion_; }
  const AircraftModel& aircraft() const override { return aircraft_; }
  bool Has(const std::string& key) const override { return e_.count(key) > 0; }
  bool Number(const std::string& key, double* value) override {
    YAML::Mark value_mark;
    return r_.ReadNumber(e_, item_mark_, p_, key, value, &value_mark);
  }
  bool String(const std::string& key, std::string* value) override {
    return r_.ReadString(e_, item_mark_, p_, key, value);
  }
  bool NumberOrLaw(const std::string& key, ScalarLawFunction* law) override {
    YAML::Node node;
    ScalarLaw read;
    if (!r_.Find(e_, item_mark_, p_, key, &node) ||
        !laws_.ReadNumberOrLaw(e_.at(key), p_ + "." + key, &read)) {
      return false;
    }
    *law = [read](double t) { return read.At(t).value; };
    return true;
  }
  void Fail(const std::string& key, const std::string& message) override {
    r_.Fail(MarkOf(key), p_ + "." + key, message);
  }
  std::string Where(const std::string& key) const override {
    return file_ + ":" + std::to_string(MarkOf(key).line + 1) + ": " + p_ +
           "." + key;
  }
  void CheckLaw(const std::string& key, ScalarLawFunction law, double lower,
                double upper) override {
    out_.law_checks.push_back(
        {MarkOf(key), p_ + "." + key, &kind_, std::move(law), lower, upper});
  }
  void PrescribePath() override { out_.path_prescribed = true; }

 private:
  // Where `key` is written (the constraint's mapping where it is not).
  YAML::Mark MarkOf(const std::string& key) const {
    const auto it = e_.find(key);
    return it == e_.end() ? item_mark_ : it->second.key_mark;
  }

  const ConstraintKind& kind_;
  const YamlEntries& e_;
  YAML::Mark item_mark_;
  std::string p_;
  const MotionLaws& motion_;
  const AircraftModel& aircraft_;
  const std::string& file_;
  LawReader& laws_;
  YamlReader& r_;
  FileConstraints& out_;
};

// Every key of `e` is the type, the reference or a parameter of `kind`.
bool CheckParameters(const ConstraintKind& kind, const YamlEntries& e,
                     const std::string& p, YamlReader* r) {
  const std::vector<std::string>& params = kind.parameters;
  bool ok = true;
  for (const auto& [key, entry] : e) {
    if (key == "type" || key == "reference" ||
        std::find(params.begin(), params.end(), key) != params.end()) {
      continue;
    }
    r->Fail(entry.key_mark, p + "." + key,
            "is not a parameter of " + kind.name +
                (params.empty() ? " (it has none)"
                                : " (its parameters: " + Join(params) + ")"));
    ok = false;
  }
  return ok;
}

// The soft form's reference, in the output's display unit [SI]; 0 if
// none.
double ReadReference(const ConstraintKind& kind, const YamlEntries& e,
                     const YAML::Mark& item_mark, const std::string& p,
                     YamlReader* r) {
  if (!e.count("reference")) return 0.0;
  const SoftFormUnit* soft = FindSoftFormUnit(kind.name);
  if (soft == nullptr) {
    r->Fail(e.at("reference").key_mark, p + ".reference",
            kind.name + " has no soft form");
    return 0.0;
  }
  double reference = 0;
  YAML::Mark reference_mark;
  if (!r->ReadNumber(e, item_mark, p, "reference", &reference,
                     &reference_mark)) {
    return 0.0;
  }
  if (!(reference > 0.0 && reference <= 1e9)) {
    r->Fail(reference_mark, p + ".reference",
            "must be a positive number (in " +
                std::string(*soft->display_unit ? soft->display_unit
                                                : "the control's SI unit") +
                "), got " + FormatNumber(reference, 10));
  }
  return reference * soft->display_scale;
}

// The constraint `item` of the list (at `p`): its type, parameters,
// binding and reference; false if it is not made.
bool ReadConstraint(const AircraftModel& aircraft, const YAML::Node& item,
                    const std::string& p, const MotionLaws& motion,
                    const std::string& file, LawReader* laws,
                    FileConstraints* out, Specification* spec) {
  YamlReader& r = *laws->reader();
  YamlEntries e;
  std::string type;
  if (!r.ReadMap(item, item.Mark(), p, ConstraintKeys(), &e) ||
      !r.ReadString(e, item.Mark(), p, "type", &type)) {
    return false;
  }
  const ConstraintKind* kind = FindConstraintKind(type);
  if (kind == nullptr || !kind->bind) {
    r.Fail(
        e.at("type").key_mark, p + ".type",
        "unknown constraint type '" + type + "' (known: " + FileTypes() + ")");
    return false;
  }
  if (!CheckParameters(*kind, e, p, &r)) return false;
  FileConstraintSource source(*kind, e, item.Mark(), p, motion, aircraft, file,
                              laws, out);
  ConstraintLaws bound;
  if (!kind->bind(&source, &bound)) return false;
  spec->references.push_back(ReadReference(*kind, e, item.Mark(), p, &r));
  out->constraints.push_back(kind->make(bound));
  out->names.push_back(type);
  return true;
}

// The equations a constraint adds on a grid of n elements, through the
// real ConstraintBuilder.
int Equations(const Constraint& constraint, const Scales& scales, int n) {
  Trajectory traj;
  traj.t = UniformGrid(1.0, n);
  traj.nodes.resize(n + 1);
  traj.elements.assign(n, ElementVector::Zero());
  ceres::Problem problem;
  ConstraintBuilder builder(&traj, scales, &problem);
  constraint.AddTo(&builder);
  return builder.equations();
}

// A constraint's count a n + b: a per element and node, b in all (the
// phase condition), from the counts on grids of 3 and 5 elements.
struct EquationCount {
  int per_element = 0;
  int in_all = 0;
};
EquationCount CountEquations(const Constraint& constraint,
                             const Scales& scales) {
  const int e3 = Equations(constraint, scales, 3);
  const int e5 = Equations(constraint, scales, 5);
  EquationCount count;
  count.per_element = (e5 - e3) / 2;
  count.in_all = e3 - 3 * count.per_element;
  return count;
}

// The counts of all the constraints, and the terms that make them
// ("path 3 + roll_angle 1").
struct Counts {
  int per_element = 0, in_all = 0;
  std::string per_element_terms, in_all_terms;
  bool piloting = false;  // some constraint is a piloting condition
};
Counts CountAll(const FileConstraints& constraints, const Scales& scales) {
  const std::vector<std::unique_ptr<Constraint>>& list =
      constraints.constraints;
  Counts all;
  std::vector<std::string> terms, terms_in_all;
  for (size_t k = 0; k < list.size(); ++k) {
    const EquationCount count = CountEquations(*list[k], scales);
    if (count.per_element != 0 || count.in_all == 0) {
      all.per_element += count.per_element;
      terms.push_back(constraints.names[k] + " " +
                      std::to_string(count.per_element));
    }
    if (count.in_all != 0) {
      all.in_all += count.in_all;
      terms_in_all.push_back(constraints.names[k] + " " +
                             std::to_string(count.in_all));
    }
    std::unique_ptr<ceres::CostFunction> pilot(
        list[k]->CreatePilotingResidual(0.0, scales));
    all.piloting |= pilot != nullptr;
  }
  all.per_element_terms = Join(terms, " + ");
  all.in_all_terms = Join(terms_in_all, " + ");
  return all;
}

// The law of one check: in [lower, upper] at 257 times over the period,
// and back to its value at 0 after T; shown in the type's display unit.
void CheckConstraintLaw(const LawCheck& check, double T, bool periodic,
                        YamlReader* r) {
  const std::string& type = check.kind->name;
  const SoftFormUnit& soft = check.kind->soft;
  const std::string unit = std::string(" ") + soft.display_unit;
  constexpr int kSamples = 256;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = T * k / kSamples;
    const double value = check.law(t);
    if (!(value >= check.lower && value <= check.upper)) {
      r->Fail(check.mark, check.path,
              type + " " + FormatNumber(value / soft.display_scale, 10) + unit +
                  " at t = " + FormatNumber(t, 10) + " s is outside [" +
                  FormatNumber(check.lower / soft.display_scale, 10) + ", " +
                  FormatNumber(check.upper / soft.display_scale, 10) + "]" +
                  unit);
      break;
    }
  }
  const double a = check.law(0.0), c = check.law(T);
  if (periodic &&
      !(std::abs(c - a) <= kPeriodicTolerance * (1.0 + std::abs(a)))) {
    const double scale = 1.0 / soft.display_scale;
    r->Fail(check.mark, check.path,
            "the " + type +
                " law is not periodic: " + FormatNumber(a * scale, 10) + unit +
                " at 0, " + FormatNumber(c * scale, 10) + unit +
                " at T = " + FormatNumber(T, 10) +
                " s (a maneuver between two trims: boundary: split)");
  }
}

}  // namespace

void ReadConstraints(const AircraftModel& aircraft, const YamlEntries& top,
                     const YAML::Mark& top_mark, const MotionLaws& motion,
                     const std::string& file, LawReader* laws,
                     FileConstraints* out, Specification* spec) {
  YamlReader& r = *laws->reader();
  YAML::Node list;
  if (!r.Find(top, top_mark, "", "constraints", &list, &out->list_mark)) {
    return;
  }
  if (!list.IsSequence() || list.size() == 0) {
    r.Fail(out->list_mark, "constraints",
           "must be a sequence of constraints, each {type: ...}");
    return;
  }
  for (size_t k = 0; k < list.size(); ++k) {
    ReadConstraint(aircraft, list[k], "constraints[" + std::to_string(k) + "]",
                   motion, file, laws, out, spec);
  }
}

void CheckConstraintLaws(const FileConstraints& constraints, double T,
                         bool periodic, YamlReader* reader) {
  for (const LawCheck& check : constraints.law_checks) {
    CheckConstraintLaw(check, T, periodic, reader);
  }
}

void CheckEquationCount(const FileConstraints& constraints,
                        const AircraftModel& aircraft,
                        const Specification& spec, int regularized,
                        bool period_unknown, bool periodic,
                        YamlReader* reader) {
  const Counts count = CountAll(constraints, aircraft.scales());
  const int total = count.per_element, total_in_all = count.in_all;
  const std::string& counts = count.per_element_terms;
  const std::string& counts_in_all = count.in_all_terms;
  // The unknowns besides the grid's: none while the period is given; an
  // unknown period adds one, which a phase condition balances.
  const int extra_unknowns = period_unknown ? 1 : 0;
  const bool soft = spec.form == SpecificationForm::kSoft;
  if (soft && total + regularized < kNumControls) {
    reader->Fail(
        constraints.list_mark, "constraints",
        "the constraints give " + counts + " = " + std::to_string(total) +
            " equations per element and node and the regularization " +
            std::to_string(regularized) + "; the soft form needs at least " +
            std::to_string(kNumControls) +
            " (fewer outputs than controls: regularize the others)");
  } else if (!soft && total != kNumControls) {
    reader->Fail(
        constraints.list_mark, "constraints",
        "the constraints give " + counts + " = " + std::to_string(total) +
            " equations per element and node; " +
            (periodic ? "a periodic problem" : "a problem between two trims") +
            " needs " + std::to_string(kNumControls) + ", one per control (" +
            NamesOf(aircraft.controls()) +
            "); or form: soft for a redundant specification");
  } else if (total_in_all != extra_unknowns) {
    reader->Fail(
        constraints.list_mark, "constraints",
        "the constraints give " +
            (counts_in_all.empty()
                 ? std::string("no equation")
                 : counts_in_all + " = " + std::to_string(total_in_all) +
                       " equations") +
            " in all besides those per element and node; " +
            (period_unknown
                 ? std::string("an unknown period (period_s: unknown) "
                               "needs exactly 1, a phase condition that "
                               "fixes it (type: phase)")
                 : std::string("a problem with a given period (period_s) "
                               "has no unknown more to balance them (a "
                               "phase condition belongs to a problem "
                               "whose period is an unknown)")));
  } else if (!count.piloting) {
    reader->Fail(
        constraints.list_mark, "constraints",
        "no constraint gives the trims a piloting condition on the "
        "attitude (roll_angle, wing_axis, heading or symmetric_flight)");
  }
}

}  // namespace ifd
