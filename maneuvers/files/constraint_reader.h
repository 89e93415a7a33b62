// The constraints of a maneuver file (docs/maneuvers.md, "Constraint
// types"): the list `constraints`, each {type: ..., its parameters,
// reference: ...}, a type of the table of
// maneuvers/constraints/constraint_kinds.h; the checks of their own laws
// (in range and periodic) and of their equation count (kNumControls per
// element and node, and in all as many as the problem has unknowns besides
// the grid's).
#ifndef IFD_MANEUVERS_FILES_CONSTRAINT_READER_H_
#define IFD_MANEUVERS_FILES_CONSTRAINT_READER_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/constraints/constraint.h"
#include "ifd/maneuvers/constraints/constraint_kinds.h"
#include "ifd/maneuvers/constraints/constraint_source.h"
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/maneuvers/files/law_reader.h"
#include "ifd/model/aircraft_model.h"
#include "yaml-cpp/yaml.h"

namespace ifd {

// A constraint's own law [SI], checked once the motion is known to lie in
// [lower, upper] and to be periodic (ConstraintSource::CheckLaw); its
// problems reported at `mark` and `path` in the display unit of its type.
struct LawCheck {
  YAML::Mark mark;
  std::string path;
  const ConstraintKind* kind;
  std::function<double(double)> law;
  double lower, upper;
};

struct FileConstraints {
  std::vector<std::unique_ptr<Constraint>> constraints;
  std::vector<std::string> names;  // their types
  std::vector<LawCheck> law_checks;
  bool path_prescribed = false;  // a path constraint: the trims fly it
  YAML::Mark list_mark;          // where `constraints` is written
};

// Reads the list `constraints` of the document's top-level entries, for
// `aircraft` and the `motion` laws, into *out, and each constraint's
// reference (0: its type's default) into spec->references: each item's
// type found in the table, its keys checked against the type's parameters,
// its laws bound by the type's binding (through a ConstraintSource on the
// item) and the constraint made by the type's make. `file` names the file
// in the messages given later (a phase node beyond the grid); `laws` reads
// the parameters that are laws.
void ReadConstraints(const AircraftModel& aircraft, const YamlEntries& top,
                     const YAML::Mark& top_mark, const MotionLaws& motion,
                     const std::string& file, LawReader* laws,
                     FileConstraints* out, Specification* spec);

// The constraints' own laws: finite, in range (sampled at 257 times over
// the period T) and, where the problem is periodic, periodic in value.
void CheckConstraintLaws(const FileConstraints& constraints, double T,
                         bool periodic, YamlReader* reader);

// The count: kNumControls equations per element and node (at least that
// with the regularization in the soft form), as many in all (phase
// conditions) as the problem has unknowns besides the grid's (one for an
// unknown period), and a piloting condition for the trims. Counted through
// the real ConstraintBuilder on grids of 3 and 5 elements, where the laws
// are sound (the count evaluates them).
void CheckEquationCount(const FileConstraints& constraints,
                        const AircraftModel& aircraft,
                        const Specification& spec, int regularized,
                        bool period_unknown, bool periodic, YamlReader* reader);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_CONSTRAINT_READER_H_
