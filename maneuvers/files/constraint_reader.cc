#include "ifd/maneuvers/files/constraint_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "ceres/problem.h"
#include "ifd/core/input_limits.h"
#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"
#include "ifd/core/text.h"
#include "ifd/core/trajectory.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"

namespace ifd {
namespace {

// Constraint laws are periodic to this relative tolerance (as the motion).
constexpr double kPeriodicTolerance = 1e-6;

// The keys of a constraint and the parameters of each type.
// "reference" (the soft form's weight, docs/maneuvers.md) is a key of every
// type.
const std::vector<std::string> kConstraintKeys = {
    "type", "control",     "value",    "speed_m_s", "gamma_deg",
    "node", "heading_deg", "beta_deg", "reference"};
const std::vector<std::string>& ConstraintParameters(const std::string& type) {
  static const std::map<std::string, std::vector<std::string>> table = {
      {"fixed_control", {"control", "value"}}, {"airspeed", {"speed_m_s"}},
      {"flight_path_angle", {"gamma_deg"}},    {"sideslip", {"beta_deg"}},
      {"phase", {"node", "heading_deg"}},
  };
  static const std::vector<std::string> none;
  const auto it = table.find(type);
  return it == table.end() ? none : it->second;
}

// The soft form's reference, in the output's display unit; 0 if none.
double ReadReference(const YamlEntries& e, const YAML::Mark& item_mark,
                     const std::string& p, const std::string& type,
                     YamlReader* reader) {
  YamlReader& r = *reader;
  double reference = 0;
  if (e.count("reference")) {
    const SoftOutputKind* soft = FindSoftOutputKind(type);
    YAML::Mark reference_mark;
    if (soft == nullptr) {
      r.Fail(e.at("reference").key_mark, p + ".reference",
             type + " has no soft form");
    } else if (r.ReadNumber(e, item_mark, p, "reference", &reference,
                            &reference_mark)) {
      if (!(reference > 0.0 && reference <= 1e9)) {
        r.Fail(reference_mark, p + ".reference",
               "must be a positive number (in " +
                   std::string(*soft->display_unit ? soft->display_unit
                                                   : "the control's SI "
                                                     "unit") +
                   "), got " + FormatNumber(reference, 10));
      }
      reference *= soft->display_scale;
    }
  }
  return reference;
}

// The constraint `item` of the list (at `p`); false if it is not made.
bool ReadConstraint(const AircraftModel& aircraft, const YAML::Node& item,
                    const std::string& p,
                    const std::shared_ptr<const Laws>& laws,
                    const std::string& source, LawReader* reader,
                    FileConstraints* out, Specification* spec) {
  LawReader& b = *reader;
  YamlReader& r = *reader->reader();
  YamlEntries e;
  std::string type;
  if (!r.ReadMap(item, item.Mark(), p, kConstraintKeys, &e) ||
      !r.ReadString(e, item.Mark(), p, "type", &type)) {
    return false;
  }
  const ConstraintKind* kind = FindConstraintKind(type);
  const YAML::Mark type_mark = e.at("type").key_mark;
  if (kind == nullptr) {
    r.Fail(type_mark, p + ".type",
           "unknown constraint type '" + type +
               "' (known: " + NamesOf(ConstraintKinds()) + ")");
    return false;
  }
  const bool control = type == "fixed_control";
  const std::vector<std::string>& params = ConstraintParameters(type);
  bool params_ok = true;
  for (const auto& [key, entry] : e) {
    if (key == "type" || key == "reference" ||
        std::find(params.begin(), params.end(), key) != params.end()) {
      continue;
    }
    r.Fail(entry.key_mark, p + "." + key,
           "is not a parameter of " + type +
               (params.empty() ? " (it has none)"
                               : " (its parameters: " + Join(params) + ")"));
    params_ok = false;
  }
  if (!params_ok) return false;
  ConstraintLaws c;
  auto needs = [&](const std::optional<ScalarLaw>& law, const char* key) {
    if (law) return true;
    r.Fail(type_mark, p + ".type", type + " needs the law motion." + key);
    return false;
  };
  if (type == "roll_angle" && needs(laws->roll_deg, "roll_deg")) {
    c.scalar = [laws](double t) {
      return laws->roll_deg->At(t).value * kDegree;
    };
  } else if (type == "wing_axis" && needs(laws->roll_deg, "roll_deg")) {
    // e_0 = R(chi i_1) i_3 with chi the roll law.
    c.vector = [laws](double t) {
      const double chi = laws->roll_deg->At(t).value * kDegree;
      return Eigen::Vector3d(0.0, -std::sin(chi), std::cos(chi));
    };
  } else if (type == "heading" && needs(laws->heading_deg, "heading_deg")) {
    c.scalar = [laws](double t) {
      return laws->heading_deg->At(t).value * kDegree;
    };
  } else if (type == "element_velocity" || type == "symmetric_flight") {
    c.vector = [laws](double t) { return laws->position.At(t).rate; };
  } else if (type == "path") {
    out->path_prescribed = true;
    c.vector = [laws](double t) { return laws->position.At(t).value; };
  } else if (type == "altitude") {
    c.scalar = [laws](double t) { return -laws->position.At(t).value[2]; };
  } else if (type == "sideslip") {
    // beta: the law given (a number or terms) [deg], else zero; the
    // trims' velocity is the path's rate.
    std::optional<ScalarLaw> given;
    if (e.count("beta_deg")) {
      ScalarLaw law;
      if (!b.ReadNumberOrLaw(e.at("beta_deg"), p + ".beta_deg", &law)) {
        return false;
      }
      given = law;
    }
    c.scalar = [given](double t) {
      return given ? given->At(t).value * kDegree : 0.0;
    };
    c.vector = [laws](double t) { return laws->position.At(t).rate; };
    if (given) {
      out->law_checks.push_back(
          {e.at("beta_deg").key_mark, p + ".beta_deg", type, c.scalar});
    }
  } else if (type == "airspeed" || type == "flight_path_angle") {
    // The law given (a number or terms), else the path's.
    const bool speed = type == "airspeed";
    const char* key = speed ? "speed_m_s" : "gamma_deg";
    std::optional<ScalarLaw> given;
    if (e.count(key)) {
      ScalarLaw law;
      if (!b.ReadNumberOrLaw(e.at(key), p + "." + key, &law)) {
        return false;
      }
      given = law;
    }
    const std::string where = p + "." + (given ? key : "type");
    const YAML::Mark mark = given ? e.at(key).key_mark : e.at("type").key_mark;
    if (speed) {
      c.scalar = [laws, given](double t) {
        return given ? given->At(t).value : laws->position.At(t).rate.norm();
      };
    } else {
      c.scalar = [laws, given](double t) {
        if (given) return given->At(t).value * kDegree;
        const Eigen::Vector3d v = laws->position.At(t).rate;
        return std::atan2(-v[2], std::hypot(v[0], v[1]));
      };
    }
    out->law_checks.push_back({mark, where, type, c.scalar});
  } else if (type == "phase") {
    c.index = 0;
    c.scalar = [](double) { return 0.0; };
    if (e.count("node")) {
      double node = 0;
      YAML::Mark node_mark;
      if (!r.ReadNumber(e, item.Mark(), p, "node", &node, &node_mark)) {
        return false;
      }
      if (!(node >= 1 && node <= limits::kMaxElements &&
            node == std::floor(node))) {
        r.Fail(e.at("node").key_mark, p + ".node",
               "must be a whole number in [1, n], got " +
                   FormatNumber(node, 10) + " (node 1 is the first)");
        return false;
      }
      c.index = static_cast<int>(node) - 1;
      c.origin = source + ":" + std::to_string(e.at("node").key_mark.line + 1) +
                 ": " + p + ".node";
    }
    if (e.count("heading_deg")) {
      double psi = 0;
      YAML::Mark psi_mark;
      if (!r.ReadNumber(e, item.Mark(), p, "heading_deg", &psi, &psi_mark)) {
        return false;
      }
      c.scalar = [psi](double) { return psi * kDegree; };
    }
  } else if (control) {
    std::string name;
    double value = 0;
    YAML::Mark value_mark;
    if (!r.ReadString(e, item.Mark(), p, "control", &name) ||
        !r.ReadNumber(e, item.Mark(), p, "value", &value, &value_mark)) {
      return false;
    }
    std::vector<std::string> controls;
    for (int i = 0; i < kNumControls; ++i) {
      const ControlInfo& info = aircraft.controls()[i];
      controls.push_back(info.name);
      if (info.name == name) {
        c.index = i;
        c.scalar = [value, info](double) { return value * info.display_scale; };
      }
    }
    if (c.index < 0) {
      r.Fail(e.at("control").key_mark, p + ".control",
             "unknown control '" + name + "' of " + aircraft.name() +
                 " (known: " + Join(controls) + ")");
    }
  }
  if (!c.scalar && !c.vector) return false;
  spec->references.push_back(ReadReference(e, item.Mark(), p, type, &r));
  out->constraints.push_back(kind->make(c));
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

}  // namespace

void ReadConstraints(const AircraftModel& aircraft, const YamlEntries& top,
                     const YAML::Mark& top_mark,
                     const std::shared_ptr<const Laws>& laws,
                     const std::string& source, LawReader* reader,
                     FileConstraints* out, Specification* spec) {
  YamlReader& r = *reader->reader();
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
                   laws, source, reader, out, spec);
  }
}

