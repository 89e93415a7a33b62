// A maneuver described in a YAML file (the format: docs/maneuvers.md):
// period, elements, reference speed, the prescribed motion as sums of terms
// (maneuvers/files/motion_terms.h), an optional position offset over the
// period, the angular velocity of the trim reference (derived or given) and the
// constraints, each a type of the library of
// maneuvers/constraints/constraint_kinds.h.
//
// Two steps, both before any solve: Load reads the file and its header
// (name, period, elements; unknown top-level keys); Make builds the
// maneuver for an aircraft and a period and checks what needs them: every
// key and term, the expressions (parse errors with their position), the
// tables, the control names, each constraint type's parameters and laws
// (the laws of airspeed, flight_path_angle, climb_rate and sideslip in range
// and periodic), the equation count (kNumControls per element and node, and
// none in all while the period is given: a phase condition needs an unknown
// period) and the periodicity of the motion. The steps are in
// maneuvers/files/: law_reader.h (laws and terms), motion_section.h (the
// motion and its periodicity), specification_reader.h (limits and the soft
// form) and constraint_reader.h (the constraints by the table, their laws
// and their count). Every problem is reported as
//   <file>:<line>: <key.path>: <problem>
// (src/io/yaml_reader.h), all of a file's problems together.
#ifndef IFD_MANEUVERS_FILES_MANEUVER_FILE_H_
#define IFD_MANEUVERS_FILES_MANEUVER_FILE_H_

#include <memory>
#include <string>

#include "ifd/maneuvers/maneuver.h"
#include "ifd/model/aircraft_model.h"
#include "yaml-cpp/yaml.h"

namespace ifd {

class ManeuverFile {
 public:
  // Reads `path`; nullptr with *error on a file that cannot be read, a YAML
  // syntax error, unknown top-level keys or a bad header.
  static std::unique_ptr<ManeuverFile> Load(const std::string& path,
                                            std::string* error);
  // The same from text; `source` names it in messages and `directory`
  // resolves the relative paths of tables.
  static std::unique_ptr<ManeuverFile> Parse(const std::string& text,
                                             const std::string& source,
                                             const std::string& directory,
                                             std::string* error);

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  // The file's T [s], or its first guess where the period is unknown.
  double period() const { return period_; }
  bool period_unknown() const { return period_unknown_; }
  int elements() const { return elements_; }  // the file's n
  // `boundary:` (ReadBoundary of end_trims.h): periodic, or a maneuver
  // between two trims.
  BoundaryForm boundary() const { return boundary_; }
  bool periodic() const { return boundary_ == BoundaryForm::kPeriodic; }
  // The aircraft the file is written for (its optional `aircraft:` key: the
  // name of a shipped aircraft file, data/aircraft/<name>.yaml), or "".
  // `ifd` flies it when --aircraft is not given.
  const std::string& aircraft() const { return aircraft_; }
  // That aircraft file's path (checked to exist when the file was read), or
  // "" without the key.
  const std::string& aircraft_path() const { return aircraft_path_; }

  // The maneuver for `aircraft` with period T (0: the file's; with an
  // unknown period, the first guess); nullptr
  // with *error (all the problems found) if the file does not pose a
  // periodic problem.
  // `amplitude` in [0, 1] scales the path's departures from steady flight
  // (the position terms other than line, helix and circle, and the offset
  // they make): 0 is the steady flight, 1 the maneuver (the amplitude
  // continuation of docs/maneuvers.md).
  std::unique_ptr<Maneuver> Make(const AircraftModel& aircraft, double period,
                                 std::string* error,
                                 double amplitude = 1.0) const;
  // Whether the path has departures from steady flight to scale.
  bool HasDepartures() const;

 private:
  ManeuverFile() = default;
  std::string source_, directory_;
  YAML::Node document_;
  std::string name_, description_, aircraft_, aircraft_path_;
  double period_ = 0;
  bool period_unknown_ = false;
  BoundaryForm boundary_ = BoundaryForm::kPeriodic;
  int elements_ = 0;
};

// The shipped maneuver file data/maneuvers/<name>.yaml of the source tree,
// or "" if there is none.
std::string ShippedManeuverFile(const std::string& name);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_MANEUVER_FILE_H_
