// The motion of a maneuver file (docs/maneuvers.md, "The motion"): the
// `motion` section's laws (position, roll_deg, heading_deg,
// angular_velocity) and the top-level `offset_m`, read, checked to be
// periodic where the problem is, and made into the reference motion that
// seeds the trims.
#ifndef IFD_MANEUVERS_FILES_MOTION_SECTION_H_
#define IFD_MANEUVERS_FILES_MOTION_SECTION_H_

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "Eigen/Core"
#include "ifd/io/yaml_reader.h"
#include "ifd/maneuvers/constraints/constraint_source.h"
#include "ifd/maneuvers/files/law_reader.h"
#include "ifd/maneuvers/files/motion_terms.h"
#include "ifd/maneuvers/reference_motion.h"
#include "yaml-cpp/yaml.h"

namespace ifd {

// The laws of the motion section, shared by the reference motion and the
// constraints' time laws. Angles in degrees as in the file.
struct FileMotionLaws {
  VectorLaw position;  // [m]
  std::optional<ScalarLaw> roll_deg, heading_deg;
  std::optional<VectorLaw> omega;  // explicit [rad/s]; none: derived
};

struct MotionSection {
  std::shared_ptr<FileMotionLaws> laws = std::make_shared<FileMotionLaws>();
  // Where each law's key is written ("position", "roll_deg", ...).
  std::map<std::string, YAML::Mark> marks;
  // The section and every law in it read without a problem.
  bool ok = false;
};

// The `motion` section of the document's top-level entries.
MotionSection ReadMotion(const YamlEntries& top, const YAML::Mark& top_mark,
                         LawReader* laws);

// The top-level `offset_m` [m], if given.
std::optional<Eigen::Vector3d> ReadOffset(const YamlEntries& top,
                                          const YAML::Mark& top_mark,
                                          LawReader* laws);

// Periodicity over the period T: the velocity, the roll and heading laws
// modulo 360 deg (and their rates), a given angular velocity and the
// attitude it turns through, and the offset (that of the path scaled by
// `amplitude`, whose `departures` scale with it); up to a heading change
// dpsi [rad] about the vertical (0: none): the velocity turned by it, the
// heading law changed by it.
void CheckMotionPeriodic(const MotionSection& motion, const YamlEntries& top,
                         std::optional<Eigen::Vector3d> offset,
                         double amplitude, const VectorLaw& departures,
                         double T, double dpsi, YamlReader* reader);

// The motion laws as the constraint types take them
// (maneuvers/constraints/constraint_source.h): in SI, the roll and heading
// empty where the file has none.
MotionLaws ConstraintMotion(const std::shared_ptr<const FileMotionLaws>& laws);

// The trim reference of a file maneuver: v = x_dot; omega given, or derived
// as the turn rate of the velocity plus the roll rate about it; the
// position where `path_prescribed` (a path constraint).
std::unique_ptr<ReferenceMotion> MakeFileMotion(
    std::shared_ptr<const FileMotionLaws> laws, bool path_prescribed,
    double gravity);

}  // namespace ifd

#endif  // IFD_MANEUVERS_FILES_MOTION_SECTION_H_
