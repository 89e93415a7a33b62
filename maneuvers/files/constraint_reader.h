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
#include "ifd/maneuvers/constraints/specification.h"
#include "ifd/maneuvers/files/law_reader.h"
#include "ifd/maneuvers/files/motion_section.h"
#include "ifd/model/aircraft_model.h"
#include "yaml-cpp/yaml.h"

namespace ifd {

// A constraint's own law, checked once the motion is known.
struct LawCheck {
  YAML::Mark mark;
  std::string path, type;
  std::function<double(double)> law;  // [m/s] or [rad]
};

struct FileConstraints {
  std::vector<std::unique_ptr<Constraint>> constraints;
  std::vector<std::string> names;  // their types
  std::vector<LawCheck> law_checks;
  bool path_prescribed = false;  // a path constraint: the trims fly it
  YAML::Mark list_mark;          // where `constraints` is written
};

// Reads the list `constraints` of the document's top-level entries, for
// `aircraft` and the motion's `laws`, into *out, and each constraint's
// reference (0: its type's default) into spec->references. `source` names
// the file in the messages given later (a phase node beyond the grid).
void ReadConstraints(const AircraftModel& aircraft, const YamlEntries& top,
                     const YAML::Mark& top_mark,
                     const std::shared_ptr<const Laws>& laws,
                     const std::string& source, LawReader* reader,
                     FileConstraints* out, Specification* spec);

// The constraints' own laws: finite, in range and periodic in value
// (sampled at 257 times over the period T).
void CheckConstraintLaws(const FileConstraints& constraints, double T,
                         YamlReader* reader);

// The count: kNumControls equations per element and node (at least that
// with the regularization in the soft form), as many in all (phase
// conditions) as the problem has unknowns besides the grid's (one for an
// unknown period), and a piloting condition for the trims. Counted through
// the real ConstraintBuilder on grids of 3 and 5 elements, where the laws
// are sound (the count evaluates them).
void CheckEquationCount(const FileConstraints& constraints,
                        const AircraftModel& aircraft,
                        const Specification& spec, int regularized,
                        bool period_unknown, YamlReader* reader);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_CONSTRAINT_READER_H_