void CheckConstraintLaws(const FileConstraints& constraints, double T,
                         YamlReader* r) {
  for (const LawCheck& check : constraints.law_checks) {
    const bool speed = check.type == "airspeed";
    constexpr int kSamples = 256;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = T * k / kSamples;
      const double value = check.law(t);
      const double shown = speed ? value : value / kDegree;
      const bool in_range =
          speed ? value >= limits::kMinSpeed && value <= limits::kMaxSpeed
                : std::abs(value) <= 0.5 * kPi;
      if (!in_range) {
        r->Fail(check.mark, check.path,
                check.type + " " + FormatNumber(shown, 10) +
                    (speed ? " m/s" : " deg") +
                    " at t = " + FormatNumber(t, 10) + " s is outside " +
                    (speed ? "[" + FormatNumber(limits::kMinSpeed, 10) + ", " +
                                 FormatNumber(limits::kMaxSpeed, 10) + "] m/s"
                           : std::string("[-90, 90] deg")));
        break;
      }
    }
    const double a = check.law(0.0), c = check.law(T);
    if (!(std::abs(c - a) <= kPeriodicTolerance * (1.0 + std::abs(a)))) {
      const double scale = speed ? 1.0 : 1.0 / kDegree;
      const char* unit = speed ? " m/s" : " deg";
      r->Fail(check.mark, check.path,
              "the " + check.type +
                  " law is not periodic: " + FormatNumber(a * scale, 10) +
                  unit + " at 0, " + FormatNumber(c * scale, 10) + unit +
                  " at T = " + FormatNumber(T, 10) + " s");
    }
  }
}

void CheckEquationCount(const FileConstraints& constraints,
                        const AircraftModel& aircraft,
                        const Specification& spec, int regularized,
                        bool period_unknown, YamlReader* reader) {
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
            " equations per element and node; a periodic problem needs " +
            std::to_string(kNumControls) + ", one per control (" +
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
